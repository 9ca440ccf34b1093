// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// msseg's own named parameters. They follow CGAL's pattern: each is a tag plus a free
// function returning a `CGAL::Named_function_parameters`, so that
//
//   msseg::parameters::geometric_bandwidth(0.05).vertex_point_map(vpm)
//
// chains into CGAL's own parameters. The opposite direction uses the two-argument form:
//
//   msseg::parameters::normal_bandwidth(0.3, CGAL::parameters::random_seed(7))
#ifndef MSSEG_PARAMETERS_H
#define MSSEG_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

namespace msseg {

namespace internal_np {
enum geometric_bandwidth_t { geometric_bandwidth };
enum normal_bandwidth_t { normal_bandwidth };
enum convergence_tolerance_t { convergence_tolerance };
enum mode_merge_tolerance_t { mode_merge_tolerance };
enum minimum_region_area_t { minimum_region_area };
enum literal_t { literal };
enum chart_cost_t { chart_cost };
enum chart_distance_epsilon_t { chart_distance_epsilon };
enum use_mean_shift_t { use_mean_shift };
enum maximum_growth_iterations_t { maximum_growth_iterations };
enum statistics_t { statistics };
enum number_of_fitting_iterations_t { number_of_fitting_iterations };
} // namespace internal_np

namespace parameters {

#define MSSEG_ADD_NAMED_PARAMETER(NAME)                                                            \
  template <typename T>                                                                            \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t> NAME(const T& value) {                 \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t>(value);                       \
  }                                                                                                \
  template <typename T, typename U, typename Tag, typename Base>                                   \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t,                                        \
                                  CGAL::Named_function_parameters<U, Tag, Base>>                   \
  NAME(const T& value, const CGAL::Named_function_parameters<U, Tag, Base>& np) {                  \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t,                               \
                                           CGAL::Named_function_parameters<U, Tag, Base>>(value,   \
                                                                                          np);     \
  }

/// h_g, relative to the longest edge of the bounding box (the paper's convention).
MSSEG_ADD_NAMED_PARAMETER(geometric_bandwidth)
/// h_n, absolute, on unit normals.
MSSEG_ADD_NAMED_PARAMETER(normal_bandwidth)
/// mean shift stops for a point when its step is below this fraction of the bandwidths.
MSSEG_ADD_NAMED_PARAMETER(convergence_tolerance)
/// modes closer than this fraction of both bandwidths count as one.
MSSEG_ADD_NAMED_PARAMETER(mode_merge_tolerance)
/// connected same-mode regions below this area (absolute) merge into a neighbour.
MSSEG_ADD_NAMED_PARAMETER(minimum_region_area)
/// `true` runs the paper to the letter: plain mean, no pruning, no seed repair.
MSSEG_ADD_NAMED_PARAMETER(literal)
/// a model of `ChartCost` (`msseg/chart_cost.h`), e.g. `msseg::Crease_chart_cost()`.
MSSEG_ADD_NAMED_PARAMETER(chart_cost)
/// the epsilon added to every edge cost (the paper uses 1e-5).
MSSEG_ADD_NAMED_PARAMETER(chart_distance_epsilon)
/// `false` runs chart growth on the raw face normals (the paper's ablation).
MSSEG_ADD_NAMED_PARAMETER(use_mean_shift)
/// upper bound on the Lloyd iterations once all seeds are placed.
MSSEG_ADD_NAMED_PARAMETER(maximum_growth_iterations)
/// a pointer to a `msseg::Segmentation_statistics` to fill.
MSSEG_ADD_NAMED_PARAMETER(statistics)
/// vertex-fitting iterations of `smooth_mesh_with_mean_shift` (its `number_of_iterations`
/// goes to the mean shift).
MSSEG_ADD_NAMED_PARAMETER(number_of_fitting_iterations)

#undef MSSEG_ADD_NAMED_PARAMETER

} // namespace parameters
} // namespace msseg

#endif // MSSEG_PARAMETERS_H
