// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_RECOVER_NARROW_FEATURES_H
#define MSSEG_INTERNAL_RECOVER_NARROW_FEATURES_H

#include <msseg/internal/dual_graph.h>
#include <msseg/internal/face_data.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace msseg {
namespace internal {

/// gives back its raw normal to every face of a clean mesh whose filtered normal `normal` is
/// 2 h_n or more from it, and calls `restored(f)` for each: stage 1 gave it a mode its own
/// geometry contradicts (a small region pruned into its surroundings: a hole's wall in a CAD
/// export, or on a coarse one every face but the largest's). On a noisy mesh noise tilts faces
/// that far, and raw normals there made charts of noise spots.
template <class Restored = void (*)(std::uint32_t)>
void restore_contradicted_raw_normals(
    const Face_data &data, std::vector<Vector3> &normal, double h_n,
    Restored restored = [](std::uint32_t) {}) {
  const double restore = 2 * h_n;
  for (std::uint32_t f = 0; f < data.size(); ++f)
    if (!data.degenerate[f] && (data.normal[f] - normal[f]).norm() >= restore) {
      normal[f] = data.normal[f];
      restored(f);
    }
}

/// gives every face whose filtered normal lies outside the normal window of its own raw normal
/// (`|raw - filtered| >= h_n`) the filtered normal of the neighbour that lies closest to its raw
/// normal, where that one is closer: mean shift pulls the faces of a feature narrower than its
/// window into the larger mode beside it, but their raw normals still point the feature's way.
/// Sweeps, each on the normals of the last, until nothing changes or `sweeps` are done; returns
/// the faces changed. Then, with `restore_raw` (a clean mesh),
/// `restore_contradicted_raw_normals()`.
inline std::size_t recover_narrow_features(const Dual_graph &graph, const Face_data &data,
                                           std::vector<Vector3> &normal, double h_n,
                                           unsigned sweeps, bool restore_raw) {
  std::vector<char> changed(data.size(), 0);
  const double h_n2 = h_n * h_n;
  for (unsigned sweep = 0; sweep < sweeps; ++sweep) {
    std::vector<Vector3> next = normal;
    std::size_t moved = 0;
    for (std::uint32_t f = 0; f < data.size(); ++f) {
      if (data.degenerate[f])
        continue;
      double best = (data.normal[f] - normal[f]).squaredNorm();
      if (best < h_n2)
        continue;
      std::uint32_t from = f;
      for (auto e : make_iterator_range(out_edges(f, graph))) {
        const std::uint32_t g = target(e, graph);
        const double d = (data.normal[f] - normal[g]).squaredNorm();
        if (d < best) {
          best = d;
          from = g;
        }
      }
      if (from != f) {
        next[f] = normal[from];
        changed[f] = 1;
        ++moved;
      }
    }
    normal.swap(next);
    if (moved == 0)
      break;
  }
  if (restore_raw)
    restore_contradicted_raw_normals(data, normal, h_n, [&](std::uint32_t f) { changed[f] = 1; });
  return std::size_t(std::count(changed.begin(), changed.end(), 1));
}

} // namespace internal
} // namespace msseg

#endif
