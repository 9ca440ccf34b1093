// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_GROW_CHARTS_H
#define MSSEG_GROW_CHARTS_H

#include <msseg/Chart_growing.h>
#include <msseg/Crease_and_concavity_chart_cost.h>
#include <msseg/Feature_sensitive_chart_cost.h>
#include <msseg/estimate_number_of_charts.h>
#include <msseg/parameters.h>
#include <msseg/segmentation_statistics.h>

#include <CGAL/Real_timer.h>

#include <functional>
#include <utility>

namespace msseg {

namespace internal {

// `timer`, started by the caller, gives the statistics' stage 2 time.
template <class Cost, class ConcurrencyTag, class FaceGraph, class FaceNormalMap,
          class FaceChartMap, class NamedParameters>
std::size_t grow_charts_with_cost(const FaceGraph &g, Faces_and_dual_graph &&prepared,
                                  FaceNormalMap normals, std::size_t number_of_charts,
                                  FaceChartMap charts, const NamedParameters &np,
                                  const CGAL::Real_timer &timer) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Chart_count_estimate estimate;
  if (choose_parameter(get_parameter(np, internal_np::automatic_number_of_charts), false)) {
    estimate = internal::estimate_number_of_charts(g, prepared, normals, number_of_charts, np);
    number_of_charts = estimate.number_of_charts;
  }
  using Growing = Chart_growing<FaceGraph, Cost, ConcurrencyTag>;
  Growing growing(g, std::move(prepared), normals, np);
  // CGAL's `callback` convention: called with the progress in [0, 1]; false stops early.
  std::function<bool(double)> callback = choose_parameter(
      get_parameter(np, CGAL::internal_np::callback), std::function<bool(double)>());
  const Stop_reason reason = growing.run(number_of_charts, [&](const Growing &c) {
    if (!callback)
      return true;
    const double seeding =
        double(c.number_of_charts()) / double(std::max<std::size_t>(1, number_of_charts));
    return callback(0.9 * std::min(1., seeding));
  });
  if (callback)
    callback(1.0);
  const std::size_t count = growing.write_charts(charts);
  Segmentation_statistics *stats = choose_parameter(
      get_parameter(np, internal_np::statistics), static_cast<Segmentation_statistics *>(nullptr));
  if (stats) {
    stats->charts = count;
    stats->iterations = growing.iterations();
    stats->stop_reason = reason;
    stats->removed_seeds = growing.removed_seeds();
    stats->removed_noise_charts = growing.removed_noise_charts();
    stats->growth_seconds = timer.time();
    stats->chart_count = estimate;
  }
  return count;
}

/// `msseg::grow_charts()` on the faces and dual graph of `g` built beforehand, which it takes
/// over; `timer`, started by the caller, gives the statistics' stage 2 time.
/// \pre `number_of_charts` is at least 1
template <class ConcurrencyTag, class FaceGraph, class FaceNormalMap, class FaceChartMap,
          class NamedParameters>
std::size_t grow_charts(const FaceGraph &g, Faces_and_dual_graph &&prepared, FaceNormalMap normals,
                        std::size_t number_of_charts, FaceChartMap charts,
                        const NamedParameters &np, const CGAL::Real_timer &timer) {
  if constexpr (!CGAL::parameters::is_default_parameter<NamedParameters,
                                                        internal_np::chart_cost_t>::value) {
    using Cost = typename CGAL::internal_np::Lookup_named_param_def<
        internal_np::chart_cost_t, NamedParameters, Crease_and_concavity_chart_cost>::type;
    return grow_charts_with_cost<Cost, ConcurrencyTag>(g, std::move(prepared), normals,
                                                       number_of_charts, charts, np, timer);
  } else {
    // `literal` is the paper to the letter, its eq. 3 included.
    const bool literal = CGAL::parameters::choose_parameter(
        CGAL::parameters::get_parameter(np, internal_np::literal), false);
    if (literal)
      return grow_charts_with_cost<Feature_sensitive_chart_cost, ConcurrencyTag>(
          g, std::move(prepared), normals, number_of_charts, charts, np, timer);
    return grow_charts_with_cost<Crease_and_concavity_chart_cost, ConcurrencyTag>(
        g, std::move(prepared), normals, number_of_charts, charts, np, timer);
  }
}

} // namespace internal

/// \ingroup PkgMSSegSegmentation
/// cuts `g` into charts by Lloyd-style iterated region growing over the face normals
/// `normals` (Yamauchi et al. 2005, section 3), and returns the number of charts.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` (needs TBB) or
///         `CGAL::Parallel_if_available_tag`, the default; the charts are the same with each
/// \tparam FaceGraph a model of `FaceListGraph`, triangles only
/// \tparam FaceNormalMap a model of `ReadablePropertyMap` from faces to unit `Vector_3`
/// \tparam FaceChartMap a model of `WritablePropertyMap` from faces to an integer type
/// \tparam NamedParameters a sequence of named parameters
///
/// \param g the mesh
/// \param normals face normals, typically from `mean_shift_face_normals()`
/// \param number_of_charts N_c, at least 1, or its upper bound under
///        `automatic_number_of_charts`. It is raised to the number of connected components
///        (each gets at least one chart) and lowered to the number of faces.
/// \param[out] charts receives chart ids in [0, returned value - 1]; ids are numbered by
///        their lowest face index, and every chart is edge-connected
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{automatic_number_of_charts}
///     \cgalParamDescription{`true` grows the number of charts `estimate_number_of_charts()`
///       finds in `normals`, at most `number_of_charts`; it reads that function's parameters
///       (`minimum_patch_share`, `normal_bandwidth`, `geometric_bandwidth`)
///       (`msseg::parameters`)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{minimum_patch_share}
///     \cgalParamDescription{with `automatic_number_of_charts`: the smallest patch that counts
///       as a chart, a share of the mean chart area of `number_of_charts` charts
///       (`msseg::parameters`)}
///     \cgalParamType{`double`, in (0, 1]}
///     \cgalParamDefault{`0.1`}
///   \cgalParamNEnd
///   \cgalParamNBegin{chart_cost}
///     \cgalParamDescription{the Phase 1 edge cost (`msseg::parameters::chart_cost`)}
///     \cgalParamType{a model of `ChartCost` (`msseg/chart_cost.h`)}
///     \cgalParamDefault{`msseg::Crease_and_concavity_chart_cost()`; under `literal`,
///       `msseg::Feature_sensitive_chart_cost()`, the paper's eq. 3}
///   \cgalParamNEnd
///   \cgalParamNBegin{chart_distance_epsilon}
///     \cgalParamDescription{added to every edge cost (`msseg::parameters`)}
///     \cgalParamType{`double`, positive}
///     \cgalParamDefault{`1e-5`, the paper's value}
///   \cgalParamNEnd
///   \cgalParamNBegin{feature_seeding}
///     \cgalParamDescription{`true` seeds the charts at the features: faces whose filtered
///       normal contradicts their raw one by h_n or more take a neighbour's
///       (`internal::recover_narrow_features()`), the regions of nearly equal normals are
///       merged, the weakest boundary first, to `number_of_charts`, and each is seeded at its
///       deepest face; the chart cost then reads the recovered normals. It reads
///       `normal_bandwidth` and `geometric_bandwidth` as `mean_shift_face_normals()` does.
///       `false` is the paper's seeding: one face drawn with `random_seed`, then the farthest
///       faces one by one (`msseg::parameters`)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`; `false` under `literal`}
///   \cgalParamNEnd
///   \cgalParamNBegin{literal}
///     \cgalParamDescription{the paper to the letter: no regrowth before Phase 2, no seed
///       repair, the paper's seeding (`msseg::parameters`)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{minimum_region_area}
///     \cgalParamDescription{once all seeds are placed, charts smaller than this (model
///       units) lose their seed (`msseg::parameters`)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{a tenth of the mean chart area}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_growth_iterations}
///     \cgalParamDescription{limit on the iterations once all seeds are placed
///       (`msseg::parameters`)}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{`100`}
///   \cgalParamNEnd
///   \cgalParamNBegin{settled_area_share}
///     \cgalParamDescription{the iterations stop (settled) once all seeds are placed and one
///       iteration's Phase 1 moved less than this share of the area to another chart than the
///       iteration before; `0` iterates until the seeds stop moving or repeat
///       (`msseg::parameters`)}
///     \cgalParamType{`double` in [0, 1]}
///     \cgalParamDefault{`0.01`; `0` under `literal`}
///   \cgalParamNEnd
///   \cgalParamNBegin{statistics}
///     \cgalParamDescription{filled with what the run did (`msseg::parameters`)}
///     \cgalParamType{`msseg::Segmentation_statistics*`}
///     \cgalParamDefault{`nullptr`}
///   \cgalParamNEnd
///   \cgalParamNBegin{random_seed}
///     \cgalParamDescription{picks the first seed, without `feature_seeding`
///       (`CGAL::parameters`)}
///     \cgalParamType{`unsigned int`}
///     \cgalParamDefault{`0`}
///   \cgalParamNEnd
///   \cgalParamNBegin{callback}
///     \cgalParamDescription{called after every iteration with an estimate of the progress
///       in [0, 1]; returning `false` stops early (`CGAL::parameters`)}
///     \cgalParamType{`std::function<bool(double)>`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `Point_3`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a vertex index in [0, `num_vertices(g)`), which fixes the first
///       vertex of each face so that every `FaceGraph` model rounds alike (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `std::size_t`}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{a face index in [0, `num_faces(g)`) (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from faces to `std::size_t`}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \pre the normals of `normals` are unit vectors (or null, for a face without one)
/// \returns the number of charts: `number_of_charts`, unless the mesh has fewer faces or more
///          components, no face is left to seed, or charts too small to be a face of a
///          noisy part were merged away (`Chart_growing::remove_noise_charts()`; counted in
///          the statistics' `removed_noise_charts`)
/// \throws std::invalid_argument if `g` is not a non-empty triangle mesh, `number_of_charts`
///         is 0, a normal is not finite, `chart_distance_epsilon` is not positive, or in any
///         case where `estimate_number_of_charts()` throws it (when automatic)
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class FaceGraph,
          class FaceNormalMap, class FaceChartMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
std::size_t grow_charts(const FaceGraph &g, FaceNormalMap normals, std::size_t number_of_charts,
                        FaceChartMap charts,
                        const NamedParameters &np = CGAL::parameters::default_values()) {
  if (number_of_charts == 0)
    throw std::invalid_argument("the number of charts must be at least 1");
  CGAL::Real_timer timer;
  timer.start();
  return internal::grow_charts<ConcurrencyTag>(g, internal::collect_faces_and_dual_graph(g, np),
                                               normals, number_of_charts, charts, np, timer);
}

} // namespace msseg

#endif
