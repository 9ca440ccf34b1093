// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_CUT_CHARTS_TO_DISKS_H
#define MSSEG_CUT_CHARTS_TO_DISKS_H

#include <msseg/Atlas_statistics.h>
#include <msseg/internal/atlas_cut_to_disk.h>
#include <msseg/internal/atlas_mesh.h>
#include <msseg/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cstddef>
#include <vector>

namespace msseg {
namespace internal {

/// `chart_map`'s labels as charts, each edge-connected and a disk once the seams are cut.
template <class Mesh, class FaceChartMap>
Atlas_charts disk_charts(const Mesh &m, FaceChartMap chart_map, Atlas_seams &seams,
                         Atlas_statistics &stats, std::vector<std::size_t> &pending) {
  using Label = typename boost::property_traits<FaceChartMap>::value_type;
  std::vector<Label> labels(m.number_of_faces());
  for (std::size_t f = 0; f < labels.size(); ++f)
    labels[f] = get(chart_map, m.face_handles[f]);
  std::vector<Label> distinct = labels;
  std::sort(distinct.begin(), distinct.end());
  stats.input_charts =
      std::size_t(std::unique(distinct.begin(), distinct.end()) - distinct.begin());
  Atlas_charts charts = connected_charts(m, labels, seams, stats.disconnected_charts_split);
  Disk_cut_counts counts;
  for (std::size_t c = 0; c < charts.size(); ++c) // the charts split off are appended
    cut_chart_to_disk(m, seams, charts, c, counts,
                      [&](std::size_t added) { pending.push_back(added); });
  stats.charts_cut += counts.charts_cut;
  stats.cut_edges += counts.cut_edges;
  stats.cut_length += counts.cut_length;
  stats.closed_charts_split += counts.closed_charts_split;
  stats.disk_rule_splits += counts.charts_split;
  return charts;
}

/// writes each face's chart of `charts` to `chart_map`, and the seams to the named parameter
/// `seam_edge_map` of `np` where it is given.
template <class Mesh, class FaceChartMap, class NamedParameters>
void write_charts_and_seams(const Mesh &m, const Atlas_charts &charts, const Atlas_seams &seams,
                            FaceChartMap chart_map, const NamedParameters &np) {
  for (std::size_t f = 0; f < m.number_of_faces(); ++f)
    put(chart_map, m.face_handles[f], charts.chart[f]);
  if constexpr (!CGAL::parameters::is_default_parameter<NamedParameters,
                                                        internal_np::seam_edge_map_t>::value) {
    auto seam_map = CGAL::parameters::get_parameter(np, internal_np::seam_edge_map);
    for (std::size_t e = 0; e < m.number_of_edges(); ++e)
      put(seam_map, m.edge_handles[e], seams.on_edge(e));
  }
}

} // namespace internal

/// \ingroup PkgMSSegAtlas
/// cuts or splits the charts of `chart_map` until each is a topological disk, and returns the
/// number of charts. This is the first step of `parameterize_charts()`:
/// - a chart whose faces are not edge-connected becomes one chart per part;
/// - a closed chart (no boundary) is split in two, along the Voronoi boundary of its two faces
///   farthest apart (through face centroids);
/// - a chart with several boundary loops is cut along shortest edge paths through it, from its
///   first loop to the nearest other loop, until one loop is left;
/// - a chart with handles is cut along a tree-cotree cut graph whose dual tree keeps the longest
///   edges, so that the cut keeps the short ones, its dead ends pruned.
///
/// \tparam FaceGraph a model of `FaceListGraph` (triangles only)
/// \tparam FaceChartMap a model of `ReadWritePropertyMap` from faces to an integer type
/// \param g the mesh
/// \param[in,out] chart_map any chart id per face on input; on output ids in
///        [0, returned value - 1], numbered by lowest face index
/// \param np named parameters among those below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{seam_edge_map}
///     \cgalParamDescription{receives `true` on every edge the atlas cuts (between two charts,
///       or inside a chart), `false` elsewhere (`msseg::parameters`)}
///     \cgalParamType{a model of `WritablePropertyMap` from edges to `bool`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{atlas_statistics}
///     \cgalParamDescription{receives the counts of step 1 (`msseg::parameters`)}
///     \cgalParamType{`msseg::Atlas_statistics*`}
///     \cgalParamDefault{`nullptr`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws std::invalid_argument for a face that is not a triangle
template <class FaceGraph, class FaceChartMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
std::size_t cut_charts_to_disks(const FaceGraph &g, FaceChartMap chart_map,
                                const NamedParameters &np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto vpm = CGAL::get_const_property_map(CGAL::vertex_point, g);
  internal::Atlas_mesh<FaceGraph, decltype(vpm)> m(g, vpm);
  internal::Atlas_seams seams(m);
  Atlas_statistics local;
  Atlas_statistics *stats = choose_parameter(get_parameter(np, internal_np::atlas_statistics),
                                             static_cast<Atlas_statistics *>(nullptr));
  std::vector<std::size_t> pending;
  internal::Atlas_charts charts = internal::disk_charts(m, chart_map, seams, local, pending);
  internal::renumber_by_lowest_face(charts);
  internal::write_charts_and_seams(m, charts, seams, chart_map, np);
  local.charts = charts.size();
  if (stats)
    *stats = local;
  return charts.size();
}

} // namespace msseg

#endif
