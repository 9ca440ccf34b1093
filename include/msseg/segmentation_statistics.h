// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_SEGMENTATION_STATISTICS_H
#define MSSEG_SEGMENTATION_STATISTICS_H

#include <cstddef>

namespace msseg {

/// \ingroup PkgMSSegSegmentation
/// Where the Lloyd iterations of chart growth stand: not begun, still running, or why they
/// stopped. A finished run reports one of the last three; `not_run` and `running` describe a
/// `Chart_growing` before `initialize()` and between its steps.
enum class Stop_reason {
  not_run,        ///< no iteration has run (`Chart_growing::initialize()` not called)
  running,        ///< initialised, and the iterations go on
  converged,      ///< the seeds stopped moving
  cycle,          ///< a set of seeds came back
  iteration_limit ///< the iteration limit, or a callback, stopped them
};

/// \ingroup PkgMSSegSegmentation
/// returns the name of `r` as `msseg segment` reports it: "converged", "cycle", "limit",
/// "running" or "not run".
inline const char *to_string(Stop_reason r) {
  switch (r) {
  case Stop_reason::not_run:
    return "not run";
  case Stop_reason::running:
    return "running";
  case Stop_reason::converged:
    return "converged";
  case Stop_reason::cycle:
    return "cycle";
  case Stop_reason::iteration_limit:
    return "limit";
  }
  return "not run";
}

/// \ingroup PkgMSSegSegmentation
/// What `estimate_number_of_charts()` found, and why it chose its count. All zero when the
/// count was given.
struct Chart_count_estimate {
  std::size_t number_of_charts = 0; ///< the count chosen
  std::size_t jumps = 0;            ///< patches bounded by the jumps of the normal field, all sizes
  std::size_t patches = 0;          ///< those patches once smooth boundaries are joined, all sizes
  std::size_t counted_patches = 0;  ///< patches large enough to be a chart (before the bound)
  /// of those, the patches narrower than h_g that count as their boundary is a crease
  std::size_t narrow_crease_patches = 0;
  std::size_t maximum = 0;           ///< the upper bound
  double feature_threshold = 0;      ///< |n_i - n_j| at or above which an edge bounds patches
  double minimum_patch_share = 0;    ///< of the mean area of `maximum` charts, for a patch to count
  double smallest_counted_share = 0; ///< the smallest counted patch, a share of the surface
  double largest_uncounted_share = 0; ///< the largest patch left out, a share of the surface
};

/// \ingroup PkgMSSegSegmentation
/// What a run did, filled through the named parameter `msseg::parameters::statistics(&s)`:
/// the stage 1 members by `mean_shift_face_normals()`, the stage 2 members by `grow_charts()`,
/// all by `segment_mesh()`.
struct Segmentation_statistics {
  // Stage 1, mean shift.
  double geometric_bandwidth = 0;          ///< h_g used, relative to the longest bbox edge
  double geometric_bandwidth_absolute = 0; ///< h_g used, in model units
  double normal_bandwidth = 0;             ///< h_n used
  std::size_t modes = 0;                   ///< distinct modes after merging (and pruning)
  std::size_t degenerate_faces = 0;        ///< faces without a normal (zero area)
  std::size_t pruned_faces = 0;            ///< faces of small regions given a neighbour's mode
  double mean_shift_iterations = 0;        ///< mean number of iterations per face
  double neighbours_per_face = 0;          ///< mean k-d tree hits per face and iteration
  double mean_shift_seconds = 0;           ///< wall-clock time of stage 1
  // Stage 2, chart growth.
  std::size_t charts = 0;     ///< charts returned
  std::size_t iterations = 0; ///< Lloyd iterations (Phase 1 + Phase 2), seeding included
  /// why the iterations stopped; `not_run` until `grow_charts()` fills it
  Stop_reason stop_reason = Stop_reason::not_run;
  std::size_t removed_seeds = 0; ///< seeds whose chart could not grow, moved elsewhere
  double growth_seconds = 0;     ///< wall-clock time of stage 2
  /// the automatic chart count (`automatic_number_of_charts`); zero when N_c was given.
  Chart_count_estimate chart_count;
};

} // namespace msseg

#endif
