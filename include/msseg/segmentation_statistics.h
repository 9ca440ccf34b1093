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
  settled,        ///< an iteration moved less than the settled share of the area to another chart
  iteration_limit ///< the iteration limit, or a callback, stopped them
};

/// \ingroup PkgMSSegSegmentation
/// returns the name of `r` as `msseg segment` reports it: "converged", "cycle", "settled", "limit",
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
  case Stop_reason::settled:
    return "settled";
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
  /// charts too small to be a face of a noisy part, merged into their neighbours once the
  /// iterations stopped (`Chart_growing::remove_noise_charts()`): so many fewer than asked
  std::size_t removed_noise_charts = 0;
  double growth_seconds = 0; ///< wall-clock time of stage 2
  /// the automatic chart count (`automatic_number_of_charts`); zero when N_c was given.
  Chart_count_estimate chart_count;
};

/// \ingroup PkgMSSegSegmentation
/// What a statistic is, for a writer that groups them: `msseg segment --stats` puts the
/// bandwidths under "parameters" and the times under "seconds" (without the suffix
/// `_seconds`); Python's dict keeps all of them at the top.
enum class Statistic_kind {
  result,    ///< what the run found or did
  parameter, ///< a value the run used, given or chosen by default (stage 1's bandwidths)
  seconds    ///< a wall-clock time, named `..._seconds`
};

/// \ingroup PkgMSSegSegmentation
/// calls `visit(name, value, kind)` on every member of `c`, `value` a const reference to the
/// member, `name` its key in `--stats`' and Python's `chart_count`; `kind` is always
/// `Statistic_kind::result`.
template <class Visit> void for_each_field(const Chart_count_estimate &c, Visit &&visit) {
  constexpr Statistic_kind result = Statistic_kind::result;
  visit("chosen", c.number_of_charts, result);
  visit("maximum", c.maximum, result);
  visit("jumps", c.jumps, result);
  visit("patches", c.patches, result);
  visit("counted_patches", c.counted_patches, result);
  visit("narrow_crease_patches", c.narrow_crease_patches, result);
  visit("feature_threshold", c.feature_threshold, result);
  visit("minimum_patch_share", c.minimum_patch_share, result);
  visit("smallest_counted_share", c.smallest_counted_share, result);
  visit("largest_uncounted_share", c.largest_uncounted_share, result);
}

/// \ingroup PkgMSSegSegmentation
/// calls `visit(name, value, kind)` on every stage 1 member of `s`, in the order of the
/// struct's declaration: `value` is a const reference to the member, `name` its key in
/// `msseg segment --stats` and in Python's `statistics` dict, `kind` what it is.
template <class Visit>
void for_each_mean_shift_field(const Segmentation_statistics &s, Visit &&visit) {
  visit("hg", s.geometric_bandwidth, Statistic_kind::parameter);
  visit("hg_absolute", s.geometric_bandwidth_absolute, Statistic_kind::parameter);
  visit("hn", s.normal_bandwidth, Statistic_kind::parameter);
  visit("modes", s.modes, Statistic_kind::result);
  visit("degenerate_faces", s.degenerate_faces, Statistic_kind::result);
  visit("pruned_faces", s.pruned_faces, Statistic_kind::result);
  visit("mean_shift_iterations_per_face", s.mean_shift_iterations, Statistic_kind::result);
  visit("neighbours_per_face", s.neighbours_per_face, Statistic_kind::result);
  visit("mean_shift_seconds", s.mean_shift_seconds, Statistic_kind::seconds);
}

/// \ingroup PkgMSSegSegmentation
/// calls `visit(name, value, kind)` on every stage 2 member of `s`, as
/// `for_each_mean_shift_field()` does; `stop_reason` comes as a `Stop_reason` (see
/// `to_string()`), and `chart_count` as a `Chart_count_estimate`, whose own fields
/// `for_each_field()` lists.
template <class Visit> void for_each_growth_field(const Segmentation_statistics &s, Visit &&visit) {
  visit("charts", s.charts, Statistic_kind::result);
  visit("iterations", s.iterations, Statistic_kind::result);
  visit("stop_reason", s.stop_reason, Statistic_kind::result);
  visit("removed_seeds", s.removed_seeds, Statistic_kind::result);
  visit("removed_noise_charts", s.removed_noise_charts, Statistic_kind::result);
  visit("growth_seconds", s.growth_seconds, Statistic_kind::seconds);
  visit("chart_count", s.chart_count, Statistic_kind::result);
}

/// \ingroup PkgMSSegSegmentation
/// calls `visit(name, value, kind)` on every member of `s`, stage 1's then stage 2's
/// (`for_each_mean_shift_field()`, `for_each_growth_field()`): the one list of the
/// statistics, which the tool's `--stats` and Python's dict both write.
template <class Visit> void for_each_field(const Segmentation_statistics &s, Visit &&visit) {
  for_each_mean_shift_field(s, visit);
  for_each_growth_field(s, visit);
}

} // namespace msseg

#endif
