// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_DIJKSTRA_GROWTH_H
#define MSSEG_INTERNAL_DIJKSTRA_GROWTH_H

#include <msseg/internal/face_adjacency.h>

#include <boost/graph/properties.hpp>

#include <cstdint>
#include <queue>
#include <utility>
#include <vector>

namespace msseg {
namespace internal {

/// Dijkstra over the face graph from `sources`, whose entries in `values` are set; the one
/// growth engine of Phase 1 (full and partial) and Phase 2.
///
/// It goes only where it lowers a value, so on a mesh already labelled it revisits just the
/// faces whose value changes (Boost's `dijkstra_shortest_paths_no_init` visits every face it
/// can reach). Faces are settled in the order of (value, face index): with a cost that
/// depends on the settling order (MCGIM's), the result is defined by the input alone.
///
/// - `less(a, b)`: a strict weak order on values;
/// - `extend(value_of_u, u, v, edge_index)`: the value offered to `v` through the edge;
/// - `follow(u, v)`: whether the edge may be used;
/// - `settle(u)`: called when `u`'s value is final, once per face for positive edge costs.
///
/// The queue keeps (value, face) entries and skips outdated ones: keeping the keys in the
/// queue saves the cache misses of an indexed heap, and it needs no shared state, so
/// disjoint regions can grow concurrently.
template <class Value, class Less, class Extend, class Follow, class Settle>
void dijkstra_growth(const Face_graph &graph, const std::vector<std::uint32_t> &sources,
                     std::vector<Value> &values, Less less, Extend extend, Follow follow,
                     Settle settle) {
  using Entry = std::pair<Value, std::uint32_t>;
  const auto later = [less](const Entry &a, const Entry &b) {
    return less(b.first, a.first) || (!less(a.first, b.first) && b.second < a.second);
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(later)> queue(later);
  for (std::uint32_t s : sources)
    queue.emplace(values[s], s);
  std::uint32_t last = ~std::uint32_t(0); // a face listed twice among the sources settles once
  while (!queue.empty()) {
    const Entry top = queue.top();
    queue.pop();
    const std::uint32_t u = top.second;
    if (less(values[u], top.first) || u == last)
      continue; // outdated: u was reached more cheaply since, or is a repeated source
    last = u;
    settle(u);
    for (auto e : make_iterator_range(out_edges(u, graph))) {
      const std::uint32_t v = target(e, graph);
      if (!follow(u, v))
        continue;
      const Value candidate = extend(top.first, u, v, boost::get(boost::edge_index, graph, e));
      if (less(candidate, values[v])) {
        values[v] = candidate;
        queue.emplace(candidate, v);
      }
    }
  }
}

} // namespace internal
} // namespace msseg

#endif
