// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_FACE_ADJACENCY_H
#define MSSEG_INTERNAL_FACE_ADJACENCY_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/compressed_sparse_row_graph.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace msseg {
namespace internal {

/// The dual graph of a mesh (faces joined across interior edges) as a Boost CSR graph, built
/// once. Rows are sorted by face index, so every FaceGraph model gives the same traversal order.
using Face_graph =
    boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, boost::no_property,
                                       boost::no_property, std::uint32_t, std::uint32_t>;

template <class FaceGraph, class NamedParameters>
Face_graph build_face_graph(const FaceGraph &g, const NamedParameters &np) {
  auto fim = CGAL::get_initialized_face_index_map(g, np);
  const std::size_t n = num_faces(g);
  // The neighbours are bucketed by face index (a counting sort), so only each row of at most
  // three needs sorting: a fifth of the time of sorting all arcs on igea, for the same arcs.
  std::vector<std::size_t> row_start(n + 1, 0);
  const auto for_each_neighbour = [&](auto visit) {
    for (auto f : faces(g))
      for (auto h : halfedges_around_face(halfedge(f, g), g))
        if (!is_border(opposite(h, g), g))
          visit(std::uint32_t(get(fim, f)), std::uint32_t(get(fim, face(opposite(h, g), g))));
  };
  for_each_neighbour([&](std::uint32_t from, std::uint32_t) { ++row_start[from + 1]; });
  for (std::size_t i = 0; i < n; ++i)
    row_start[i + 1] += row_start[i];
  std::vector<std::uint32_t> neighbour(row_start[n]);
  std::vector<std::size_t> filled(row_start.begin(), row_start.end() - 1);
  for_each_neighbour([&](std::uint32_t from, std::uint32_t to) { neighbour[filled[from]++] = to; });
  std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs;
  arcs.reserve(neighbour.size());
  for (std::uint32_t i = 0; i < n; ++i) {
    auto first = neighbour.begin() + std::ptrdiff_t(row_start[i]);
    auto last = neighbour.begin() + std::ptrdiff_t(row_start[i + 1]);
    std::sort(first, last);
    for (auto j = first; j != last; ++j)
      if (j == first || *j != *(j - 1)) // two faces sharing two edges are joined once
        arcs.emplace_back(i, *j);
  }
  return Face_graph(boost::edges_are_sorted, arcs.begin(), arcs.end(), std::uint32_t(n));
}

/// labels the edge-connected components of the faces for which `same(i, j)` holds across
/// each edge; returns the number of components. Labels follow the lowest face index.
template <class Same>
std::size_t label_components(const Face_graph &graph, std::vector<std::uint32_t> &label,
                             Same same) {
  const std::size_t n = num_vertices(graph);
  const std::uint32_t none = ~std::uint32_t(0);
  label.assign(n, none);
  std::vector<std::uint32_t> stack;
  std::uint32_t count = 0;
  for (std::uint32_t s = 0; s < n; ++s) {
    if (label[s] != none)
      continue;
    label[s] = count;
    stack.push_back(s);
    while (!stack.empty()) {
      const std::uint32_t u = stack.back();
      stack.pop_back();
      for (auto e : make_iterator_range(out_edges(u, graph))) {
        const std::uint32_t v = target(e, graph);
        if (label[v] == none && same(u, v)) {
          label[v] = count;
          stack.push_back(v);
        }
      }
    }
    ++count;
  }
  return count;
}

} // namespace internal
} // namespace msseg

#endif
