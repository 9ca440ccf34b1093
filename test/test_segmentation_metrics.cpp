// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#define BOOST_TEST_MODULE segmentation_metrics
#include <boost/test/unit_test.hpp>

#include "metric_strips.h"

#include <msseg/metrics/segmentation_metrics.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <map>
#include <string>
#include <vector>

using namespace metric_strips;

BOOST_AUTO_TEST_CASE(metrics_on_polyhedron_with_associative_maps) {
  const shapes::Polyhedron mesh = shapes::to_mesh<shapes::Polyhedron>(strip({0, 1, 2, 3}));
  using Face = boost::graph_traits<shapes::Polyhedron>::face_descriptor;
  std::map<Face, int> s_values, r_values;
  std::size_t k = 0;
  for (Face f : faces(mesh)) {
    s_values[f] = issue_segmentation[k];
    r_values[f] = issue_reference[k++];
  }
  boost::associative_property_map<std::map<Face, int>> s(s_values), r(r_values);
  const msseg::Segmentation_metrics m = msseg::segmentation_metrics(mesh, s, r);
  check_close(m.hamming.rm, 1. / 6);
  check_close(m.hamming.rf, 1. / 3);
  check_close(1 - m.rand_index, 4. / 15);
  check_close(m.consistency.gce, 2. / 9);
  check_close(m.consistency.lce, 1. / 12);
  BOOST_REQUIRE(m.cut_discrepancy);
  check_close(*m.cut_discrepancy, 0.25 / six_faces_radius);
}

BOOST_AUTO_TEST_CASE(segmentation_metrics_identical_segmentations_give_zero) {
  Mesh mesh = six_faces();
  auto s = labels(mesh, issue_segmentation, "f:s");
  // Same partition, other label values: only equality of labels matters.
  auto r = labels(mesh, {7, 7, 40, 40, 3, 3}, "f:r");
  const msseg::Segmentation_metrics m = msseg::segmentation_metrics(mesh, s, r);
  BOOST_REQUIRE(m.cut_discrepancy);
  BOOST_TEST(*m.cut_discrepancy == 0.);
  BOOST_TEST(m.hamming.rm == 0.);
  BOOST_TEST(m.hamming.rf == 0.);
  BOOST_TEST(m.hamming.distance == 0.);
  BOOST_TEST(1 - m.rand_index == 0.);
  BOOST_TEST(m.consistency.gce == 0.);
  BOOST_TEST(m.consistency.lce == 0.);
}

BOOST_AUTO_TEST_CASE(mean_over_references_skips_undefined_cut_discrepancy) {
  Issue_example example;
  Mesh &mesh = example.mesh;
  auto &s = example.s;
  auto &r = example.r;
  auto one = labels(mesh, {0, 0, 0, 0, 0, 0}, "f:one");
  const msseg::Segmentation_metrics a = msseg::segmentation_metrics(mesh, s, r);
  const msseg::Segmentation_metrics b = msseg::segmentation_metrics(mesh, s, one);
  const msseg::Segmentation_metrics mean = msseg::mean_over_references({a, b});
  BOOST_REQUIRE(mean.cut_discrepancy);
  check_close(*mean.cut_discrepancy, *a.cut_discrepancy);
  check_close(mean.hamming.distance, (a.hamming.distance + b.hamming.distance) / 2);
  check_close(mean.rand_index, (a.rand_index + b.rand_index) / 2);
  check_close(mean.consistency.gce, (a.consistency.gce + b.consistency.gce) / 2);
}
