// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_FEATURE_SENSITIVE_CHART_COST_H
#define MSSEG_FEATURE_SENSITIVE_CHART_COST_H

#include <msseg/chart_cost.h>

namespace msseg {

/// \ingroup PkgMSSegChartCosts
/// the paper's eq. 3, `||N_i - N_j||`, on the (filtered) normals: the default under `literal`
/// (otherwise `Crease_and_concavity_chart_cost`). Gentle turning adds up, so a long smooth bend
/// costs as much as a crease.
///
/// \cgalModels{ChartCost}
struct Feature_sensitive_chart_cost {
  /// the cost of growing a chart across `e`.
  double operator()(const Chart_cost_edge &e) const { return (e.from_normal - e.to_normal).norm(); }
};

} // namespace msseg

#endif
