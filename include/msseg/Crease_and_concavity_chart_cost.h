// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_CREASE_AND_CONCAVITY_CHART_COST_H
#define MSSEG_CREASE_AND_CONCAVITY_CHART_COST_H

#include <msseg/chart_cost.h>

#include <algorithm>

namespace msseg {

/// \ingroup PkgMSSegChartCosts
/// the default chart cost: creases beyond the noise, then concave turning.
///
/// With d = `||N_i - N_j||` on the filtered normals, an edge costs
/// `max(0, d - noise_threshold)^2 + turning_weight * d * w`, where `w` is
/// `convex_turning_weight` on a convex edge (the faces bend away from each other,
/// `(c_j - c_i) . (N_i - N_j) < 0`) and 1 otherwise.
/// - The squared crease term makes a crease cost more than any smooth turn of the same total
///   angle (m steps of theta/m cost theta^2/m), and the threshold drops the small jumps that
///   noise leaves between filtered normals, so a noisy cylinder is one chart and the balance
///   between creases and gentle turning no longer depends on the resolution.
/// - Where there is no crease (natural shapes), the small turning term decides. Convex turning
///   counts less, after the minima rule: parts meet at concave creases (Katz and Tal).
///
/// `doc/manual.md` ("The default chart cost") gives the measurements behind the defaults.
///
/// \cgalModels{ChartCost}
struct Crease_and_concavity_chart_cost {
  /// normal jumps up to this (about 5.7 degrees) pay no crease term.
  double noise_threshold = 0.1;
  /// weight of the turning term against the crease term.
  double turning_weight = 0.2;
  /// share of the turning term a convex edge pays.
  double convex_turning_weight = 0.2;

  /// the cost of growing a chart across `e`.
  double operator()(const Chart_cost_edge &e) const {
    const Eigen::Vector3d jump = e.from_normal - e.to_normal;
    const double d = jump.norm();
    const double crease = std::max(0., d - noise_threshold);
    const bool convex = (e.to_centroid - e.from_centroid).dot(jump) < 0;
    return crease * crease + turning_weight * d * (convex ? convex_turning_weight : 1.);
  }
};

} // namespace msseg

#endif
