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
enum settled_area_share_t { settled_area_share };
enum statistics_t { statistics };
enum number_of_fitting_iterations_t { number_of_fitting_iterations };
enum face_mode_map_t { face_mode_map };
enum automatic_number_of_charts_t { automatic_number_of_charts };
enum minimum_patch_share_t { minimum_patch_share };
enum feature_seeding_t { feature_seeding };
// The texture atlas (`parameterize_charts()` and its steps).
enum parameterization_t { parameterization };
enum maximum_stretch_t { maximum_stretch };
enum atlas_resolution_t { atlas_resolution };
enum atlas_gutter_t { atlas_gutter };
enum seam_edge_map_t { seam_edge_map };
enum atlas_statistics_t { atlas_statistics };
enum crease_angle_t { crease_angle };
} // namespace internal_np

namespace parameters {

#define MSSEG_ADD_NAMED_PARAMETER(NAME)                                                            \
  template <typename T>                                                                            \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t> NAME(const T &value) {                 \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t>(value);                       \
  }                                                                                                \
  template <typename T, typename U, typename Tag, typename Base>                                   \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t,                                        \
                                  CGAL::Named_function_parameters<U, Tag, Base>>                   \
  NAME(const T &value, const CGAL::Named_function_parameters<U, Tag, Base> &np) {                  \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t,                               \
                                           CGAL::Named_function_parameters<U, Tag, Base>>(value,   \
                                                                                          np);     \
  }

// Each tag is documented in full (description, type, default) in the named-parameter blocks
// of the functions that read it, which the comment on the tag names.

/// \addtogroup PkgMSSegNamedParameters
/// Each is also `NAME(value, np)`, which prepends it to the named parameters `np`.
/// @{

/// h_g, relative to the longest edge of the bounding box: `mean_shift_face_normals()`.
MSSEG_ADD_NAMED_PARAMETER(geometric_bandwidth)
/// h_n, on unit normals: `mean_shift_face_normals()`.
MSSEG_ADD_NAMED_PARAMETER(normal_bandwidth)
/// the mean-shift stopping step, a fraction of the bandwidths: `mean_shift_face_normals()`.
MSSEG_ADD_NAMED_PARAMETER(convergence_tolerance)
/// the chaining distance between modes, a fraction of the bandwidths:
/// `mean_shift_face_normals()`.
MSSEG_ADD_NAMED_PARAMETER(mode_merge_tolerance)
/// an area in model units: regions below it are pruned (`mean_shift_face_normals()`), charts
/// below it lose their seed (`grow_charts()`).
MSSEG_ADD_NAMED_PARAMETER(minimum_region_area)
/// the paper to the letter: `mean_shift_face_normals()`, `grow_charts()`.
MSSEG_ADD_NAMED_PARAMETER(literal)
/// a model of `ChartCost`, the Phase 1 edge cost: `grow_charts()`.
MSSEG_ADD_NAMED_PARAMETER(chart_cost)
/// added to every edge cost: `grow_charts()`.
MSSEG_ADD_NAMED_PARAMETER(chart_distance_epsilon)
/// `false` grows charts on the raw face normals: `segment_mesh()`.
MSSEG_ADD_NAMED_PARAMETER(use_mean_shift)
/// the limit on the Lloyd iterations once all seeds are placed: `grow_charts()`.
MSSEG_ADD_NAMED_PARAMETER(maximum_growth_iterations)
/// the share of the area below which an iteration's moves end the Lloyd iterations:
/// `grow_charts()`.
MSSEG_ADD_NAMED_PARAMETER(settled_area_share)
/// a `msseg::Segmentation_statistics*` to fill: `mean_shift_face_normals()`, `grow_charts()`,
/// `segment_mesh()`, `smooth_mesh_with_mean_shift()`.
MSSEG_ADD_NAMED_PARAMETER(statistics)
/// the vertex-fitting iterations: `smooth_mesh_with_mean_shift()`.
MSSEG_ADD_NAMED_PARAMETER(number_of_fitting_iterations)
/// receives each face's mode id: `mean_shift_face_normals()`.
MSSEG_ADD_NAMED_PARAMETER(face_mode_map)
/// `true` makes the number of charts an upper bound and finds the count itself:
/// `grow_charts()`, `segment_mesh()` (see `estimate_number_of_charts()`).
MSSEG_ADD_NAMED_PARAMETER(automatic_number_of_charts)
/// the smallest feature patch that counts as a chart, a share of the mean chart area of the most
/// charts allowed: `estimate_number_of_charts()`.
MSSEG_ADD_NAMED_PARAMETER(minimum_patch_share)
/// `false` seeds the charts as the paper does (one random seed, then the farthest faces)
/// instead of at stage 1's regions merged to the charts wanted: `grow_charts()`.
MSSEG_ADD_NAMED_PARAMETER(feature_seeding)
/// `msseg::Parameterization::lscm` or `arap`, how each chart is flattened:
/// `parameterize_charts()`.
MSSEG_ADD_NAMED_PARAMETER(parameterization)
/// the largest L-infinity stretch a chart may keep before it is split: `parameterize_charts()`.
MSSEG_ADD_NAMED_PARAMETER(maximum_stretch)
/// the atlas's side in texels: `pack_charts()`, `parameterize_charts()`.
MSSEG_ADD_NAMED_PARAMETER(atlas_resolution)
/// the texels kept free between charts and around the atlas: `pack_charts()`,
/// `parameterize_charts()`.
MSSEG_ADD_NAMED_PARAMETER(atlas_gutter)
/// receives `true` on the edges the atlas cuts: `cut_charts_to_disks()`,
/// `parameterize_charts()`.
MSSEG_ADD_NAMED_PARAMETER(seam_edge_map)
/// a `msseg::Atlas_statistics*` to fill: `parameterize_charts()`.
MSSEG_ADD_NAMED_PARAMETER(atlas_statistics)
/// the dihedral angle, in degrees, above which an edge is a crease:
/// `compute_atlas_metrics()`.
MSSEG_ADD_NAMED_PARAMETER(crease_angle)

/// @}

#undef MSSEG_ADD_NAMED_PARAMETER

} // namespace parameters
} // namespace msseg

#endif // MSSEG_PARAMETERS_H
