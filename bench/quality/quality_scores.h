// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The quality benchmark's scores: matched area between two labelings of one mesh, and the
// mean angle between face normals and their true normals.
#ifndef MSSEG_BENCH_QUALITY_SCORES_H
#define MSSEG_BENCH_QUALITY_SCORES_H

#include "quality_shapes.h"

#include <cstddef>
#include <vector>

namespace quality {

/// pairs reference and predicted charts one to one, greedily by decreasing shared area, and
/// returns the share of the surface in matched pairs: 1 for the same partition, whatever the
/// label values. Both labelings are per face of `mesh`.
double matched_area(const Mesh &mesh, const std::vector<std::size_t> &reference,
                    const std::vector<std::size_t> &predicted);

/// the number of distinct labels whose faces cover at least `share` of the area.
std::size_t count_labels_covering(const Mesh &mesh, const std::vector<std::size_t> &labels,
                                  double share);

/// the mean over faces of the angle, in degrees, between a face's normal and `true_normal`.
double mean_normal_error_degrees(const Mesh &mesh, const std::vector<Vector> &true_normal);

} // namespace quality

#endif
