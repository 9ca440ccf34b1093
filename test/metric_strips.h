// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Strips of triangles whose benchmark metrics are worked out by hand (doc/metrics.md), shared
// by the metric tests.
#ifndef MSSEG_TEST_METRIC_STRIPS_H
#define MSSEG_TEST_METRIC_STRIPS_H

#include "shapes.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace metric_strips {

using Mesh = shapes::Surface_mesh;
using face_descriptor = Mesh::Face_index;

/// a strip in the plane z = 0 between y = 0 and y = 1, cut at the given x into columns of two
/// triangles each: column c gives faces 2c = (b_c, b_c+1, t_c) and 2c+1 = (b_c+1, t_c+1, t_c),
/// so consecutive faces share an edge and the faces form a path.
inline shapes::Soup strip(const std::vector<double> &xs) {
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
inline Mesh six_faces() {
  return shapes::to_mesh<Mesh>(strip({0, 1, 2, 3}));
}

/// a face property map holding `labels`, the k-th for the k-th face.
inline Mesh::Property_map<face_descriptor, int> labels(Mesh &mesh, const std::vector<int> &values,
                                                       const std::string &name) {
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

inline void check_close(double value, double expected) {
  BOOST_TEST(value == expected, boost::test_tools::tolerance(tolerance));
}

/// the six faces with the issue's segmentation `s` and reference `r`.
struct Issue_example {
  Mesh mesh = six_faces();
  Mesh::Property_map<face_descriptor, int> s = labels(mesh, issue_segmentation, "f:s");
  Mesh::Property_map<face_descriptor, int> r = labels(mesh, issue_reference, "f:r");
};

} // namespace metric_strips

#endif
