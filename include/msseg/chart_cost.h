// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The ChartCost concept: what Phase 1 pays to grow a chart across an edge of the face graph.
#ifndef MSSEG_CHART_COST_H
#define MSSEG_CHART_COST_H

#include <Eigen/Core>

#include <type_traits>
#include <utility>

namespace msseg {

/// the two faces of a face-graph edge, as a chart cost sees them: the chart grows from
/// `from` into `to`. Normals are unit (the filtered normals in `segment_mesh()`).
struct Chart_cost_edge {
  const Eigen::Vector3d &from_normal;
  const Eigen::Vector3d &to_normal;
  const Eigen::Vector3d &from_centroid;
  const Eigen::Vector3d &to_centroid;
};

/// \concept ChartCost
///
/// The cost of one edge in Phase 1's multi-source Dijkstra (the paper's eq. 3 is a model).
/// `chart_distance_epsilon` is added to it, so a model returns a non-negative number and
/// may return 0.
///
/// A model is one of two kinds:
/// - **static**: `double operator()(const Chart_cost_edge&) const`. The cost depends on the two
///   faces only; it is computed once per edge, on several threads at once (so the call must
///   not change shared state), and a Lloyd iteration regrows only the charts whose seed moved.
/// - **chart-dependent**: a nested type `Chart_state`, `Chart_state empty_chart() const`,
///   `void add_face(Chart_state&, const Eigen::Vector3d& normal) const` (called when a face
///   joins the chart) and `double operator()(const Chart_state&, const Chart_cost_edge&) const`.
///   Charts then depend on the order faces are settled in, so every iteration regrows all.
///
/// Optionally, `template <class ForEachEdge> void prepare(ForEachEdge for_each_edge)`, called
/// once before any cost: `for_each_edge(f)` calls `f(const Chart_cost_edge&)` on every directed
/// edge. `Automatic_chart_cost` picks its rule there.
///
/// Models: `Crease_and_concavity_chart_cost` (the default), `Feature_sensitive_chart_cost`
/// (the paper's eq. 3, the default under `literal`), `Crease_chart_cost`, `Mcgim_chart_cost`
/// (MCGIM's eq. 4), `Automatic_chart_cost`.

/// whether `Cost` is a chart-dependent model of `ChartCost`.
template <class Cost, class = void> struct is_chart_dependent_cost : std::false_type {};
template <class Cost>
struct is_chart_dependent_cost<Cost, std::void_t<typename Cost::Chart_state>> : std::true_type {};

namespace internal {
template <class Cost, class ForEachEdge, class = void> struct has_prepare : std::false_type {};
template <class Cost, class ForEachEdge>
struct has_prepare<
    Cost, ForEachEdge,
    std::void_t<decltype(std::declval<Cost &>().prepare(std::declval<ForEachEdge>()))>>
    : std::true_type {};

/// calls `cost.prepare(for_each_edge)` where the model has it.
template <class Cost, class ForEachEdge>
void prepare_chart_cost(Cost &cost, ForEachEdge for_each_edge) {
  if constexpr (has_prepare<Cost, ForEachEdge>::value)
    cost.prepare(for_each_edge);
}
} // namespace internal

} // namespace msseg

#endif
