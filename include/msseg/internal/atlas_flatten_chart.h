// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Flattening one disk chart with CGAL's Surface_mesh_parameterization, through a
// `CGAL::Seam_mesh` over the whole mesh whose seams are the atlas's seams: each chart is then a
// connected component of the seam mesh with one border, which is what the parameterizers take.
// The UVs land per corner (halfedge index), then each chart is checked: orientation (a chart
// the solver mirrored is mirrored back), flipped triangles, L-infinity stretch once the chart
// has the surface's area, and overlaps of the chart with itself.
#ifndef MSSEG_INTERNAL_ATLAS_FLATTEN_CHART_H
#define MSSEG_INTERNAL_ATLAS_FLATTEN_CHART_H

#include <msseg/Parameterization.h>
#include <msseg/internal/atlas_charts.h>
#include <msseg/internal/atlas_triangle_distortion.h>
#include <msseg/internal/atlas_uv_overlaps.h>

#include <CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/boost/graph/Seam_mesh.h>

#include <boost/property_map/property_map.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace msseg {

namespace internal {

/// What the check of a flattened chart found.
struct Chart_check {
  bool solved = false;          // the solver succeeded with finite UVs
  std::size_t flipped = 0;      // triangles of positive area with UV area <= 0
  double largest_stretch = 0;   // Sander's L-infinity, the chart scaled to its surface area
  bool overlaps_itself = false; // two of its triangles overlap in UV
  double surface_area = 0, uv_area = 0;
};

template <class Mesh> class Chart_flattener {
  using TM = typename std::remove_const<
      typename std::remove_reference<decltype(std::declval<Mesh>().g)>::type>::type;
  using TM_halfedge = typename boost::graph_traits<TM>::halfedge_descriptor;
  using Vertex_index_map = typename CGAL::GetInitializedVertexIndexMap<TM>::const_type;
  using Halfedge_index_map = typename CGAL::GetInitializedHalfedgeIndexMap<TM>::const_type;
  using TM_edge = typename boost::graph_traits<TM>::edge_descriptor;
  /// The seam flag of an edge of the underlying mesh, stored by the atlas's edge index.
  struct Seam_edges {
    using key_type = TM_edge;
    using value_type = char;
    using reference = char &;
    using category = boost::lvalue_property_map_tag;
    char *flags;
    const Mesh *mesh;
    Halfedge_index_map him;
    char &operator[](const key_type &e) const {
      return flags[mesh->edge[get(him, CGAL::halfedge(e, mesh->g))]];
    }
    friend char get(const Seam_edges &m, const key_type &e) { return m[e]; }
    friend void put(const Seam_edges &m, const key_type &e, char v) { m[e] = v; }
  };
  using Seam_vertices = boost::iterator_property_map<char *, Vertex_index_map, char, char &>;
  using Seam_mesh = CGAL::Seam_mesh<TM, Seam_edges, Seam_vertices>;
  using Seam_halfedge = typename boost::graph_traits<Seam_mesh>::halfedge_descriptor;
  using Seam_vertex = typename boost::graph_traits<Seam_mesh>::vertex_descriptor;
  using Point_2 =
      typename CGAL::Kernel_traits<typename boost::property_traits<typename boost::property_map<
          TM, CGAL::vertex_point_t>::const_type>::value_type>::Kernel::Point_2;

  /// The UVs the parameterizers write, per seam-mesh vertex, stored at the index of the
  /// halfedge of the underlying mesh that names the vertex.
  struct Uv_map {
    using key_type = Seam_vertex;
    using value_type = Point_2;
    using reference = Point_2;
    using category = boost::read_write_property_map_tag;
    std::vector<Point_2> *uv;
    Halfedge_index_map him;
    friend Point_2 get(const Uv_map &m, const key_type &v) {
      return (*m.uv)[get(m.him, TM_halfedge(v))];
    }
    friend void put(const Uv_map &m, const key_type &v, const Point_2 &p) {
      (*m.uv)[get(m.him, TM_halfedge(v))] = p;
    }
  };

public:
  Chart_flattener(const Mesh &m, Atlas_seams &seams)
      : m_(m), him_(CGAL::get_initialized_halfedge_index_map(m.g)),
        seam_mesh_(m.g, Seam_edges{seams.edge_data(), &m, him_},
                   Seam_vertices(seams.vertex_data(), CGAL::get_initialized_vertex_index_map(m.g))),
        seams_(seams), solver_uv_(m.number_of_halfedges()) {}

  /// flattens the disk chart `c` into `corner_uv` (per halfedge index) and checks it.
  Chart_check flatten(const Atlas_charts &charts, std::size_t c, Parameterization method,
                      std::vector<Point2> &corner_uv) {
    namespace SMP = CGAL::Surface_mesh_parameterization;
    seam_mesh_.set_seam_edges_number(seams_.number_of_edges());
    Chart_check check;
    // A border halfedge of the seam mesh: across a boundary side of the chart.
    Seam_halfedge border;
    bool found = false;
    for (std::size_t f : charts.faces[c]) {
      const std::size_t h0 = m_.face_halfedge[f];
      for (std::size_t h : {h0, m_.next[h0], m_.prev(h0)})
        if (m_.face_across(h) == Mesh::none || seams_.on_edge(m_.edge[h])) {
          border = opposite(Seam_halfedge(m_.halfedge_handles[h]), seam_mesh_);
          found = true;
          break;
        }
      if (found)
        break;
    }
    if (!found)
      return check;
    const Uv_map uv_map{&solver_uv_, him_};
    SMP::Error_code status = SMP::ERROR_EMPTY_MESH;
    if (method == Parameterization::arap)
      status =
          SMP::parameterize(seam_mesh_, SMP::ARAP_parameterizer_3<Seam_mesh>(), border, uv_map);
    else
      status =
          SMP::parameterize(seam_mesh_, SMP::LSCM_parameterizer_3<Seam_mesh>(), border, uv_map);
    if (status != SMP::OK)
      return check;
    check.solved = true;
    double signed_area = 0;
    for (std::size_t f : charts.faces[c]) {
      const std::size_t h0 = m_.face_halfedge[f];
      std::array<Point2, 3> uv;
      int k = 0;
      for (std::size_t h : {h0, m_.next[h0], m_.prev(h0)}) {
        const Seam_vertex v = target(Seam_halfedge(m_.halfedge_handles[h]), seam_mesh_);
        const Point_2 &p = solver_uv_[get(him_, TM_halfedge(v))];
        corner_uv[h] = {{CGAL::to_double(p.x()), CGAL::to_double(p.y())}};
        if (!std::isfinite(corner_uv[h][0]) || !std::isfinite(corner_uv[h][1]))
          check.solved = false;
        uv[k++] = corner_uv[h];
      }
      signed_area += twice_signed_uv_area(uv[0], uv[1], uv[2]) / 2;
    }
    if (!check.solved)
      return check;
    if (signed_area < 0) // the solver's two pinned vertices can mirror the chart
      for (std::size_t f : charts.faces[c]) {
        const std::size_t h0 = m_.face_halfedge[f];
        for (std::size_t h : {h0, m_.next[h0], m_.prev(h0)})
          corner_uv[h][0] = -corner_uv[h][0];
      }
    measure(charts, c, corner_uv, check);
    return check;
  }

  /// the flips, stretch and self-overlap of chart `c` as `corner_uv` holds it.
  void measure(const Atlas_charts &charts, std::size_t c, const std::vector<Point2> &corner_uv,
               Chart_check &check) const {
    std::vector<Uv_triangle> triangles;
    std::vector<double> largest;
    triangles.reserve(charts.faces[c].size());
    check.surface_area = check.uv_area = 0;
    check.flipped = 0;
    for (std::size_t f : charts.faces[c]) {
      const std::array<Point3, 3> q = corners_3d(f);
      const std::array<Point2, 3> uv = corners_uv(f, corner_uv);
      const double a3 = triangle_area(q), a2 = twice_signed_uv_area(uv[0], uv[1], uv[2]) / 2;
      check.surface_area += a3;
      check.uv_area += a2;
      if (a3 > 0 && !(a2 > 0))
        ++check.flipped;
      triangles.push_back({uv, c});
      largest.push_back(a3 > 0 ? triangle_stretch(q, uv).largest : 0);
    }
    // Scaled to the surface's area, UV shrinks by k and the stretch grows by it.
    const double k = check.uv_area > 0 ? std::sqrt(check.uv_area / check.surface_area) : 0;
    check.largest_stretch = 0;
    for (double s : largest)
      check.largest_stretch = std::max(check.largest_stretch, s * k);
    check.overlaps_itself = false;
    if (check.flipped == 0)
      for_each_uv_overlap(triangles,
                          [&](std::size_t, std::size_t) { check.overlaps_itself = true; });
  }

  std::array<Point3, 3> corners_3d(std::size_t f) const {
    const std::size_t h0 = m_.face_halfedge[f];
    return {{m_.point[m_.target[h0]], m_.point[m_.target[m_.next[h0]]],
             m_.point[m_.target[m_.prev(h0)]]}};
  }
  std::array<Point2, 3> corners_uv(std::size_t f, const std::vector<Point2> &corner_uv) const {
    const std::size_t h0 = m_.face_halfedge[f];
    return {{corner_uv[h0], corner_uv[m_.next[h0]], corner_uv[m_.prev(h0)]}};
  }

private:
  const Mesh &m_;
  Halfedge_index_map him_;
  Seam_mesh seam_mesh_;
  Atlas_seams &seams_;
  std::vector<Point_2> solver_uv_;
};

} // namespace internal
} // namespace msseg

#endif
