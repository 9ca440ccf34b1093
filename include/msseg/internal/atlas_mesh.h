// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The mesh as the atlas steps walk it: every element by index, with the incidences and points
// in flat arrays, so that the cutting, splitting and packing loops read arrays rather than
// going through a FaceGraph's descriptors. Built once per call.
#ifndef MSSEG_INTERNAL_ATLAS_MESH_H
#define MSSEG_INTERNAL_ATLAS_MESH_H

#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace msseg {
namespace internal {

// The graph functions, unqualified so that argument-dependent lookup finds them for every
// FaceGraph model at instantiation (CGAL's, OpenMesh's), outside `Atlas_mesh`, whose members
// `next`, `target`, `edge` and `face` would hide them.
namespace atlas_graph {
template <class G> auto faces_of(const G &g) {
  return faces(g);
}
template <class G> auto vertices_of(const G &g) {
  return vertices(g);
}
template <class G> auto halfedges_of(const G &g) {
  return halfedges(g);
}
template <class H, class G> auto next_of(H h, const G &g) {
  return next(h, g);
}
template <class H, class G> auto target_of(H h, const G &g) {
  return target(h, g);
}
template <class H, class G> auto face_of(H h, const G &g) {
  return face(h, g);
}
template <class H, class G> auto edge_of(H h, const G &g) {
  return edge(h, g);
}
template <class F, class G> auto halfedge_of(F f, const G &g) {
  return halfedge(f, g);
}
} // namespace atlas_graph

/// The mesh by indices. A corner is a halfedge `h` with a face: the corner of `target(h)` in
/// `face(h)`. UVs are stored per halfedge index.
template <class FaceGraph, class VertexPointMap> struct Atlas_mesh {
  using Graph_traits = boost::graph_traits<FaceGraph>;
  using face_descriptor = typename Graph_traits::face_descriptor;
  using halfedge_descriptor = typename Graph_traits::halfedge_descriptor;
  using edge_descriptor = typename Graph_traits::edge_descriptor;
  using vertex_descriptor = typename Graph_traits::vertex_descriptor;
  using Point_3 = typename boost::property_traits<VertexPointMap>::value_type;
  using Kernel = typename CGAL::Kernel_traits<Point_3>::Kernel;

  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

  const FaceGraph &g;
  std::vector<face_descriptor> face_handles;
  std::vector<halfedge_descriptor> halfedge_handles;
  std::vector<edge_descriptor> edge_handles;
  std::vector<vertex_descriptor> vertex_handles;
  // per halfedge index
  std::vector<std::size_t> next, opposite, target, edge, face; // face: `none` on a border
  std::vector<std::size_t> face_halfedge;                      // per face index
  std::vector<std::size_t> edge_halfedge;                      // per edge index
  std::vector<std::array<double, 3>> point;                    // per vertex index

  Atlas_mesh(const FaceGraph &graph, VertexPointMap vpm) : g(graph) {
    auto vim = CGAL::get_initialized_vertex_index_map(g);
    auto him = CGAL::get_initialized_halfedge_index_map(g);
    auto fim = CGAL::get_initialized_face_index_map(g);
    face_handles.resize(num_faces(g));
    halfedge_handles.resize(num_halfedges(g));
    vertex_handles.resize(num_vertices(g));
    for (face_descriptor f : atlas_graph::faces_of(g))
      face_handles[get(fim, f)] = f;
    for (vertex_descriptor v : atlas_graph::vertices_of(g))
      vertex_handles[get(vim, v)] = v;
    point.resize(vertex_handles.size());
    for (std::size_t v = 0; v < vertex_handles.size(); ++v) {
      const auto &p = get(vpm, vertex_handles[v]);
      point[v] = {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
    }
    const std::size_t nh = halfedge_handles.size();
    next.resize(nh);
    opposite.resize(nh);
    target.resize(nh);
    edge.resize(nh);
    face.resize(nh);
    for (halfedge_descriptor h : atlas_graph::halfedges_of(g))
      halfedge_handles[get(him, h)] = h;
    for (std::size_t i = 0; i < nh; ++i) {
      const halfedge_descriptor h = halfedge_handles[i];
      next[i] = get(him, atlas_graph::next_of(h, g));
      opposite[i] = get(him, CGAL::opposite(h, g));
      target[i] = get(vim, atlas_graph::target_of(h, g));
      face[i] = CGAL::is_border(h, g) ? none : std::size_t(get(fim, atlas_graph::face_of(h, g)));
    }
    // Edges numbered by their lower halfedge (Polyhedron_3 without ids has no edge index).
    for (std::size_t i = 0; i < nh; ++i)
      if (i < opposite[i]) {
        edge[i] = edge[opposite[i]] = edge_handles.size();
        edge_handles.push_back(atlas_graph::edge_of(halfedge_handles[i], g));
      }
    face_halfedge.resize(face_handles.size());
    for (std::size_t f = 0; f < face_handles.size(); ++f) {
      const std::size_t h = get(him, atlas_graph::halfedge_of(face_handles[f], g));
      if (next[next[next[h]]] != h)
        throw std::invalid_argument("the atlas needs a triangle mesh; face " + std::to_string(f) +
                                    " is not a triangle");
      face_halfedge[f] = h;
    }
    edge_halfedge.resize(edge_handles.size());
    for (std::size_t h = 0; h < nh; ++h)
      edge_halfedge[edge[h]] = h;
  }

  std::size_t number_of_faces() const { return face_handles.size(); }
  std::size_t number_of_halfedges() const { return halfedge_handles.size(); }
  std::size_t number_of_edges() const { return edge_handles.size(); }
  std::size_t number_of_vertices() const { return vertex_handles.size(); }

  std::size_t prev(std::size_t h) const { return next[next[h]]; }
  std::size_t source(std::size_t h) const { return target[opposite[h]]; }
  bool is_border_edge(std::size_t e) const {
    const std::size_t h = edge_halfedge[e];
    return face[h] == none || face[opposite[h]] == none;
  }
  /// the face across the edge of `h`, or `none`.
  std::size_t face_across(std::size_t h) const { return face[opposite[h]]; }

  double edge_length(std::size_t e) const {
    const std::size_t h = edge_halfedge[e];
    return distance(point[source(h)], point[target[h]]);
  }
  std::array<double, 3> centroid(std::size_t f) const {
    const std::size_t h = face_halfedge[f];
    std::array<double, 3> c{{0, 0, 0}};
    for (std::size_t k : {h, next[h], next[next[h]]})
      for (int i = 0; i < 3; ++i)
        c[i] += point[target[k]][i] / 3;
    return c;
  }
  double area(std::size_t f) const {
    const std::size_t h = face_halfedge[f];
    const auto &a = point[target[h]], &b = point[target[next[h]]], &c = point[target[prev(h)]];
    const std::array<double, 3> u{{b[0] - a[0], b[1] - a[1], b[2] - a[2]}},
        v{{c[0] - a[0], c[1] - a[1], c[2] - a[2]}};
    const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2],
                 z = u[0] * v[1] - u[1] * v[0];
    return 0.5 * std::sqrt(x * x + y * y + z * z);
  }
  static double distance(const std::array<double, 3> &a, const std::array<double, 3> &b) {
    const double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
    return std::sqrt(x * x + y * y + z * z);
  }
};

} // namespace internal
} // namespace msseg

#endif
