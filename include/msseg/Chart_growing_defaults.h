// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_CHART_GROWING_DEFAULTS_H
#define MSSEG_CHART_GROWING_DEFAULTS_H

#include <cstddef>

namespace msseg {

/// \ingroup PkgMSSegSegmentation
/// Defaults of stage 2.
struct Chart_growing_defaults {
  static constexpr double chart_distance_epsilon = 1e-5; ///< the paper's epsilon
  /// the limit on the iterations once all seeds are placed.
  static constexpr std::size_t maximum_growth_iterations = 100;
  /// the iterations stop once one moves less than this share of the area to another chart
  /// (0 under `literal`).
  static constexpr double settled_area_share = 0.01;
  /// charts below this share of the mean chart area cannot grow.
  static constexpr double minimum_chart_share = 0.1;
  /// feature seeding: stage 1's regions are flood-filled across filtered-normal jumps below
  /// this fraction of h_n (a jump of h_n or more is a feature; half of it is not noise).
  static constexpr double region_jump_in_h_n = 0.5;
  /// feature seeding: the sweeps of `internal::recover_narrow_features()`.
  static constexpr unsigned narrow_feature_sweeps = 10;
  /// feature seeding, on noisy meshes: a region with fewer faces than this and less area than
  /// a disc of radius h_g is too small to be a face of the part, and merges first.
  static constexpr double least_region_faces = 20;
  /// feature seeding: a mesh with this share of coplanar edges or more is clean (a CAD
  /// tessellation), where a region of two triangles is a face of the part and a raw normal
  /// can be trusted; below it, the mesh counts as noisy in proportion.
  static constexpr double clean_coplanar_share = 0.2;
};

} // namespace msseg

#endif
