// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_MEAN_SHIFT_DEFAULTS_H
#define MSSEG_MEAN_SHIFT_DEFAULTS_H

namespace msseg {

/// \ingroup PkgMSSegSegmentation
/// Defaults of stage 1, in one place so the documentation and the tool can quote them.
struct Mean_shift_defaults {
  static constexpr double geometric_bandwidth_in_mean_edges = 3.0; ///< h_g = 3 x mean edge
  /// the default h_n's floor, the paper's 0.3 (about 17 degrees); see
  /// `internal::default_normal_bandwidth()`.
  static constexpr double normal_bandwidth = 0.3;
  /// the default h_n's multiple of the median normal difference across edges.
  static constexpr double normal_noise_factor = 1.5;
  /// below the 1.0 of a 60-degree crease, so creases of 60 degrees and more stay apart.
  static constexpr double maximum_default_normal_bandwidth = 0.8;
  static constexpr unsigned int number_of_iterations = 50; ///< the cap of each face's climb
  static constexpr double convergence_tolerance = 1e-3;    ///< of both bandwidths
  static constexpr double mode_merge_tolerance = 0.5;      ///< of both bandwidths
  /// minimum region area: the area of a disc of this radius, as a fraction of h_g.
  static constexpr double minimum_region_radius_in_windows = 1.0 / 3.0;
};

} // namespace msseg

#endif // MSSEG_MEAN_SHIFT_DEFAULTS_H
