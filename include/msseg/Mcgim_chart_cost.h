// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_MCGIM_CHART_COST_H
#define MSSEG_MCGIM_CHART_COST_H

#include <msseg/chart_cost.h>

#include <algorithm>

namespace msseg {

/// \ingroup PkgMSSegChartCosts
/// MCGIM's eq. 4 (Sander et al. 2003): `(1 - N_r . N_j) ||c_i - c_j||`, with `N_r` the mean
/// normal of the chart's settled faces (the face grown from, while the chart has none).
///
/// \cgalModels{ChartDependentChartCost}
struct Mcgim_chart_cost {
  /// the sum of the normals of the chart's settled faces.
  using Chart_state = Eigen::Vector3d;
  /// no face yet: the zero sum.
  Chart_state empty_chart() const { return Chart_state::Zero(); }
  /// adds a settled face's normal to the sum.
  void add_face(Chart_state &sum, const Eigen::Vector3d &normal) const { sum += normal; }
  /// the cost of growing the chart of normal sum `sum` across `e`.
  double operator()(const Chart_state &sum, const Chart_cost_edge &e) const {
    const double length = sum.norm();
    const Eigen::Vector3d n_r = length > 0 ? Eigen::Vector3d(sum / length) : e.from_normal;
    const double c = std::max(0., 1. - n_r.dot(e.to_normal));
    return c * (e.from_centroid - e.to_centroid).norm();
  }
};

} // namespace msseg

#endif
