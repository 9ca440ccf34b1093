// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#define BOOST_TEST_MODULE consistency_error
#include <boost/test/unit_test.hpp>

#include "metric_strips.h"

#include <msseg/metrics/consistency_error.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <map>
#include <string>
#include <vector>

using namespace metric_strips;

BOOST_AUTO_TEST_CASE(consistency_error_six_faces_of_equal_area) {
  Issue_example example;
  Mesh &mesh = example.mesh;
  auto &s = example.s;
  auto &r = example.r;
  const msseg::Consistency_error e = msseg::consistency_error(mesh, s, r);
  check_close(e.gce, 2. / 9);
  check_close(e.lce, 1. / 12);
  const msseg::Consistency_error swapped = msseg::consistency_error(mesh, r, s);
  check_close(swapped.gce, 2. / 9);
  check_close(swapped.lce, 1. / 12);
}

BOOST_AUTO_TEST_CASE(consistency_error_zero_when_one_refines_the_other) {
  Mesh mesh = six_faces();
  auto coarse = labels(mesh, {0, 0, 0, 1, 1, 1}, "f:coarse");
  auto fine = labels(mesh, {0, 1, 1, 2, 3, 3}, "f:fine");
  const msseg::Consistency_error e = msseg::consistency_error(mesh, fine, coarse);
  BOOST_TEST(e.gce == 0.);
  BOOST_TEST(e.lce == 0.);
}

// A strip of widths 1 and 3: faces 0, 1 of area 1/2, faces 2, 3 of area 3/2, labelled
// S1 = [0, 0, 0, 1] and S2 = [0, 0, 1, 1]. The three metrics weight differently there.

BOOST_AUTO_TEST_CASE(consistency_error_area_ratios_averaged_over_faces) {
  Mesh mesh = shapes::to_mesh<Mesh>(strip({0, 1, 4}));
  auto s = labels(mesh, {0, 0, 0, 1}, "f:s");
  auto r = labels(mesh, {0, 0, 1, 1}, "f:r");
  // E(S1, S2, f) = 0.6, 0.6, 0.4, 0 and E(S2, S1, f) = 0, 0, 0.5, 0.5, each face counting once:
  // GCE = min(1.6, 1) / 4, LCE = 0.4 / 4. (Face-count ratios would give LCE = 0.125, and
  // area-weighted sums GCE = 0.3.)
  const msseg::Consistency_error e = msseg::consistency_error(mesh, s, r);
  check_close(e.gce, 0.25);
  check_close(e.lce, 0.1);
}
