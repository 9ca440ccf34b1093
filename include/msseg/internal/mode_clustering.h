// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_MODE_CLUSTERING_H
#define MSSEG_INTERNAL_MODE_CLUSTERING_H

#include <msseg/internal/Index_sets.h>
#include <msseg/internal/concurrency.h>
#include <msseg/internal/dual_graph.h>
#include <msseg/internal/face_data.h>
#include <msseg/internal/grid_cells.h>
#include <msseg/internal/mean_shift_engine.h>
#include <msseg/internal/renumber_by_lowest_face.h>

#include <algorithm>
#include <cstdint>
#include <deque>
#include <numeric>
#include <vector>

namespace msseg {
namespace internal {

/// groups converged points into modes: two points belong to one mode when a chain of points
/// links them, each step closer than `tolerance * h_g` in position and `tolerance * h_n` in
/// normal. Chaining is what makes a plane one mode: the density over its centroids is flat,
/// so their modes spread along it. Returns the mode id of every face, numbered by lowest face.
///
/// The linked pairs are found in a grid of cells of side `tolerance * h_g`, among
/// the points of touching cells, with the distance test of a k-d tree's `Fuzzy_sphere` written
/// out: a query per point found the same links at several times the cost
/// (doc/performance.md, "Stage 1: mode clustering without a tree").
template <class ConcurrencyTag>
std::vector<std::uint32_t> cluster_modes(const std::vector<Feature> &modes,
                                         const std::vector<bool> &degenerate, double h_g,
                                         double h_n, double tolerance) {
  const std::size_t n = modes.size();
  const double link_g = tolerance * h_g, link_n = tolerance * h_n;
  const double squared_link_g = link_g * link_g, squared_link_n = link_n * link_n;
  std::vector<std::uint32_t> id(n, ~std::uint32_t(0));
  std::uint32_t next = 0;
  if (!(link_g > 0 && link_n > 0)) { // a zero tolerance links nothing: a mode per point
    for (std::uint32_t i = 0; i < n; ++i)
      if (!degenerate[i])
        id[i] = next++;
    return id;
  }
  const Grid_cells cells(
      n, [&](std::size_t i) -> const Vector3 & { return modes[i].p; }, link_g,
      [&](std::size_t i) { return bool(degenerate[i]); }, ConcurrencyTag());
  // The points are copied in cell order and linked by their place there, so that the points of
  // touching cells are read from a few runs of memory.
  const std::vector<std::uint32_t> &order = cells.sorted_points();
  const std::size_t m = order.size();
  std::vector<Vector3> p(m), q(m);
  for (std::size_t k = 0; k < m; ++k) {
    p[k] = modes[order[k]].p;
    q[k] = modes[order[k]].q;
  }
  const auto linked = [&](std::size_t k, std::size_t l) {
    double d = (p[k].x() - p[l].x()) * (p[k].x() - p[l].x());
    d += (p[k].y() - p[l].y()) * (p[k].y() - p[l].y());
    d += (p[k].z() - p[l].z()) * (p[k].z() - p[l].z());
    return d < squared_link_g && (q[k] - q[l]).squaredNorm() < squared_link_n;
  };
  // Each part links the points of its cells in sets of its own; the modes are the connected
  // components of all the links together, which merging the parts' sets gives whatever the
  // split. Parts, not threads, own the sets, so that memory stays bounded on many cores;
  // blocks of cells are dealt to the parts in turn, as dense modes come in runs of cells.
  constexpr std::size_t block = 256;
  const std::size_t parts = std::min<std::size_t>(arena_concurrency<ConcurrencyTag>(), 8);
  std::vector<Index_sets> part_sets(parts, Index_sets(0));
  for_each_index<ConcurrencyTag>(parts, [&](std::size_t part) {
    part_sets[part] = Index_sets(m);
    auto local = part_sets[part].sets();
    // First the pairs within each cell; a cell whose points all end in one set is whole.
    // Every part links them in all cells (a small share of the pairs), so that any cell it
    // meets below is whole or not in its own sets.
    std::vector<char> whole(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      for (std::size_t k = cells.first(c); k < cells.first(c + 1); ++k)
        for (std::size_t l = k + 1; l < cells.first(c + 1); ++l)
          if (linked(k, l))
            local.union_set(k, l);
      const std::size_t root = local.find_set(cells.first(c));
      whole[c] = true;
      for (std::size_t k = cells.first(c) + 1; k < cells.first(c + 1) && whole[c]; ++k)
        whole[c] = local.find_set(k) == root;
    }
    // Then the pairs across touching cells. Two whole cells need one link: once their sets
    // are one, every pair across them is linked through it.
    for (std::size_t first = part * block; first < cells.size(); first += parts * block)
      for (std::size_t c = first; c < std::min(first + block, cells.size()); ++c)
        cells.for_each_neighbour(c, [&](std::size_t d) {
          if (d <= c)
            return;
          const bool both_whole = whole[c] && whole[d];
          if (both_whole && local.find_set(cells.first(c)) == local.find_set(cells.first(d)))
            return;
          for (std::size_t k = cells.first(c); k < cells.first(c + 1); ++k)
            for (std::size_t l = cells.first(d); l < cells.first(d + 1); ++l)
              if (linked(k, l)) {
                local.union_set(k, l);
                if (both_whole)
                  return;
              }
        });
  });
  // The other parts' links are merged into the first part's sets.
  auto sets = part_sets[0].sets();
  for (std::size_t part = 1; part < parts; ++part) {
    auto local = part_sets[part].sets();
    for (std::uint32_t k = 0; k < m; ++k)
      sets.union_set(k, local.find_set(k));
  }
  std::vector<std::uint32_t> place(n, ~std::uint32_t(0));
  for (std::size_t k = 0; k < m; ++k)
    place[order[k]] = std::uint32_t(k);
  std::vector<std::uint32_t> root_id(m, ~std::uint32_t(0));
  for (std::uint32_t i = 0; i < n; ++i) {
    if (degenerate[i])
      continue;
    const std::uint32_t r = sets.find_set(place[i]);
    if (root_id[r] == ~std::uint32_t(0))
      root_id[r] = next++;
    id[i] = root_id[r];
  }
  return id;
}

/// Small-region pruning, in the spirit of Comaniciu and Meer's elimination of small regions:
/// a region is an edge-connected set of faces of one mode; those of area below `min_area` (and
/// degenerate faces, whose mode is `~0`) take the mode and filtered normal of an adjacent kept
/// face, growing inwards from the kept regions one layer at a time. The largest
/// region of each connected component is always kept. Returns the number of faces changed.
inline std::size_t prune_small_regions(const Dual_graph &graph, const Face_data &data,
                                       std::vector<std::uint32_t> &mode,
                                       std::vector<Vector3> &normal, double min_area) {
  const std::uint32_t none = ~std::uint32_t(0);
  std::vector<std::uint32_t> region;
  const std::size_t region_count = label_components(
      graph, region, [&](std::uint32_t a, std::uint32_t b) { return mode[a] == mode[b]; });
  std::vector<double> area(region_count, 0.);
  for (std::size_t f = 0; f < mode.size(); ++f)
    area[region[f]] += mode[f] == none ? 0. : data.area[f];

  std::vector<std::uint32_t> component;
  const std::size_t component_count =
      label_components(graph, component, [](std::uint32_t, std::uint32_t) { return true; });
  std::vector<std::uint32_t> largest(component_count, none);
  for (std::size_t f = 0; f < mode.size(); ++f) {
    std::uint32_t &best = largest[component[f]];
    if (mode[f] != none && (best == none || area[region[f]] > area[best]))
      best = region[f];
  }
  std::vector<bool> kept(region_count, false);
  for (std::size_t r = 0; r < region_count; ++r)
    kept[r] = area[r] >= min_area;
  for (std::uint32_t r : largest)
    if (r != none)
      kept[r] = true;
  for (std::size_t f = 0; f < mode.size(); ++f)
    if (mode[f] == none)
      kept[region[f]] = false;

  // Fill in rounds, one layer of faces per round, so the order of faces does not matter. An
  // unassigned face takes the mode of most of its assigned neighbours (a face along a crease
  // has two edges on its own side), then of the one closest to its own raw normal.
  std::vector<bool> done(mode.size(), false);
  for (std::uint32_t f = 0; f < mode.size(); ++f)
    done[f] = mode[f] != none && kept[region[f]];
  std::vector<std::uint32_t> layer, pick;
  std::size_t changed = 0;
  for (;;) {
    layer.clear();
    pick.clear();
    for (std::uint32_t f = 0; f < mode.size(); ++f) {
      if (done[f])
        continue;
      // The mode most of the assigned neighbours share wins; the raw normal breaks ties.
      std::uint32_t best = none;
      int best_votes = 0;
      for (auto e : make_iterator_range(out_edges(f, graph))) {
        const std::uint32_t v = target(e, graph);
        if (!done[v])
          continue;
        int votes = 0;
        for (auto e2 : make_iterator_range(out_edges(f, graph)))
          votes += done[target(e2, graph)] && mode[target(e2, graph)] == mode[v];
        if (best == none || votes > best_votes ||
            (votes == best_votes &&
             data.normal[f].dot(normal[v]) > data.normal[f].dot(normal[best]))) {
          best = v;
          best_votes = votes;
        }
      }
      if (best != none) {
        layer.push_back(f);
        pick.push_back(best);
      }
    }
    if (layer.empty())
      break;
    for (std::size_t k = 0; k < layer.size(); ++k) {
      mode[layer[k]] = mode[pick[k]];
      normal[layer[k]] = normal[pick[k]];
      done[layer[k]] = true;
    }
    changed += layer.size();
  }
  return changed;
}

/// renumbers mode ids to 0..k-1 by lowest face; returns k. A face without a mode (~0) keeps
/// that id.
inline std::size_t compact_ids(std::vector<std::uint32_t> &id) {
  std::size_t modes = 0;
  for (std::uint32_t m : id)
    if (m != ~std::uint32_t(0))
      modes = std::max<std::size_t>(modes, std::size_t(m) + 1);
  return renumber_by_lowest_face(id, modes);
}

} // namespace internal
} // namespace msseg

#endif
