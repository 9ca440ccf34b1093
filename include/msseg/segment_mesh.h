// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_SEGMENT_MESH_H
#define MSSEG_SEGMENT_MESH_H

#include <msseg/grow_charts.h>
#include <msseg/internal/faces_and_dual_graph.h>
#include <msseg/mean_shift_face_normals.h>

#include <CGAL/Real_timer.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/property_map/property_map.hpp>

#include <utility>
#include <vector>

namespace msseg {

/// \ingroup PkgMSSegSegmentation
/// segments `g` into charts with the whole method of Yamauchi et al. 2005: mean-shift
/// filtering of the face normals (`mean_shift_face_normals()`), then iterated region growing
/// on the filtered normals (`grow_charts()`), and returns the number of charts.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` (needs TBB) or
///         `CGAL::Parallel_if_available_tag`, the default: both stages run on TBB's threads
///         where it is linked; the charts are the same with each
/// \tparam FaceGraph a model of `FaceListGraph`, triangles only
/// \tparam FaceChartMap a model of `WritablePropertyMap` from faces to an integer type
/// \tparam NamedParameters a sequence of named parameters
///
/// \param g the mesh
/// \param number_of_charts N_c, at least 1, or its upper bound under
///        `automatic_number_of_charts`; adjusted as in `grow_charts()`
/// \param[out] charts receives chart ids in [0, returned value - 1]
/// \param np an optional sequence of named parameters among the ones listed below; each one is
///        passed to the stage that reads it, and is described in full there
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{use_mean_shift}
///     \cgalParamDescription{`false` skips stage 1 and grows charts on the raw face normals,
///       the paper's ablation (`msseg::parameters`)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geometric_bandwidth}
///     \cgalParamDescription{stage 1's h_g, relative to the longest edge of the bounding box
///       (`msseg::parameters`)}
///     \cgalParamType{`double`, positive and finite}
///     \cgalParamDefault{3 times the mean edge length}
///   \cgalParamNEnd
///   \cgalParamNBegin{normal_bandwidth}
///     \cgalParamDescription{stage 1's h_n, on unit normals (`msseg::parameters`)}
///     \cgalParamType{`double`, positive and finite}
///     \cgalParamDefault{adaptive, from `0.3` to `0.8` (see `mean_shift_face_normals()`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{stage 1's iteration cap per face (`CGAL::parameters`)}
///     \cgalParamType{`unsigned int`}
///     \cgalParamDefault{`50`}
///   \cgalParamNEnd
///   \cgalParamNBegin{convergence_tolerance}
///     \cgalParamDescription{stage 1's stopping step, a fraction of both bandwidths
///       (`msseg::parameters`)}
///     \cgalParamType{`double`, non-negative}
///     \cgalParamDefault{`1e-3`}
///   \cgalParamNEnd
///   \cgalParamNBegin{mode_merge_tolerance}
///     \cgalParamDescription{stage 1's chaining distance between modes, a fraction of both
///       bandwidths (`msseg::parameters`)}
///     \cgalParamType{`double`, non-negative}
///     \cgalParamDefault{`0.5`}
///   \cgalParamNEnd
///   \cgalParamNBegin{minimum_region_area}
///     \cgalParamDescription{read by both stages (model units): smaller regions of one mode
///       are pruned, and smaller charts lose their seed (`msseg::parameters`)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{stage 1: the area of a disc of radius h_g / 3; stage 2: a tenth of
///       the mean chart area}
///   \cgalParamNEnd
///   \cgalParamNBegin{literal}
///     \cgalParamDescription{the paper to the letter in both stages (`msseg::parameters`)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{automatic_number_of_charts}
///     \cgalParamDescription{`true` grows as many charts as `estimate_number_of_charts()`
///       finds in the filtered normals, at most `number_of_charts` (`msseg::parameters`)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{minimum_patch_share}
///     \cgalParamDescription{with `automatic_number_of_charts`: the smallest patch that counts
///       as a chart, a share of the mean chart area of `number_of_charts` charts; smaller
///       gives more, finer charts (`msseg::parameters`)}
///     \cgalParamType{`double`, in (0, 1]}
///     \cgalParamDefault{`0.1`}
///   \cgalParamNEnd
///   \cgalParamNBegin{chart_cost}
///     \cgalParamDescription{stage 2's Phase 1 edge cost (`msseg::parameters`)}
///     \cgalParamType{a model of `ChartCost` (`msseg/chart_cost.h`)}
///     \cgalParamDefault{`msseg::Crease_and_concavity_chart_cost()`; under `literal`,
///       `msseg::Feature_sensitive_chart_cost()`, the paper's eq. 3}
///   \cgalParamNEnd
///   \cgalParamNBegin{chart_distance_epsilon}
///     \cgalParamDescription{added to every edge cost of stage 2 (`msseg::parameters`)}
///     \cgalParamType{`double`, positive}
///     \cgalParamDefault{`1e-5`, the paper's value}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_growth_iterations}
///     \cgalParamDescription{stage 2's limit on the iterations once all seeds are placed
///       (`msseg::parameters`)}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{`100`}
///   \cgalParamNEnd
///   \cgalParamNBegin{settled_area_share}
///     \cgalParamDescription{stage 2's iterations stop (settled) once all seeds are placed and one
///       iteration's Phase 1 moved less than this share of the area to another chart than the
///       iteration before; `0` iterates until the seeds stop moving or repeat
///       (`msseg::parameters`)}
///     \cgalParamType{`double` in [0, 1]}
///     \cgalParamDefault{`0.01`; `0` under `literal`}
///   \cgalParamNEnd
///   \cgalParamNBegin{statistics}
///     \cgalParamDescription{filled with what both stages did; the stage 1 part is zero
///       without mean shift (`msseg::parameters`)}
///     \cgalParamType{`msseg::Segmentation_statistics*`}
///     \cgalParamDefault{`nullptr`}
///   \cgalParamNEnd
///   \cgalParamNBegin{random_seed}
///     \cgalParamDescription{picks stage 2's first seed (`CGAL::parameters`)}
///     \cgalParamType{`unsigned int`}
///     \cgalParamDefault{`0`}
///   \cgalParamNEnd
///   \cgalParamNBegin{callback}
///     \cgalParamDescription{stage 2's progress in [0, 1]; returning `false` stops early
///       (`CGAL::parameters`)}
///     \cgalParamType{`std::function<bool(double)>`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_normal_map}
///     \cgalParamDescription{input normals, when the caller has them (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from faces to `Vector_3`}
///     \cgalParamDefault{computed from the vertex positions}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `Point_3`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the traits whose `Vector_3` holds the filtered normals
///       (`CGAL::parameters`)}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the point type}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{a face index in [0, `num_faces(g)`) (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from faces to `std::size_t`}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a vertex index in [0, `num_vertices(g)`) (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `std::size_t`}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the number of charts: `number_of_charts`, unless the mesh has fewer faces or more
///          components, no face is left to seed, or charts too small to be a face of a
///          noisy part were merged away (`Chart_growing::remove_noise_charts()`; counted in
///          the statistics' `removed_noise_charts`)
/// \throws std::invalid_argument if `number_of_charts` is 0, or in any case where
///         `mean_shift_face_normals()` (when `use_mean_shift`) or `grow_charts()` throws it
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class FaceGraph,
          class FaceChartMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::size_t segment_mesh(const FaceGraph &g, std::size_t number_of_charts, FaceChartMap charts,
                         const NamedParameters &np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using Geom_traits = typename CGAL::GetGeomTraits<FaceGraph, NamedParameters>::type;
  using Vector_3 = typename Geom_traits::Vector_3;
  if (number_of_charts == 0)
    throw std::invalid_argument("the number of charts must be at least 1");

  auto fim = CGAL::get_initialized_face_index_map(g, np);
  // Null vectors from the start: a boost::vector_property_map would fill with Vector_3(),
  // whose coordinates are uninitialized (GCC 12 warns).
  std::vector<Vector_3> normal_of(num_faces(g), Vector_3(CGAL::NULL_VECTOR));
  const auto normals = boost::make_iterator_property_map(normal_of.begin(), fim);
  const bool use_mean_shift =
      choose_parameter(get_parameter(np, internal_np::use_mean_shift), true);
  Segmentation_statistics *stats = choose_parameter(
      get_parameter(np, internal_np::statistics), static_cast<Segmentation_statistics *>(nullptr));

  // The faces and the dual graph, built once for both stages (stage 1's time includes them).
  CGAL::Real_timer timer;
  timer.start();
  internal::Faces_and_dual_graph prepared = internal::collect_faces_and_dual_graph(g, np);
  if (use_mean_shift) {
    internal::mean_shift_face_normals<ConcurrencyTag>(g, prepared, normals, np, timer);
  } else {
    for (auto f : faces(g)) {
      const internal::Vector3 &n = prepared.data.normal[get(fim, f)];
      normals[f] = Vector_3(n.x(), n.y(), n.z());
    }
    if (stats)
      *stats = Segmentation_statistics();
  }
  timer.reset();
  return internal::grow_charts<ConcurrencyTag>(g, std::move(prepared), normals, number_of_charts,
                                               charts, np, timer);
}

} // namespace msseg

#endif
