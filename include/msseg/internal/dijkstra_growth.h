// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_DIJKSTRA_GROWTH_H
#define MSSEG_INTERNAL_DIJKSTRA_GROWTH_H

#include <msseg/internal/Radix_heap.h>
#include <msseg/internal/chart_label.h>
#include <msseg/internal/dual_graph.h>

#include <boost/graph/properties.hpp>

#include <algorithm>
#include <cstdint>
#include <queue>
#include <utility>
#include <vector>

namespace msseg {
namespace internal {

/// In which order `dijkstra_growth()` settles faces of equal value.
enum class Settling_order {
  /// by (value, face index): needed when the settling order changes the values, as with
  /// chart-dependent costs (MCGIM's); a binary heap.
  by_value_then_face,
  /// any order of non-decreasing value: the values are then the smallest over all paths,
  /// whatever the order, since extending a path never shortens it; a radix heap. Values must
  /// be non-negative distances (`distance_of()`).
  by_value
};

/// How `dijkstra_growth()` reads and lowers the values: as the only thread that writes them.
struct Exclusive_values {
  template <class Value> const Value &load(const Value &slot) const { return slot; }
  /// sets `slot` to `candidate` if that is less; returns whether it did.
  template <class Value, class Less>
  bool lower(Value &slot, const Value &candidate, Less less) const {
    if (!less(candidate, slot))
      return false;
    slot = candidate;
    return true;
  }
};

inline double distance_of(double value) {
  return value;
}
inline double distance_of(const Chart_label &label) {
  return label.distance;
}

/// Dijkstra over the dual graph from `sources`, whose entries in `values` are set; the one
/// growth engine of Phase 1 (full, partial and on several threads) and Phase 2.
///
/// It goes only where it lowers a value, so on a mesh already labelled it revisits just the
/// faces whose value changes (Boost's `dijkstra_shortest_paths_no_init` visits every face it
/// can reach).
///
/// - `less(a, b)`: a strict weak order on values;
/// - `extend(value_of_u, u, v, edge_index)`: the value offered to `v` through the edge, never
///   less than `value_of_u`;
/// - `follow(u, v)`: whether the edge may be used;
/// - `settle(u)`: called when `u`'s value is final, once per face for positive edge costs
///   under `Settling_order::by_value_then_face` (under `by_value`, a face whose value ties
///   with another's may settle again when that tie lowers it; with a shared `store`, in
///   each thread that lowered it).
///
/// The queue keeps (value, face) entries and skips outdated ones: keeping the keys in the
/// queue saves the cache misses of an indexed heap, and it needs no shared state, so
/// disjoint regions can grow concurrently. `store` reads and lowers the values
/// (`Exclusive_values`; threads that share the values use `Shared_chart_labels`).
template <Settling_order order, class Value, class Less, class Extend, class Follow, class Settle,
          class Store = Exclusive_values>
void dijkstra_growth(const Dual_graph &graph, const std::vector<std::uint32_t> &sources,
                     std::vector<Value> &values, Less less, Extend extend, Follow follow,
                     Settle settle, Store store = Store()) {
  using Entry = std::pair<Value, std::uint32_t>;
  const auto later = [less](const Entry &a, const Entry &b) {
    return less(b.first, a.first) || (!less(a.first, b.first) && b.second < a.second);
  };
  const auto key_of = [](const Entry &e) { return distance_of(e.first); };
  using Queue = std::conditional_t<order == Settling_order::by_value_then_face,
                                   std::priority_queue<Entry, std::vector<Entry>, decltype(later)>,
                                   Radix_heap<Entry, decltype(key_of)>>;
  Queue queue = [&] {
    if constexpr (order == Settling_order::by_value_then_face)
      return Queue(later);
    else
      return Queue(key_of);
  }();
  // A face listed twice among the sources settles once.
  std::vector<std::uint32_t> unique_sources(sources);
  std::sort(unique_sources.begin(), unique_sources.end());
  unique_sources.erase(std::unique(unique_sources.begin(), unique_sources.end()),
                       unique_sources.end());
  for (std::uint32_t s : unique_sources)
    queue.push(Entry(store.load(values[s]), s));
  while (!queue.empty()) {
    Entry top;
    if constexpr (order == Settling_order::by_value_then_face) {
      top = queue.top();
      queue.pop();
    } else {
      top = queue.pop();
    }
    const std::uint32_t u = top.second;
    if (less(store.load(values[u]), top.first))
      continue; // outdated: u was reached more cheaply since
    settle(u);
    for (auto e : make_iterator_range(out_edges(u, graph))) {
      const std::uint32_t v = target(e, graph);
      if (!follow(u, v))
        continue;
      const Value candidate = extend(top.first, u, v, boost::get(boost::edge_index, graph, e));
      if (store.lower(values[v], candidate, less))
        queue.push(Entry(candidate, v));
    }
  }
}

} // namespace internal
} // namespace msseg

#endif
