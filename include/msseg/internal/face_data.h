// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_FACE_DATA_H
#define MSSEG_INTERNAL_FACE_DATA_H

#include <msseg/internal/check_triangle_mesh.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace msseg {
namespace internal {

using Vector3 = Eigen::Vector3d;

/// Per-face geometry in double precision, indexed by the face index map.
struct Face_data {
  std::vector<Vector3> centroid;
  std::vector<Vector3> normal; // unit; zero for degenerate faces
  std::vector<double> area;
  std::vector<bool> degenerate;
  double longest_bbox_edge = 0;
  double mean_edge_length = 0;
  std::size_t size() const { return centroid.size(); }
};

/// gathers centroids, unit normals and areas; throws on non-finite coordinates.
/// When `np` holds a `face_normal_map`, its normals are used (normalised) instead.
template <class FaceGraph, class NamedParameters>
Face_data collect_face_data(const FaceGraph &g, const NamedParameters &np) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;

  check_triangle_mesh(g);
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              CGAL::get_const_property_map(CGAL::vertex_point, g));
  auto fim = CGAL::get_initialized_face_index_map(g, np);
  auto vim = CGAL::get_initialized_vertex_index_map(g, np);

  const std::size_t n = num_faces(g);
  Face_data data;
  data.centroid.resize(n);
  data.normal.resize(n);
  data.area.resize(n);
  data.degenerate.resize(n);

  Vector3 lo = Vector3::Constant(HUGE_VAL), hi = Vector3::Constant(-HUGE_VAL);
  double edge_sum = 0;
  std::size_t edge_count = 0;
  for (auto f : faces(g)) {
    const std::size_t i = get(fim, f);
    // Start at the lowest vertex index, so that every FaceGraph model rounds alike.
    auto start = halfedge(f, g);
    for (auto h : CGAL::halfedges_around_face(halfedge(f, g), g))
      if (get(vim, target(h, g)) < get(vim, target(start, g)))
        start = h;
    Vector3 p[3];
    int k = 0;
    for (auto v : CGAL::vertices_around_face(start, g)) {
      const auto &q = get(vpm, v);
      p[k] = Vector3(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
      if (!p[k].allFinite())
        throw std::invalid_argument("the mesh has a vertex with a non-finite coordinate");
      lo = lo.cwiseMin(p[k]);
      hi = hi.cwiseMax(p[k]);
      ++k;
    }
    for (int e = 0; e < 3; ++e)
      edge_sum += (p[e] - p[(e + 1) % 3]).norm();
    edge_count += 3;
    // The edges scaled by a power of two to at most 1, exactly: squares of tiny edges would
    // underflow (a mesh scaled by 1e-80 had 384 "degenerate" faces), and the normal, the area
    // and the test below are the same, bit for bit, as unscaled wherever nothing underflows.
    Vector3 u = p[1] - p[0], v = p[2] - p[0];
    int exponent = 0;
    std::frexp(std::max(u.cwiseAbs().maxCoeff(), v.cwiseAbs().maxCoeff()), &exponent);
    u *= std::ldexp(1.0, -exponent);
    v *= std::ldexp(1.0, -exponent);
    const Vector3 cross = u.cross(v);
    const double twice_area = cross.norm();
    data.centroid[i] = (p[0] + p[1] + p[2]) / 3.0;
    data.area[i] = std::ldexp(0.5 * twice_area, 2 * exponent);
    // Relative test: a sliver whose cross product is lost in rounding has no usable normal.
    const double scale = u.squaredNorm() + v.squaredNorm();
    data.degenerate[i] = !(twice_area > 1e-14 * scale) || !std::isfinite(data.area[i]);
    data.normal[i] = data.degenerate[i] ? Vector3::Zero() : Vector3(cross / twice_area);
  }
  if (std::find(data.degenerate.begin(), data.degenerate.end(), false) == data.degenerate.end())
    throw std::invalid_argument("every face of the mesh is degenerate (zero area)");
  if (!(hi - lo).allFinite())
    throw std::invalid_argument("the mesh's bounding box is not finite (coordinates too large)");
  data.longest_bbox_edge = (hi - lo).maxCoeff();
  data.mean_edge_length = edge_sum / double(edge_count);
  if (!(data.longest_bbox_edge > 0) || !std::isfinite(data.mean_edge_length))
    throw std::invalid_argument("the mesh is degenerate: its bounding box has no extent");

  if constexpr (!is_default_parameter<NamedParameters, CGAL::internal_np::face_normal_t>::value) {
    auto fnm = get_parameter(np, CGAL::internal_np::face_normal);
    for (auto f : faces(g)) {
      const std::size_t i = get(fim, f);
      const auto nv = get(fnm, f);
      Vector3 m(CGAL::to_double(nv.x()), CGAL::to_double(nv.y()), CGAL::to_double(nv.z()));
      const double len = m.norm();
      if (!(len > 0) || !std::isfinite(len)) {
        data.degenerate[i] = true;
        data.normal[i] = Vector3::Zero();
      } else {
        data.normal[i] = m / len;
      }
    }
  }
  return data;
}

/// the vectors of the face map `normals` (any kernel's `Vector_3`) by face index.
template <class FaceGraph, class FaceNormalMap, class NamedParameters>
std::vector<Vector3> face_normal_vectors(const FaceGraph &g, const FaceNormalMap &normals,
                                         const NamedParameters &np) {
  auto fim = CGAL::get_initialized_face_index_map(g, np);
  std::vector<Vector3> normal(num_faces(g), Vector3::Zero());
  for (auto f : faces(g)) {
    const auto n = get(normals, f);
    normal[get(fim, f)] =
        Vector3(CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z()));
  }
  return normal;
}

} // namespace internal
} // namespace msseg

#endif
