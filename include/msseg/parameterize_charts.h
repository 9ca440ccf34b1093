// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_PARAMETERIZE_CHARTS_H
#define MSSEG_PARAMETERIZE_CHARTS_H

#include <msseg/Atlas_statistics.h>
#include <msseg/Parameterization.h>
#include <msseg/cut_charts_to_disks.h>
#include <msseg/internal/atlas_flatten_chart.h>
#include <msseg/internal/atlas_pack.h>
#include <msseg/internal/concurrency.h>
#include <msseg/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Real_timer.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace msseg {

/// \ingroup PkgMSSegAtlas
/// The defaults of `parameterize_charts()`.
struct Atlas_defaults {
  /// the L-infinity stretch (Sander et al. 2001, each chart scaled to its surface area) above
  /// which a chart is split; measured in doc/manual.md, section "Atlas"
  static constexpr double maximum_stretch = 4.0;
  static constexpr int resolution = 1024; ///< texels along each side of the atlas
  static constexpr int gutter = 2;        ///< texels between charts and along the sides
};

/// \ingroup PkgMSSegAtlas
/// builds a texture atlas from the charts of `chart_map`: UVs per face corner in the unit
/// square, and returns the number of charts of the atlas. Four steps:
/// 1. *Disks*: `cut_charts_to_disks()` cuts or splits each chart until it is a topological disk.
/// 2. *Flattening*: each chart is parameterized with CGAL's `Surface_mesh_parameterization`
///    through a `CGAL::Seam_mesh` whose seams are the chart boundaries and the cuts: LSCM with
///    a free boundary by default, ARAP as an option (`parameterization`).
/// 3. *Checks*: a chart with a flipped triangle, an overlap with itself, a failed solve, or an
///    L-infinity stretch above `maximum_stretch` is split in two (its two faces farthest apart
///    grow the halves) and each half goes back to step 1.
/// 4. *Packing*: `pack_charts()` at `atlas_resolution` texels with `atlas_gutter` texels
///    between charts.
/// The charts are flattened in rounds, in parallel under `CGAL::Parallel_tag`, and split
/// between rounds in a fixed order, so the result does not depend on the tag or the thread
/// count.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` (needs TBB) or
///         `CGAL::Parallel_if_available_tag`, the default; the atlas is the same with each
/// \tparam FaceGraph a model of `FaceListGraph` (triangles only); its internal vertex points
///         are read, as CGAL's parameterizers read them
/// \tparam FaceChartMap a model of `ReadWritePropertyMap` from faces to an integer type
/// \tparam HalfedgeUVMap a model of `WritablePropertyMap` from halfedges to the kernel's
///         `Point_2`
/// \param g the mesh
/// \param[in,out] chart_map any chart id per face on input (e.g. from `segment_mesh()`); on
///        output the atlas's charts, in [0, returned value - 1], numbered by lowest face index
/// \param[out] uv_map for each halfedge `h` with a face, the UV of `target(h)` in `face(h)`, in
///        [0, 1]^2; corners that no seam separates get equal UVs, bit for bit
/// \param np named parameters among those below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{parameterization}
///     \cgalParamDescription{how charts are flattened (`msseg::parameters`)}
///     \cgalParamType{`msseg::Parameterization`}
///     \cgalParamDefault{`msseg::Parameterization::lscm`}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_stretch}
///     \cgalParamDescription{charts with a larger L-infinity stretch are split
///       (`msseg::parameters`); infinity keeps every chart that has no flip and no overlap}
///     \cgalParamType{`double`, at least 1}
///     \cgalParamDefault{`Atlas_defaults::maximum_stretch`}
///   \cgalParamNEnd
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
///   \cgalParamNBegin{seam_edge_map}
///     \cgalParamDescription{receives `true` on every edge cut in the atlas (between charts or
///       inside one), `false` elsewhere (`msseg::parameters`)}
///     \cgalParamType{a model of `WritablePropertyMap` from edges to `bool`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{atlas_statistics}
///     \cgalParamDescription{receives what each step did (`msseg::parameters`)}
///     \cgalParamType{`msseg::Atlas_statistics*`}
///     \cgalParamDefault{`nullptr`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws std::invalid_argument for an empty mesh, a face that is not a triangle, a bad
///         resolution, gutter or stretch bound, or charts that do not fit the atlas
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class FaceGraph,
          class FaceChartMap, class HalfedgeUVMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
std::size_t parameterize_charts(const FaceGraph &g, FaceChartMap chart_map, HalfedgeUVMap uv_map,
                                const NamedParameters &np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const Parameterization method =
      choose_parameter(get_parameter(np, internal_np::parameterization), Parameterization::lscm);
  const double maximum_stretch = choose_parameter(get_parameter(np, internal_np::maximum_stretch),
                                                  Atlas_defaults::maximum_stretch);
  const int resolution = choose_parameter(get_parameter(np, internal_np::atlas_resolution),
                                          Atlas_defaults::resolution);
  const int gutter =
      choose_parameter(get_parameter(np, internal_np::atlas_gutter), Atlas_defaults::gutter);
  Atlas_statistics *stats = choose_parameter(get_parameter(np, internal_np::atlas_statistics),
                                             static_cast<Atlas_statistics *>(nullptr));
  if (!(maximum_stretch >= 1))
    throw std::invalid_argument("the stretch bound must be at least 1");
  if (resolution <= 2 * gutter || gutter < 0)
    throw std::invalid_argument("the atlas resolution must be above twice the gutter");
  if (faces(g).empty())
    throw std::invalid_argument("the mesh has no faces");

  const auto vpm = CGAL::get_const_property_map(CGAL::vertex_point, g);
  using Mesh = internal::Atlas_mesh<FaceGraph, decltype(vpm)>;
  Mesh m(g, vpm);
  internal::Atlas_seams seams(m);
  Atlas_statistics s;
  s.maximum_stretch = maximum_stretch;
  CGAL::Real_timer timer;
  timer.start();
  std::vector<std::size_t> pending;
  internal::Atlas_charts charts = internal::disk_charts(m, chart_map, seams, s, pending);
  s.cut_seconds = timer.time();

  // Steps 2 and 3 in rounds: flatten every pending chart (in parallel under Parallel_tag), then
  // split the charts that fail, in chart order, and make the halves disks for the next round.
  timer.reset();
  internal::Chart_flattener<Mesh> flattener(m, seams);
  std::vector<internal::Point2> corner_uv(m.number_of_halfedges());
  pending.clear();
  for (std::size_t c = 0; c < charts.size(); ++c)
    pending.push_back(c);
  internal::Disk_cut_counts counts;
  while (!pending.empty()) {
    std::vector<internal::Chart_check> checks(pending.size());
    internal::for_each_index<ConcurrencyTag>(pending.size(), [&](std::size_t i) {
      checks[i] = flattener.flatten(charts, pending[i], method, corner_uv);
    });
    s.parameterizations += pending.size();
    std::vector<std::size_t> next;
    for (std::size_t i = 0; i < pending.size(); ++i) {
      const internal::Chart_check &check = checks[i];
      const std::size_t c = pending[i];
      std::size_t *reason = nullptr;
      if (!check.solved)
        reason = &s.splits_for_failures;
      else if (check.flipped > 0)
        reason = &s.splits_for_flips;
      else if (check.overlaps_itself)
        reason = &s.splits_for_overlaps;
      else if (check.largest_stretch > maximum_stretch)
        reason = &s.splits_for_stretch;
      if (!reason)
        continue;
      if (charts.faces[c].size() < 2) {
        ++s.unresolved_charts;
        continue;
      }
      ++*reason;
      const std::size_t added = internal::split_chart_in_two(m, seams, charts, c);
      for (std::size_t half : {c, added}) {
        next.push_back(half);
        internal::cut_chart_to_disk(m, seams, charts, half, counts,
                                    [&](std::size_t more) { next.push_back(more); });
      }
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    pending = std::move(next);
  }
  s.charts_cut += counts.charts_cut;
  s.cut_edges += counts.cut_edges;
  s.cut_length += counts.cut_length;
  s.closed_charts_split += counts.closed_charts_split;
  s.disk_rule_splits += counts.charts_split;
  s.parameterization_seconds = timer.time();

  timer.reset();
  internal::renumber_by_lowest_face(charts);
  const internal::Packing_result packed =
      internal::pack_atlas(m, charts, corner_uv, resolution, gutter);
  s.packing_seconds = timer.time();
  s.charts = charts.size();
  s.texels_per_unit = packed.texels_per_unit;
  s.packing_efficiency = packed.efficiency;

  using Point_2 = typename boost::property_traits<HalfedgeUVMap>::value_type;
  for (std::size_t h = 0; h < m.number_of_halfedges(); ++h)
    if (m.face[h] != Mesh::none)
      put(uv_map, m.halfedge_handles[h], Point_2(corner_uv[h][0], corner_uv[h][1]));
  internal::write_charts_and_seams(m, charts, seams, chart_map, np);
  if (stats)
    *stats = s;
  return charts.size();
}

} // namespace msseg

#endif
