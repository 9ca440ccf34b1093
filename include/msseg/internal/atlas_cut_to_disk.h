// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Making one chart a topological disk, with short cuts found by simple rules:
// - a closed chart (no boundary) is split in two (`split_chart_in_two`);
// - several boundary loops are joined by shortest paths along mesh edges through the chart:
//   from the first loop to the nearest other loop, cut, and again until one loop is left
//   (Prim's rule on the loops);
// - a handle left (genus > 0 with one loop) is cut along a tree-cotree cut graph: the edges
//   not crossed by a maximum spanning tree of the dual graph (weighted by edge length, so that
//   the edges left are short), with the branches that end inside the chart pruned away; what
//   remains joins the handles' loops to the boundary.
// If a rule fails (loops that touch at a vertex, a cut that does not give a disk) the chart is
// split in two instead.
#ifndef MSSEG_INTERNAL_ATLAS_CUT_TO_DISK_H
#define MSSEG_INTERNAL_ATLAS_CUT_TO_DISK_H

#include <msseg/internal/atlas_chart_topology.h>
#include <msseg/internal/atlas_split_chart.h>

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace msseg {
namespace internal {

/// What making charts disks did.
struct Disk_cut_counts {
  std::size_t charts_cut = 0;          // charts made disks by cuts
  std::size_t cut_edges = 0;           // edges cut inside charts
  double cut_length = 0;               // their length
  std::size_t closed_charts_split = 0; // closed charts split in two
  std::size_t charts_split = 0;        // charts split where a cut rule failed
};

/// the interior, uncut edges of chart `c` as halfedges (each edge once, the halfedge of its
/// lower-index face).
template <class Mesh>
std::vector<std::size_t> uncut_inner_halfedges(const Mesh &m, const Atlas_seams &seams,
                                               const Atlas_charts &charts, std::size_t c) {
  std::vector<std::size_t> result;
  for (std::size_t f : charts.faces[c]) {
    const std::size_t h0 = m.face_halfedge[f];
    for (std::size_t h : {h0, m.next[h0], m.prev(h0)}) {
      const std::size_t g = m.face_across(h);
      if (g != Mesh::none && g > f && charts.chart[g] == c && !seams.on_edge(m.edge[h]))
        result.push_back(h);
    }
  }
  return result;
}

/// cuts the shortest path through chart `c` from boundary loop 0 to the nearest other loop;
/// returns false when there is none (the loops touch, or no path).
template <class Mesh>
bool join_nearest_loop(const Mesh &m, Atlas_seams &seams, const Atlas_charts &charts, std::size_t c,
                       const Chart_topology &t, Disk_cut_counts &counts) {
  std::unordered_set<std::size_t> sources, targets;
  for (std::size_t s = 0; s < t.sides.size(); ++s) {
    const std::size_t h = t.sides[s];
    for (std::size_t v : {m.source(h), m.target[h]})
      (t.side_loop[s] == 0 ? sources : targets).insert(v);
  }
  for (std::size_t v : sources)
    if (targets.count(v))
      return false;
  // The graph: uncut inner edges of the chart, both directions.
  std::unordered_map<std::size_t, std::vector<std::size_t>> out; // vertex -> halfedges
  for (std::size_t h : uncut_inner_halfedges(m, seams, charts, c)) {
    out[m.source(h)].push_back(h);
    out[m.target[h]].push_back(m.opposite[h]);
  }
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::unordered_map<std::size_t, double> distance;
  std::unordered_map<std::size_t, std::size_t> reached_by; // vertex -> halfedge into it
  std::vector<std::size_t> ordered_sources(sources.begin(), sources.end());
  std::sort(ordered_sources.begin(), ordered_sources.end());
  for (std::size_t v : ordered_sources) {
    distance[v] = 0;
    queue.push({0.0, v});
  }
  std::size_t reached = Mesh::none;
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d != distance[v])
      continue;
    if (targets.count(v)) {
      reached = v;
      break;
    }
    const auto it = out.find(v);
    if (it == out.end())
      continue;
    for (std::size_t h : it->second) {
      const std::size_t w = m.target[h];
      const double dw = d + m.edge_length(m.edge[h]);
      const auto known = distance.find(w);
      if (known == distance.end() || dw < known->second) {
        distance[w] = dw;
        reached_by[w] = h;
        queue.push({dw, w});
      }
    }
  }
  if (reached == Mesh::none)
    return false;
  for (std::size_t v = reached; !sources.count(v);) {
    const std::size_t h = reached_by[v];
    seams.set(m.edge[h], m.source(h), m.target[h], true);
    ++counts.cut_edges;
    counts.cut_length += m.edge_length(m.edge[h]);
    v = m.source(h);
  }
  return true;
}

/// cuts chart `c` (one boundary loop, genus > 0) along a pruned tree-cotree cut graph.
template <class Mesh>
void cut_handles(const Mesh &m, Atlas_seams &seams, const Atlas_charts &charts, std::size_t c,
                 const Chart_topology &t, Disk_cut_counts &counts) {
  std::vector<std::size_t> inner = uncut_inner_halfedges(m, seams, charts, c);
  // The dual tree takes the longest edges first, so the cotree keeps the short ones.
  std::stable_sort(inner.begin(), inner.end(), [&](std::size_t a, std::size_t b) {
    return m.edge_length(m.edge[a]) > m.edge_length(m.edge[b]);
  });
  std::unordered_map<std::size_t, std::size_t> local;
  for (std::size_t f : charts.faces[c])
    local.emplace(f, local.size());
  std::vector<std::size_t> rank(local.size()), parent(local.size());
  boost::disjoint_sets<std::size_t *, std::size_t *> tree(rank.data(), parent.data());
  for (std::size_t i = 0; i < local.size(); ++i)
    tree.make_set(i);
  std::vector<std::size_t> cotree;
  for (std::size_t h : inner) {
    const std::size_t a = tree.find_set(local[m.face[h]]),
                      b = tree.find_set(local[m.face_across(h)]);
    if (a != b)
      tree.link(a, b);
    else
      cotree.push_back(h);
  }
  // Prune the branches that end inside the chart: a vertex off the boundary with one cotree
  // edge left loses it, until none is left.
  std::unordered_set<std::size_t> on_boundary;
  for (std::size_t h : t.sides) {
    on_boundary.insert(m.source(h));
    on_boundary.insert(m.target[h]);
  }
  std::unordered_map<std::size_t, std::vector<std::size_t>> at_vertex; // vertex -> cotree slots
  for (std::size_t i = 0; i < cotree.size(); ++i) {
    at_vertex[m.source(cotree[i])].push_back(i);
    at_vertex[m.target[cotree[i]]].push_back(i);
  }
  std::vector<char> alive(cotree.size(), 1);
  std::unordered_map<std::size_t, std::size_t> degree;
  std::vector<std::size_t> leaves;
  for (const auto &[v, slots] : at_vertex) {
    degree[v] = slots.size();
    if (slots.size() == 1 && !on_boundary.count(v))
      leaves.push_back(v);
  }
  std::sort(leaves.begin(), leaves.end());
  while (!leaves.empty()) {
    const std::size_t v = leaves.back();
    leaves.pop_back();
    if (degree[v] != 1)
      continue;
    for (std::size_t i : at_vertex[v]) {
      if (!alive[i])
        continue;
      alive[i] = 0;
      for (std::size_t w : {m.source(cotree[i]), m.target[cotree[i]]}) {
        --degree[w];
        if (w != v && degree[w] == 1 && !on_boundary.count(w))
          leaves.push_back(w);
      }
    }
  }
  for (std::size_t i = 0; i < cotree.size(); ++i)
    if (alive[i]) {
      const std::size_t h = cotree[i];
      seams.set(m.edge[h], m.source(h), m.target[h], true);
      ++counts.cut_edges;
      counts.cut_length += m.edge_length(m.edge[h]);
    }
}

/// makes chart `c` a disk by cuts or, where the rules above say so, by splitting it; the
/// charts split off are appended to `charts` and reported through `added` (they need the same
/// treatment).
template <class Mesh>
void cut_chart_to_disk(const Mesh &m, Atlas_seams &seams, Atlas_charts &charts, std::size_t c,
                       Disk_cut_counts &counts, const std::function<void(std::size_t)> &added) {
  bool cut = false;
  while (true) {
    Chart_topology t = chart_topology(m, seams, charts.faces[c]);
    if (t.is_disk())
      break;
    bool ok = true;
    if (t.components != 1 || t.boundary_loops == 0) {
      ok = false;
      if (t.components == 1)
        ++counts.closed_charts_split;
      else
        ++counts.charts_split;
    } else if (t.boundary_loops > 1) {
      ok = join_nearest_loop(m, seams, charts, c, t, counts);
      if (!ok)
        ++counts.charts_split;
    } else { // one loop, handles
      cut_handles(m, seams, charts, c, t, counts);
      ok = chart_topology(m, seams, charts.faces[c]).is_disk();
      if (!ok)
        ++counts.charts_split;
    }
    if (ok) {
      cut = true;
      continue;
    }
    if (charts.faces[c].size() < 2) // a lone triangle is a disk; this cannot happen
      break;
    cut = false;
    added(split_chart_in_two(m, seams, charts, c));
  }
  if (cut)
    ++counts.charts_cut;
}

} // namespace internal
} // namespace msseg

#endif
