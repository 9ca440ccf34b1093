// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The quality benchmark's case families, each run over the chosen methods into one table.
#ifndef MSSEG_BENCH_QUALITY_FAMILIES_H
#define MSSEG_BENCH_QUALITY_FAMILIES_H

#include "quality_table.h"

#include <cstddef>
#include <ostream>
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

  // The fine-feature families of issue 27 (quality_fine_families.cpp).
  std::string split = "both";        ///< the cases run: "tune", "test" or "both"
  std::string n_convention = "both"; ///< N: "all" reference patches, "share" (>= 0.5 %), "both"
  std::size_t parts = 24;            ///< generated parts of each kind (turned, prismatic)
  std::vector<unsigned> part_noise_seeds = {1, 2}; ///< the vertex noise seeds of those parts
  std::string dump_dir;  ///< if not empty, each case's mesh and reference are written there
  bool per_case = false; ///< also print one row per case and method
};

/// the family names in run order: polyhedra, cad, fandisk, psb, resolution, stage1, then the
/// fine-feature families turned, prismatic, cad-export, cgal-cad, fig4, fandisk-n.
const std::vector<std::string> &family_names();

/// the families run when none is named: those of issue 10 (polyhedra to stage1).
const std::vector<std::string> &default_family_names();

/// runs family `name`; a family whose data is missing gives a table holding only a note. The
/// fine-feature families give a summary table per split (and the per-case tables if asked).
std::vector<Table> run_family(const std::string &name, const Options &options);

/// whether `name` is one of the fine-feature families.
bool is_fine_feature_family(const std::string &name);

/// the fine-feature family `name` (quality_fine_families.cpp).
std::vector<Table> fine_feature_family(const std::string &name, const Options &options);

/// checks every measure and the part generators on hand-built cases with known answers;
/// prints one line per check to `out` and returns the number of failed checks
/// (quality_self_test.cpp).
int run_self_test(std::ostream &out, const Options &options);

/// the PSB family (quality_psb.cpp).
Table psb_family(const Options &options);

} // namespace quality

#endif
