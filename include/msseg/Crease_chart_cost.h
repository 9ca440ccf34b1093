// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_CREASE_CHART_COST_H
#define MSSEG_CREASE_CHART_COST_H

#include <msseg/chart_cost.h>

namespace msseg {

/// \ingroup PkgMSSegChartCosts
/// `||N_i - N_j||^2`: smooth turning (m steps of theta/m cost theta^2/m) sums to almost
/// nothing, while creases stay costly.
///
/// \cgalModels{ChartCost}
struct Crease_chart_cost {
  /// the cost of growing a chart across `e`.
  double operator()(const Chart_cost_edge &e) const {
    const double d = (e.from_normal - e.to_normal).norm();
    return d * d;
  }
};

} // namespace msseg

#endif
