// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// What a Phase 1 edge cost sees of an edge, and which of the two concepts a cost models: the
// concepts themselves, `ChartCost` and `ChartDependentChartCost`, are documented in
// doc/Concepts/.
#ifndef MSSEG_CHART_COST_H
#define MSSEG_CHART_COST_H

#include <Eigen/Core>

#include <type_traits>
#include <utility>

namespace msseg {

/// \ingroup PkgMSSegChartCosts
/// the two faces of a face-graph edge, as a model of `ChartCost` or
/// `ChartDependentChartCost` sees them: the chart grows from `from` into `to`. Normals are
/// unit (the filtered normals in `segment_mesh()`), in double precision whatever the kernel,
/// as is all of Phase 1.
struct Chart_cost_edge {
  const Eigen::Vector3d &from_normal;   ///< the unit normal of the face the chart grows from
  const Eigen::Vector3d &to_normal;     ///< the unit normal of the face it grows into
  const Eigen::Vector3d &from_centroid; ///< the centroid of the face it grows from
  const Eigen::Vector3d &to_centroid;   ///< the centroid of the face it grows into
};

/// \ingroup PkgMSSegChartCosts
/// whether `Cost` is a model of `ChartDependentChartCost` (it has a nested type `Chart_state`)
/// rather than of `ChartCost`.
template <class Cost, class = void> struct is_chart_dependent_cost : std::false_type {};
/// \cond SKIP_IN_MANUAL
template <class Cost>
struct is_chart_dependent_cost<Cost, std::void_t<typename Cost::Chart_state>> : std::true_type {};
/// \endcond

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
