// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_SEEDED_GROWTH_H
#define MSSEG_INTERNAL_SEEDED_GROWTH_H

#include <msseg/chart_cost.h>
#include <msseg/internal/chart_label.h>
#include <msseg/internal/concurrency.h>
#include <msseg/internal/concurrent_growth.h>
#include <msseg/internal/dijkstra_growth.h>
#include <msseg/internal/dual_graph.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace msseg {
namespace internal {

/// Phase 1: one chart per seed, grown by a multi-source Dijkstra whose edge costs are
/// `cost` plus `epsilon`.
///
/// Between calls, `labels()` holds the charts grown from `grown_seeds_` (empty: none yet, or
/// forgotten by `invalidate()`). `update()` and `remove_charts()` then regrow only what can
/// change. With a static cost, enough faces to grow and `CGAL::Parallel_tag`, the charts are
/// split into one part per thread, grown at once into the same labels
/// (`internal/concurrent_growth.h`): the labels are those of one Dijkstra, whatever the thread
/// count.
template <class Cost, class ConcurrencyTag> class Seeded_growth {
public:
  /// the fewest faces to grow (cleared faces and sources) for which Phase 1 runs on several
  /// threads: below it, more threads gained nothing (doc/performance.md).
  static constexpr std::size_t concurrent_growth_minimum = 131072;

  Seeded_growth(const Dual_graph &graph, std::vector<Eigen::Vector3d> normals,
                std::vector<Eigen::Vector3d> centroids, Cost cost, double epsilon)
      : normal_(std::move(normals)), centroid_(std::move(centroids)), cost_(std::move(cost)),
        epsilon_(epsilon) {
    prepare_chart_cost(cost_, [&](auto &&visit) {
      for (auto e : make_iterator_range(edges(graph)))
        visit(edge(source(e, graph), target(e, graph)));
    });
    if constexpr (!is_chart_dependent_cost<Cost>::value) {
      static_weight_.resize(num_edges(graph));
      for_each_arc<ConcurrencyTag>(graph, [this](std::uint32_t u, std::uint32_t v, std::size_t e) {
        static_weight_[e] = cost_(edge(u, v)) + epsilon_;
      });
    }
  }

  /// grows every chart anew from `seeds` (chart k from `seeds[k]`).
  void grow(const Dual_graph &graph, const std::vector<std::uint32_t> &seeds) {
    label_.assign(normal_.size(), unreached_label);
    for (std::size_t k = 0; k < seeds.size(); ++k)
      label_[seeds[k]] = Chart_label{0., std::uint32_t(k)};
    if constexpr (is_chart_dependent_cost<Cost>::value)
      grow_chart_dependent(graph, seeds);
    else
      relax(graph, seeds,
            std::vector<std::size_t>(seeds.size(),
                                     label_.size() / std::max<std::size_t>(1, seeds.size())));
    grown_seeds_ = seeds;
  }

  /// makes `labels()` those of `grow(graph, seeds)`. When only some seeds moved or were
  /// appended since the last growth, the faces of the moved charts are cleared, and a
  /// Dijkstra from the moved and new seeds and from the faces bordering the cleared ones goes
  /// only where it lowers a label. Chart-dependent costs always regrow fully.
  void update(const Dual_graph &graph, const std::vector<std::uint32_t> &seeds) {
    if (is_chart_dependent_cost<Cost>::value || grown_seeds_.empty() ||
        seeds.size() < grown_seeds_.size()) {
      grow(graph, seeds);
      return;
    }
    std::vector<char> moved(seeds.size(), 1); // appended seeds count as moved
    bool any_moved = false;
    for (std::size_t k = 0; k < grown_seeds_.size(); ++k) {
      moved[k] = seeds[k] != grown_seeds_[k];
      any_moved = any_moved || moved[k];
    }
    std::vector<std::uint32_t> cleared;
    std::vector<std::size_t> cleared_of(seeds.size(), 0);
    if (any_moved)
      for (std::uint32_t f = 0; f < label_.size(); ++f)
        if (label_[f].chart != no_index && moved[label_[f].chart]) {
          ++cleared_of[label_[f].chart];
          label_[f] = unreached_label;
          cleared.push_back(f);
        }
    std::vector<std::uint32_t> sources;
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      if (!moved[k])
        continue;
      label_[seeds[k]] = Chart_label{0., std::uint32_t(k)};
      sources.push_back(seeds[k]);
    }
    append_faces_beside(graph, cleared, sources);
    relax(graph, sources, cleared_of);
    grown_seeds_ = seeds;
  }

  /// makes `labels()` those of `grow(graph, seeds)` after charts were removed: chart k of the
  /// last growth becomes `new_index[k]` (`no_index` if removed; the kept ones in their order),
  /// and `seeds` are the kept seeds. The kept labels stay the smallest (distance, chart) over
  /// the seeds that remain, so only the removed charts' faces are cleared and grown into from
  /// the faces beside them. Chart-dependent costs regrow fully.
  void remove_charts(const Dual_graph &graph, const std::vector<std::uint32_t> &new_index,
                     const std::vector<std::uint32_t> &seeds) {
    if (is_chart_dependent_cost<Cost>::value || grown_seeds_.size() != new_index.size()) {
      grow(graph, seeds);
      return;
    }
    std::vector<std::uint32_t> cleared;
    for (std::uint32_t f = 0; f < label_.size(); ++f) {
      if (label_[f].chart == no_index)
        continue;
      label_[f].chart = new_index[label_[f].chart];
      if (label_[f].chart == no_index) {
        label_[f] = unreached_label;
        cleared.push_back(f);
      }
    }
    std::vector<std::uint32_t> sources;
    append_faces_beside(graph, cleared, sources);
    // The removed charts' faces are not counted as the work of the charts that take them
    // over: this regrowth, at most N_c times a run, stays on one thread unless its sources
    // alone reach `concurrent_growth_minimum`.
    relax(graph, sources, std::vector<std::size_t>(seeds.size(), 0));
    grown_seeds_ = seeds;
  }

  /// forgets the last growth: the next `update()` grows anew.
  void invalidate() { grown_seeds_.clear(); }

  const std::vector<Chart_label> &labels() const { return label_; }
  const Cost &cost() const { return cost_; }

private:
  Chart_cost_edge edge(std::uint32_t from, std::uint32_t to) const {
    return Chart_cost_edge{normal_[from], normal_[to], centroid_[from], centroid_[to]};
  }

  // One Dijkstra from `sources`; or, with enough faces to grow and several threads, one per
  // part of the charts on each thread, which gives the same labels (`grow_parts_concurrently()`).
  // `cleared_of[k]` is how many faces of chart k were cleared for it to grow back.
  void relax(const Dual_graph &graph, const std::vector<std::uint32_t> &sources,
             const std::vector<std::size_t> &cleared_of) {
    // More parts than threads would run one after the other, each undoing the last.
    const std::size_t threads = number_of_threads<ConcurrencyTag>();
    const std::size_t work = std::accumulate(cleared_of.begin(), cleared_of.end(), sources.size());
    if (threads > 1 && work >= concurrent_growth_minimum) {
      const std::vector<std::vector<std::uint32_t>> parts =
          split_sources_by_chart(sources, label_, centroid_, cleared_of, threads);
      if (parts.size() > 1) {
        grow_parts_concurrently<ConcurrencyTag>(graph, parts, label_, static_weight_);
        return;
      }
    }
    grow_with_weights(graph, sources, label_, static_weight_);
  }

  // A face joins its chart's state once it is settled; costs are read at relaxation.
  void grow_chart_dependent(const Dual_graph &graph, const std::vector<std::uint32_t> &seeds) {
    if constexpr (is_chart_dependent_cost<Cost>::value) {
      std::vector<typename Cost::Chart_state> chart(seeds.size(), cost_.empty_chart());
      dijkstra_growth<Settling_order::by_value_then_face>(
          graph, seeds, label_, Chart_label_less(),
          [&](const Chart_label &l, std::uint32_t u, std::uint32_t v, std::size_t) {
            return Chart_label{l.distance + (cost_(chart[l.chart], edge(u, v)) + epsilon_),
                               l.chart};
          },
          [](std::uint32_t, std::uint32_t) { return true; },
          [&](std::uint32_t u) { cost_.add_face(chart[label_[u].chart], normal_[u]); });
    }
  }

  // The reached faces beside the cleared ones still unreached: their charts grow back into
  // the cleared faces. (Faces unreached before were in components without a seed, and border
  // none that are reached.)
  void append_faces_beside(const Dual_graph &graph, const std::vector<std::uint32_t> &cleared,
                           std::vector<std::uint32_t> &sources) const {
    for (std::uint32_t f : cleared) {
      if (label_[f].chart != no_index)
        continue; // a moved seed
      for (auto e : make_iterator_range(out_edges(f, graph)))
        if (label_[target(e, graph)].chart != no_index)
          sources.push_back(target(e, graph));
    }
  }

  std::vector<Eigen::Vector3d> normal_, centroid_;
  Cost cost_;
  double epsilon_;
  std::vector<double> static_weight_; // cost + epsilon per edge index, for static costs
  std::vector<Chart_label> label_;
  std::vector<std::uint32_t> grown_seeds_; // the seeds `label_` was grown from
};

} // namespace internal
} // namespace msseg

#endif
