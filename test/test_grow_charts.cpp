// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// grow_charts on given normals: what it reports, how the callback sees and stops it, and the
// chart ids it writes.
#define BOOST_TEST_MODULE grow_charts
#include <boost/test/unit_test.hpp>

#include "segmentation_checks.h"
#include "shapes.h"

#include <msseg/grow_charts.h>

#include <functional>
#include <vector>

using namespace shapes;
namespace mp = msseg::parameters;

namespace {

/// the cube of `cube(4)` with each face's exact normal, the side it lies on.
struct Cube_with_normals {
  Soup soup = cube(4);
  Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
  Surface_mesh::Property_map<Surface_mesh::Face_index, Vector> normals =
      mesh.add_property_map<Surface_mesh::Face_index, Vector>("f:n").first;
  Cube_with_normals() {
    for (auto f : faces(mesh)) {
      auto h = halfedge(f, mesh);
      const Vector n = CGAL::cross_product(
          mesh.point(target(h, mesh)) - mesh.point(source(h, mesh)),
          mesh.point(target(next(h, mesh), mesh)) - mesh.point(target(h, mesh)));
      normals[f] = n / std::sqrt(n.squared_length());
    }
  }
};

} // namespace

BOOST_AUTO_TEST_CASE(exact_side_normals_give_the_six_sides) {
  // Crossing a cube edge costs sqrt 2 while a side costs epsilon per step, so each of the six
  // charts is one side. Feature seeding places the six seeds at the sides' deepest faces at
  // once, and the first iteration settles; the paper's seeding adds one seed per iteration.
  for (bool feature_seeding : {true, false}) {
    Cube_with_normals cube;
    std::vector<std::size_t> chart(num_faces(cube.mesh));
    msseg::Segmentation_statistics stats;
    const std::size_t count = msseg::grow_charts(
        cube.mesh, cube.normals, 6,
        boost::make_iterator_property_map(chart.begin(), get(CGAL::face_index, cube.mesh)),
        mp::statistics(&stats, mp::feature_seeding(feature_seeding)));
    BOOST_TEST(count == 6u);
    BOOST_TEST(checks::matched_area(cube.mesh, chart, cube.soup.true_face) > 1. - 1e-12);
    BOOST_TEST(stats.charts == 6u);
    BOOST_TEST((stats.stop_reason == msseg::Stop_reason::converged));
    if (feature_seeding)
      BOOST_TEST(stats.iterations == 1u);
    else
      BOOST_TEST(stats.iterations >= 6u); // five seeding iterations, then one that settles
    BOOST_TEST(chart[0] == 0u);           // ids are numbered by lowest face index
  }
}

BOOST_AUTO_TEST_CASE(the_callback_sees_progress_and_can_stop) {
  Cube_with_normals cube;
  std::vector<std::size_t> chart(num_faces(cube.mesh));
  auto map = boost::make_iterator_property_map(chart.begin(), get(CGAL::face_index, cube.mesh));
  std::vector<double> seen;
  std::function<bool(double)> record = [&](double p) {
    seen.push_back(p);
    return true;
  };
  // The paper's seeding, so that there are several iterations to report (feature seeding
  // settles the cube in one).
  const auto papers_seeding = mp::feature_seeding(false);
  msseg::grow_charts(cube.mesh, cube.normals, 6, map, papers_seeding.callback(record));
  BOOST_TEST(seen.size() >= 2u);
  for (std::size_t k = 1; k < seen.size(); ++k)
    BOOST_TEST(seen[k] >= seen[k - 1]);
  BOOST_TEST(seen.back() == 1.);

  // Stopping after the first iteration leaves the limit as the reason, and every seed placed.
  msseg::Segmentation_statistics stats;
  std::function<bool(double)> stop = [](double) { return false; };
  const std::size_t count = msseg::grow_charts(
      cube.mesh, cube.normals, 6, map, mp::statistics(&stats, papers_seeding.callback(stop)));
  BOOST_TEST((stats.stop_reason == msseg::Stop_reason::iteration_limit));
  BOOST_TEST(stats.iterations == 1u);
  BOOST_TEST(count == 6u);
}

BOOST_AUTO_TEST_CASE(impossible_requests_are_refused) {
  Cube_with_normals cube;
  std::vector<std::size_t> chart(num_faces(cube.mesh));
  auto map = boost::make_iterator_property_map(chart.begin(), get(CGAL::face_index, cube.mesh));
  BOOST_CHECK_THROW(msseg::grow_charts(cube.mesh, cube.normals, 0, map), std::invalid_argument);
  cube.normals[*faces(cube.mesh).begin()] = Vector(std::nan(""), 0, 1);
  BOOST_CHECK_THROW(msseg::grow_charts(cube.mesh, cube.normals, 6, map), std::invalid_argument);
}
