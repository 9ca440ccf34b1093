// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#define BOOST_TEST_MODULE hamming_distance
#include <boost/test/unit_test.hpp>

#include "metric_strips.h"

#include <msseg/metrics/hamming_distance.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <map>
#include <string>
#include <vector>

using namespace metric_strips;

BOOST_AUTO_TEST_CASE(hamming_distance_six_faces_of_equal_area) {
  Issue_example example;
  Mesh &mesh = example.mesh;
  auto &s = example.s;
  auto &r = example.r;
  const msseg::Hamming_distance h = msseg::hamming_distance(mesh, s, r);
  check_close(h.rm, 1. / 6);
  check_close(h.rf, 1. / 3);
  check_close(h.distance, 1. / 4);
  // The missing rate of (S1, S2) is the false alarm rate of (S2, S1).
  const msseg::Hamming_distance swapped = msseg::hamming_distance(mesh, r, s);
  check_close(swapped.rm, 1. / 3);
  check_close(swapped.rf, 1. / 6);
}

BOOST_AUTO_TEST_CASE(hamming_distance_weights_faces_by_area) {
  Mesh mesh = shapes::to_mesh<Mesh>(strip({0, 1, 4}));
  auto s = labels(mesh, {0, 0, 0, 1}, "f:s");
  auto r = labels(mesh, {0, 0, 1, 1}, "f:r");
  const msseg::Hamming_distance h = msseg::hamming_distance(mesh, s, r);
  // S2's {2, 3} (area 3) best meets S1 in area 3/2, so 3/2 of 4 is missed.
  check_close(h.rm, 0.375);
  // S1's {0, 1, 2} (area 5/2) best meets S2 in area 3/2 (face 2), so 1 of 4 is a false alarm.
  check_close(h.rf, 0.25);
  check_close(h.distance, 0.3125);
}

BOOST_AUTO_TEST_CASE(hamming_distance_of_a_refinement_has_no_false_alarm) {
  // Every segment of a refinement lies inside one reference segment.
  Mesh mesh = six_faces();
  auto coarse = labels(mesh, {0, 0, 0, 1, 1, 1}, "f:coarse");
  auto fine = labels(mesh, {0, 1, 1, 2, 3, 3}, "f:fine");
  BOOST_TEST(msseg::hamming_distance(mesh, fine, coarse).rf == 0.);
}
