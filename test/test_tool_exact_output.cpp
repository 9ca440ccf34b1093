// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact output (issue 11): `msseg segment` and `msseg smooth --iterations 0` (which moves no
// vertex) write every coordinate as it was read, bit for bit, in binary PLY, text PLY, OFF and
// OBJ, with the faces in input order and their vertex indices unchanged. The coordinates are
// chosen so that printing with 6 or 15 significant digits changes them.
#define BOOST_TEST_MODULE test_tool_exact_output
#include <boost/test/unit_test.hpp>

#include "tool_sandbox.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Simple_cartesian.h>

#include <array>
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

namespace {

using Point = CGAL::Simple_cartesian<double>::Point_3;
using Face = std::vector<std::size_t>;

const double far = 1000000.123456789;                      // 1e+06 with 6 digits
const double tiny = 1.23456789e-7;                         // 1.23457e-07 with 6 digits
const double sum = 0.1 + 0.2;                              // 0.30000000000000004: 17 digits
const double denormal = std::ldexp(1.0, -1074);            // the smallest positive double
const double one_ulp_above_one = 1 + std::ldexp(1.0, -52); // 1.0000000000000002

/// an octahedron around (far, 0, 0) whose zero coordinates are replaced by the values above:
/// no face is degenerate, and every coordinate breaks short printing.
const std::vector<Point> points = {{far + 1, tiny, denormal},
                                   {far - 1, -denormal, -tiny},
                                   {far + tiny, one_ulp_above_one, sum},
                                   {far - tiny, -one_ulp_above_one, -sum},
                                   {far + sum, denormal, one_ulp_above_one},
                                   {far, sum, -1}};
const std::vector<Face> faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                 {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};

/// reads `path` back with CGAL's reader and compares it with the input, exactly.
void expect_exact_copy(const std::string &path) {
  std::vector<Point> read_points;
  std::vector<Face> read_faces;
  BOOST_TEST_REQUIRE(CGAL::IO::read_polygon_soup(path, read_points, read_faces), path);
  BOOST_TEST_REQUIRE(read_points.size() == points.size(), path);
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      BOOST_TEST(read_points[i][k] == points[i][k],
                 path << ": vertex " << i << " coordinate " << k << " reads "
                      << tool_test::shortest_text(read_points[i][k]) << ", was "
                      << tool_test::shortest_text(points[i][k]));
  BOOST_TEST((read_faces == faces), path);
}

std::string header_of(const std::string &path) {
  const std::string bytes = tool_test::Sandbox::read(path);
  return bytes.substr(0, bytes.find("end_header"));
}

} // namespace

/// runs `msseg COMMAND input -o NAME OPTIONS` for each output name (--ascii for text.ply) and
/// reads each output back.
void expect_exact_outputs(const tool_test::Sandbox &box, const std::string &command,
                          const std::string &options, const std::vector<std::string> &names) {
  const std::string input = box.write("octahedron.off", tool_test::off_text(points, faces));
  for (const std::string &name : names) {
    const std::string out = box.out(name);
    const std::string ascii = name == "text.ply" ? " --ascii" : "";
    const tool_test::Run run = box.run(command, input + " -o " + out + " " + options + ascii);
    BOOST_TEST_REQUIRE(run.status == 0, name << ": " << run.err);
    expect_exact_copy(out);
  }
}

BOOST_AUTO_TEST_CASE(segment_writes_every_coordinate_exactly) {
  tool_test::Sandbox box("test_tool_exact_output_segment");
  expect_exact_outputs(box, "segment", "--charts 2 --quiet",
                       {"binary.ply", "text.ply", "mesh.off"});
  // Binary by default, with doubles and the documented face properties.
  const std::string binary = header_of(box.out("binary.ply"));
  BOOST_TEST(binary.find("format binary_little_endian 1.0\n") != std::string::npos, binary);
  BOOST_TEST(binary.find("property double x\n") != std::string::npos, binary);
  BOOST_TEST(binary.find("property uchar red\n") != std::string::npos, binary);
  BOOST_TEST(binary.find("property int chart\n") != std::string::npos, binary);
  BOOST_TEST(header_of(box.out("text.ply")).find("format ascii 1.0\n") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(smooth_without_fitting_writes_every_coordinate_exactly) {
  tool_test::Sandbox box("test_tool_exact_output_smooth");
  expect_exact_outputs(box, "smooth", "--iterations 0 --quiet",
                       {"binary.ply", "text.ply", "mesh.off", "mesh.obj"});
  BOOST_TEST(header_of(box.out("binary.ply")).find("format binary_little_endian") !=
             std::string::npos);
}

// The tool restarts itself under glibc malloc tunables (src/allocator_setup.h) unless
// GLIBC_TUNABLES is set. Memory placement must not reach the output: a read of uninitialised
// or freed memory would differ between the two heaps.
BOOST_AUTO_TEST_CASE(the_allocator_settings_do_not_change_the_output) {
  tool_test::Sandbox box("test_tool_exact_output_allocator");
  const std::string input = MSSEG_CGAL_DATA_DIR "/meshes/fandisk.off";
  const std::string options = " --charts 12 --threads 2 --quiet";
  const tool_test::Run tuned = box.run("segment", input + " -o " + box.out("tuned.ply") + options);
  const tool_test::Run plain =
      box.run("segment", input + " -o " + box.out("plain.ply") + options, 600, "GLIBC_TUNABLES=");
  BOOST_TEST_REQUIRE(tuned.status == 0, tuned.err);
  BOOST_TEST_REQUIRE(plain.status == 0, plain.err);
  const std::string bytes = tool_test::Sandbox::read(box.out("tuned.ply"));
  BOOST_TEST(bytes.size() > 100000u); // fandisk's 12,946 faces, not an empty file
  BOOST_TEST((bytes == tool_test::Sandbox::read(box.out("plain.ply"))));
}
