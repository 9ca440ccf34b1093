// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#define BOOST_TEST_MODULE cut_discrepancy
#include <boost/test/unit_test.hpp>

#include "metric_strips.h"

#include <msseg/metrics/cut_discrepancy.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <map>
#include <string>
#include <vector>

using namespace metric_strips;

BOOST_AUTO_TEST_CASE(cut_discrepancy_six_faces_of_equal_area) {
  Issue_example example;
  Mesh &mesh = example.mesh;
  auto &s = example.s;
  auto &r = example.r;
  // C1 = {b1, t1, b2, t2}, C2 = {b1, t0, t1, b2}: only t2 (to t1) and t0 (to t1) are off the
  // other cut, each one unit edge away, so the mean over the 8 cut vertices is 1/4.
  const std::optional<double> cd = msseg::cut_discrepancy(mesh, s, r);
  BOOST_REQUIRE(cd);
  check_close(*cd, 0.25 / six_faces_radius);
  check_close(*msseg::cut_discrepancy(mesh, r, s), *cd);
}

BOOST_AUTO_TEST_CASE(cut_discrepancy_parallel_cuts_two_edges_apart) {
  // Four unit columns; S1 cuts at x = 1, S2 at x = 3: each of the four cut vertices is two
  // unit edges from the other cut.
  Mesh mesh = shapes::to_mesh<Mesh>(strip({0, 1, 2, 3, 4}));
  auto s = labels(mesh, {0, 0, 1, 1, 1, 1, 1, 1}, "f:s");
  auto r = labels(mesh, {0, 0, 0, 0, 0, 0, 1, 1}, "f:r");
  // Mean radius by hand: centroids (c + 1/3, 1/3) and (c + 2/3, 2/3), all of area 1/2,
  // around the centre (2, 1/2).
  double radius = 0;
  for (int c = 0; c < 4; ++c)
    radius += std::hypot(c + 1. / 3 - 2, 1. / 3 - 0.5) + std::hypot(c + 2. / 3 - 2, 2. / 3 - 0.5);
  radius /= 8;
  const std::optional<double> cd = msseg::cut_discrepancy(mesh, s, r);
  BOOST_REQUIRE(cd);
  check_close(*cd, 2 / radius);
}

BOOST_AUTO_TEST_CASE(cut_discrepancy_on_a_cube_face_cut) {
  // A unit cube, 2 x 2 cells per side: S1 is the top side against the rest, S2 the bottom.
  // The cuts are the squares z = 1 and z = 0, one unit edge apart along every vertical line.
  const shapes::Soup soup = shapes::cube(2);
  Mesh mesh = shapes::to_mesh<Mesh>(soup);
  std::vector<int> top, bottom;
  for (const auto &t : soup.triangles) {
    double z = 0;
    for (std::size_t v : t)
      z += soup.points[v].z() / 3;
    top.push_back(z > 1 - 1e-9 ? 1 : 0);
    bottom.push_back(z < 1e-9 ? 1 : 0);
  }
  auto s = labels(mesh, top, "f:s");
  auto r = labels(mesh, bottom, "f:r");
  // Each of the 8 + 8 cut vertices is two edges of length 1/2 straight down (or up) from the
  // other cut; no path is shorter, since every edge changes z by at most 1/2.
  const double radius = msseg::mean_radius(mesh);
  const std::optional<double> cd = msseg::cut_discrepancy(mesh, s, r);
  BOOST_REQUIRE(cd);
  check_close(*cd, 1 / radius);
}

BOOST_AUTO_TEST_CASE(cut_discrepancy_undefined_without_a_cut) {
  Mesh mesh = six_faces();
  auto s = labels(mesh, issue_segmentation, "f:s");
  auto one = labels(mesh, {5, 5, 5, 5, 5, 5}, "f:one");
  BOOST_TEST(!msseg::cut_discrepancy(mesh, s, one));
  BOOST_TEST(!msseg::cut_discrepancy(mesh, one, s));
  BOOST_TEST(!msseg::cut_discrepancy(mesh, one, one));
}
