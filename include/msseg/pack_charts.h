// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_PACK_CHARTS_H
#define MSSEG_PACK_CHARTS_H

#include <msseg/internal/atlas_charts.h>
#include <msseg/internal/atlas_mesh.h>
#include <msseg/internal/atlas_pack.h>
#include <msseg/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cstddef>
#include <map>
#include <vector>

namespace msseg {

/// \ingroup PkgMSSegAtlas
/// packs flattened charts into the unit square, the last step of `parameterize_charts()`, and
/// returns the packing efficiency: the charts' UV area over the square's. Each chart is scaled
/// to its surface area (one texel density for all) and turned so that its minimum-area
/// enclosing rectangle is axis-aligned with its long side along u. At a texel density, each
/// chart is rasterized (the texels its triangles cover, grown by the gutter), and the charts,
/// largest first, go to the lowest free place, then the leftmost, over four quarter turns, so
/// that a chart may settle into another's hollows; the density is the largest at which all
/// fit (binary search). Every chart ends at least `atlas_gutter` texels away from the others
/// and from the square's sides.
///
/// \tparam FaceGraph a model of `FaceListGraph` (triangles only)
/// \tparam FaceChartMap a model of `ReadablePropertyMap` from faces to an integer type
/// \tparam HalfedgeUVMap a model of `ReadWritePropertyMap` from halfedges to `Point_2`
/// \param g the mesh
/// \param chart_map the chart of each face (any ids; a chart is the faces of one id)
/// \param[in,out] uv_map the UV of each corner: the halfedge `h` with a face holds the UV of
///        `target(h)` in `face(h)`; each chart's UVs must be a map without flips, in any units
/// \param np named parameters among those below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{atlas_resolution}
///     \cgalParamDescription{the side of the atlas in texels (`msseg::parameters`)}
///     \cgalParamType{`int`, above twice the gutter}
///     \cgalParamDefault{`1024`}
///   \cgalParamNEnd
///   \cgalParamNBegin{atlas_gutter}
///     \cgalParamDescription{texels kept free between charts and along the sides
///       (`msseg::parameters`)}
///     \cgalParamType{`int`, non-negative}
///     \cgalParamDefault{`2`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws std::invalid_argument when the charts do not fit (more charts than the atlas has
///         room for at one texel each), or for a bad resolution or gutter
template <class FaceGraph, class FaceChartMap, class HalfedgeUVMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
double pack_charts(const FaceGraph &g, FaceChartMap chart_map, HalfedgeUVMap uv_map,
                   const NamedParameters &np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const int resolution = choose_parameter(get_parameter(np, internal_np::atlas_resolution), 1024);
  const int gutter = choose_parameter(get_parameter(np, internal_np::atlas_gutter), 2);
  const auto vpm = CGAL::get_const_property_map(CGAL::vertex_point, g);
  internal::Atlas_mesh<FaceGraph, decltype(vpm)> m(g, vpm);
  using Label = typename boost::property_traits<FaceChartMap>::value_type;
  std::vector<Label> labels(m.number_of_faces());
  for (std::size_t f = 0; f < labels.size(); ++f)
    labels[f] = get(chart_map, m.face_handles[f]);
  // One chart per label: the parts of a label are packed as one.
  internal::Atlas_charts charts;
  charts.chart.resize(labels.size());
  std::map<Label, std::size_t> number;
  for (std::size_t f = 0; f < labels.size(); ++f) {
    const auto it = number.emplace(labels[f], number.size()).first;
    if (it->second == charts.faces.size())
      charts.faces.emplace_back();
    charts.chart[f] = it->second;
    charts.faces[it->second].push_back(f);
  }
  std::vector<internal::Point2> corner_uv(m.number_of_halfedges());
  for (std::size_t h = 0; h < m.number_of_halfedges(); ++h)
    if (m.face[h] != m.none) {
      const auto &p = get(uv_map, m.halfedge_handles[h]);
      corner_uv[h] = {{CGAL::to_double(p.x()), CGAL::to_double(p.y())}};
    }
  const internal::Packing_result packed =
      internal::pack_atlas(m, charts, corner_uv, resolution, gutter);
  using Point_2 = typename boost::property_traits<HalfedgeUVMap>::value_type;
  for (std::size_t h = 0; h < m.number_of_halfedges(); ++h)
    if (m.face[h] != m.none)
      put(uv_map, m.halfedge_handles[h], Point_2(corner_uv[h][0], corner_uv[h][1]));
  return packed.efficiency;
}

} // namespace msseg

#endif
