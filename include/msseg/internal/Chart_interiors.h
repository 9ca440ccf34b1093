// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_CHART_INTERIORS_H
#define MSSEG_INTERNAL_CHART_INTERIORS_H

#include <msseg/internal/chart_label.h>
#include <msseg/internal/concurrency.h>
#include <msseg/internal/dijkstra_growth.h>
#include <msseg/internal/dual_graph.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace msseg {
namespace internal {

/// A face's eq. 5 distance from its chart's boundary, and the neighbour it was reached from
/// (itself on the boundary; `no_index` if the chart has no boundary).
struct Chart_depth {
  double value;
  std::uint32_t parent;
};

inline double distance_of(const Chart_depth &depth) {
  return depth.value;
}

inline bool operator==(const Chart_depth &a, const Chart_depth &b) {
  return a.value == b.value; // the parent is one of possibly several equally short ways
}
inline bool operator!=(const Chart_depth &a, const Chart_depth &b) {
  return !(a == b);
}

struct Chart_depth_less {
  bool operator()(const Chart_depth &a, const Chart_depth &b) const { return a.value < b.value; }
};

/// Phase 2: the most interior face of every chart, the one with the largest centroid-path
/// distance (eq. 5) from the chart's boundary, i.e. its faces beside another chart or the
/// mesh border.
///
/// Between calls, `depth_[f]` is that distance for each face's chart at the last call,
/// `measured_chart_[f]` (empty: nothing measured yet, or forgotten by `invalidate()`). The next
/// call then measures again only what the faces that changed chart can change: their own
/// depths, and those reached through them or through a face that is no longer on a boundary
/// (the subtrees of the shortest-path forest that `parent` links). The depths are the
/// shortest distances over all paths, so this gives exactly the depths of measuring anew.
/// Charts are measured on several threads under `CGAL::Parallel_tag`.
template <class ConcurrencyTag> class Chart_interiors {
public:
  Chart_interiors(const Dual_graph &graph, const std::vector<Eigen::Vector3d> &centroid)
      : step_(num_edges(graph)), depth_(num_vertices(graph), unmeasured) {
    for_each_arc<ConcurrencyTag>(graph, [&](std::uint32_t u, std::uint32_t v, std::size_t e) {
      step_[e] = (centroid[u] - centroid[v]).norm();
    });
  }

  /// the most interior face of each chart of `labels`; chart k keeps `seeds[k]` unless a face
  /// is strictly deeper, so a converged seed set stays put.
  std::vector<std::uint32_t> most_interior_faces(const Dual_graph &graph,
                                                 const std::vector<Chart_label> &labels,
                                                 const std::vector<std::uint32_t> &seeds) {
    const std::vector<char> changed = changed_charts(labels, seeds.size());
    if (measured_chart_.size() != labels.size())
      measure_all(graph, labels);
    else
      measure_changes(graph, labels);
    std::vector<std::uint32_t> best(seeds);
    for (std::uint32_t f = 0; f < labels.size(); ++f) {
      const std::uint32_t k = labels[f].chart;
      if (k == no_index || !changed[k])
        continue;
      const double d = depth_[f].value, b = depth_[best[k]].value;
      if ((std::isinf(d) ? 0. : d) > (std::isinf(b) ? 0. : b))
        best[k] = f;
    }
    measured_chart_.resize(labels.size());
    for (std::size_t f = 0; f < labels.size(); ++f)
      measured_chart_[f] = labels[f].chart;
    return best;
  }

  /// renumbers the charts of the last measure after charts were removed: chart k becomes
  /// `new_index[k]` (`no_index` if removed), so the next call measures again only the faces
  /// that changed chart, as after any other change.
  void renumber_charts(const std::vector<std::uint32_t> &new_index) {
    for (std::uint32_t &chart : measured_chart_)
      if (chart != no_index)
        chart = chart < new_index.size() ? new_index[chart] : no_index;
  }

  /// forgets the last measure: the next call measures every chart.
  void invalidate() { measured_chart_.clear(); }

  /// each face's depth at the last call, as `depths()[f].value`.
  const std::vector<Chart_depth> &depths() const { return depth_; }

private:
  static constexpr Chart_depth unmeasured{std::numeric_limits<double>::infinity(), no_index};

  std::vector<char> changed_charts(const std::vector<Chart_label> &labels,
                                   std::size_t charts) const {
    const bool all = measured_chart_.size() != labels.size();
    std::vector<char> changed(charts, all);
    for (std::size_t f = 0; !all && f < labels.size(); ++f) {
      const std::uint32_t before = measured_chart_[f], now = labels[f].chart;
      if (before == now)
        continue;
      if (before != no_index && before < charts)
        changed[before] = 1;
      if (now != no_index)
        changed[now] = 1;
    }
    return changed;
  }

  static bool on_boundary(const Dual_graph &graph, const std::vector<Chart_label> &labels,
                          std::uint32_t f) {
    bool boundary = out_degree(f, graph) < 3;
    for (auto e : make_iterator_range(out_edges(f, graph)))
      boundary = boundary || labels[target(e, graph)].chart != labels[f].chart;
    return boundary;
  }

  static std::size_t chart_count(const std::vector<Chart_label> &labels) {
    std::size_t charts = 0;
    for (const Chart_label &l : labels)
      if (l.chart != no_index)
        charts = std::max<std::size_t>(charts, l.chart + 1);
    return charts;
  }

  void measure_all(const Dual_graph &graph, const std::vector<Chart_label> &labels) {
    std::vector<std::vector<std::uint32_t>> boundary_of(chart_count(labels));
    for (std::uint32_t f = 0; f < labels.size(); ++f) {
      if (labels[f].chart == no_index)
        continue;
      const bool boundary = on_boundary(graph, labels, f);
      depth_[f] = boundary ? Chart_depth{0., f} : unmeasured;
      if (boundary)
        boundary_of[labels[f].chart].push_back(f);
    }
    grow_depths_in_parallel(graph, labels, boundary_of);
  }

  void measure_changes(const Dual_graph &graph, const std::vector<Chart_label> &labels) {
    const std::uint32_t n = std::uint32_t(labels.size());
    std::vector<char> stale(labels.size(), 0);
    std::vector<std::uint32_t> checked; // faces that changed chart, and their neighbours
    for (std::uint32_t f : find_in_face_order<ConcurrencyTag>(
             n, [&](std::uint32_t f, std::vector<std::uint32_t> &changed) {
               if (measured_chart_[f] != labels[f].chart)
                 changed.push_back(f);
             })) {
      mark_stale(graph, f, stale);
      checked.push_back(f);
      for (auto e : make_iterator_range(out_edges(f, graph)))
        checked.push_back(target(e, graph));
    }
    std::vector<std::uint32_t> sources;
    for (std::uint32_t f : checked) {
      if (labels[f].chart == no_index)
        continue;
      const bool was_boundary = depth_[f].parent == f, boundary = on_boundary(graph, labels, f);
      if (was_boundary && !boundary)
        mark_stale(graph, f, stale);
      if (boundary && !was_boundary) {
        depth_[f] = Chart_depth{0., f};
        sources.push_back(f);
      }
    }
    // The faces beside stale ones pass their still exact depths on.
    const std::vector<std::uint32_t> beside_stale = find_in_face_order<ConcurrencyTag>(
        n, [&](std::uint32_t f, std::vector<std::uint32_t> &found) {
          if (!stale[f] || labels[f].chart == no_index)
            return;
          for (auto e : make_iterator_range(out_edges(f, graph))) {
            const std::uint32_t g = target(e, graph);
            if (!stale[g] && labels[g].chart == labels[f].chart && depth_[g].parent != no_index)
              found.push_back(g);
          }
        });
    sources.insert(sources.end(), beside_stale.begin(), beside_stale.end());
    std::vector<std::vector<std::uint32_t>> sources_of(chart_count(labels));
    for (std::uint32_t f : sources)
      sources_of[labels[f].chart].push_back(f);
    grow_depths_in_parallel(graph, labels, sources_of);
  }

  // Clears the depth of `f` and of every face whose depth was reached through it.
  void mark_stale(const Dual_graph &graph, std::uint32_t f, std::vector<char> &stale) {
    if (stale[f])
      return;
    std::vector<std::uint32_t> stack(1, f);
    stale[f] = 1;
    while (!stack.empty()) {
      const std::uint32_t u = stack.back();
      stack.pop_back();
      depth_[u] = unmeasured;
      for (auto e : make_iterator_range(out_edges(u, graph))) {
        const std::uint32_t v = target(e, graph);
        if (!stale[v] && depth_[v].parent == u) {
          stale[v] = 1;
          stack.push_back(v);
        }
      }
    }
  }

  // Charts are disjoint, so they are measured in parallel, each by itself from
  // `sources_of[chart]`: the depths do not depend on the thread count.
  void grow_depths_in_parallel(const Dual_graph &graph, const std::vector<Chart_label> &labels,
                               const std::vector<std::vector<std::uint32_t>> &sources_of) {
    for_each_index<ConcurrencyTag>(
        sources_of.size(), [&](std::size_t k) { grow_depths(graph, labels, sources_of[k]); });
  }

  void grow_depths(const Dual_graph &graph, const std::vector<Chart_label> &labels,
                   const std::vector<std::uint32_t> &sources) {
    dijkstra_growth<Settling_order::by_value>(
        graph, sources, depth_, Chart_depth_less(),
        [this](const Chart_depth &d, std::uint32_t u, std::uint32_t, std::size_t e) {
          return Chart_depth{d.value + step_[e], u};
        },
        [&labels](std::uint32_t u, std::uint32_t v) { return labels[u].chart == labels[v].chart; },
        [](std::uint32_t) {});
  }

  std::vector<double> step_; // eq. 5's edge length: the distance between the two centroids
  std::vector<Chart_depth> depth_;
  std::vector<std::uint32_t> measured_chart_;
};

} // namespace internal
} // namespace msseg

#endif
