// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_FEATURE_SENSITIVE_CHART_COST_H
#define MSSEG_FEATURE_SENSITIVE_CHART_COST_H

#include <msseg/chart_cost.h>

namespace msseg {

/// the paper's eq. 3, `||N_i - N_j||`, on the (filtered) normals: the default `ChartCost`.
/// Gentle turning adds up, so a long smooth bend costs as much as a crease.
struct Feature_sensitive_chart_cost {
  double operator()(const Chart_cost_edge &e) const { return (e.from_normal - e.to_normal).norm(); }
};

} // namespace msseg

#endif
