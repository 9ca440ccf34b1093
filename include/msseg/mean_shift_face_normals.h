// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_MEAN_SHIFT_FACE_NORMALS_H
#define MSSEG_MEAN_SHIFT_FACE_NORMALS_H

#include <msseg/internal/bandwidths.h>
#include <msseg/internal/faces_and_dual_graph.h>
#include <msseg/internal/mode_clustering.h>
#include <msseg/internal/shift_faces_to_modes.h>
#include <msseg/parameters.h>
#include <msseg/segmentation_statistics.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Real_timer.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace msseg {

namespace internal {

/// `msseg::mean_shift_face_normals()` on the faces and dual graph of `g` built beforehand;
/// `timer`, started by the caller, gives the statistics' stage 1 time.
template <class ConcurrencyTag, class FaceGraph, class FaceNormalMap, class NamedParameters>
std::size_t mean_shift_face_normals(const FaceGraph &g, const Faces_and_dual_graph &prepared,
                                    FaceNormalMap filtered_normals, const NamedParameters &np,
                                    const CGAL::Real_timer &timer) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using Geom_traits = typename CGAL::GetGeomTraits<FaceGraph, NamedParameters>::type;
  using Vector_3 = typename Geom_traits::Vector_3;

  const Face_data &data = prepared.data;
  const Dual_graph &graph = prepared.graph;
  const double h_g = absolute_geometric_bandwidth(data, np);
  const double h_n = normal_bandwidth(graph, data, np);
  const unsigned int max_iterations =
      choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations),
                       Mean_shift_defaults::number_of_iterations);
  const double tolerance = choose_parameter(get_parameter(np, internal_np::convergence_tolerance),
                                            Mean_shift_defaults::convergence_tolerance);
  const double merge = choose_parameter(get_parameter(np, internal_np::mode_merge_tolerance),
                                        Mean_shift_defaults::mode_merge_tolerance);
  if (!(tolerance >= 0) || !(merge >= 0))
    throw std::invalid_argument("tolerances must be non-negative numbers");
  const bool literal = choose_parameter(get_parameter(np, internal_np::literal), false);
  const double min_area = choose_parameter(
      get_parameter(np, internal_np::minimum_region_area),
      CGAL_PI * std::pow(Mean_shift_defaults::minimum_region_radius_in_windows * h_g, 2));
  Segmentation_statistics *stats = choose_parameter(
      get_parameter(np, internal_np::statistics), static_cast<Segmentation_statistics *>(nullptr));

  const std::size_t n = data.size();
  const Shifted_faces shifted =
      shift_faces_to_modes<ConcurrencyTag>(data, h_g, h_n, literal, max_iterations, tolerance);
  const std::vector<Feature> &modes = shifted.modes;

  std::vector<std::uint32_t> mode_id =
      cluster_modes<ConcurrencyTag>(modes, data.degenerate, h_g, h_n, merge);
  std::vector<Vector3> normal(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double len = modes[i].q.norm();
    normal[i] = len > 0 ? Vector3(modes[i].q / len) : Vector3::Zero();
  }
  const std::size_t pruned =
      prune_small_regions(graph, data, mode_id, normal, literal ? 0. : min_area);
  const std::size_t mode_count = compact_ids(mode_id);

  auto fim = CGAL::get_initialized_face_index_map(g, np);
  for (auto f : faces(g)) {
    const Vector3 &m = normal[get(fim, f)];
    put(filtered_normals, f, Vector_3(m.x(), m.y(), m.z()));
  }
  if constexpr (!CGAL::parameters::is_default_parameter<NamedParameters,
                                                        internal_np::face_mode_map_t>::value) {
    auto mode_map = CGAL::parameters::get_parameter(np, internal_np::face_mode_map);
    using Mode = typename boost::property_traits<decltype(mode_map)>::value_type;
    for (auto f : faces(g))
      if (mode_id[get(fim, f)] != ~std::uint32_t(0))
        put(mode_map, f, Mode(mode_id[get(fim, f)]));
  }

  if (stats) {
    stats->geometric_bandwidth = h_g / data.longest_bbox_edge;
    stats->geometric_bandwidth_absolute = h_g;
    stats->normal_bandwidth = h_n;
    stats->modes = mode_count;
    stats->degenerate_faces = std::count(data.degenerate.begin(), data.degenerate.end(), true);
    stats->pruned_faces = pruned - std::min(pruned, stats->degenerate_faces);
    stats->mean_shift_iterations = shifted.mean_iterations();
    stats->neighbours_per_face = shifted.mean_neighbours();
    stats->mean_shift_seconds = timer.time();
  }
  return mode_count;
}

} // namespace internal

/// \ingroup PkgMSSegSegmentation
/// computes, for each face, the unit normal of its mean-shift mode in the 6-D space of face
/// centroids and face normals (Yamauchi et al. 2005, section 2), and returns the number of
/// distinct modes.
///
/// Each face i is the sample (c_i, n_i); mean shift with Epanechnikov kernels of bandwidths h_g
/// (centroids) and h_n (normals) climbs from it to a mode, whose normal part, normalised, is the
/// face's filtered normal. The step, the pruning of small regions and the handling of degenerate
/// faces are explained in `doc/manual.md`, "The algorithm in a page", stage 1.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` (needs TBB) or
///         `CGAL::Parallel_if_available_tag`, the default; the normals are the same with each
/// \tparam FaceGraph a model of `FaceListGraph`, triangles only
/// \tparam FaceNormalMap a model of `WritablePropertyMap` from faces to the traits' `Vector_3`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param g the mesh
/// \param[out] filtered_normals receives the unit filtered normal of every face
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{geometric_bandwidth}
///     \cgalParamDescription{h_g, relative to the longest edge of the bounding box (the
///       paper's convention) (`msseg::parameters`)}
///     \cgalParamType{`double`, positive and finite}
///     \cgalParamDefault{3 times the mean edge length}
///   \cgalParamNEnd
///   \cgalParamNBegin{normal_bandwidth}
///     \cgalParamDescription{h_n, on unit normals (`msseg::parameters`)}
///     \cgalParamType{`double`, positive and finite}
///     \cgalParamDefault{`0.3`, or 1.5 times the median normal difference across edges where
///       that is larger (noisy meshes), at most `0.8`}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{the iteration cap of each face's climb (`CGAL::parameters`)}
///     \cgalParamType{`unsigned int`}
///     \cgalParamDefault{`50`}
///   \cgalParamNEnd
///   \cgalParamNBegin{convergence_tolerance}
///     \cgalParamDescription{a climb stops when its step is below this fraction of both
///       bandwidths (`msseg::parameters`)}
///     \cgalParamType{`double`, non-negative}
///     \cgalParamDefault{`1e-3`}
///   \cgalParamNEnd
///   \cgalParamNBegin{mode_merge_tolerance}
///     \cgalParamDescription{converged points closer than this fraction of both bandwidths are
///       chained into one mode (`msseg::parameters`)}
///     \cgalParamType{`double`, non-negative}
///     \cgalParamDefault{`0.5`}
///   \cgalParamNEnd
///   \cgalParamNBegin{minimum_region_area}
///     \cgalParamDescription{edge-connected regions of one mode below this area (model units)
///       take the mode of their surroundings; ignored if `literal` (`msseg::parameters`)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{the area of a disc of radius h_g / 3}
///   \cgalParamNEnd
///   \cgalParamNBegin{literal}
///     \cgalParamDescription{the paper to the letter: plain mean in the joint window, no
///       pruning (`msseg::parameters`)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{statistics}
///     \cgalParamDescription{filled with the stage 1 part of what the run did
///       (`msseg::parameters`)}
///     \cgalParamType{`msseg::Segmentation_statistics*`}
///     \cgalParamDefault{`nullptr`}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_mode_map}
///     \cgalParamDescription{receives each face's mode id in [0, returned value - 1], numbered
///       by lowest face index, after pruning; a face left without a mode (in a connected
///       component whose faces are all degenerate) is not written (`msseg::parameters`)}
///     \cgalParamType{a model of `WritablePropertyMap` from faces to an integer type}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_normal_map}
///     \cgalParamDescription{input normals, when the caller has them; a null or non-finite one
///       makes its face degenerate (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from faces to `Vector_3`}
///     \cgalParamDefault{computed from the vertex positions}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `Point_3`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the traits whose `Vector_3` is written to `filtered_normals`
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
/// \returns the number of distinct modes (after pruning, unless `literal`)
/// \throws std::invalid_argument if `g` is not a non-empty triangle mesh, a coordinate or the
///         bounding box is not finite, the bounding box has no extent, every face is
///         degenerate, a bandwidth is not positive and finite, or a tolerance is negative or NaN
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class FaceGraph,
          class FaceNormalMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::size_t
mean_shift_face_normals(const FaceGraph &g, FaceNormalMap filtered_normals,
                        const NamedParameters &np = CGAL::parameters::default_values()) {
  CGAL::Real_timer timer;
  timer.start();
  return internal::mean_shift_face_normals<ConcurrencyTag>(
      g, internal::collect_faces_and_dual_graph(g, np), filtered_normals, np, timer);
}

} // namespace msseg

#endif
