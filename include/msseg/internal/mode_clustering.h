// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_MODE_CLUSTERING_H
#define MSSEG_INTERNAL_MODE_CLUSTERING_H

#include <msseg/internal/Index_sets.h>
#include <msseg/internal/concurrency.h>
#include <msseg/internal/dual_graph.h>
#include <msseg/internal/face_data.h>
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
template <class ConcurrencyTag>
std::vector<std::uint32_t> cluster_modes(const std::vector<Feature> &modes,
                                         const std::vector<bool> &degenerate, double h_g,
                                         double h_n, double tolerance) {
  const std::size_t n = modes.size();
  Face_data positions; // reuse the engine's k-d tree over the converged positions
  positions.centroid.reserve(n);
  positions.normal.reserve(n);
  for (const Feature &m : modes) {
    positions.centroid.push_back(m.p);
    positions.normal.push_back(m.q);
  }
  positions.degenerate = degenerate;
  const double link_g = tolerance * h_g, link_n = tolerance * h_n;
  const Mean_shift_engine index(positions, link_g, link_n, true);
  // Each part links the points it queries in sets of its own; the modes are the connected
  // components of all the links together, which merging the parts' sets gives whatever the
  // split. Parts, not threads, own the sets, so that memory stays bounded on many cores;
  // blocks of points are dealt to the parts in turn, as dense modes come in runs of faces.
  constexpr std::uint32_t block = 1024;
  const std::size_t parts = std::min<std::size_t>(arena_concurrency<ConcurrencyTag>(), 8);
  std::vector<Index_sets> part_sets(parts, Index_sets(0));
  for_each_index<ConcurrencyTag>(parts, [&](std::size_t part) {
    part_sets[part] = Index_sets(n);
    auto local = part_sets[part].sets();
    std::vector<std::uint32_t> near;
    for (std::size_t first = part * block; first < n; first += parts * block)
      for (std::uint32_t i = std::uint32_t(first); i < std::min<std::size_t>(first + block, n);
           ++i) {
        if (degenerate[i])
          continue;
        index.neighbours(modes[i].p, near);
        for (std::uint32_t j : near)
          if (j > i && (modes[i].q - modes[j].q).squaredNorm() < link_n * link_n)
            local.union_set(i, j);
      }
  });
  // The other parts' links are merged into the first part's sets.
  auto sets = part_sets[0].sets();
  for (std::size_t part = 1; part < parts; ++part) {
    auto local = part_sets[part].sets();
    for (std::uint32_t i = 0; i < n; ++i)
      sets.union_set(i, local.find_set(i));
  }
  std::vector<std::uint32_t> id(n, ~std::uint32_t(0)), root_id(n, ~std::uint32_t(0));
  std::uint32_t next = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (degenerate[i])
      continue;
    const std::uint32_t r = sets.find_set(i);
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
