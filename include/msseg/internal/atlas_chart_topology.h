// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The topology of one chart once the seams are cut: its vertices are the fans of corners that
// no seam separates (the vertices of `CGAL::Seam_mesh`), and its boundary loops are the cycles
// of boundary sides (a side is a halfedge of the chart on a seam or on the mesh border). A
// chart is a disk when it is connected, has one boundary loop and Euler characteristic 1.
#ifndef MSSEG_INTERNAL_ATLAS_CHART_TOPOLOGY_H
#define MSSEG_INTERNAL_ATLAS_CHART_TOPOLOGY_H

#include <msseg/internal/atlas_seams.h>

#include <boost/pending/disjoint_sets.hpp>

#include <cstddef>
#include <unordered_map>
#include <vector>

namespace msseg {
namespace internal {

struct Chart_topology {
  std::size_t faces = 0, vertices = 0, edges = 0;
  std::size_t boundary_loops = 0;
  std::size_t components = 0;
  /// the boundary sides (halfedge indices) and the loop of each, in [0, boundary_loops)
  std::vector<std::size_t> sides, side_loop;
  long euler_characteristic() const { return long(vertices) - long(edges) + long(faces); }
  bool is_disk() const {
    return components == 1 && boundary_loops == 1 && euler_characteristic() == 1;
  }
};

/// whether the edge of halfedge `h` (in a face of the chart) is on the chart's boundary: a seam
/// or the mesh border.
template <class Mesh>
bool is_boundary_side(const Mesh &m, const Atlas_seams &seams, std::size_t h) {
  return m.face_across(h) == Mesh::none || seams.on_edge(m.edge[h]);
}

/// the topology of the chart made of `chart_faces` (face indices), seams cut.
template <class Mesh>
Chart_topology chart_topology(const Mesh &m, const Atlas_seams &seams,
                              const std::vector<std::size_t> &chart_faces) {
  Chart_topology t;
  t.faces = chart_faces.size();
  // Local numbers: corners 3 per face in face order, faces in order.
  std::unordered_map<std::size_t, std::size_t> corner_number; // halfedge -> local corner
  corner_number.reserve(3 * chart_faces.size());
  std::vector<std::size_t> corner_halfedge;
  for (std::size_t f : chart_faces) {
    const std::size_t h = m.face_halfedge[f];
    for (std::size_t k : {h, m.next[h], m.prev(h)}) {
      corner_number.emplace(k, corner_halfedge.size());
      corner_halfedge.push_back(k);
    }
  }
  const std::size_t nc = corner_halfedge.size();
  std::vector<std::size_t> rank(nc), parent(nc), face_rank(t.faces), face_parent(t.faces);
  boost::disjoint_sets<std::size_t *, std::size_t *> fans(rank.data(), parent.data());
  boost::disjoint_sets<std::size_t *, std::size_t *> parts(face_rank.data(), face_parent.data());
  for (std::size_t i = 0; i < nc; ++i)
    fans.make_set(i);
  for (std::size_t i = 0; i < t.faces; ++i)
    parts.make_set(i);
  std::size_t inner_edges_twice = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    const std::size_t h = corner_halfedge[c];
    const std::size_t out = m.next[h]; // leaves target(h) inside face(h)
    if (is_boundary_side(m, seams, out))
      continue;
    const auto across = corner_number.find(m.opposite[out]); // the corner of target(h) there
    if (across == corner_number.end())
      continue; // the face across is in another chart (whose edge is then a seam)
    fans.union_set(c, across->second);
    parts.union_set(c / 3, across->second / 3);
    ++inner_edges_twice;
  }
  for (std::size_t i = 0; i < nc; ++i)
    if (fans.find_set(i) == i)
      ++t.vertices;
  for (std::size_t i = 0; i < t.faces; ++i)
    if (parts.find_set(i) == i)
      ++t.components;
  // Boundary sides, linked into loops: the side ending at a fan continues with the side that
  // starts there. A side from source(h) to target(h) starts at corner prev(h), ends at h.
  for (std::size_t c = 0; c < nc; ++c)
    if (is_boundary_side(m, seams, corner_halfedge[c]))
      t.sides.push_back(corner_halfedge[c]);
  t.edges = inner_edges_twice / 2 + t.sides.size();
  std::unordered_map<std::size_t, std::size_t> side_starting_at; // fan root -> side number
  for (std::size_t s = 0; s < t.sides.size(); ++s)
    side_starting_at.emplace(fans.find_set(corner_number[m.prev(t.sides[s])]), s);
  std::vector<std::size_t> side_rank(t.sides.size()), side_parent(t.sides.size());
  boost::disjoint_sets<std::size_t *, std::size_t *> loops(side_rank.data(), side_parent.data());
  for (std::size_t s = 0; s < t.sides.size(); ++s)
    loops.make_set(s);
  for (std::size_t s = 0; s < t.sides.size(); ++s) {
    const auto next_side = side_starting_at.find(fans.find_set(corner_number[t.sides[s]]));
    if (next_side != side_starting_at.end())
      loops.union_set(s, next_side->second);
  }
  std::unordered_map<std::size_t, std::size_t> loop_number;
  t.side_loop.resize(t.sides.size());
  for (std::size_t s = 0; s < t.sides.size(); ++s)
    t.side_loop[s] = loop_number.emplace(loops.find_set(s), loop_number.size()).first->second;
  t.boundary_loops = loop_number.size();
  return t;
}

} // namespace internal
} // namespace msseg

#endif
