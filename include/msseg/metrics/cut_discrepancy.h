// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_METRICS_CUT_DISCREPANCY_H
#define MSSEG_METRICS_CUT_DISCREPANCY_H

#include <msseg/metrics/mean_radius.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/function_property_map.hpp>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace msseg {
namespace internal {

/// marks the endpoints of the edges between two faces of different labels; returns how many.
template <class FaceGraph, class LabelMap, class VertexIndexMap>
std::size_t mark_cut_vertices(const FaceGraph &g, LabelMap labels, VertexIndexMap vim,
                              std::vector<char> &on_cut) {
  on_cut.assign(num_vertices(g), 0);
  std::size_t count = 0;
  for (auto e : edges(g)) {
    if (CGAL::is_border(e, g))
      continue;
    const auto h = halfedge(e, g);
    if (get(labels, face(h, g)) == get(labels, face(opposite(h, g), g)))
      continue;
    for (auto v : {source(h, g), target(h, g)}) {
      char &mark = on_cut[get(vim, v)];
      count += mark == 0;
      mark = 1;
    }
  }
  return count;
}

/// the edge-path distance of each vertex to the nearest marked one (infinity where none is
/// reachable): Boost's Dijkstra over the edge graph, from every marked vertex at once.
template <class FaceGraph, class VertexPointMap, class VertexIndexMap, class GeomTraits>
std::vector<double> distances_to_marked(const FaceGraph &g, VertexPointMap vpm, VertexIndexMap vim,
                                        const GeomTraits &gt, const std::vector<char> &marked) {
  using vertex_descriptor = typename boost::graph_traits<FaceGraph>::vertex_descriptor;
  using edge_descriptor = typename boost::graph_traits<FaceGraph>::edge_descriptor;
  std::vector<vertex_descriptor> sources;
  for (auto v : vertices(g))
    if (marked[get(vim, v)])
      sources.push_back(v);
  auto squared_distance = gt.compute_squared_distance_3_object();
  const auto length =
      boost::make_function_property_map<edge_descriptor, double>([&](const edge_descriptor &e) {
        return std::sqrt(
            CGAL::to_double(squared_distance(get(vpm, source(e, g)), get(vpm, target(e, g)))));
      });
  std::vector<double> distance(num_vertices(g));
  boost::dijkstra_shortest_paths(g, sources.begin(), sources.end(), boost::dummy_property_map(),
                                 boost::make_iterator_property_map(distance.begin(), vim), length,
                                 vim, std::less<double>(), std::plus<double>(),
                                 std::numeric_limits<double>::infinity(), 0.,
                                 boost::default_dijkstra_visitor());
  return distance;
}

} // namespace internal

/// \ingroup PkgMSSegMetrics
/// computes the Cut Discrepancy between the segmentation `segmentation` and the reference
/// `reference` as the Princeton Segmentation Benchmark's code does (Chen et al. 2009).
///
/// A cut is the set of edges between two faces of different labels, C1 and C2 the vertices of
/// the two cuts. Every vertex of C1 takes its distance to C2 along the mesh edges, and every
/// vertex of C2 its distance to C1. The result is the mean of these |C1| + |C2| distances over
/// the mean radius of the surface (`msseg::mean_radius()`). Edge-path distances and the pooled
/// mean follow the benchmark's code: `doc/metrics.md`, "Cut Discrepancy (CD)". The value is
/// symmetric, 0 when the cuts coincide, and takes O(V log V) time.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph`, triangles only
/// \tparam SegmentationMap, ReferenceMap models of `ReadablePropertyMap` from faces to a label
///         type with `==`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param g the mesh
/// \param segmentation the segmentation to score (S1)
/// \param reference the ground truth (S2)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `Point_3`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a vertex index in [0, `num_vertices(g)`) (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `std::size_t`}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel for face areas and edge lengths (`CGAL::parameters`)}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the point type}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the Cut Discrepancy, or nothing when either labelling has no cut (the benchmark
///          leaves the value undefined then). Cut vertices that cannot reach the other cut (in
///          a mesh component without it) are left out of the mean.
template <class TriangleMesh, class SegmentationMap, class ReferenceMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
std::optional<double>
cut_discrepancy(const TriangleMesh &g, SegmentationMap segmentation, ReferenceMap reference,
                const NamedParameters &np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using Geom_traits = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  const Geom_traits gt =
      choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    CGAL::get_const_property_map(CGAL::vertex_point, g));
  const auto vim = CGAL::get_initialized_vertex_index_map(g, np);

  std::vector<char> on_cut1, on_cut2;
  if (internal::mark_cut_vertices(g, segmentation, vim, on_cut1) == 0 ||
      internal::mark_cut_vertices(g, reference, vim, on_cut2) == 0)
    return std::nullopt;
  const std::vector<double> to_cut1 = internal::distances_to_marked(g, vpm, vim, gt, on_cut1);
  const std::vector<double> to_cut2 = internal::distances_to_marked(g, vpm, vim, gt, on_cut2);
  double sum = 0;
  std::size_t count = 0;
  auto add = [&](double d) {
    if (std::isfinite(d)) {
      sum += d;
      ++count;
    }
  };
  for (std::size_t i = 0; i < on_cut1.size(); ++i) {
    if (on_cut1[i])
      add(to_cut2[i]);
    if (on_cut2[i])
      add(to_cut1[i]);
  }
  const double radius = mean_radius(g, np);
  if (count == 0 || !(radius > 0))
    return std::nullopt;
  return sum / double(count) / radius;
}

} // namespace msseg

#endif // MSSEG_METRICS_CUT_DISCREPANCY_H
