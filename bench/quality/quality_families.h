// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The quality benchmark's case families, each run over the chosen methods into one table.
#ifndef MSSEG_BENCH_QUALITY_FAMILIES_H
#define MSSEG_BENCH_QUALITY_FAMILIES_H

#include "quality_table.h"

#include <cstddef>
#include <string>
#include <vector>

namespace quality {

struct Options {
  std::vector<std::string> methods;
  bool quick = false;        ///< one case per family
  std::string cgal_meshes;   ///< CGAL's data/meshes folder
  std::string shared_data;   ///< the folder with meshes/ and psb/; may not exist
  std::size_t psb_limit = 0; ///< the first K PSB models only; 0 for all
  /// each of our scores is the mean over stage 2's random seeds 0 to K - 1 (VSA and SDF run
  /// once): single runs differ by more between seeds than small changes move them.
  unsigned random_seeds = 1;
  /// the seeds of the CAD parts' vertex noise: 1 and 2 are the cases tuned on, others are
  /// held out.
  std::vector<unsigned> cad_noise_seeds = {1, 2};
};

/// the family names in run order: polyhedra, cad, fandisk, psb, resolution, stage1.
const std::vector<std::string> &family_names();

/// runs family `name`; a family whose data is missing gives a table holding only a note.
Table run_family(const std::string &name, const Options &options);

/// the PSB family (quality_psb.cpp).
Table psb_family(const Options &options);

} // namespace quality

#endif
