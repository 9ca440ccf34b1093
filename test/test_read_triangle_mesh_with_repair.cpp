// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Hostile and messy input for read_triangle_mesh_with_repair: every file is written to a
// temporary folder and the exact outcome (error text, repair counts, face map) is checked.
// msseg's PLY parser is held to CGAL's `read_PLY`, called as the reference on files built here.
#define BOOST_TEST_MODULE read_triangle_mesh_with_repair
#include <boost/test/unit_test.hpp>

#include <msseg/io/read_triangle_mesh_with_repair.h>

#include <CGAL/IO/PLY.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;
namespace fs = std::filesystem;

/// a fresh temporary folder, removed at the end of the test.
struct Temp_dir {
  fs::path path;
  Temp_dir() {
    path = fs::temp_directory_path() /
           ("msseg_repair_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter()++));
    fs::create_directories(path);
  }
  ~Temp_dir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  static int &counter() {
    static int c = 0;
    return c;
  }
  std::string write(const std::string &name, const std::string &contents) const {
    const fs::path file = path / name;
    std::ofstream(file, std::ios::binary) << contents;
    return file.string();
  }
};

struct Loaded {
  Mesh mesh;
  std::vector<std::size_t> map;
  msseg::io::Mesh_repair_report report;
};

Loaded load(const std::string &name, const std::string &contents) {
  Temp_dir dir;
  Loaded l;
  l.report = msseg::io::read_triangle_mesh_with_repair(dir.write(name, contents), l.mesh);
  l.map = l.report.input_face_to_face;
  return l;
}

/// the message `read_triangle_mesh_with_repair` throws for `contents`, or "" if none.
std::string error_of(const std::string &name, const std::string &contents) {
  try {
    load(name, contents);
  } catch (const msseg::io::Input_error &e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string &text, const std::string &part) {
  return text.find(part) != std::string::npos;
}

#define CHECK_ERROR(name, contents, part)                                                          \
  do {                                                                                             \
    const std::string message = error_of(name, contents);                                          \
    BOOST_TEST_INFO("message: " << message);                                                       \
    BOOST_CHECK(contains(message, part));                                                          \
    BOOST_CHECK(message.find('\n') == std::string::npos);                                          \
  } while (false)

/// the corner coordinates of mesh face `f`, as a set.
std::set<std::vector<double>> corners(const Mesh &mesh, std::size_t f) {
  std::set<std::vector<double>> result;
  for (Mesh::Vertex_index v : vertices_around_face(mesh.halfedge(Mesh::Face_index(f)), mesh)) {
    const Point &p = mesh.point(v);
    result.insert({p.x(), p.y(), p.z()});
  }
  return result;
}

const std::string tetrahedron_vertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
const std::string tetrahedron_faces = "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
const std::string tetrahedron = "OFF\n4 4 0\n" + tetrahedron_vertices + tetrahedron_faces;

} // namespace

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_missing_file) {
  Mesh mesh;
  try {
    msseg::io::read_triangle_mesh_with_repair("/nonexistent/msseg/mesh.off", mesh);
    BOOST_FAIL("no error");
  } catch (const msseg::io::Input_error &e) {
    BOOST_CHECK_EQUAL(std::string(e.what()),
                      "cannot read '/nonexistent/msseg/mesh.off': no such file");
  }
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_directory) {
  Temp_dir dir;
  fs::create_directory(dir.path / "folder.off");
  Mesh mesh;
  BOOST_CHECK_EXCEPTION(
      msseg::io::read_triangle_mesh_with_repair((dir.path / "folder.off").string(), mesh),
      msseg::io::Input_error,
      [](const msseg::io::Input_error &e) { return contains(e.what(), "it is a directory"); });
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_refuses_files_that_are_not_regular) {
  Temp_dir dir;
  fs::create_symlink("/dev/zero", dir.path / "zero.off");
  BOOST_TEST_REQUIRE(::mkfifo((dir.path / "pipe.obj").c_str(), 0600) == 0);
  Mesh mesh;
  for (const auto &[name, kind] :
       {std::pair{"zero.off", "a character device"}, std::pair{"pipe.obj", "a pipe"}}) {
    const std::string path = (dir.path / name).string();
    try {
      msseg::io::read_triangle_mesh_with_repair(path, mesh);
      BOOST_FAIL("no error for " << name);
    } catch (const msseg::io::Input_error &e) {
      BOOST_TEST(std::string(e.what()) == "cannot read '" + path + "': not a regular file (" +
                                              kind +
                                              "); mesh files are read whole, so only regular "
                                              "files are");
    }
  }
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_reads_what_editors_leave) {
  // A UTF-8 byte order mark before the text, and CR-only line ends, read as if absent.
  std::string cr = tetrahedron;
  std::replace(cr.begin(), cr.end(), '\n', '\r');
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";
  std::string cr_obj = obj;
  std::replace(cr_obj.begin(), cr_obj.end(), '\n', '\r');
  for (const auto &[name, contents] :
       std::vector<std::pair<std::string, std::string>>{{"bom.off", "\xef\xbb\xbf" + tetrahedron},
                                                        {"cr.off", cr},
                                                        {"bom.obj", "\xef\xbb\xbf" + obj},
                                                        {"cr.obj", cr_obj}}) {
    const Loaded l = load(name, contents);
    BOOST_TEST(num_faces(l.mesh) == 4u, name);
    BOOST_TEST(l.report.empty(), name << ": " << l.report.summary());
  }
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_bad_content_errors) {
  CHECK_ERROR("empty.off", "", "empty file");
  CHECK_ERROR("empty.obj", "", "empty file");
  CHECK_ERROR("garbage.off", std::string("\x01\x89PNG\r\n\x1a\n\xff\xfe garbage", 20),
              "no 'OFF' header");
  CHECK_ERROR("garbage.ply",
              "\x7f"
              "ELF\x02\x01",
              "the first line is not 'ply'");
  CHECK_ERROR("garbage.obj", "this is not a mesh\n", "not a valid OBJ file");
  CHECK_ERROR("mesh.xyz", tetrahedron, "unsupported format '.xyz'");
  CHECK_ERROR("noextension", tetrahedron, "no extension");
  // Truncated: counts announce more than the bytes can hold, or the lines stop early.
  CHECK_ERROR("huge.off", "OFF\n1000000 2000000 0\n0 0 0\n", "more than the remaining");
  CHECK_ERROR("truncated.off", tetrahedron.substr(0, tetrahedron.size() - 16),
              "ends after 2 of 4 faces");
  CHECK_ERROR("truncated_vertices.off",
              "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n\n\n\n\n\n\n\n\n\n\n\n\n\n\n\n\n\n\n\n",
              "ends after 3 of 4 vertices");
  CHECK_ERROR("nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
              "vertex 1 (line 4) has a NaN coordinate");
  CHECK_ERROR("inf.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 -inf 0\n3 0 1 2\n", "infinite coordinate");
  CHECK_ERROR("overflow.off", "OFF\n3 1 0\n0 0 0\n1e999 0 0\n0 1 0\n3 0 1 2\n",
              "infinite coordinate");
  CHECK_ERROR("huge_coordinate.off", "OFF\n3 1 0\n0 0 0\n1e300 0 0\n0 1 0\n3 0 1 2\n",
              "vertex 1 has coordinate 1e+300, beyond the supported magnitude 1e+50");
  CHECK_ERROR("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 NaN 0\nf 1 2 3\n", "NaN coordinate, line 3");
  CHECK_ERROR("inf.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n",
              "infinite coordinate '1e999', line 2");
  CHECK_ERROR("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
              "face 0 (line 6) has vertex index 3, out of range (3 vertices)");
  CHECK_ERROR("negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
              "is not a non-negative integer");
  CHECK_ERROR("bad_size.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 1 2\n",
              "does not start with a vertex count");
  CHECK_ERROR("short_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n",
              "announces 4 vertices but lists 3");
  // OBJ indices are named as written, with their line: n + 1 (which CGAL's reader lets
  // through), 0, a negative one reaching before the first vertex, and one beyond int.
  CHECK_ERROR("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
              "face 0 (line 4) has vertex index 4, out of range (3 vertices)");
  CHECK_ERROR("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 0 3 4\n",
              "face 0 (line 5) has vertex index 0, out of range (OBJ counts vertices from 1)");
  CHECK_ERROR("negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -7\n",
              "face 0 (line 4) has vertex index -7, out of range (it counts back from the 3 "
              "vertices before it)");
  CHECK_ERROR("beyond_int.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 4294967300\n",
              "face 0 (line 5) has vertex index 4294967300, out of range (4 vertices)");
  // a file CGAL's reader reads (a "vp" line is not plain OBJ): the same names
  CHECK_ERROR("zero_not_plain.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvp 1\nf 0 1 2\n",
              "face 0 (line 5) has vertex index 0, out of range (OBJ counts vertices from 1)");
  CHECK_ERROR("short_vertex.obj", "v 1 1\n", "vertex 0 (line 1) has 2 coordinates, not 3");
  // counts beyond int are bounded by the bytes, as any other
  CHECK_ERROR("faces_2e31.off", "OFF\n3 2147483648 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
              "announces 3 vertices and 2147483648 faces, more than the remaining");
  CHECK_ERROR("count_20_digits.off", "OFF\n99999999999999999999 1 0\n0 0 0\n",
              "announces 18446744073709551615 vertices");
  CHECK_ERROR("gzip.off", std::string("\x1f\x8b\x08\x00", 4) + "OFF",
              "not a valid OFF file: the file is gzip-compressed; decompress it first (gunzip)");
  CHECK_ERROR("cr_only.ply", "ply\rformat ascii 1.0\relement vertex 0\rend_header\r",
              "its lines end in CR alone (classic Mac OS line ends); PLY needs LF or CRLF");
  CHECK_ERROR("nan_ascii.stl",
              "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 nan 0\n"
              "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n",
              "not a valid STL file: NaN coordinate, line 5");
  CHECK_ERROR("tiny.off", "OFF\n3 1 0\n0 0 0\n1e-120 0 0\n0 1e-120 0\n3 0 1 2\n",
              "the mesh is 1e-120 across (its bounding box's longest side), below the supported "
              "size 1e-100 (rescale the mesh)");
  CHECK_ERROR("no_faces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "no faces");
  CHECK_ERROR("no_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces");
  CHECK_ERROR("degenerate.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0 1\n2 1 2\n",
              "every face is degenerate (2 faces with fewer than 3 distinct vertices)");
  CHECK_ERROR("collinear.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n",
              "every face has zero area (1 face with collinear vertices)");
  CHECK_ERROR("binary.off", "OFF BINARY\n", "binary OFF");
  CHECK_ERROR("homogeneous.off", "4OFF\n3 1 0\n0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n",
              "homogeneous");
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_ply_errors) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  BOOST_CHECK(error_of("ok.ply", header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").empty());
  CHECK_ERROR("nan.ply", header + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "vertex 1 y is NaN");
  CHECK_ERROR("truncated.ply", header + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n",
              "the data ends inside face 0");
  CHECK_ERROR("range.ply", header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n",
              "face 0 has vertex index 5, out of range");
  // the header takes lines 1 to 9: the messages count the data's lines from 10
  CHECK_ERROR("word.ply", header + "0 0 0\n1 abc 0\n0 1 0\n3 0 1 2\n",
              "vertex 1 y: 'abc' is not a number, line 11");
  CHECK_ERROR("index.ply", header + "0 0 0\n1 0 0\n0 1 0\n\n\n3 0 1 2.5\n",
              "face 0 vertex_indices: '2.5' is not a int, line 15");
  CHECK_ERROR("length.ply", header + "0 0 0\n1 0 0\n0 1 0\n256 0 1 2\n",
              "face 0 vertex_indices length: '256' is not a uchar, line 13");
  CHECK_ERROR("property_first.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n",
              "'property' before any 'element'");
  CHECK_ERROR("no_x.ply",
              "ply\nformat ascii 1.0\nelement vertex 1\nproperty int x\nend_header\n1\n",
              "needs a float or double property 'x'");
  CHECK_ERROR("empty_element.ply",
              "ply\nformat ascii 1.0\nelement vertex 999999999999\nend_header\n",
              "has no properties");
  // A binary list of 2^31-1 entries would make CGAL allocate 8 GiB.
  std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
                       "property float y\nproperty float z\nelement face 1\n"
                       "property list int int vertex_indices\nend_header\n";
  binary += std::string("\xff\xff\xff\x7f", 4);
  CHECK_ERROR("huge_list.ply", binary,
              "has a list of length 2147483647, beyond the end of the file");
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_single_triangle) {
  Loaded l = load("one.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  BOOST_CHECK_EQUAL(num_faces(l.mesh), 1u);
  BOOST_CHECK_EQUAL(num_vertices(l.mesh), 3u);
  BOOST_CHECK(l.map == std::vector<std::size_t>({0}));
  BOOST_CHECK(l.report.empty());
  BOOST_CHECK_EQUAL(l.report.summary(), "no repairs");
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_clean_mesh_is_identity) {
  Loaded l = load("tet.off", tetrahedron);
  BOOST_CHECK_EQUAL(num_faces(l.mesh), 4u);
  BOOST_CHECK(l.map == std::vector<std::size_t>({0, 1, 2, 3}));
  BOOST_CHECK(l.report.empty());
  BOOST_CHECK(CGAL::is_closed(l.mesh));
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_isolated_vertices) {
  Loaded l = load("isolated.off",
                  "OFF\n6 4 0\n" + tetrahedron_vertices + "5 5 5\n6 6 6\n" + tetrahedron_faces);
  BOOST_CHECK_EQUAL(num_vertices(l.mesh), 4u);
  BOOST_CHECK_EQUAL(l.report.removed_isolated_vertices, 2u);
  BOOST_CHECK(l.report.actions == std::vector<std::string>({"removed 2 vertices used by no face"}));
  BOOST_CHECK(l.map == std::vector<std::size_t>({0, 1, 2, 3}));
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_quads) {
  // A unit cube of 6 quads, with a triangle in the middle of the list.
  const std::string cube =
      "OFF\n8 7 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
      "4 0 3 2 1\n4 4 5 6 7\n3 0 1 5\n3 0 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  Loaded l = load("cube.off", cube);
  BOOST_CHECK_EQUAL(num_faces(l.mesh), 12u);
  BOOST_CHECK_EQUAL(l.report.triangulated_faces, 5u);
  BOOST_CHECK_EQUAL(l.report.triangles_from_polygons, 10u);
  BOOST_CHECK(l.report.actions ==
              std::vector<std::string>({"triangulated 5 non-triangle faces into 10 triangles"}));
  BOOST_CHECK(l.map == std::vector<std::size_t>({0, 2, 4, 5, 6, 8, 10}));
  BOOST_CHECK(CGAL::is_closed(l.mesh));
  BOOST_CHECK_EQUAL(l.report.reversed_faces, 0u);
  // each quad's first triangle lies in the quad's plane
  for (std::size_t f : {0, 1}) {
    double z = f == 0 ? 0 : 1;
    for (const std::vector<double> &c : corners(l.mesh, l.map[f]))
      BOOST_CHECK_EQUAL(c[2], z);
  }
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_non_convex_polygon) {
  // an L-shaped hexagon: a fan from vertex 0 would leave the polygon; CGAL's CDT does not.
  Loaded l =
      load("ell.off", "OFF\n6 1 0\n0 0 0\n2 0 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n6 0 1 2 3 4 5\n");
  BOOST_CHECK_EQUAL(num_faces(l.mesh), 4u);
  double area = 0;
  for (Mesh::Face_index f : l.mesh.faces())
    area += CGAL::Polygon_mesh_processing::face_area(f, l.mesh);
  BOOST_CHECK_CLOSE(area, 3.0, 1e-9);
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_duplicates_map_to_twin) {
  // faces: t0, t1, t0 again, t0 reversed, t1 rotated, t2, t3
  const std::string soup = "OFF\n4 7 0\n" + tetrahedron_vertices +
                           "3 0 2 1\n3 0 1 3\n3 0 2 1\n3 1 2 0\n3 3 0 1\n3 1 2 3\n3 0 3 2\n";
  Loaded l = load("dup.off", soup);
  BOOST_CHECK_EQUAL(num_faces(l.mesh), 4u);
  BOOST_CHECK_EQUAL(l.report.removed_duplicate_faces, 3u);
  BOOST_CHECK(l.map == std::vector<std::size_t>({0, 1, 0, 0, 1, 2, 3}));
  BOOST_CHECK(l.report.actions ==
              std::vector<std::string>(
                  {"removed 3 duplicate faces (same vertices as an earlier face), each "
                   "labelled like its twin"}));
  BOOST_CHECK(CGAL::is_closed(l.mesh));
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_degenerate_faces_map_to_neighbours) {
  // 0: (0,0,1) shares edge 0-1 with t0 and t1 -> the lowest, 0; 1: t0; 2: (2 2 2) shares
  // vertex 2 with t0, t2, t3 -> 0; 3: t1; 4: a 2-gon on vertex 4, used by no kept face -> 0;
  // 5: t2; 6: pinched (3 0 3 1) shares edge 3-0 with t1, t3 and 3-1 with t1, t2 -> 1; 7: t3.
  const std::string soup =
      "OFF\n5 8 0\n" + tetrahedron_vertices + "9 9 9\n" +
      "3 0 0 1\n3 0 2 1\n3 2 2 2\n3 0 1 3\n2 4 4\n3 1 2 3\n4 3 0 3 1\n3 0 3 2\n";
  Loaded l = load("degenerate.off", soup);
  BOOST_CHECK_EQUAL(num_faces(l.mesh), 4u);
  BOOST_CHECK_EQUAL(l.report.dropped_degenerate_faces, 4u);
  BOOST_CHECK_EQUAL(l.report.removed_isolated_vertices, 1u);
  BOOST_CHECK(l.map == std::vector<std::size_t>({0, 0, 0, 1, 0, 2, 1, 3}));
  BOOST_CHECK_EQUAL(l.report.actions.size(), 2u);
  BOOST_CHECK(contains(l.report.actions[0], "dropped 4 degenerate faces"));
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_map_follows_geometry) {
  // Duplicates, a quad, a degenerate face and a merged vertex together; every kept input
  // triangle must map to a mesh face with its own corners.
  const std::string soup =
      "OFF\n7 8 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n1 0 0\n2 2 2\n"
      "3 0 1 4\n4 0 3 2 1\n3 5 2 4\n3 1 4 0\n3 2 3 4\n3 6 6 6\n3 3 0 4\n3 2 3 4\n";
  Loaded l = load("mixed.off", soup);
  BOOST_CHECK_EQUAL(l.report.merged_duplicate_vertices, 1u);
  BOOST_CHECK_EQUAL(l.report.removed_duplicate_faces, 2u);
  BOOST_CHECK_EQUAL(l.report.dropped_degenerate_faces, 1u);
  BOOST_CHECK_EQUAL(l.report.triangulated_faces, 1u);
  BOOST_CHECK_EQUAL(num_faces(l.mesh), 6u);
  BOOST_CHECK(CGAL::is_closed(l.mesh));
  const std::vector<std::set<std::vector<double>>> expected = {
      {{0, 0, 0}, {1, 0, 0}, {0.5, 0.5, 1}}, {},
      {{1, 0, 0}, {1, 1, 0}, {0.5, 0.5, 1}}, {{0, 0, 0}, {1, 0, 0}, {0.5, 0.5, 1}},
      {{1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}}, {},
      {{0, 1, 0}, {0, 0, 0}, {0.5, 0.5, 1}}, {{1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}}};
  BOOST_REQUIRE_EQUAL(l.map.size(), 8u);
  for (std::size_t k = 0; k < expected.size(); ++k)
    if (!expected[k].empty())
      BOOST_CHECK(corners(l.mesh, l.map[k]) == expected[k]);
  BOOST_CHECK_EQUAL(l.map[5], 0u); // vertex 6 is used by no kept face
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_zero_area_faces_are_counted) {
  // a flat square split with a needle: vertex 4 lies on edge 0-1, so (0,4,1) has zero area.
  Loaded l = load("needle.off", "OFF\n5 4 0\n0 0 0\n2 0 0\n2 2 0\n0 2 0\n1 0 0\n"
                                "3 0 4 1\n3 0 1 2\n3 0 2 3\n3 1 4 0\n");
  BOOST_CHECK_EQUAL(l.report.zero_area_faces, 1u);
  BOOST_CHECK_EQUAL(l.report.removed_duplicate_faces, 1u);
  BOOST_CHECK(contains(l.report.summary(), "kept 1 zero-area face (collinear vertices)"));
  BOOST_CHECK(l.map == std::vector<std::size_t>({0, 1, 2, 0}));
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_non_manifold_and_orientation) {
  // two tetrahedra touching at vertex 0 (pinched), the second with one face flipped.
  const std::string soup = "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n" +
                           tetrahedron_faces + "3 0 4 5\n3 0 6 4\n3 0 5 6\n3 4 5 6\n";
  Loaded l = load("bowtie.off", soup);
  BOOST_CHECK_EQUAL(num_faces(l.mesh), 8u);
  BOOST_CHECK_EQUAL(num_vertices(l.mesh), 8u);
  BOOST_CHECK_EQUAL(l.report.non_manifold_vertices, 1u);
  BOOST_CHECK_EQUAL(l.report.added_vertex_copies, 1u);
  BOOST_CHECK_EQUAL(l.report.reversed_faces, 1u);
  BOOST_CHECK(l.report.actions ==
              std::vector<std::string>({"reversed 1 face to orient each component consistently",
                                        "split 1 non-manifold vertex, adding 1 vertex copy"}));
  BOOST_CHECK(l.map == std::vector<std::size_t>({0, 1, 2, 3, 4, 5, 6, 7}));
  BOOST_CHECK(CGAL::is_closed(l.mesh));
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_crlf_and_variants) {
  std::string crlf;
  for (char c : tetrahedron)
    crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  Loaded off = load("crlf.off", crlf);
  BOOST_CHECK_EQUAL(num_faces(off.mesh), 4u);
  BOOST_CHECK(off.report.empty());
  Loaded obj = load("crlf.obj", "# comment\r\nv 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nv 0 0 1\r\n"
                                "f 1 3 2\r\nf 1 2 4\r\nf 2 3 4\r\nf 1 4 3\r\n");
  BOOST_CHECK_EQUAL(num_faces(obj.mesh), 4u);
  BOOST_CHECK(obj.report.empty());
  // colours and comments are ignored
  Loaded coff = load("colors.off", "COFF\n# comment\n4 4 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
                                   "0 1 0 0 0 255 255\n0 0 1 9 9 9 255\n" +
                                       tetrahedron_faces);
  BOOST_CHECK_EQUAL(num_faces(coff.mesh), 4u);
  BOOST_CHECK(coff.report.empty());
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_stream_formats) {
  Mesh mesh;
  std::istringstream ply(
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
      "property double z\nelement face 2\nproperty list uchar int vertex_indices\n"
      "end_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n3 0 0 1\n");
  msseg::io::Mesh_repair_report report =
      msseg::io::read_triangle_mesh_with_repair(ply, "PLY", mesh);
  BOOST_CHECK_EQUAL(num_faces(mesh), 2u);
  BOOST_CHECK(report.input_face_to_face == std::vector<std::size_t>({0, 0}));
  BOOST_CHECK_EQUAL(report.triangulated_faces, 1u);
  BOOST_CHECK_EQUAL(report.dropped_degenerate_faces, 1u);

  // binary little endian: one triangle
  std::string bin = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                    "property float y\nproperty float z\nelement face 1\n"
                    "property list uchar int vertex_indices\nend_header\n";
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  bin.append(reinterpret_cast<const char *>(xyz), sizeof xyz);
  bin += '\x03';
  const std::int32_t ids[3] = {0, 1, 2};
  bin.append(reinterpret_cast<const char *>(ids), sizeof ids);
  std::istringstream binary(bin);
  report = msseg::io::read_triangle_mesh_with_repair(binary, ".ply", mesh);
  BOOST_CHECK_EQUAL(num_faces(mesh), 1u);
  BOOST_CHECK(report.empty());

  std::istringstream off(tetrahedron);
  BOOST_CHECK_THROW(msseg::io::read_triangle_mesh_with_repair(off, "gltf", mesh),
                    msseg::io::Input_error);
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_polyhedron) {
  Temp_dir dir;
  const std::string soup = "OFF\n4 6 0\n" + tetrahedron_vertices +
                           "3 0 2 1\n3 0 0 3\n3 0 1 3\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
  Polyhedron polyhedron;
  const msseg::io::Mesh_repair_report report =
      msseg::io::read_triangle_mesh_with_repair(dir.write("p.off", soup), polyhedron);
  BOOST_CHECK_EQUAL(num_faces(polyhedron), 4u);
  BOOST_CHECK(report.input_face_to_face == std::vector<std::size_t>({0, 1, 1, 1, 2, 3}));
  // faces(polyhedron) is in insertion order: face 2 is the soup's (1 2 3)
  auto f = std::next(faces(polyhedron).begin(), 2);
  std::set<double> sum;
  for (auto v : vertices_around_face(halfedge(*f, polyhedron), polyhedron))
    sum.insert(v->point().x() + 2 * v->point().y() + 4 * v->point().z());
  BOOST_CHECK(sum == std::set<double>({1, 2, 4}));
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_coordinates_read_exactly) {
  // Decimal forms that 6, 15 or 17 significant digits, or a reader that is not correctly
  // rounded, get wrong: the compiler's conversion of the same literals is the reference.
  const std::vector<std::string> text = {"0.1",
                                         "0.30000000000000004",
                                         "1.23456789e-7",
                                         "1000000.123456789",
                                         "2.2250738585072011e-308",
                                         "4.9e-324",
                                         "9007199254740993",
                                         "1",
                                         "1e-400",
                                         "-0.0",
                                         ".7",
                                         "123456.7890123e+2"};
  const std::vector<double> value = {0.1,
                                     0.30000000000000004,
                                     1.23456789e-7,
                                     1000000.123456789,
                                     2.2250738585072011e-308,
                                     4.9e-324,
                                     9007199254740993.0,
                                     1,
                                     0,
                                     -0.0,
                                     .7,
                                     123456.7890123e+2};
  std::string off_vertices, obj_vertices;
  for (std::size_t v = 0; v < 4; ++v) {
    const std::string xyz = text[3 * v] + " " + text[3 * v + 1] + " " + text[3 * v + 2] + "\n";
    off_vertices += xyz;
    obj_vertices += "v " + xyz;
  }
  const std::string obj_faces = "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";
  // OFF; plain OBJ (msseg's parser); OBJ with a line only CGAL's reader knows ("bevel")
  for (const Loaded &l : {load("exact.off", "OFF\n4 4 0\n" + off_vertices + tetrahedron_faces),
                          load("exact.obj", obj_vertices + obj_faces),
                          load("exact_cgal.obj", "bevel off\n" + obj_vertices + obj_faces)}) {
    BOOST_REQUIRE_EQUAL(num_vertices(l.mesh), 4u);
    for (std::size_t v = 0; v < 4; ++v)
      for (int c = 0; c < 3; ++c) {
        const double read = l.mesh.point(Mesh::Vertex_index(v))[c];
        BOOST_TEST_INFO("vertex " << v << " coordinate " << c);
        BOOST_CHECK(read == value[3 * v + c] &&
                    std::signbit(read) == std::signbit(value[3 * v + c]));
      }
  }
}

BOOST_AUTO_TEST_CASE(read_triangle_mesh_with_repair_obj_face_read_like_cgal) {
  // CGAL's reader takes an index, then skips to the next space: "1\t2\t3" is the single index
  // 1, so that face is degenerate. A faster parser must not read three indices there.
  const Loaded l = load("tabs.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                    "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 1\t4\t3\n");
  BOOST_CHECK_EQUAL(num_faces(l.mesh), 3u);
  BOOST_CHECK_EQUAL(l.report.dropped_degenerate_faces, 1u);
  // with spaces, "/vt/vn" parts and a relative index, the same face is read in full
  const Loaded full = load("slashes.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                          "f 1/1/1 3//2 2\nf 1 2 4\nf 2 3 4\nf -4  4/2 3\r\n");
  BOOST_CHECK_EQUAL(num_faces(full.mesh), 4u);
  BOOST_CHECK(full.report.empty());
}

namespace {

enum class Ply_format { ascii, little_endian, big_endian };

/// PLY data as a test writes it: each value in the format and the declared type. ASCII
/// floating-point values get 17 digits, so that a float property reads back only through
/// `strtof` as CGAL reads it.
struct Ply_data {
  Ply_format format;
  std::string bytes;

  void value(const std::string &type, double v) {
    if (format == Ply_format::ascii) {
      char text[40];
      if (msseg::io::internal::ply_is_float(type))
        std::snprintf(text, sizeof text, "%.17g ", v);
      else
        std::snprintf(text, sizeof text, "%lld ", static_cast<long long>(v));
      bytes += text;
      return;
    }
    const std::size_t size = msseg::io::internal::ply_type_size(type);
    unsigned char raw[8] = {0};
    if (size == 4 && msseg::io::internal::ply_is_float(type)) {
      const float f = static_cast<float>(v);
      std::memcpy(raw, &f, 4);
    } else if (size == 8) {
      std::memcpy(raw, &v, 8);
    } else {
      const std::uint64_t u = static_cast<std::uint64_t>(static_cast<long long>(v));
      for (std::size_t b = 0; b < size; ++b)
        raw[b] = static_cast<unsigned char>(u >> (8 * b)); // least significant first
    }
    if (format == Ply_format::big_endian)
      std::reverse(raw, raw + size);
    bytes.append(reinterpret_cast<const char *>(raw), size);
  }
  void end_item() {
    if (format == Ply_format::ascii)
      bytes += '\n';
  }
};

std::string ply_format_line(Ply_format format) {
  return format == Ply_format::ascii           ? "format ascii 1.0\n"
         : format == Ply_format::little_endian ? "format binary_little_endian 1.0\n"
                                               : "format binary_big_endian 1.0\n";
}

struct Soup {
  bool ok = false;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
};

Soup msseg_soup(const std::string &bytes) {
  Soup soup;
  soup.ok = msseg::io::internal::parse_PLY_bytes(bytes, soup.points, soup.polygons);
  return soup;
}

/// the reference: CGAL 5.5's reader, on bytes the check accepts.
Soup cgal_soup(const std::string &bytes) {
  msseg::io::internal::check_PLY_bytes(bytes);
  Soup soup;
  std::istringstream in(bytes, std::ios::in | std::ios::binary);
  soup.ok = CGAL::IO::read_PLY(in, soup.points, soup.polygons, CGAL::parameters::verbose(false));
  return soup;
}

/// whether two reads are the same: both failed (what a failed read leaves is not used), or
/// both read the same soup, every coordinate bit for bit.
bool same_soup(const Soup &a, const Soup &b) {
  if (!a.ok || !b.ok)
    return a.ok == b.ok;
  if (a.polygons != b.polygons || a.points.size() != b.points.size())
    return false;
  for (std::size_t v = 0; v < a.points.size(); ++v)
    for (int c = 0; c < 3; ++c) {
      const double x = a.points[v][c], y = b.points[v][c];
      if (std::memcmp(&x, &y, sizeof x) != 0)
        return false;
    }
  return true;
}

/// a box [0, 0.1] x [0, 1/3] x [0, 2/3] (values a float does not hold), its six faces as
/// quads, plus a pentagon over the bottom face; the corners' order is the usual bit order.
const std::vector<std::vector<std::size_t>> box_polygons = {
    {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},   {2, 6, 7, 3},
    {0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 3, 2, 0}};

double box_coordinate(std::size_t v, int c) {
  const double size[3] = {0.1, 1.0 / 3, 2.0 / 3};
  return (v >> c) & 1 ? size[c] : 0.0;
}

/// where the test puts the vertex properties other than x, y, z, and an element other than
/// vertices and faces.
enum class Extra { none, before, after };

/// a PLY file of the box in `format` with coordinates of `coordinate` type, face lists of
/// `length` and `index` types, normals and colours `extra_vertex` x y z, and an `edge` element
/// (with a list) `extra_element` the faces; `face_name` and `list_name` name the face element
/// and its list.
std::string box_ply(Ply_format format, const std::string &coordinate, const std::string &length,
                    const std::string &index, Extra extra_vertex, Extra extra_element,
                    const std::string &face_name = "face",
                    const std::string &list_name = "vertex_indices") {
  std::string header = "ply\n" + ply_format_line(format) + "comment built by the test\n";
  const std::string extras = "property float nx\nproperty double ny\nproperty short nz\n"
                             "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  header += "element vertex 8\n";
  if (extra_vertex == Extra::before)
    header += extras;
  header += "property " + coordinate + " x\nproperty " + coordinate + " y\nproperty " + coordinate +
            " z\n";
  if (extra_vertex == Extra::after)
    header += extras;
  const std::string edges = "element edge 2\nproperty int vertex1\nproperty list uchar uint "
                            "path\nproperty double weight\n";
  if (extra_element == Extra::before)
    header += edges;
  header += "element " + face_name + " " + std::to_string(box_polygons.size()) +
            "\nproperty list " + length + " " + index + " " + list_name + "\nproperty uchar red\n";
  if (extra_element == Extra::after)
    header += edges;
  header += "end_header\n";
  Ply_data data{format, header};
  const auto write_extras = [&](std::size_t v) {
    for (const char *type : {"float", "double", "short", "uchar", "uchar", "uchar"})
      data.value(type, type[0] == 'u' ? 200.0 : -0.25 * static_cast<double>(v));
  };
  for (std::size_t v = 0; v < 8; ++v) {
    if (extra_vertex == Extra::before)
      write_extras(v);
    for (int c = 0; c < 3; ++c)
      data.value(coordinate, box_coordinate(v, c));
    if (extra_vertex == Extra::after)
      write_extras(v);
    data.end_item();
  }
  const auto write_edges = [&] {
    for (std::size_t e = 0; e < 2; ++e) {
      data.value("int", -7);
      data.value("uchar", 3);
      for (std::size_t j = 0; j < 3; ++j)
        data.value("uint", 4000000000.0);
      data.value("double", 1e300);
      data.end_item();
    }
  };
  if (extra_element == Extra::before)
    write_edges();
  for (const std::vector<std::size_t> &polygon : box_polygons) {
    data.value(length, static_cast<double>(polygon.size()));
    for (std::size_t corner : polygon)
      data.value(index, static_cast<double>(corner));
    data.value("uchar", 17);
    data.end_item();
  }
  if (extra_element == Extra::after)
    write_edges();
  return data.bytes;
}

} // namespace

BOOST_AUTO_TEST_CASE(parse_PLY_bytes_reads_what_CGAL_reads) {
  // every layout of the box: both soups equal, and equal to the box itself
  const std::vector<std::pair<std::string, std::string>> lists = {
      {"uchar", "int"}, {"uchar", "uint"}, {"int", "int"}, {"int", "uint32"}, {"ushort", "int32"}};
  std::size_t files = 0;
  for (Ply_format format : {Ply_format::ascii, Ply_format::little_endian, Ply_format::big_endian})
    for (const std::string coordinate : {"float", "double"})
      for (const auto &list : lists)
        for (Extra extra_vertex : {Extra::none, Extra::before, Extra::after})
          for (Extra extra_element : {Extra::none, Extra::before, Extra::after}) {
            const std::string bytes =
                box_ply(format, coordinate, list.first, list.second, extra_vertex, extra_element);
            const Soup ours = msseg_soup(bytes), cgal = cgal_soup(bytes);
            BOOST_TEST_INFO("format " << int(format) << ", " << coordinate << ", list "
                                      << list.first << " " << list.second << ", extras "
                                      << int(extra_vertex) << " " << int(extra_element));
            BOOST_CHECK(same_soup(ours, cgal));
            BOOST_REQUIRE(ours.ok);
            BOOST_CHECK(ours.polygons == box_polygons);
            BOOST_REQUIRE_EQUAL(ours.points.size(), 8u);
            bool box = true;
            for (std::size_t v = 0; v < 8; ++v)
              for (int c = 0; c < 3; ++c) {
                const double exact = box_coordinate(v, c);
                box =
                    box && ours.points[v][c] ==
                               (coordinate == "float" ? static_cast<double>(float(exact)) : exact);
              }
            BOOST_CHECK(box);
            ++files;
          }
  BOOST_CHECK_EQUAL(files, 3u * 2 * 5 * 3 * 3);

  // the whole read: the box's six quads make 12 triangles; the pentagon (the bottom quad's
  // corners, then vertex 0 again) adds none, its triangles repeating the bottom's or degenerate
  for (Ply_format format : {Ply_format::ascii, Ply_format::little_endian, Ply_format::big_endian}) {
    const Loaded l =
        load("box.ply", box_ply(format, "double", "uchar", "int", Extra::after, Extra::before));
    BOOST_CHECK_EQUAL(num_vertices(l.mesh), 8u);
    BOOST_CHECK_EQUAL(num_faces(l.mesh), 12u);
    BOOST_CHECK_EQUAL(l.map.size(), box_polygons.size());
  }
}

BOOST_AUTO_TEST_CASE(parse_PLY_bytes_takes_what_CGAL_takes) {
  using msseg::io::internal::parse_PLY_bytes;
  const auto both = [](const std::string &bytes) {
    const Soup ours = msseg_soup(bytes), cgal = cgal_soup(bytes);
    BOOST_TEST_INFO("ok " << ours.ok << " " << cgal.ok << ", points " << ours.points.size() << " "
                          << cgal.points.size() << ", polygons " << ours.polygons.size() << " "
                          << cgal.polygons.size());
    BOOST_CHECK(same_soup(ours, cgal));
    return ours;
  };
  for (Ply_format format : {Ply_format::ascii, Ply_format::little_endian, Ply_format::big_endian}) {
    BOOST_TEST_INFO("format " << int(format));
    // the other names CGAL knows: faces, vertex_index
    BOOST_CHECK(both(box_ply(format, "float", "uchar", "int", Extra::none, Extra::none, "faces",
                             "vertex_index"))
                    .polygons == box_polygons);
    // a face list of another index type is not read: CGAL fails, even on a mesh otherwise fine
    BOOST_CHECK(!both(box_ply(format, "float", "uchar", "short", Extra::none, Extra::none)).ok);
    BOOST_CHECK(
        !both(box_ply(format, "float", "uchar", "int", Extra::none, Extra::none, "face", "corners"))
             .ok);
    // the same list under another element's name is another element, ignored
    const Soup tiles =
        both(box_ply(format, "float", "uchar", "int", Extra::none, Extra::none, "tile"));
    BOOST_CHECK(tiles.ok && tiles.polygons.empty() && tiles.points.size() == 8);
  }
  const std::string vertex = "element vertex 3\nproperty double x\nproperty double y\n"
                             "property double z\n";
  const std::string ascii = "ply\nformat ascii 1.0\n";
  // an int index of -1 is sign extended, as CGAL's std::size_t(int32) does: out of range
  const std::string negative = ascii + vertex +
                               "element face 1\nproperty list uchar int vertex_indices\n"
                               "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n";
  BOOST_CHECK(both(negative).polygons ==
              std::vector<std::vector<std::size_t>>({{0, 1, static_cast<std::size_t>(-1)}}));
  CHECK_ERROR("negative.ply", negative, "face 0 has vertex index -1, out of range (3 vertices)");
  // a float beyond float's range fails CGAL's operator>> (a double would read it)
  const std::string big_float = ascii +
                                "element vertex 1\nproperty float x\nproperty float y\n"
                                "property double z\nelement face 0\nproperty list uchar int "
                                "vertex_indices\nend_header\n0 1e39 1e39\n";
  BOOST_CHECK(!both(big_float).ok);
  CHECK_ERROR("big_float.ply", big_float, "not a valid PLY file (CGAL's reader failed)");
  // a float below its range reads as 0; "+1" is a number; a second x is not the coordinate
  const Soup small =
      both(ascii + "element vertex 1\nproperty float x\nproperty float y\n"
                   "property double z\nproperty float x\nend_header\n1e-50 +1 1e-50 7\n");
  BOOST_CHECK(small.ok && small.points == std::vector<Point>({Point(0, 1, 1e-50)}));
  // two vertex elements append their points; the first word of line 1 must be "ply"
  const Soup twice = both(ascii + vertex + vertex +
                          "end_header\n0 0 0\n1 0 0\n0 1 0\n"
                          "2 0 0\n3 0 0\n4 0 0\n");
  BOOST_CHECK(twice.ok && twice.points.size() == 6 && twice.points[5] == Point(4, 0, 0));
  BOOST_CHECK(!both("plyx\nformat ascii 1.0\n" + vertex + "end_header\n0 0 0\n1 0 0\n0 1 0\n").ok);
  // the bytes after the last element are not read
  BOOST_CHECK(both(negative + "trailing words\n").ok);
}

BOOST_AUTO_TEST_CASE(parse_PLY_bytes_hostile_binary) {
  // the walk's messages in both byte orders: a truncated vertex, a list beyond the file
  for (Ply_format format : {Ply_format::little_endian, Ply_format::big_endian}) {
    BOOST_TEST_INFO("format " << int(format));
    const std::string box = box_ply(format, "double", "uchar", "int", Extra::none, Extra::none);
    const std::size_t data = box.find("end_header\n") + 11;
    CHECK_ERROR("truncated.ply", box.substr(0, data + 2 * 24 + 20),
                "the data ends inside vertex 2 (truncated file?)");
    std::string huge = box.substr(0, data + 8 * 24);
    Ply_data length{format, ""};
    length.value("uchar", 200);
    huge += length.bytes;
    CHECK_ERROR("huge_list.ply", huge,
                "face 0 has a list of length 200, beyond the end of the file");
    // a huge count reserves nothing before the data runs out
    std::string lying = box;
    lying.replace(lying.find("element vertex 8"), 16, "element vertex 999999999999");
    CHECK_ERROR("lying.ply", lying, "the data ends inside vertex");
  }
}
