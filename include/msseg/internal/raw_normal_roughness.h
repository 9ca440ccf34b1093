// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_RAW_NORMAL_ROUGHNESS_H
#define MSSEG_INTERNAL_RAW_NORMAL_ROUGHNESS_H

#include <msseg/Chart_growing_defaults.h>
#include <msseg/internal/dual_graph.h>
#include <msseg/internal/face_data.h>
#include <msseg/internal/median.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace msseg {
namespace internal {

/// how rough the raw normals are: the median, over the faces, of |n_f - m_f|, with m_f the
/// normalised sum of the raw normals of f's neighbours. On a smooth mesh a face's normal is
/// close to its neighbours' mean (equal on a plane; a third of a facet's turn on a cylinder
/// cut into quads); vertex noise tilts each face on its own. Degenerate faces take no part. 0
/// for a mesh with no such face.
inline double raw_normal_roughness(const Dual_graph &graph, const Face_data &data) {
  std::vector<double> roughness;
  roughness.reserve(data.size());
  for (std::uint32_t f = 0; f < data.size(); ++f) {
    if (data.degenerate[f])
      continue;
    Vector3 sum = Vector3::Zero();
    for (auto e : make_iterator_range(out_edges(f, graph)))
      if (!data.degenerate[target(e, graph)])
        sum += data.normal[target(e, graph)];
    const double length = sum.norm();
    if (length > 0)
      roughness.push_back((data.normal[f] - sum / length).norm());
  }
  return roughness.empty() ? 0. : upper_median(roughness);
}

/// how far a mesh of this `raw_normal_roughness()` is noisy, in [0, 1]: 0 up to
/// `Chart_growing_defaults::rough_normals_from`, 1 from `rough_normals_full`, linear between.
inline double rough_share(double roughness) {
  constexpr double from = Chart_growing_defaults::rough_normals_from;
  constexpr double full = Chart_growing_defaults::rough_normals_full;
  return std::clamp((roughness - from) / (full - from), 0., 1.);
}

} // namespace internal
} // namespace msseg

#endif
