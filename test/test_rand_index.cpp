// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#define BOOST_TEST_MODULE rand_index
#include <boost/test/unit_test.hpp>

#include "metric_strips.h"

#include <msseg/metrics/rand_index.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <map>
#include <string>
#include <vector>

using namespace metric_strips;

BOOST_AUTO_TEST_CASE(rand_index_six_faces_of_equal_area) {
  Issue_example example;
  Mesh &mesh = example.mesh;
  auto &s = example.s;
  auto &r = example.r;
  // 4 of the 15 face pairs disagree: {0,1}, {2,3}, {3,4}, {3,5}.
  check_close(1 - msseg::rand_index(mesh, s, r), 4. / 15);
  check_close(1 - msseg::rand_index(mesh, r, s), 4. / 15);
}

BOOST_AUTO_TEST_CASE(rand_index_counts_faces_not_area) {
  Mesh mesh = shapes::to_mesh<Mesh>(strip({0, 1, 4}));
  auto s = labels(mesh, {0, 0, 0, 1}, "f:s");
  auto r = labels(mesh, {0, 0, 1, 1}, "f:r");
  // Pairs {0,2}, {1,2}, {2,3} of the 6 disagree.
  check_close(1 - msseg::rand_index(mesh, s, r), 0.5);
}
