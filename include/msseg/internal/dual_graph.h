// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_DUAL_GRAPH_H
#define MSSEG_INTERNAL_DUAL_GRAPH_H

#include <msseg/internal/concurrency.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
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
using Dual_graph =
    boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, boost::no_property,
                                       boost::no_property, std::uint32_t, std::uint32_t>;

template <class FaceGraph, class NamedParameters>
Dual_graph build_dual_graph(const FaceGraph &g, const NamedParameters &np) {
  auto fim = CGAL::get_initialized_face_index_map(g, np);
  const std::size_t n = num_faces(g);
  // Faces visited in index order, each row sorted: the arcs come out sorted, with no sort of
  // them all (doc/performance.md, "Figures that were in the code").
  std::vector<typename boost::graph_traits<FaceGraph>::face_descriptor> face_of(n);
  for (auto f : faces(g))
    face_of[get(fim, f)] = f;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs;
  arcs.reserve(3 * n);
  std::vector<std::uint32_t> row;
  for (std::uint32_t i = 0; i < n; ++i) {
    row.clear();
    for (auto h : CGAL::halfedges_around_face(halfedge(face_of[i], g), g))
      if (!CGAL::is_border(opposite(h, g), g))
        row.push_back(std::uint32_t(get(fim, face(opposite(h, g), g))));
    std::sort(row.begin(), row.end());
    // two faces sharing two edges are joined once
    row.erase(std::unique(row.begin(), row.end()), row.end());
    for (std::uint32_t j : row)
      arcs.emplace_back(i, j);
  }
  return Dual_graph(boost::edges_are_sorted, arcs.begin(), arcs.end(), std::uint32_t(n));
}

/// calls `visit(u, v, edge_index)` on every arc u -> v of `graph`, with the faces shared out
/// among the threads under `CGAL::Parallel_tag`: `visit` must then be safe to call
/// concurrently (writing per-arc results by index is).
template <class ConcurrencyTag, class Visit>
void for_each_arc(const Dual_graph &graph, Visit visit) {
  for_each_block<ConcurrencyTag>(
      num_vertices(graph), 4096, [&](std::size_t first, std::size_t last) {
        for (std::uint32_t u = std::uint32_t(first); u != last; ++u)
          for (auto e : make_iterator_range(out_edges(u, graph)))
            visit(u, target(e, graph), boost::get(boost::edge_index, graph, e));
      });
}

/// calls `find(f, found)` for every face f in [0, `n`), with the faces shared out among the
/// threads under `CGAL::Parallel_tag`, `find` appending to `found` what it finds at f; returns
/// everything found, in the order of one loop over the faces. `find` may read shared state,
/// not change it.
template <class ConcurrencyTag, class Find>
std::vector<std::uint32_t> find_in_face_order(std::uint32_t n, Find find) {
  constexpr std::uint32_t block = 16384;
  std::vector<std::vector<std::uint32_t>> found_in((n + block - 1) / block);
  for_each_index<ConcurrencyTag>(found_in.size(), [&](std::size_t b) {
    const std::uint32_t end = std::uint32_t(std::min<std::size_t>(n, (b + 1) * block));
    for (std::uint32_t f = std::uint32_t(b * block); f < end; ++f)
      find(f, found_in[b]);
  });
  std::vector<std::uint32_t> found;
  for (const std::vector<std::uint32_t> &part : found_in)
    found.insert(found.end(), part.begin(), part.end());
  return found;
}

/// labels the edge-connected components of the faces for which `same(i, j)` holds across
/// each edge; returns the number of components. Labels follow the lowest face index.
template <class Same>
std::size_t label_components(const Dual_graph &graph, std::vector<std::uint32_t> &label,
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
