// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_ATLAS_METRICS_H
#define MSSEG_ATLAS_METRICS_H

#include <msseg/internal/atlas_mesh.h>
#include <msseg/internal/atlas_triangle_distortion.h>
#include <msseg/internal/atlas_uv_overlaps.h>
#include <msseg/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cmath>
#include <cstddef>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace msseg {

/// \ingroup PkgMSSegAtlas
/// The quality of a texture atlas, as `compute_atlas_metrics()` measures it.
struct Atlas_metrics {
  std::size_t faces = 0;  ///< faces measured
  std::size_t charts = 0; ///< distinct chart ids
  /// Sander et al.'s L2 stretch, sqrt(sum_T A_T (Gamma_T^2 + gamma_T^2) / 2 / sum_T A_T) over
  /// the triangles T of positive area A_T, the UVs scaled so that their total area is the
  /// surface's: 1 for an isometry, above 1 otherwise
  double l2_stretch = 0;
  double linf_stretch = 0; ///< the largest Gamma_T, on the same scale
  /// the mean change of the corner angles, in degrees, weighted by the triangles' areas
  double angle_distortion = 0;
  double packing_efficiency = 0; ///< the UV area over the unit square's
  /// the length of the seams (interior edges whose two faces do not share the UVs of both its
  /// ends) over the length of all edges
  double seam_length_ratio = 0;
  /// of the seam length, the share on edges whose dihedral angle is above `crease_angle`
  double seam_share_on_creases = 0;
  /// triangles of positive area whose UV orientation is not their chart's (or of zero UV area)
  std::size_t flipped_triangles = 0;
  std::size_t overlapping_triangle_pairs = 0; ///< pairs whose UV interiors meet
  std::size_t overlapping_charts = 0;         ///< charts with a triangle in such a pair
};

/// \ingroup PkgMSSegAtlas
/// measures the atlas given by `uv_map` (per corner) and `chart_map` on `g`.
///
/// \tparam FaceGraph a model of `FaceListGraph` (triangles only)
/// \tparam FaceChartMap a model of `ReadablePropertyMap` from faces to an integer type
/// \tparam HalfedgeUVMap a model of `ReadablePropertyMap` from halfedges to `Point_2`: the
///         halfedge `h` with a face holds the UV of `target(h)` in `face(h)`, in the unit square
/// \param g the mesh
/// \param chart_map the chart of each face, as `parameterize_charts()` leaves it
/// \param uv_map the UV of each corner, as `parameterize_charts()` leaves it
/// \param np named parameters among those below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{crease_angle}
///     \cgalParamDescription{the dihedral angle in degrees (between the two face normals)
///       above which an edge is a crease, for `seam_share_on_creases` (`msseg::parameters`)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{`30`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `Point_3`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class FaceGraph, class FaceChartMap, class HalfedgeUVMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Atlas_metrics
compute_atlas_metrics(const FaceGraph &g, FaceChartMap chart_map, HalfedgeUVMap uv_map,
                      const NamedParameters &np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const double crease_degrees =
      choose_parameter(get_parameter(np, internal_np::crease_angle), 30.0);
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    CGAL::get_const_property_map(CGAL::vertex_point, g));
  using Mesh = internal::Atlas_mesh<FaceGraph, decltype(vpm)>;
  const Mesh m(g, vpm);
  using internal::Point2;
  using internal::Point3;
  Atlas_metrics r;
  r.faces = m.number_of_faces();
  std::vector<Point2> uv(m.number_of_halfedges());
  for (std::size_t h = 0; h < m.number_of_halfedges(); ++h)
    if (m.face[h] != Mesh::none) {
      const auto &p = get(uv_map, m.halfedge_handles[h]);
      uv[h] = {{CGAL::to_double(p.x()), CGAL::to_double(p.y())}};
    }
  using Label = typename boost::property_traits<FaceChartMap>::value_type;
  std::map<Label, std::size_t> chart_number;
  std::vector<std::size_t> chart(r.faces);
  for (std::size_t f = 0; f < r.faces; ++f)
    chart[f] =
        chart_number.emplace(get(chart_map, m.face_handles[f]), chart_number.size()).first->second;
  r.charts = chart_number.size();

  auto corners = [&](std::size_t f) {
    const std::size_t h = m.face_halfedge[f];
    return std::array<std::size_t, 3>{{h, m.next[h], m.prev(h)}};
  };
  // Each chart's orientation is the sign of its UV area.
  std::vector<double> chart_signed_area(r.charts, 0);
  std::vector<double> area3(r.faces), area2(r.faces);
  double total3 = 0, total2 = 0;
  for (std::size_t f = 0; f < r.faces; ++f) {
    const auto k = corners(f);
    area3[f] = m.area(f);
    area2[f] = internal::twice_signed_uv_area(uv[k[0]], uv[k[1]], uv[k[2]]) / 2;
    chart_signed_area[chart[f]] += area2[f];
    total3 += area3[f];
    total2 += std::abs(area2[f]);
  }
  r.packing_efficiency = total2;
  const double k = total2 > 0 && total3 > 0 ? std::sqrt(total2 / total3) : 0;
  double l2_sum = 0, angle_sum = 0, weight = 0;
  std::vector<internal::Uv_triangle> triangles(r.faces);
  for (std::size_t f = 0; f < r.faces; ++f) {
    const auto c = corners(f);
    const std::array<Point3, 3> q{
        {m.point[m.target[c[0]]], m.point[m.target[c[1]]], m.point[m.target[c[2]]]}};
    const std::array<Point2, 3> t{{uv[c[0]], uv[c[1]], uv[c[2]]}};
    triangles[f] = {t, chart[f]};
    if (!(area3[f] > 0))
      continue;
    const bool chart_positive = chart_signed_area[chart[f]] >= 0;
    if (area2[f] == 0 || (area2[f] > 0) != chart_positive)
      ++r.flipped_triangles;
    const internal::Triangle_stretch s = internal::triangle_stretch(q, t);
    l2_sum += area3[f] * (s.l2 * k) * (s.l2 * k);
    r.linf_stretch = std::max(r.linf_stretch, s.largest * k);
    angle_sum += area3[f] * internal::mean_angle_change(q, t);
    weight += area3[f];
  }
  r.l2_stretch = weight > 0 ? std::sqrt(l2_sum / weight) : 0;
  r.angle_distortion = weight > 0 ? angle_sum / weight * 180 / CGAL_PI : 0;

  std::set<std::size_t> overlapping;
  internal::for_each_uv_overlap(triangles, [&](std::size_t i, std::size_t j) {
    ++r.overlapping_triangle_pairs;
    overlapping.insert(chart[i]);
    overlapping.insert(chart[j]);
  });
  r.overlapping_charts = overlapping.size();

  // Seams: interior edges across which a corner's UV changes.
  const double cos_crease = std::cos(crease_degrees * CGAL_PI / 180);
  double all_length = 0, seam_length = 0, crease_seam_length = 0;
  auto normal = [&](std::size_t f) {
    const auto c = corners(f);
    const Point3 &a = m.point[m.target[c[0]]], &b = m.point[m.target[c[1]]],
                 &d = m.point[m.target[c[2]]];
    const Point3 u{{b[0] - a[0], b[1] - a[1], b[2] - a[2]}},
        v{{d[0] - a[0], d[1] - a[1], d[2] - a[2]}};
    Point3 n{{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]}};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 0)
      for (double &x : n)
        x /= len;
    return n;
  };
  for (std::size_t e = 0; e < m.number_of_edges(); ++e) {
    const double length = m.edge_length(e);
    all_length += length;
    const std::size_t h = m.edge_halfedge[e], o = m.opposite[h];
    if (m.face[h] == Mesh::none || m.face[o] == Mesh::none)
      continue;
    // In face(h) the corners of target(h) and source(h) are h and prev(h); in face(o) they
    // are prev(o) and o.
    const bool seam = uv[h] != uv[m.prev(o)] || uv[o] != uv[m.prev(h)];
    if (!seam)
      continue;
    seam_length += length;
    const Point3 a = normal(m.face[h]), b = normal(m.face[o]);
    if (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] < cos_crease)
      crease_seam_length += length;
  }
  r.seam_length_ratio = all_length > 0 ? seam_length / all_length : 0;
  r.seam_share_on_creases = seam_length > 0 ? crease_seam_length / seam_length : 0;
  return r;
}

} // namespace msseg

#endif
