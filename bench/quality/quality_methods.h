// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The segmentations the quality benchmark scores: msseg with its defaults (N given or found),
// with each chart cost, literal and without mean shift, and CGAL's VSA and SDF.
#ifndef MSSEG_BENCH_QUALITY_METHODS_H
#define MSSEG_BENCH_QUALITY_METHODS_H

#include "quality_shapes.h"

#include <cstddef>
#include <string>
#include <vector>

namespace quality {

/// the method names in table order: default, auto-count, fig4, feature, crease, mcgim, auto,
/// literal, literal-fig4, no-mean-shift, vsa, sdf, sharp.
const std::vector<std::string> &quality_method_names();

/// one line per method for --help.
std::string quality_method_descriptions();

/// splits a comma-separated list, keeps the table order; throws `std::invalid_argument`
/// naming an unknown method.
std::vector<std::string> parse_quality_methods(const std::string &list);

/// the dihedral angle, in degrees, of method "sharp" (the reference's flood fill angle).
constexpr double sharp_method_angle = 25;

/// whether method `name` is given N (auto-count and sharp find their own count).
bool takes_number_of_charts(const std::string &name);

/// how many runs method `name` gets when `wanted` random seeds are asked for: `wanted` for
/// ours (stage 2's first seed), 1 for VSA, SDF and sharp, which as run here take no seed.
unsigned random_seeds_of(const std::string &name, unsigned wanted);

/// the labels per face of `mesh` that method `name` gives for `charts` charts (SDF takes
/// `sdf_clusters` clusters instead), ours with `random_seed`; throws what the method throws.
std::vector<std::size_t> run_quality_method(const std::string &name, const Mesh &mesh,
                                            std::size_t charts, std::size_t sdf_clusters,
                                            unsigned random_seed = 0);

} // namespace quality

#endif
