// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// atlas and atlas_metrics over NumPy arrays: the texture atlas of `msseg atlas`, and the metrics
// of its --stats for any per-corner UVs (xatlas's, for the benchmark).
#include "bindings.h"
#include "mesh_from_arrays.h"
#include "thread_limit.h"

#include <pybind11/stl.h> // std::optional arguments

#include <msseg/atlas_metrics.h>
#include <msseg/internal/atlas_uv_vertices.h>
#include <msseg/parameterize_charts.h>
#include <msseg/segment_mesh.h>

#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace msseg_python {

namespace {

namespace mp = msseg::parameters;
using namespace pybind11::literals;
using Corner_uv = std::array<std::array<double, 2>, 3>;

/// for row `k` of the soup (input face k), the corner of its mesh face at each of the row's
/// vertices (matched by position, as the repair may reorder or flip a face), in row order.
std::array<Mesh::Halfedge_index, 3> row_corners(const Loaded_mesh &loaded, const Soup &soup,
                                                std::size_t k) {
  const Mesh &mesh = loaded.mesh;
  const Mesh::Face_index f(std::uint32_t(loaded.report.input_face_to_face[k]));
  std::array<Mesh::Halfedge_index, 3> face_corners;
  int i = 0;
  for (auto h : halfedges_around_face(halfedge(f, mesh), mesh))
    face_corners[i++ % 3] = h;
  std::array<Mesh::Halfedge_index, 3> result = face_corners;
  for (int j = 0; j < 3 && j < int(soup.polygons[k].size()); ++j)
    for (auto h : face_corners)
      if (mesh.point(target(h, mesh)) == soup.points[soup.polygons[k][j]])
        result[j] = h;
  return result;
}

py::tuple atlas(const py::object &V, const py::object &F, long long charts, bool automatic,
                const std::string &method, std::optional<double> maximum_stretch,
                long long resolution, long long gutter, long long random_seed, long long threads,
                const std::optional<py::dict> &statistics) {
  checked_integer(charts, 1, 1LL << 40, "charts");
  checked_integer(resolution, 1, 65536, "resolution");
  checked_integer(gutter, 0, 32768, "gutter");
  checked_integer(random_seed, 0, 4294967295LL, "random_seed");
  checked_integer(threads, 0, 4096, "threads");
  if (method != "lscm" && method != "arap")
    throw py::value_error("method must be 'lscm' or 'arap', not '" + method + "'");
  const double stretch = maximum_stretch.value_or(msseg::Atlas_defaults::maximum_stretch);
  Soup soup = soup_from_arrays(V, F);
  const Soup rows = soup;
  Loaded_mesh loaded;
  std::vector<std::size_t> chart;
  msseg::Atlas_statistics stats;
  msseg::Atlas_metrics metrics;
  std::size_t segments = 0;
  {
    py::gil_scoped_release release;
    Thread_limit limit;
    limit_threads(limit, std::size_t(threads));
    loaded = mesh_from_soup(std::move(soup));
    chart.assign(num_faces(loaded.mesh), 0);
    auto chart_map =
        boost::make_iterator_property_map(chart.begin(), get(CGAL::face_index, loaded.mesh));
    segments =
        msseg::segment_mesh(loaded.mesh, std::size_t(charts), chart_map,
                            mp::automatic_number_of_charts(
                                automatic, CGAL::parameters::random_seed(unsigned(random_seed))));
    auto uv = loaded.mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
    msseg::parameterize_charts(
        loaded.mesh, chart_map, uv,
        mp::parameterization(
            method == "arap" ? msseg::Parameterization::arap : msseg::Parameterization::lscm,
            mp::maximum_stretch(stretch,
                                mp::atlas_resolution(
                                    int(resolution),
                                    mp::atlas_gutter(int(gutter), mp::atlas_statistics(&stats))))));
    metrics = msseg::compute_atlas_metrics(loaded.mesh, chart_map, uv);
  }
  const Mesh &mesh = loaded.mesh;
  const auto uv = mesh.property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  const std::size_t m = rows.polygons.size();
  std::vector<std::array<std::size_t, 3>> face_vertices(m);
  std::vector<Corner_uv> corner_uv(m);
  for (std::size_t k = 0; k < m; ++k) {
    const auto corners = row_corners(loaded, rows, k);
    for (int j = 0; j < 3; ++j) {
      corner_uv[k][j] = {{uv[corners[j]].x(), uv[corners[j]].y()}};
      face_vertices[k][j] = std::size_t(target(corners[j], mesh));
    }
  }
  const msseg::internal::Uv_vertices numbered =
      msseg::internal::number_uv_vertices(face_vertices, corner_uv, mesh.num_vertices());
  py::array_t<double> uv_array({py::ssize_t(3 * m), py::ssize_t(2)});
  py::array_t<long long> index_array({py::ssize_t(m), py::ssize_t(3)});
  double *u = uv_array.mutable_data();
  long long *idx = index_array.mutable_data();
  for (std::size_t k = 0; k < m; ++k)
    for (int j = 0; j < 3; ++j) {
      u[2 * (3 * k + j)] = corner_uv[k][j][0];
      u[2 * (3 * k + j) + 1] = corner_uv[k][j][1];
      idx[3 * k + j] = (long long)numbered.corner[k][j];
    }
  py::array_t<std::int32_t> chart_array =
      vector_to_array<std::int32_t>(values_of_input_rows(loaded, chart));
  if (statistics)
    fill_statistics(statistics,
                    py::dict("faces"_a = num_faces(mesh), "segmentation_charts"_a = segments,
                             "charts"_a = stats.charts, "l2_stretch"_a = metrics.l2_stretch,
                             "linf_stretch"_a = metrics.linf_stretch,
                             "angle_distortion_degrees"_a = metrics.angle_distortion,
                             "packing_efficiency"_a = metrics.packing_efficiency,
                             "seam_length_ratio"_a = metrics.seam_length_ratio,
                             "seam_share_on_creases"_a = metrics.seam_share_on_creases,
                             "flipped_triangles"_a = metrics.flipped_triangles,
                             "overlapping_charts"_a = metrics.overlapping_charts,
                             "charts_cut"_a = stats.charts_cut,
                             "splits_for_flips"_a = stats.splits_for_flips,
                             "splits_for_stretch"_a = stats.splits_for_stretch,
                             "splits_for_overlaps"_a = stats.splits_for_overlaps,
                             "repairs"_a = loaded.report.actions));
  return py::make_tuple(uv_array, index_array, chart_array);
}

py::dict metrics_dict(const msseg::Atlas_metrics &r) {
  return py::dict(
      "faces"_a = r.faces, "charts"_a = r.charts, "l2_stretch"_a = r.l2_stretch,
      "linf_stretch"_a = r.linf_stretch, "angle_distortion_degrees"_a = r.angle_distortion,
      "packing_efficiency"_a = r.packing_efficiency, "seam_length_ratio"_a = r.seam_length_ratio,
      "seam_share_on_creases"_a = r.seam_share_on_creases,
      "flipped_triangles"_a = r.flipped_triangles,
      "overlapping_triangle_pairs"_a = r.overlapping_triangle_pairs,
      "overlapping_charts"_a = r.overlapping_charts);
}

py::dict atlas_metrics(const py::object &V, const py::object &F, const py::object &uv,
                       const py::object &charts, double crease_angle) {
  Soup soup = soup_from_arrays(V, F);
  const Soup rows = soup;
  const std::size_t m = rows.polygons.size();
  const std::vector<std::size_t> labels = labels_from_array(charts, m, "charts");
  const py::array_t<double, py::array::c_style | py::array::forcecast> corner_uv(uv);
  if (corner_uv.ndim() != 2 || corner_uv.shape(0) != py::ssize_t(3 * m) || corner_uv.shape(1) != 2)
    throw py::value_error("uv must have shape (3 * faces, 2), got another shape");
  const double *u = corner_uv.data();
  msseg::Atlas_metrics result;
  {
    py::gil_scoped_release release;
    Loaded_mesh loaded = mesh_from_soup(std::move(soup));
    Mesh &mesh = loaded.mesh;
    auto uv_map = mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
    std::vector<std::size_t> chart(num_faces(mesh), 0);
    for (std::size_t k = 0; k < m; ++k) {
      const auto corners = row_corners(loaded, rows, k);
      for (int j = 0; j < 3; ++j)
        uv_map[corners[j]] = {u[2 * (3 * k + j)], u[2 * (3 * k + j) + 1]};
      chart[loaded.report.input_face_to_face[k]] = labels[k];
    }
    result = msseg::compute_atlas_metrics(
        mesh, boost::make_iterator_property_map(chart.begin(), get(CGAL::face_index, mesh)), uv_map,
        mp::crease_angle(crease_angle));
  }
  return metrics_dict(result);
}

} // namespace

void bind_atlas(py::module_ &m) {
  m.def("atlas", &atlas, "V"_a, "F"_a, "charts"_a = 20, py::kw_only(),
        "automatic_number_of_charts"_a = false, "method"_a = "lscm",
        "maximum_stretch"_a = py::none(), "resolution"_a = msseg::Atlas_defaults::resolution,
        "gutter"_a = msseg::Atlas_defaults::gutter, "random_seed"_a = 0, "threads"_a = 0,
        "statistics"_a = py::none(),
        "segments the mesh (as segment_mesh) and builds a texture atlas from the charts (as "
        "msseg atlas): returns (uv, uv_index, charts): uv is (3 m) x 2, the UV of corner j of row "
        "k of F in row 3 k + j; uv_index is m x 3, the OBJ vt number of each corner; charts the "
        "atlas chart of each row of F. A dict given as `statistics` is filled with the metrics "
        "and the counts of each step");
  m.def("atlas_metrics", &atlas_metrics, "V"_a, "F"_a, "uv"_a, "charts"_a, py::kw_only(),
        "crease_angle"_a = 30.0,
        "the metrics of msseg atlas --stats for any atlas: uv as atlas() returns it, charts one "
        "id per row of F");
}

} // namespace msseg_python
