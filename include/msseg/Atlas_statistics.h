// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_ATLAS_STATISTICS_H
#define MSSEG_ATLAS_STATISTICS_H

#include <cstddef>

namespace msseg {

/// \ingroup PkgMSSegAtlas
/// What `parameterize_charts()` did, filled through the named parameter
/// `msseg::parameters::atlas_statistics(&s)`.
struct Atlas_statistics {
  std::size_t input_charts = 0; ///< distinct chart ids given
  /// chart ids whose faces fell into several edge-connected parts, each made a chart
  std::size_t disconnected_charts_split = 0;
  // Step 1, disks.
  std::size_t charts_cut = 0;          ///< charts made disks by cuts inside them
  std::size_t cut_edges = 0;           ///< edges cut inside charts (the last cuts kept)
  double cut_length = 0;               ///< their length, in model units
  std::size_t closed_charts_split = 0; ///< closed charts (no boundary) split in two
  std::size_t disk_rule_splits = 0;    ///< charts split where no cut rule applied
  // Steps 2 and 3, flattening and its checks.
  std::size_t parameterizations = 0;   ///< charts flattened, repeats included
  std::size_t splits_for_flips = 0;    ///< charts split for flipped triangles
  std::size_t splits_for_stretch = 0;  ///< charts split for L-infinity stretch above the bound
  std::size_t splits_for_overlaps = 0; ///< charts split as they overlapped themselves
  std::size_t splits_for_failures = 0; ///< charts split as the solver failed
  std::size_t unresolved_charts = 0;   ///< single triangles still failing a check (degenerate)
  double maximum_stretch = 0;          ///< the bound used
  // Step 4, packing.
  std::size_t charts = 0;              ///< charts in the atlas
  double texels_per_unit = 0;          ///< texels per model unit of length
  double packing_efficiency = 0;       ///< chart area over the atlas's area
  double cut_seconds = 0;              ///< the time of step 1, in seconds
  double parameterization_seconds = 0; ///< steps 2 and 3, the splits' cuts included
  double packing_seconds = 0;          ///< step 4
};

} // namespace msseg

#endif
