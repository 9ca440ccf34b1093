// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The Princeton Segmentation Benchmark metrics on strips of triangles whose values are worked
// out by hand (see doc/metrics.md for the definitions).
#define BOOST_TEST_MODULE segmentation_metrics
#include <boost/test/unit_test.hpp>

#include "shapes.h"

#include <msseg/metrics/consistency_error.h>
#include <msseg/metrics/cut_discrepancy.h>
#include <msseg/metrics/hamming_distance.h>
#include <msseg/metrics/rand_index.h>
#include <msseg/read_face_labels.h>
#include <msseg/metrics/segmentation_metrics.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Mesh = shapes::Surface_mesh;
using face_descriptor = Mesh::Face_index;

/// a strip in the plane z = 0 between y = 0 and y = 1, cut at the given x into columns of two
/// triangles each: column c gives faces 2c = (b_c, b_c+1, t_c) and 2c+1 = (b_c+1, t_c+1, t_c),
/// so consecutive faces share an edge and the faces form a path.
shapes::Soup strip(const std::vector<double>& xs) {
  shapes::Soup soup;
  for (double x : xs) {
    soup.points.emplace_back(x, 0., 0.);
    soup.points.emplace_back(x, 1., 0.);
  }
  for (std::size_t c = 0; c + 1 < xs.size(); ++c) {
    const std::size_t b0 = 2 * c, t0 = 2 * c + 1, b1 = 2 * c + 2, t1 = 2 * c + 3;
    soup.triangles.push_back({b0, b1, t0});
    soup.triangles.push_back({b1, t1, t0});
  }
  return soup;
}

/// the six equal-area faces of the issue's example.
Mesh six_faces() { return shapes::to_mesh<Mesh>(strip({0, 1, 2, 3})); }

/// a face property map holding `labels`, the k-th for the k-th face.
Mesh::Property_map<face_descriptor, int> labels(Mesh& mesh, const std::vector<int>& values,
                                                const std::string& name) {
  auto map = mesh.add_property_map<face_descriptor, int>(name, 0).first;
  BOOST_REQUIRE_EQUAL(values.size(), num_faces(mesh));
  std::size_t k = 0;
  for (face_descriptor f : faces(mesh))
    map[f] = values[k++];
  return map;
}

const std::vector<int> issue_segmentation = {0, 0, 1, 1, 2, 2};
const std::vector<int> issue_reference = {0, 1, 3, 2, 2, 2};

/// the strip of `six_faces()` has mean radius (sqrt 50 + sqrt 26 + sqrt 2) / 18: its face
/// centroids sit at (1/6)(+-7, +-1), (1/6)(+-5, +-1), (1/6)(+-1, +-1) from its centre.
const double six_faces_radius = (std::sqrt(50.) + std::sqrt(26.) + std::sqrt(2.)) / 18;

const double tolerance = 1e-12;

void check_close(double value, double expected) {
  BOOST_TEST(value == expected, boost::test_tools::tolerance(tolerance));
}

std::filesystem::path temporary_file(const std::string& name, const std::string& contents) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("msseg_test_segmentation_metrics_" + name);
  std::ofstream(path, std::ios::binary) << contents;
  return path;
}

/// the message of the `Input_error` that reading `contents` as a .seg of `faces` faces throws.
std::string seg_error(const std::string& name, const std::string& contents, std::size_t faces) {
  const auto path = temporary_file(name, contents);
  std::string message;
  try {
    msseg::read_face_labels(path.string(), faces);
  } catch (const msseg::Input_error& e) {
    message = e.what();
  }
  std::filesystem::remove(path);
  BOOST_TEST_INFO("reading " << name);
  BOOST_TEST(!message.empty());
  BOOST_TEST(message.find(path.string()) != std::string::npos, message);
  BOOST_TEST(message.find('\n') == std::string::npos, message);
  return message;
}

} // namespace

BOOST_AUTO_TEST_CASE(hamming_distance_six_faces_of_equal_area) {
  Mesh mesh = six_faces();
  auto s = labels(mesh, issue_segmentation, "f:s");
  auto r = labels(mesh, issue_reference, "f:r");
  const msseg::Hamming_distance h = msseg::hamming_distance(mesh, s, r);
  check_close(h.rm, 1. / 6);
  check_close(h.rf, 1. / 3);
  check_close(h.distance, 1. / 4);
  // The missing rate of (S1, S2) is the false alarm rate of (S2, S1).
  const msseg::Hamming_distance swapped = msseg::hamming_distance(mesh, r, s);
  check_close(swapped.rm, 1. / 3);
  check_close(swapped.rf, 1. / 6);
}

BOOST_AUTO_TEST_CASE(rand_index_six_faces_of_equal_area) {
  Mesh mesh = six_faces();
  auto s = labels(mesh, issue_segmentation, "f:s");
  auto r = labels(mesh, issue_reference, "f:r");
  // 4 of the 15 face pairs disagree: {0,1}, {2,3}, {3,4}, {3,5}.
  check_close(1 - msseg::rand_index(mesh, s, r), 4. / 15);
  check_close(1 - msseg::rand_index(mesh, r, s), 4. / 15);
}

BOOST_AUTO_TEST_CASE(consistency_error_six_faces_of_equal_area) {
  Mesh mesh = six_faces();
  auto s = labels(mesh, issue_segmentation, "f:s");
  auto r = labels(mesh, issue_reference, "f:r");
  const msseg::Consistency_error e = msseg::consistency_error(mesh, s, r);
  check_close(e.gce, 2. / 9);
  check_close(e.lce, 1. / 12);
  const msseg::Consistency_error swapped = msseg::consistency_error(mesh, r, s);
  check_close(swapped.gce, 2. / 9);
  check_close(swapped.lce, 1. / 12);
}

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

BOOST_AUTO_TEST_CASE(consistency_error_zero_when_one_refines_the_other) {
  Mesh mesh = six_faces();
  auto coarse = labels(mesh, {0, 0, 0, 1, 1, 1}, "f:coarse");
  auto fine = labels(mesh, {0, 1, 1, 2, 3, 3}, "f:fine");
  const msseg::Consistency_error e = msseg::consistency_error(mesh, fine, coarse);
  BOOST_TEST(e.gce == 0.);
  BOOST_TEST(e.lce == 0.);
  // Every segment of a refinement lies inside one reference segment: no false alarm.
  BOOST_TEST(msseg::hamming_distance(mesh, fine, coarse).rf == 0.);
}

// A strip of widths 1 and 3: faces 0, 1 of area 1/2, faces 2, 3 of area 3/2, labelled
// S1 = [0, 0, 0, 1] and S2 = [0, 0, 1, 1]. The three metrics weight differently there.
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

BOOST_AUTO_TEST_CASE(rand_index_counts_faces_not_area) {
  Mesh mesh = shapes::to_mesh<Mesh>(strip({0, 1, 4}));
  auto s = labels(mesh, {0, 0, 0, 1}, "f:s");
  auto r = labels(mesh, {0, 0, 1, 1}, "f:r");
  // Pairs {0,2}, {1,2}, {2,3} of the 6 disagree.
  check_close(1 - msseg::rand_index(mesh, s, r), 0.5);
}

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

BOOST_AUTO_TEST_CASE(mean_radius_six_faces) {
  check_close(msseg::mean_radius(six_faces()), six_faces_radius);
}

BOOST_AUTO_TEST_CASE(cut_discrepancy_six_faces_of_equal_area) {
  Mesh mesh = six_faces();
  auto s = labels(mesh, issue_segmentation, "f:s");
  auto r = labels(mesh, issue_reference, "f:r");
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
  for (const auto& t : soup.triangles) {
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

BOOST_AUTO_TEST_CASE(mean_over_references_skips_undefined_cut_discrepancy) {
  Mesh mesh = six_faces();
  auto s = labels(mesh, issue_segmentation, "f:s");
  auto r = labels(mesh, issue_reference, "f:r");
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

BOOST_AUTO_TEST_CASE(read_face_labels_reads_psb_files) {
  std::istringstream in("0\n1\r\n  3 \n2\n\n\n");
  const std::vector<std::size_t> labels = msseg::read_face_labels(in, 4, "in.seg");
  BOOST_TEST(labels == (std::vector<std::size_t>{0, 1, 3, 2}), boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(write_face_labels_round_trip) {
  Mesh mesh = six_faces();
  auto s = labels(mesh, issue_reference, "f:s");
  const auto path = temporary_file("round_trip.seg", "");
  msseg::write_face_labels(path.string(), mesh, s);
  auto read = mesh.add_property_map<face_descriptor, int>("f:read", -1).first;
  msseg::read_face_labels(path.string(), mesh, read);
  std::filesystem::remove(path);
  for (face_descriptor f : faces(mesh))
    BOOST_TEST(read[f] == s[f]);
}

BOOST_AUTO_TEST_CASE(read_face_labels_malformed_files) {
  BOOST_TEST(seg_error("word.seg", "0\n1\nabc\n", 3).find("line 3") != std::string::npos);
  BOOST_TEST(seg_error("float.seg", "0\n1.5\n2\n", 3).find("line 2") != std::string::npos);
  BOOST_TEST(seg_error("two.seg", "0 1\n1\n2\n", 3).find("line 1") != std::string::npos);
  const std::string negative = seg_error("negative.seg", "0\n-1\n2\n", 3);
  BOOST_TEST(negative.find("line 2") != std::string::npos);
  BOOST_TEST(negative.find("negative") != std::string::npos);
  BOOST_TEST(seg_error("blank.seg", "0\n\n2\n", 3).find("line 2") != std::string::npos);
  const std::string few = seg_error("few.seg", "0\n1\n", 3);
  BOOST_TEST(few.find("line 3") != std::string::npos);
  BOOST_TEST(few.find("3 faces") != std::string::npos);
  const std::string many = seg_error("many.seg", "0\n1\n2\n3\n", 3);
  BOOST_TEST(many.find("line 4") != std::string::npos);
  BOOST_TEST(many.find("3 faces") != std::string::npos);
  BOOST_CHECK_THROW(msseg::read_face_labels("/nonexistent/msseg.seg", 3), msseg::Input_error);
}
