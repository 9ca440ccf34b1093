// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_CHART_INTERIORS_H
#define MSSEG_INTERNAL_CHART_INTERIORS_H

#include <msseg/internal/chart_label.h>
#include <msseg/internal/dijkstra_growth.h>
#include <msseg/internal/face_adjacency.h>

#include <Eigen/Core>

#include <tbb/parallel_for.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace msseg {
namespace internal {

/// Phase 2: the most interior face of every chart, the one with the largest centroid-path
/// distance (eq. 5) from the chart's boundary, i.e. its faces beside another chart or the
/// mesh border.
///
/// Between calls, `depth_[f]` is that distance for the charts of `measured_chart_`, each face's
/// chart at the last call (empty: nothing measured, or chart indices changed since). A chart's
/// depths depend on its own faces alone, so only charts whose faces changed are measured again.
class Chart_interiors {
public:
  Chart_interiors(const Face_graph &graph, const std::vector<Eigen::Vector3d> &centroid)
      : step_(num_edges(graph)),
        depth_(num_vertices(graph), std::numeric_limits<double>::infinity()) {
    for (auto e : make_iterator_range(edges(graph)))
      step_[boost::get(boost::edge_index, graph, e)] =
          (centroid[source(e, graph)] - centroid[target(e, graph)]).norm();
  }

  /// the most interior face of each chart of `labels`; chart k keeps `seeds[k]` unless a face
  /// is strictly deeper, so a converged seed set stays put.
  std::vector<std::uint32_t> most_interior_faces(const Face_graph &graph,
                                                 const std::vector<Chart_label> &labels,
                                                 const std::vector<std::uint32_t> &seeds) {
    const std::vector<char> changed = changed_charts(labels, seeds.size());
    measure(graph, labels, changed);
    std::vector<std::uint32_t> best(seeds);
    for (std::uint32_t f = 0; f < labels.size(); ++f) {
      const std::uint32_t k = labels[f].chart;
      if (k == no_index || !changed[k])
        continue;
      const double d = depth_[f], b = depth_[best[k]];
      if ((std::isinf(d) ? 0. : d) > (std::isinf(b) ? 0. : b))
        best[k] = f;
    }
    measured_chart_.resize(labels.size());
    for (std::size_t f = 0; f < labels.size(); ++f)
      measured_chart_[f] = labels[f].chart;
    return best;
  }

  /// forgets the last measure: the next call measures every chart (chart indices changed).
  void invalidate() { measured_chart_.clear(); }

private:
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

  void measure(const Face_graph &graph, const std::vector<Chart_label> &labels,
               const std::vector<char> &changed) {
    std::vector<std::vector<std::uint32_t>> boundary_of(changed.size());
    for (std::uint32_t f = 0; f < labels.size(); ++f) {
      const std::uint32_t k = labels[f].chart;
      if (k == no_index || !changed[k])
        continue;
      bool boundary = out_degree(f, graph) < 3;
      for (auto e : make_iterator_range(out_edges(f, graph)))
        boundary = boundary || labels[target(e, graph)].chart != k;
      depth_[f] = boundary ? 0. : std::numeric_limits<double>::infinity();
      if (boundary)
        boundary_of[k].push_back(f);
    }
    // Charts are disjoint, so they are measured in parallel, each by itself: the depths do
    // not depend on the thread count.
    tbb::parallel_for(std::size_t(0), changed.size(), [&](std::size_t k) {
      if (!changed[k])
        return;
      dijkstra_growth(
          graph, boundary_of[k], depth_, std::less<double>(),
          [this](double d, std::uint32_t, std::uint32_t, std::size_t e) { return d + step_[e]; },
          [&labels](std::uint32_t u, std::uint32_t v) {
            return labels[u].chart == labels[v].chart;
          },
          [](std::uint32_t) {});
    });
  }

  std::vector<double> step_; // eq. 5's edge length: the distance between the two centroids
  std::vector<double> depth_;
  std::vector<std::uint32_t> measured_chart_;
};

} // namespace internal
} // namespace msseg

#endif
