// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The vertex-update half of normal-filtering mesh smoothing: move the vertices so that the
// faces take prescribed (filtered) normals. See doc/smoothing.md.
#ifndef MSSEG_FIT_VERTICES_TO_FACE_NORMALS_H
#define MSSEG_FIT_VERTICES_TO_FACE_NORMALS_H

#include <msseg/internal/check_triangle_mesh.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace msseg {
namespace internal {

template <class Vector_3> bool is_finite_vector(const Vector_3 &v) {
  return std::isfinite(CGAL::to_double(v.x())) && std::isfinite(CGAL::to_double(v.y())) &&
         std::isfinite(CGAL::to_double(v.z()));
}

} // namespace internal

/// \ingroup PkgMSSegSmoothing
/// moves the vertices of `g` so that its faces fit the normals in `target_normals`, with the
/// iterative vertex update of Ohtake, Belyaev and co-authors' normal-filtering smoothing (the
/// second stage of Yamauchi et al. 2005, Figure 3). Each iteration updates all vertices at once
/// (Jacobi style, so the result does not depend on the vertex order):
///
/// \f[ x_i \leftarrow x_i + \frac{1}{\sum_{T \in F(i)} A_T}
///       \sum_{T \in F(i)} A_T \, n_T \left( n_T \cdot (c_T - x_i) \right) \f]
///
/// with \f$F(i)\f$ the faces incident to vertex \f$i\f$, and \f$A_T\f$, \f$c_T\f$ the current
/// area and centroid of face \f$T\f$ and \f$n_T\f$ its target normal (normalised here). A vertex
/// only moves along target normals, and degenerate input never produces NaN. Where the formula
/// comes from, why area weights, borders and degenerate faces: `doc/smoothing.md`, "The vertex
/// update".
///
/// \tparam FaceGraph a model of `MutableFaceGraph` (e.g. `CGAL::Surface_mesh`,
///         `CGAL::Polyhedron_3`)
/// \tparam FaceNormalMap a model of `ReadablePropertyMap` with
///         `boost::graph_traits<FaceGraph>::%face_descriptor` as key type and
///         `GeomTraits::Vector_3` as value type
/// \tparam NamedParameters a sequence of named parameters
///
/// \param g the triangle mesh whose vertices are moved
/// \param target_normals the normal each face should take (need not be unit length)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{the number of vertex updates. Each one removes part of the
///       deviation from the target normals; high-frequency noise goes in a few iterations,
///       while low-frequency bumps need more (`CGAL::parameters`)}
///     \cgalParamType{`unsigned int`}
///     \cgalParamDefault{`20`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_is_constrained_map}
///     \cgalParamDescription{a property map telling which vertices must not move
///       (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` with
///       `boost::graph_traits<FaceGraph>::%vertex_descriptor` as key type and `bool` as value}
///     \cgalParamDefault{no vertex is constrained}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `g`
///       (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadWritePropertyMap` with
///       `boost::graph_traits<FaceGraph>::%vertex_descriptor` as key type and
///       `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class (`CGAL::parameters`)}
///     \cgalParamType{a class model of `Kernel`}
///     \cgalParamDefault{a \cgal kernel deduced from the point type, using `CGAL::Kernel_traits`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws std::invalid_argument if `g` is not a non-empty triangle mesh
template <class FaceGraph, class FaceNormalMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
void fit_vertices_to_face_normals(FaceGraph &g, const FaceNormalMap &target_normals,
                                  const NamedParameters &np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;

  typedef boost::graph_traits<FaceGraph> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;

  typedef typename CGAL::GetGeomTraits<FaceGraph, NamedParameters>::type Geom_traits;
  typedef typename CGAL::GetVertexPointMap<FaceGraph, NamedParameters>::type Vertex_point_map;
  typedef typename Geom_traits::FT FT;
  typedef typename Geom_traits::Point_3 Point_3;
  typedef typename Geom_traits::Vector_3 Vector_3;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
      CGAL::internal_np::vertex_is_constrained_t, NamedParameters,
      CGAL::Static_boolean_property_map<vertex_descriptor, false>>::type Vertex_constraint_map;

  internal::check_triangle_mesh(g, "msseg::fit_vertices_to_face_normals");

  const Geom_traits gt =
      choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  Vertex_point_map vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                          CGAL::get_property_map(CGAL::vertex_point, g));
  const Vertex_constraint_map is_constrained = choose_parameter<Vertex_constraint_map>(
      get_parameter(np, CGAL::internal_np::vertex_is_constrained));
  const unsigned int iterations =
      choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 20u);

  auto scalar_product = gt.compute_scalar_product_3_object();
  auto squared_area = gt.compute_squared_area_3_object();
  auto centroid = gt.construct_centroid_3_object();
  auto vector = gt.construct_vector_3_object();
  auto scale = gt.construct_scaled_vector_3_object();
  auto sum = gt.construct_sum_of_vectors_3_object();
  auto translate = gt.construct_translated_point_3_object();

  // Per-vertex accumulators of the update's numerator and denominator; dynamic maps so that
  // the caller allocates nothing and any FaceGraph works.
  auto displacement = get(CGAL::dynamic_vertex_property_t<Vector_3>(), g);
  auto weight = get(CGAL::dynamic_vertex_property_t<FT>(), g);

  const Vector_3 null_vector = CGAL::NULL_VECTOR;
  for (unsigned int iteration = 0; iteration < iterations; ++iteration) {
    for (vertex_descriptor v : vertices(g)) {
      put(displacement, v, null_vector);
      put(weight, v, FT(0));
    }
    // All terms are read from the positions of the previous iteration (Jacobi update).
    for (face_descriptor f : faces(g)) {
      const halfedge_descriptor h = halfedge(f, g);
      const vertex_descriptor corners[3] = {target(h, g), target(next(h, g), g), source(h, g)};
      const Point_3 p0 = get(vpm, corners[0]), p1 = get(vpm, corners[1]), p2 = get(vpm, corners[2]);
      const double area = std::sqrt(CGAL::to_double(squared_area(p0, p1, p2)));
      Vector_3 n = get(target_normals, f);
      const double length = std::sqrt(CGAL::to_double(scalar_product(n, n)));
      // A sliver or a missing target normal carries no weight (and never a NaN).
      if (!(area > 0) || !std::isfinite(area) || !(length > 0) || !std::isfinite(length))
        continue;
      n = scale(n, FT(1) / FT(length));
      const Point_3 c = centroid(p0, p1, p2);
      const FT a(area);
      for (vertex_descriptor v : corners) {
        const FT height = scalar_product(n, vector(get(vpm, v), c)); // n_T . (c_T - x_i)
        put(displacement, v, sum(get(displacement, v), scale(n, a * height)));
        put(weight, v, get(weight, v) + a);
      }
    }
    for (vertex_descriptor v : vertices(g)) {
      if (get(is_constrained, v) || !(CGAL::to_double(get(weight, v)) > 0))
        continue;
      const Vector_3 step = scale(get(displacement, v), FT(1) / get(weight, v));
      if (internal::is_finite_vector(step))
        put(vpm, v, translate(get(vpm, v), step));
    }
  }
}

} // namespace msseg

#endif // MSSEG_FIT_VERTICES_TO_FACE_NORMALS_H
