// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Issue 30, "done when": every mesh of ../shared/data/meshes and every PSB mesh of
// ../shared/data/psb/off, segmented into 20 charts, becomes an atlas with no flipped triangle
// and no overlapping chart (compute_atlas_metrics decides overlaps with exact orientation
// tests, so a single pair of triangles whose UV interiors meet fails the mesh). The atlas's
// charts must be its charts: ids in [0, n), and every UV in the unit square. On the meshes of
// at most 3,000 faces a second run under CGAL::Sequential_tag must give the same UVs, bit for
// bit.
// igea (268,686 faces) is in since the atlas got faster: about 11 s of CPU on its own
// (doc/benchmarks.md); it was left out at 103 s.
#define BOOST_TEST_MODULE shared_parameterize_all_meshes
#include "shared_data_main.h"

#include "shapes.h"

#include <msseg/atlas_metrics.h>
#include <msseg/io/read_triangle_mesh_with_repair.h>
#include <msseg/parameterize_charts.h>
#include <msseg/segment_mesh.h>

#include <CGAL/Real_timer.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using shapes::Kernel;
using shapes::Surface_mesh;

std::vector<std::string> files_in(const std::string &folder, bool off_only) {
  std::vector<std::string> files;
  for (const auto &entry : fs::directory_iterator(folder))
    if (entry.is_regular_file() && (!off_only || entry.path().extension() == ".off"))
      files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

using Uv_map = Surface_mesh::Property_map<Surface_mesh::Halfedge_index, Kernel::Point_2>;

template <class ConcurrencyTag = CGAL::Parallel_if_available_tag>
std::size_t build_atlas(const Surface_mesh &mesh, const std::vector<std::size_t> &segments,
                        std::vector<std::size_t> &chart, Uv_map uv) {
  chart = segments;
  auto map = boost::make_iterator_property_map(chart.begin(), get(CGAL::face_index, mesh));
  return msseg::parameterize_charts<ConcurrencyTag>(mesh, map, uv);
}

void check_file(const std::string &path, double &seconds) {
  const std::string name = fs::path(path).filename().string();
  CGAL::Real_timer timer;
  timer.start();
  Surface_mesh mesh;
  BOOST_REQUIRE_NO_THROW(msseg::io::read_triangle_mesh_with_repair(path, mesh));
  std::vector<std::size_t> segments(num_faces(mesh));
  msseg::segment_mesh(
      mesh, 20, boost::make_iterator_property_map(segments.begin(), get(CGAL::face_index, mesh)));
  Uv_map uv = mesh.add_property_map<Surface_mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  std::vector<std::size_t> chart;
  std::size_t n = 0;
  BOOST_REQUIRE_NO_THROW(n = build_atlas(mesh, segments, chart, uv));
  BOOST_TEST(n >= 1u, name);
  BOOST_TEST(std::all_of(chart.begin(), chart.end(), [&](std::size_t c) { return c < n; }), name);
  bool in_square = true;
  for (auto h : halfedges(mesh))
    if (!is_border(h, mesh))
      in_square = in_square && uv[h].x() >= 0 && uv[h].x() <= 1 && uv[h].y() >= 0 && uv[h].y() <= 1;
  BOOST_TEST(in_square, name);
  const msseg::Atlas_metrics metrics = msseg::compute_atlas_metrics(
      mesh, boost::make_iterator_property_map(chart.begin(), get(CGAL::face_index, mesh)), uv);
  BOOST_TEST(metrics.flipped_triangles == 0u, name);
  BOOST_TEST(metrics.overlapping_triangle_pairs == 0u, name);
  BOOST_TEST(metrics.overlapping_charts == 0u, name);
  BOOST_TEST(metrics.charts == n, name);
  if (num_faces(mesh) <= 3000) {
    Uv_map again =
        mesh.add_property_map<Surface_mesh::Halfedge_index, Kernel::Point_2>("h:again").first;
    std::vector<std::size_t> chart_again;
    build_atlas<CGAL::Sequential_tag>(mesh, segments, chart_again, again);
    BOOST_TEST((chart_again == chart), name << ": Sequential_tag gives other charts");
    bool same = true;
    for (auto h : halfedges(mesh))
      if (!is_border(h, mesh))
        same = same && again[h] == uv[h];
    BOOST_TEST(same, name << ": Sequential_tag gives other UVs");
  }
  seconds += timer.time();
  BOOST_TEST_MESSAGE(name << ": " << num_faces(mesh) << " faces, " << n << " charts, L2 "
                          << metrics.l2_stretch << ", packing " << metrics.packing_efficiency
                          << ", " << timer.time() << " s");
}

} // namespace

// One case per folder, so that CTest runs them side by side (test/CMakeLists.txt): this is the
// suite's longest test.
void check_folder(const std::string &folder, bool off_only, std::size_t expected) {
  double seconds = 0;
  std::size_t meshes = 0;
  for (const std::string &path : files_in(folder, off_only)) {
    check_file(path, seconds);
    ++meshes;
  }
  BOOST_TEST(meshes == expected);
  BOOST_TEST_MESSAGE(meshes << " meshes in " << seconds << " s");
}

BOOST_AUTO_TEST_CASE(every_shared_mesh) {
  check_folder(msseg_test::shared_data_dir() + "meshes", false, 15u);
}

BOOST_AUTO_TEST_CASE(every_psb_mesh) {
  check_folder(msseg_test::shared_data_dir() + "psb/off", true, 76u);
}
