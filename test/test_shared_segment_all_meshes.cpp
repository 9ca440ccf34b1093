// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Issue 6, "done when": every mesh of ../shared/data/meshes and every PSB mesh of
// ../shared/data/psb/off loads through msseg::io::read_triangle_mesh_with_repair and segments with
// N_c = 20 without error. Each result keeps the invariants of test_segment_properties: every
// face labelled, ids contiguous, charts edge-connected, a stop reason within the iteration
// limit, one label per face of the file. Determinism (a second run) and Surface_mesh versus
// Polyhedron_3 are checked on the meshes of at most `cross_check_faces` faces, to keep the
// module fast. The repair report of each file that needed one is printed (--log_level=message).
// Under AddressSanitizer every file is still loaded and checked, but only meshes of at most
// 15,000 faces are segmented (see max_faces).
#define BOOST_TEST_MODULE shared_segment_all_meshes
#include "shared_data_main.h"

#include "segmentation_checks.h"
#include "shapes.h"

#include <msseg/io/read_triangle_mesh_with_repair.h>
#include <msseg/segment_mesh.h>
#include <msseg/segmentation_statistics.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Real_timer.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace mp = msseg::parameters;
using shapes::Polyhedron;
using shapes::Surface_mesh;

constexpr std::size_t charts_wanted = 20;
#if defined(__SANITIZE_ADDRESS__)
// Under AddressSanitizer (scripts/ci_hardening.sh, -O1) the whole set would run for most of
// an hour: segment the meshes of at most 15,000 faces, cross-check the smallest.
constexpr std::size_t max_faces = 15000;
constexpr std::size_t cross_check_faces = 3000;
#else
constexpr std::size_t max_faces = std::size_t(-1);
constexpr std::size_t cross_check_faces = 12000;
#endif

std::vector<std::string> files_in(const std::string &folder, bool off_only) {
  std::vector<std::string> files;
  for (const auto &entry : fs::directory_iterator(folder))
    if (entry.is_regular_file() && (!off_only || entry.path().extension() == ".off"))
      files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

struct Summary {
  std::size_t meshes = 0, faces = 0, skipped = 0;
  double seconds = 0;
  std::map<std::string, std::size_t> stops;
  std::vector<std::string> repairs;
};

std::vector<std::size_t> run(const Surface_mesh &mesh, msseg::Segmentation_statistics &stats,
                             std::size_t &count) {
  std::vector<std::size_t> chart(num_faces(mesh), std::size_t(-1));
  auto map = boost::make_iterator_property_map(chart.begin(), get(CGAL::face_index, mesh));
  count = msseg::segment_mesh(mesh, charts_wanted, map, mp::statistics(&stats));
  return chart;
}

void segment_file(const std::string &path, Summary &summary) {
  const std::string name = fs::path(path).filename().string();
  CGAL::Real_timer timer;
  timer.start();
  Surface_mesh mesh;
  msseg::io::Mesh_repair_report report;
  BOOST_REQUIRE_NO_THROW(report = msseg::io::read_triangle_mesh_with_repair(path, mesh));
  const std::vector<std::size_t> &input_face_to_face = report.input_face_to_face;
  BOOST_TEST(input_face_to_face.size() == report.input_faces, name);
  BOOST_TEST(CGAL::is_valid_polygon_mesh(mesh), name);
  BOOST_TEST(CGAL::is_triangle_mesh(mesh), name);
  if (!report.empty())
    summary.repairs.push_back(name + ": " + report.summary());
  if (num_faces(mesh) > max_faces) {
    BOOST_TEST_MESSAGE(name << ": " << num_faces(mesh) << " faces, not segmented in this build");
    ++summary.skipped;
    return;
  }

  std::vector<std::size_t> component(num_faces(mesh));
  const std::size_t components = CGAL::Polygon_mesh_processing::connected_components(
      mesh, boost::make_iterator_property_map(component.begin(), get(CGAL::face_index, mesh)));
  const std::size_t target =
      std::min<std::size_t>(std::max(charts_wanted, components), num_faces(mesh));

  msseg::Segmentation_statistics stats;
  std::size_t count = 0;
  std::vector<std::size_t> chart;
  BOOST_REQUIRE_NO_THROW(chart = run(mesh, stats, count));
  BOOST_TEST(count <= target, name << ": " << count << " charts, expected " << target);
  // Seeds removed near the iteration limit are replaced when the iterations stop; only the
  // charts merged away as noise are missing.
  BOOST_TEST(count + stats.removed_noise_charts == target,
             name << ": " << count << " charts and " << stats.removed_noise_charts
                  << " merged as noise, expected " << target);
  BOOST_TEST(std::all_of(chart.begin(), chart.end(), [&](std::size_t l) { return l < count; }),
             name);
  BOOST_TEST(checks::charts_are_contiguous_and_connected(mesh, chart, count), name);
  BOOST_TEST((stats.stop_reason != msseg::Stop_reason::not_run), name);
  BOOST_TEST(stats.iterations <=
                 target - 1 + msseg::Chart_growing_defaults::maximum_growth_iterations,
             name);
  // one label per face of the file
  for (std::size_t f : input_face_to_face)
    BOOST_TEST_REQUIRE(f < chart.size(), name);

  if (num_faces(mesh) <= cross_check_faces) {
    msseg::Segmentation_statistics again_stats;
    std::size_t again_count = 0;
    BOOST_TEST(run(mesh, again_stats, again_count) == chart, name << ": second run differs");
    BOOST_TEST(again_count == count, name);
    Polyhedron poly;
    const msseg::io::Mesh_repair_report poly_report =
        msseg::io::read_triangle_mesh_with_repair(path, poly);
    BOOST_TEST(poly_report.input_face_to_face == input_face_to_face, name);
    std::map<Polyhedron::Facet_const_handle, std::size_t> store;
    BOOST_TEST(msseg::segment_mesh(poly, charts_wanted, boost::make_assoc_property_map(store)) ==
                   count,
               name);
    std::vector<std::size_t> poly_chart;
    for (auto f : faces(poly))
      poly_chart.push_back(store[f]);
    BOOST_TEST(poly_chart == chart, name << ": Polyhedron_3 differs from Surface_mesh");
  }
  const double seconds = timer.time();
  summary.meshes += 1;
  summary.faces += num_faces(mesh);
  summary.seconds += seconds;
  ++summary.stops[msseg::to_string(stats.stop_reason)];
  std::ostringstream line;
  line << std::fixed << std::setprecision(2) << name << ": " << num_faces(mesh) << " faces, "
       << stats.modes << " modes, " << count << " charts, " << stats.iterations << " iterations ("
       << msseg::to_string(stats.stop_reason) << "), " << seconds << " s";
  BOOST_TEST_MESSAGE(line.str());
}

void report(const std::string &what, const Summary &s) {
  std::ostringstream line;
  line << std::fixed << std::setprecision(1) << what << ": " << s.meshes << " meshes segmented ("
       << s.skipped << " skipped), " << s.faces << " faces, " << s.seconds << " s; stop reasons:";
  for (const auto &st : s.stops)
    line << " " << st.first << " " << st.second;
  BOOST_TEST_MESSAGE(line.str());
  for (const std::string &r : s.repairs)
    BOOST_TEST_MESSAGE("repaired " << r);
}

} // namespace

BOOST_AUTO_TEST_CASE(shared_segment_every_mesh_with_20_charts) {
  Summary summary;
  const std::vector<std::string> files = files_in(msseg_test::shared_data_dir() + "meshes", false);
  BOOST_TEST(files.size() >= 15u);
  for (const std::string &path : files) {
    segment_file(path, summary);
  }
  report("meshes/", summary);
  BOOST_TEST(summary.meshes + summary.skipped == files.size());
}

BOOST_AUTO_TEST_CASE(shared_segment_every_psb_mesh_with_20_charts) {
  Summary summary;
  const std::vector<std::string> files = files_in(msseg_test::shared_data_dir() + "psb/off", true);
  BOOST_TEST(files.size() == 76u);
  for (const std::string &path : files) {
    segment_file(path, summary);
  }
  report("psb/off/", summary);
  BOOST_TEST(summary.meshes + summary.skipped == files.size());
}
