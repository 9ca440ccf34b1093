// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_MERGE_WEAKEST_BOUNDARIES_H
#define MSSEG_INTERNAL_MERGE_WEAKEST_BOUNDARIES_H

#include <msseg/Chart_growing_defaults.h>
#include <msseg/internal/Index_sets.h>
#include <msseg/internal/dual_graph.h>
#include <msseg/internal/face_data.h>
#include <msseg/internal/feature_patches.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <queue>
#include <tuple>
#include <vector>

namespace msseg {
namespace internal {

/// the share of the dual graph's edges whose two faces have raw normals closer than
/// `coplanar` (about 0.06 degrees at 1e-3): most of a CAD tessellation's edges (the diagonal of
/// every facet of a cylinder, every edge inside a planar face), none of a noisy mesh's.
inline double coplanar_edge_share(const Dual_graph &graph, const Face_data &data,
                                  double coplanar = 1e-3) {
  std::size_t edges_seen = 0, flat = 0;
  const double coplanar2 = coplanar * coplanar;
  for (auto e : make_iterator_range(edges(graph))) {
    const std::uint32_t u = source(e, graph), v = target(e, graph);
    if (u > v || data.degenerate[u] || data.degenerate[v])
      continue;
    ++edges_seen;
    flat += (data.normal[u] - data.normal[v]).squaredNorm() < coplanar2;
  }
  return edges_seen ? double(flat) / double(edges_seen) : 0.;
}

/// how noisy the mesh is, in [0, 1]: 0 (clean, a CAD tessellation whose raw normals can be
/// trusted) with `Chart_growing_defaults::clean_coplanar_share` coplanar edges or more, rising
/// to 1 as that share falls to none.
inline double noise_level(const Dual_graph &graph, const Face_data &data) {
  return 1. - std::min(1., coplanar_edge_share(graph, data) /
                               Chart_growing_defaults::clean_coplanar_share);
}

/// the jump across the dual edge (u, v) that a boundary between two patches weighs: that of the
/// filtered normals `normal`, scaled by (raw / filtered)^`raw_turn_exponent` where the raw
/// normals turn less. Stage 1 draws a fillet or a round narrower than its window (rows of faces
/// turning a little each) as one jump as sharp as a crease; only a crease's two raw normals
/// jump as far, so a fillet merges before a crease of the same turn. The exponent is 0 on
/// clean meshes and on smooth ones (`Chart_growing`), where it does nothing.
inline double boundary_jump(const Face_data &data, const std::vector<Vector3> &normal,
                            std::uint32_t u, std::uint32_t v, double raw_turn_exponent) {
  const double filtered = (normal[u] - normal[v]).norm();
  if (raw_turn_exponent <= 0 || data.degenerate[u] || data.degenerate[v])
    return filtered;
  const double raw = (data.normal[u] - data.normal[v]).norm();
  return raw < filtered ? filtered * std::pow(raw / filtered, raw_turn_exponent) : filtered;
}

/// how far a patch of `area` and `faces` is large enough to be a face of the part, in [0, 1]:
/// 1 once it has `least_area` or `least_faces` (either 0: not a test); below, the larger of its
/// two shares of them.
inline double face_of_the_part_share(double area, double faces, double least_area,
                                     double least_faces) {
  if (!(least_area > 0 || least_faces > 0))
    return 1.;
  const double by_area = least_area > 0 ? area / least_area : 0.;
  const double by_faces = least_faces > 0 ? faces / least_faces : 0.;
  return std::min(1., std::max(by_area, by_faces));
}

/// merges adjacent patches of `patch` (labels in [0, `count`)) until `wanted` remain (or no two
/// adjacent ones are left), the weakest boundary first: the strength of the boundary between
/// two patches is the mean, over its length, of the jump across it (`boundary_jump()`: that of
/// the filtered normals `normal`, weakened at fillets by `raw_turn_exponent`), times
/// min(1, a / `least_area`) for a the smaller patch's area, so that patches too small to be a
/// face of the part (noise, a strip of faces stage 1 left between two modes) join a neighbour
/// before any two faces of the part do. A merge adds up the boundaries of the
/// two patches. Relabels `patch` in [0, returned count - 1], numbered by lowest face.
inline std::size_t merge_weakest_boundaries(const Dual_graph &graph, const Face_data &data,
                                            const std::vector<Vector3> &normal,
                                            std::vector<std::uint32_t> &patch, std::size_t count,
                                            std::size_t wanted, double least_area,
                                            double least_faces, double noise,
                                            double raw_turn_exponent = 0) {
  struct Boundary {
    double length = 0, jump = 0; // sum of edge lengths, and of jump x length
  };
  std::vector<double> area(count, 0.), faces(count, 0.);
  for (std::size_t f = 0; f < data.size(); ++f) {
    area[patch[f]] += data.area[f];
    faces[patch[f]] += 1;
  }
  std::vector<std::map<std::uint32_t, Boundary>> beside(count);
  for (auto e : make_iterator_range(edges(graph))) {
    const std::uint32_t u = source(e, graph), v = target(e, graph);
    const std::uint32_t a = patch[u], b = patch[v];
    if (a == b)
      continue;
    // The shared edge's length, from the centroid distance (a dual graph has no edge
    // geometry); only ratios along one boundary matter.
    const double length = (data.centroid[u] - data.centroid[v]).norm();
    Boundary &between = beside[a][b];
    between.length += length;
    between.jump += length * boundary_jump(data, normal, u, v, raw_turn_exponent);
  }
  // A patch counts in full once it has the area or the faces of a face of the part.
  // Only as far as the mesh is noisy (`noise` in [0, 1]): on a clean mesh a patch of two
  // triangles is a face of the part, as much as a large one.
  const auto size_of = [&](std::uint32_t a) {
    return 1. - noise * (1. - face_of_the_part_share(area[a], faces[a], least_area, least_faces));
  };
  const auto strength = [&](std::uint32_t a, std::uint32_t b, const Boundary &between) {
    const double size = std::min(size_of(a), size_of(b));
    return between.length > 0 ? size * between.jump / between.length : 0.;
  };
  struct Candidate {
    double strength;
    std::uint32_t a, b;
    std::size_t version_a, version_b;
    bool operator>(const Candidate &o) const {
      return std::tie(strength, a, b) > std::tie(o.strength, o.a, o.b);
    }
  };
  std::vector<std::size_t> version(count, 0);
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> queue;
  const auto offer = [&](std::uint32_t a, std::uint32_t b, const Boundary &between) {
    queue.push(Candidate{strength(a, b, between), std::min(a, b), std::max(a, b),
                         version[std::min(a, b)], version[std::max(a, b)]});
  };
  for (std::uint32_t a = 0; a < count; ++a)
    for (const auto &[b, between] : beside[a])
      if (a < b)
        offer(a, b, between);
  // A merged patch keeps the id of the one that absorbed it; `merged` tells the absorbed ones.
  Index_sets index_sets(count);
  auto sets = index_sets.sets();
  std::vector<bool> merged(count, false);
  std::size_t left = count;
  while (left > wanted && !queue.empty()) {
    const Candidate c = queue.top();
    queue.pop();
    if (c.version_a != version[c.a] || c.version_b != version[c.b] || merged[c.a] || merged[c.b])
      continue;
    // The patch with more neighbours absorbs the other: fewer boundaries move.
    const std::uint32_t keep = beside[c.a].size() >= beside[c.b].size() ? c.a : c.b;
    const std::uint32_t gone = keep == c.a ? c.b : c.a;
    merged[gone] = true;
    sets.union_set(keep, gone);
    area[keep] += area[gone];
    faces[keep] += faces[gone];
    --left;
    for (const auto &[n, between] : beside[gone]) {
      if (n == keep)
        continue;
      Boundary &merged = beside[keep][n];
      merged.length += between.length;
      merged.jump += between.jump;
      auto &other = beside[n];
      other.erase(gone);
      other[keep] = merged;
    }
    beside[keep].erase(gone);
    beside[gone].clear();
    // The absorbing patch grew: only its own boundaries change strength.
    ++version[keep];
    for (const auto &[n, between] : beside[keep])
      offer(keep, n, between);
  }
  return renumber_by_lowest_face(patch, count, [&](std::uint32_t x) { return sets.find_set(x); });
}

} // namespace internal
} // namespace msseg

#endif
