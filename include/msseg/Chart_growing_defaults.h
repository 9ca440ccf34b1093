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
  /// feature seeding: where the noise level times the roughness share (see
  /// `rough_normals_from`) is this or more, a chart too small to be a face of the part (see
  /// `least_region_faces`) is noise once the iterations stop, and merges into its neighbours.
  /// The share keeps clean natural shapes out: they have no coplanar edges either, and there a
  /// small chart is a fine feature (the fangs of mannequin-devil at a small h_g).
  static constexpr double noise_chart_level = 0.5;
  /// feature seeding, on noisy meshes: how far a boundary's jump follows the raw normals where
  /// they turn less (`internal::boundary_jump()`): the exponent of their ratio, on a mesh that
  /// is noisy in full. 1/2: noise tilts the raw normals too, so they are trusted halfway.
  static constexpr double raw_turn_trust = 0.5;
  /// feature seeding: the median raw-normal roughness (`internal::raw_normal_roughness()`)
  /// from which a mesh counts as noisy, and from which it counts in full. Vertex noise of 0.2
  /// mean edges gives 0.14 to 0.2 on the benchmark's turned and prismatic parts; PSB's clean
  /// natural shapes mostly stay below 0.1 (`doc/benchmarks.md`, "Fillets against creases").
  static constexpr double rough_normals_from = 0.1;
  static constexpr double rough_normals_full = 0.15; ///< see `rough_normals_from`
};

} // namespace msseg

#endif
