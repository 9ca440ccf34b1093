// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Splitting a chart in two: two faces far apart (the farthest face from the chart's first face,
// then the farthest face from that one, along centroid paths through the chart) each grow a
// part, every face going to the nearer of the two (the first on a tie). Both parts are
// edge-connected, as each is a Dijkstra region. The chart keeps the part of the first seed;
// the other becomes a new chart.
#ifndef MSSEG_INTERNAL_ATLAS_SPLIT_CHART_H
#define MSSEG_INTERNAL_ATLAS_SPLIT_CHART_H

#include <msseg/internal/atlas_charts.h>

#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

namespace msseg {
namespace internal {

/// distances from `sources` along face centroids, over the faces of chart `c`; `owner` gets the
/// index in `sources` of the nearest.
template <class Mesh>
void grow_in_chart(const Mesh &m, const Atlas_charts &charts, std::size_t c,
                   const std::vector<std::size_t> &sources,
                   std::unordered_map<std::size_t, std::pair<double, std::size_t>> &best) {
  using Entry = std::pair<std::pair<double, std::size_t>, std::size_t>; // ((distance, owner), face)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  best.clear();
  best.reserve(charts.faces[c].size());
  for (std::size_t s = 0; s < sources.size(); ++s) {
    best[sources[s]] = {0.0, s};
    queue.push({{0.0, s}, sources[s]});
  }
  while (!queue.empty()) {
    const auto [key, f] = queue.top();
    queue.pop();
    if (best[f] != key)
      continue;
    const auto cf = m.centroid(f);
    const std::size_t h0 = m.face_halfedge[f];
    for (std::size_t h : {h0, m.next[h0], m.prev(h0)}) {
      const std::size_t g = m.face_across(h);
      if (g == Mesh::none || charts.chart[g] != c)
        continue;
      const std::pair<double, std::size_t> candidate{key.first + Mesh::distance(cf, m.centroid(g)),
                                                     key.second};
      const auto it = best.find(g);
      if (it == best.end() || candidate < it->second) {
        best[g] = candidate;
        queue.push({candidate, g});
      }
    }
  }
}

/// the face of chart `c` farthest from `from` (the lowest index on a tie).
template <class Mesh>
std::size_t farthest_face(const Mesh &m, const Atlas_charts &charts, std::size_t c,
                          std::size_t from) {
  std::unordered_map<std::size_t, std::pair<double, std::size_t>> best;
  grow_in_chart(m, charts, c, {from}, best);
  std::size_t far = from;
  double far_distance = -1;
  for (std::size_t f : charts.faces[c]) {
    const auto it = best.find(f);
    if (it != best.end() && it->second.first > far_distance) {
      far_distance = it->second.first;
      far = f;
    }
  }
  return far;
}

/// splits chart `c` (of at least two faces) in two; its cuts are removed first, and the edges
/// between the parts become seams. Returns the new chart's index.
template <class Mesh>
std::size_t split_chart_in_two(const Mesh &m, Atlas_seams &seams, Atlas_charts &charts,
                               std::size_t c) {
  clear_cuts(m, seams, charts, c);
  const std::size_t a = farthest_face(m, charts, c, charts.faces[c].front());
  std::size_t b = farthest_face(m, charts, c, a);
  if (b == a) // the chart's faces do not reach each other: take any other face
    b = charts.faces[c].front() != a ? charts.faces[c].front() : charts.faces[c].back();
  std::unordered_map<std::size_t, std::pair<double, std::size_t>> best;
  grow_in_chart(m, charts, c, {a, b}, best);
  const std::size_t added = charts.size();
  std::vector<std::size_t> kept, moved;
  for (std::size_t f : charts.faces[c]) {
    const auto it = best.find(f);
    if (it != best.end() && it->second.second == 1)
      moved.push_back(f);
    else
      kept.push_back(f);
  }
  for (std::size_t f : moved)
    charts.chart[f] = added;
  charts.faces[c] = std::move(kept);
  charts.faces.push_back(std::move(moved));
  for (std::size_t f : charts.faces[added]) {
    const std::size_t h0 = m.face_halfedge[f];
    for (std::size_t h : {h0, m.next[h0], m.prev(h0)}) {
      const std::size_t g = m.face_across(h);
      if (g != Mesh::none && charts.chart[g] == c)
        seams.set(m.edge[h], m.source(h), m.target[h], true);
    }
  }
  return added;
}

} // namespace internal
} // namespace msseg

#endif
