// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// msseg smooth on a unit cube whose sides are 8 x 8 grids of triangle pairs, with one spike:
// the centre vertex of the top side raised by a twentieth of an edge. One fitting iteration
// must flatten the spike by the factor derived below; bad options exit with 2 and one line;
// the input is never overwritten.
#define BOOST_TEST_MODULE test_tool_smooth
#include <boost/test/unit_test.hpp>

#include "tool_sandbox.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Simple_cartesian.h>

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Face = std::vector<std::size_t>;

const int grid = 8;
const double edge = 1.0 / grid;
const double spike = edge / 20;

struct Cube {
  std::vector<Point> points;
  std::vector<Face> faces;
  std::vector<Vector> side_normal; ///< the exact outward normal of each face's side
};

/// the cube, each side spanned by (u, v) from its corner o with u x v outward; grid points are
/// multiples of 1/8, exact in binary, so that the sides share their border points exactly.
Cube spiked_cube() {
  struct Side {
    Vector o, u, v;
  };
  const Side sides[6] = {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}},
                         {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                         {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}, {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}}};
  Cube cube;
  std::map<std::array<double, 3>, std::size_t> index;
  const auto vertex = [&](const Side &s, int i, int j) {
    const Vector p = s.o + (double(i) / grid) * s.u + (double(j) / grid) * s.v;
    const auto [it, added] = index.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, 0);
    if (added) {
      it->second = cube.points.size();
      cube.points.push_back(CGAL::ORIGIN + p);
    }
    return it->second;
  };
  for (const Side &s : sides)
    for (int i = 0; i < grid; ++i)
      for (int j = 0; j < grid; ++j) {
        const std::size_t a = vertex(s, i, j), b = vertex(s, i + 1, j), c = vertex(s, i + 1, j + 1),
                          d = vertex(s, i, j + 1);
        cube.faces.push_back({a, b, c});
        cube.faces.push_back({a, c, d});
        cube.side_normal.push_back(CGAL::cross_product(s.u, s.v));
        cube.side_normal.push_back(CGAL::cross_product(s.u, s.v));
      }
  const std::size_t top_centre = index.at({0.5, 0.5, 1.0});
  const Point &p = cube.points[top_centre];
  cube.points[top_centre] = Point(p.x(), p.y(), p.z() + spike);
  return cube;
}

/// the largest tangent of the angle between a face's normal and its side's normal.
double largest_normal_error(const std::vector<Point> &points, const Cube &cube) {
  double largest = 0;
  for (std::size_t f = 0; f < cube.faces.size(); ++f) {
    const Face &c = cube.faces[f];
    const Vector n = CGAL::cross_product(points[c[1]] - points[c[0]], points[c[2]] - points[c[0]]);
    const Vector &side = cube.side_normal[f];
    const double along = n * side, across = std::sqrt((n - along * side).squared_length());
    largest = std::max(largest, across / along);
  }
  return largest;
}

std::vector<Point> read_points(const std::string &path, std::size_t faces) {
  std::vector<Point> points;
  std::vector<Face> read_faces;
  BOOST_TEST_REQUIRE(CGAL::IO::read_polygon_soup(path, points, read_faces), path);
  BOOST_TEST_REQUIRE(read_faces.size() == faces, path);
  return points;
}

/// A sandbox holding the spiked cube as its input.
struct Cube_box : tool_test::Sandbox {
  explicit Cube_box(const std::string &name)
      : Sandbox(name), cube(spiked_cube()),
        input(write("spiked_cube.off", tool_test::off_text(cube.points, cube.faces))) {}
  /// runs `msseg smooth INPUT -o OUTPUT OPTIONS`.
  tool_test::Run smooth(const std::string &output, const std::string &options) const {
    return run("smooth", input + " -o " + output + " " + options);
  }
  const Cube cube;
  const std::string input;
};

/// status 2 and exactly one line on stderr, from smooth, containing `needle`.
void expect_error(const tool_test::Run &run, const std::string &needle) {
  BOOST_TEST(run.status == 2, needle << ": " << run.err);
  BOOST_TEST(run.err.rfind("msseg smooth: error: ", 0) == 0, run.err);
  BOOST_TEST(run.err.find('\n') == run.err.size() - 1, "not one line: " << run.err);
  BOOST_TEST(run.err.find(needle) != std::string::npos,
             "expected '" << needle << "' in " << run.err);
}

} // namespace

BOOST_AUTO_TEST_CASE(one_fitting_iteration_flattens_the_spike) {
  // Around the spike the filtered normals are the top's normal n (the tilt, about 4 degrees,
  // is far inside h_n = 0.3, about 17 degrees). With n as target, one fitting iteration (Jacobi,
  // doc/smoothing.md) sets each vertex height to an area-weighted mean of the heights of the
  // centroids of its faces; a centroid's height is at most a third of the spike, so no vertex
  // stays higher than spike / 3. The steepest face before has its right-angle corner at the
  // spike, slope sqrt(2) spike / edge; after, no face is steeper than sqrt(2) (spike / 3) /
  // edge: the error falls by a factor 3 or more. We ask for 2, leaving room for the filtered
  // normals' small residual tilt.
  const Cube_box box("test_tool_smooth");
  const Cube &cube = box.cube;
  const std::string out = box.out("smoothed.off");
  const tool_test::Run run = box.smooth(out, "--iterations 1");
  BOOST_TEST_REQUIRE(run.status == 0, run.err);
  BOOST_TEST(run.out.find("wrote '" + out + "'") != std::string::npos, run.out);
  const double before = largest_normal_error(cube.points, cube);
  BOOST_TEST(std::abs(before - std::sqrt(2.) / 20) < 1e-12, before);
  const double after = largest_normal_error(read_points(out, cube.faces.size()), cube);
  BOOST_TEST(after <= before / 2, "before " << before << ", after " << after);
}

BOOST_AUTO_TEST_CASE(no_fitting_iteration_leaves_every_vertex) {
  const Cube_box box("test_tool_smooth_zero");
  const std::string out = box.out("same.ply");
  const tool_test::Run run = box.smooth(out, "--iterations 0 --quiet");
  BOOST_TEST_REQUIRE(run.status == 0, run.err);
  BOOST_TEST(run.out.empty(), run.out);
  const std::vector<Point> points = read_points(out, box.cube.faces.size());
  BOOST_TEST((points == box.cube.points));
}

BOOST_AUTO_TEST_CASE(bad_options_exit_2_with_one_line) {
  const Cube_box box("test_tool_smooth_errors");
  const std::string &input = box.input;
  const auto inputs = box.snapshot();
  const std::string out = box.out("o.off");
  expect_error(box.run("smooth", input + " -o " + out + " --iterations -1"),
               "--iterations must be 0 or more");
  for (const char *value : {"0", "-1", "nan", "inf"}) {
    expect_error(box.run("smooth", input + " -o " + out + " --hn " + value), "--hn");
    expect_error(box.run("smooth", input + " -o " + out + " --hg " + value), "--hg");
  }
  expect_error(box.run("smooth", input + " -o " + out + " --bogus"), "see 'msseg smooth --help'");
  expect_error(box.run("smooth", input), "missing -o OUTPUT");
  expect_error(box.run("smooth", "-o " + out), "missing INPUT");
  expect_error(box.run("smooth", input + " " + input + " -o " + out), "one INPUT only");
  expect_error(box.run("smooth", input + " -o " + box.out("o.xyz")), "the extension must be");
  expect_error(box.run("smooth", box.path("missing.off") + " -o " + out), "missing.off");
  BOOST_TEST(!std::filesystem::exists(out));
  // The input is never the output, by any spelling.
  expect_error(box.run("smooth", input + " -o " + input), "refusing to overwrite");
  expect_error(box.run("smooth", input + " -o " + box.dir.string() + "/./spiked_cube.off"),
               "refusing to overwrite");
  BOOST_TEST((box.snapshot() == inputs));
}
