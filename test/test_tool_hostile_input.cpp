// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// `msseg segment` on hostile input (issue 6, doc/robustness.md): each case either exits with
// status 2 and one line on stderr naming the problem, or exits with 0 and the documented
// result. In every case no input file is modified (bytes compared before and after), an
// existing output is not truncated by a failed run, and the tool does not hang (each run is
// killed by timeout(1) after 120 s, which fails the test).
#define BOOST_TEST_MODULE test_tool_hostile_input
#include <boost/test/unit_test.hpp>

#include "shapes.h"
#include "tool_sandbox.h"

#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace {

const char *const tetrahedron = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

/// an octahedron-like closed mesh of 8 faces.
const char *const octahedron = "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
                               "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n"
                               "3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n";

using tool_test::Run;

std::string read_file(const fs::path &path) {
  return tool_test::Sandbox::read(path.string());
}

struct Sandbox : tool_test::Sandbox {
  Sandbox() : tool_test::Sandbox("test_tool_hostile") {}
  ~Sandbox() {
    std::error_code ec; // let the base class remove a read-only folder a test made
    fs::permissions(dir / "readonly", fs::perms::owner_all, ec);
  }

  /// runs `msseg segment ARGUMENTS`, killed after 120 s; checks the inputs are unchanged.
  Run segment(const std::string &arguments) const {
    const auto before = snapshot();
    const Run run = tool_test::Sandbox::run("segment", arguments, 120);
    BOOST_TEST(!run.timed_out, "timed out (hang?): segment " << arguments);
    BOOST_TEST(snapshot() == before, "an input file was modified by: segment " << arguments);
    return run;
  }
};

std::string quote(const std::string &path) {
  return "'" + path + "'";
}

/// exit status 2, exactly one line on stderr, starting with the subcommand's prefix and
/// containing `needle`.
void expect_error(const Run &run, const std::string &needle, const std::string &what) {
  BOOST_TEST(run.status == 2, what << ": status " << run.status << ", stderr: " << run.err);
  BOOST_TEST(!run.err.empty(), what);
  BOOST_TEST(run.err.find('\n') == run.err.size() - 1, what << ": not one line: " << run.err);
  BOOST_TEST(run.err.rfind("msseg segment: error: ", 0) == 0, what << ": " << run.err);
  BOOST_TEST(run.err.find(needle) != std::string::npos,
             what << ": expected '" << needle << "' in: " << run.err);
}

/// whether one of the repairs the statistics list contains `text`.
bool has_repair(const nlohmann::json &stats, const std::string &text) {
  for (const nlohmann::json &repair : stats["repairs"])
    if (repair.get<std::string>().find(text) != std::string::npos)
      return true;
  return false;
}

std::vector<long> read_labels(const std::string &path) {
  std::ifstream in(path);
  std::vector<long> labels;
  long l;
  while (in >> l)
    labels.push_back(l);
  return labels;
}

/// a successful run: status 0, the output mesh written, one label per input face, and the
/// statistics; returns the statistics JSON.
nlohmann::json expect_success(const Sandbox &box, const std::string &input,
                              const std::string &options, std::size_t input_faces,
                              const std::string &what) {
  const std::string out = box.out("result.ply"), labels = box.out("result.seg"),
                    stats = box.out("result.json");
  fs::remove(out);
  fs::remove(labels);
  fs::remove(stats);
  const Run run = box.segment(quote(input) + " -o " + quote(out) + " --labels " + quote(labels) +
                              " --stats " + quote(stats) + " " + options);
  BOOST_TEST(run.status == 0, what << ": status " << run.status << ", stderr: " << run.err);
  BOOST_TEST(fs::exists(out), what);
  BOOST_TEST(read_file(out).rfind("ply", 0) == 0, what);
  const std::vector<long> l = read_labels(labels);
  BOOST_TEST(l.size() == input_faces, what);
  const nlohmann::json json = Sandbox::read_json(stats);
  const double charts = json["charts"].get<double>();
  for (long x : l)
    BOOST_TEST((x >= 0 && x < charts), what << ": label " << x << " of " << charts << " charts");
  BOOST_TEST(json["stop_reason"].get<std::string>() != "", what);
  BOOST_TEST(json["stop_reason"].get<std::string>() != "not run", what);
  // Resident memory includes at least the pages of the 2.5 MB binary that ran.
  BOOST_TEST(json["peak_resident_megabytes"].get<double>() > 1., what);
  return json;
}

/// A file that loading must refuse, and a word the error names.
struct Malformed_file {
  std::string name, bytes, needle;
};

std::vector<Malformed_file> malformed_files() {
  std::mt19937 rng(6);
  std::string garbage(4096, '\0');
  for (char &c : garbage)
    c = char(rng() & 0xff);
  const std::string tet(tetrahedron);
  return {
      {"empty.off", "", "empty file"},
      {"empty.ply", "", "empty file"},
      {"empty.obj", "", "empty file"},
      {"empty.stl", "", "empty file"},
      {"garbage.off", garbage, "not a valid OFF file"},
      {"garbage.ply", garbage, "not a valid PLY file"},
      {"garbage_header.ply", "ply\n" + garbage, "not a valid PLY file"},
      {"garbage.obj", garbage, "OBJ"},
      {"garbage.stl", garbage, "STL"},
      {"text.off", "this is not a mesh\n", "not a valid OFF file"},
      {"truncated.off", tet.substr(0, 40), "truncated"},
      {"truncated_vertices.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n", "truncated"},
      {"truncated_face.off", tet.substr(0, tet.size() - 4), "announces 3 vertices but lists 1"},
      {"huge_counts.off", "OFF\n2000000000 2000000000 0\n0 0 0\n", "truncated"},
      {"truncated.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float "
       "y\n"
       "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" +
           std::string(20, '\0'),
       "truncated"},
      {"nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", "NaN"},
      {"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "NaN"},
      {"nan.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
       "float z\n"
       "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n0 nan 0\n0 1 "
       "0\n3 0 1 2\n",
       "NaN"},
      {"inf.off", "OFF\n3 1 0\n0 0 0\ninf 0 0\n0 1 0\n3 0 1 2\n", "infinite"},
      {"minus_inf.off", "OFF\n3 1 0\n0 0 0\n-inf 0 0\n0 1 0\n3 0 1 2\n", "infinite"},
      {"overflow.off", "OFF\n3 1 0\n0 0 0\n1e999 0 0\n0 1 0\n3 0 1 2\n", "infinite"},
      {"inf.obj", "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n", "infinite"},
      {"big.off", "OFF\n3 1 0\n0 0 0\n1e300 0 0\n0 1 0\n3 0 1 2\n",
       "beyond the supported magnitude"},
      {"big.obj", "v 0 0 0\nv 0 -1e300 0\nv 0 1 0\nf 1 2 3\n", "beyond the supported magnitude"},
      {"index_out_of_range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "out of range"},
      {"negative_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
       "not a non-negative integer"},
      {"huge_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 99999999999999999999\n",
       "non-negative integer"},
      {"index_out_of_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n",
       "has vertex index 9, out of range (3 vertices)"},
      {"index_next.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "out of range"},
      {"index_zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "out of range"},
      {"index_negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", "out of range"},
      {"index_out_of_range.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
       "float z\n"
       "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 "
       "0 1 3\n",
       "out of range"},
      {"slivers.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0.5 1e-17 0\n0.5 -1e-17 0\n3 0 1 2\n3 0 3 1\n",
       "degenerate"},
      {"no_faces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "no faces"},
      {"all_degenerate.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0 1\n3 2 2 2\n",
       "every face is degenerate"},
      {"all_collinear.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n",
       "every face has zero area"},
      {"homogeneous.off", "4OFF\n3 1 0\n0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n", "not supported"},
      {"binary.off", "OFF BINARY\n" + garbage.substr(0, 64), "not supported"},
      {"unknown.xyz", tet, "unsupported format"},
      {"noextension", tet, "no extension"},
      // issue 28: indices beyond int, index 0 named as written, in plain and other OBJ
      {"index_4294967300.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 4294967300\n",
       "face 0 (line 5) has vertex index 4294967300, out of range (4 vertices)"},
      {"index_zero_first.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 0 3 4\n",
       "face 0 (line 5) has vertex index 0, out of range (OBJ counts vertices from 1)"},
      {"index_zero_not_plain.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvp 0.5\nf 0 1 2\n",
       "face 0 (line 5) has vertex index 0, out of range (OBJ counts vertices from 1)"},
      {"index_20_digits.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n",
       "has vertex index 99999999999999999999, out of range (3 vertices)"},
      {"index_before_first.obj", "v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n",
       "has vertex index -3, out of range (it counts back from the 2 vertices before it)"},
      // issue 28: messages that say what is wrong
      {"short_vertex.obj", "v 1 1\n", "vertex 0 (line 1) has 2 coordinates, not 3"},
      {"gzip.off", std::string("\x1f\x8b\x08\x00\x00\x00\x00\x00", 8) + garbage.substr(0, 64),
       "gzip-compressed; decompress it first"},
      {"cr_only.ply",
       "ply\rformat ascii 1.0\relement vertex 3\rproperty float x\rproperty float y\rproperty "
       "float z\relement face 1\rproperty list uchar int vertex_indices\rend_header\r0 0 0\r1 0 "
       "0\r0 1 0\r3 0 1 2\r",
       "its lines end in CR alone"},
      {"faces_2e31.off", "OFF\n3 2147483648 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "announces 3 vertices and 2147483648 faces, more than the remaining"},
      {"vertices_4e9.off", "OFF\n4000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "announces 4000000000 vertices and 1 faces, more than the remaining"},
      {"nan_ascii.stl",
       "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex nan 0 0\nvertex 0 1 0\n"
       "endloop\nendfacet\nendsolid t\n",
       "NaN coordinate, line 5"},
      {"tiny.off", "OFF\n3 1 0\n0 0 0\n1e-120 0 0\n0 1e-120 0\n3 0 1 2\n",
       "the mesh is 1e-120 across (its bounding box's longest side), below the supported size "
       "1e-100 (rescale the mesh)"},
  };
}

} // namespace

BOOST_AUTO_TEST_CASE(unreadable_and_malformed_files_are_refused) {
  Sandbox box;
  for (const Malformed_file &c : malformed_files()) {
    const std::string input = box.write(c.name, c.bytes);
    // An existing output must survive a failed run untouched.
    const std::string out = box.out("kept.ply");
    std::ofstream(out, std::ios::binary) << "previous result";
    const Run run = box.segment(quote(input) + " -o " + quote(out) + " --quiet");
    expect_error(run, c.needle, c.name);
    BOOST_TEST(run.err.find(c.name) != std::string::npos,
               c.name << ": message names the file: " << run.err);
    BOOST_TEST(read_file(out) == "previous result", c.name << ": existing output modified");
  }
  // missing file, and a directory as input
  Run run =
      box.segment(quote(box.path("missing.off")) + " -o " + quote(box.out("o.ply")) + " --quiet");
  expect_error(run, "no such file", "missing input");
  fs::create_directories(box.dir / "folder.off");
  run = box.segment(quote(box.path("folder.off")) + " -o " + quote(box.out("o.ply")) + " --quiet");
  expect_error(run, "it is a directory", "directory input");
  BOOST_TEST(!fs::exists(box.out("o.ply")));
}

BOOST_AUTO_TEST_CASE(files_that_are_not_regular_are_refused_without_reading) {
  // A link to /dev/zero was read until memory ran out; a pipe with no writer would block.
  Sandbox box;
  fs::create_symlink("/dev/zero", box.dir / "zero.off");
  Run run =
      box.segment(quote(box.path("zero.off")) + " -o " + quote(box.out("z.ply")) + " --quiet");
  expect_error(run, "not a regular file (a character device)", "/dev/zero");
  BOOST_TEST_REQUIRE(mkfifo((box.dir / "pipe.off").c_str(), 0600) == 0);
  run = box.segment(quote(box.path("pipe.off")) + " -o " + quote(box.out("p.ply")) + " --quiet");
  expect_error(run, "not a regular file (a pipe)", "FIFO");
  BOOST_TEST(!fs::exists(box.out("z.ply")));
}

BOOST_AUTO_TEST_CASE(text_that_editors_leave_is_read) {
  // A UTF-8 byte order mark, and CR-only (classic Mac OS) line ends, in OFF and OBJ.
  Sandbox box;
  const std::string off(tetrahedron), obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                            "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  std::string cr_off = off, cr_obj = obj;
  std::replace(cr_off.begin(), cr_off.end(), '\n', '\r');
  std::replace(cr_obj.begin(), cr_obj.end(), '\n', '\r');
  for (const auto &[name, bytes] :
       std::vector<std::pair<std::string, std::string>>{{"bom.off", "\xef\xbb\xbf" + off},
                                                        {"bom.obj", "\xef\xbb\xbf" + obj},
                                                        {"cr.off", cr_off},
                                                        {"cr.obj", cr_obj}}) {
    const nlohmann::json json = expect_success(box, box.write(name, bytes), "--charts 2", 4, name);
    BOOST_TEST(json["faces"].get<int>() == 4, name);
    BOOST_TEST(json["repairs"].empty(), name << ": " << json.dump());
  }
}

BOOST_AUTO_TEST_CASE(fewer_charts_than_asked_say_why) {
  Sandbox box;
  const std::string tet = box.write("tetrahedron.off", tetrahedron);
  const Run run = box.segment(quote(tet) + " -o " + quote(box.out("t.ply")) + " --charts 7");
  BOOST_TEST(run.status == 0, run.err);
  BOOST_TEST(run.err.find("msseg segment: note: 4 charts, not the 7 asked: the mesh has only 4 "
                          "faces, one chart each\n") != std::string::npos,
             run.err);
  const nlohmann::json json = expect_success(box, tet, "--charts 7", 4, "--charts 7");
  BOOST_TEST(json["note"].get<std::string>() ==
                 "4 charts, not the 7 asked: the mesh has only 4 faces, one chart each",
             json.dump());
}

BOOST_AUTO_TEST_CASE(noise_charts_merged_away_are_said) {
  // A noisy shaft (five faces) asked for 16 charts: some seeds end on noise spots, whose charts
  // are merged into their neighbours (test_segment_mesh), and the run says how many.
  Sandbox box;
  shapes::Soup soup = shapes::revolved_profile(shapes::stepped_shaft_profile(), 80, 0.07);
  shapes::add_noise(soup, 0.4, 7);
  const std::string shaft =
      box.write("shaft.off", tool_test::off_text(soup.points, soup.triangles));
  const nlohmann::json json =
      expect_success(box, shaft, "--charts 16", soup.triangles.size(), "noisy shaft");
  const int charts = json["charts"].get<int>(), merged = json["removed_noise_charts"].get<int>();
  BOOST_REQUIRE(merged > 0); // else the case no longer shows the note
  BOOST_TEST(charts + merged == 16);
  const std::string merged_charts = std::to_string(merged) + (merged == 1 ? " chart" : " charts");
  const std::string into = merged == 1 ? "was merged into its" : "were merged into their";
  const std::string note = std::to_string(charts) + " charts, not the 16 asked: " + merged_charts +
                           " too small to be a face of this noisy mesh (under 20 faces and less "
                           "area than a disc of radius h_g) " +
                           into + " neighbours";
  BOOST_TEST(json["note"].get<std::string>() == note, json.dump());
  const Run run = box.segment(quote(shaft) + " -o " + quote(box.out("s.ply")) + " --charts 16");
  BOOST_TEST(run.err.find("msseg segment: note: " + note + "\n") != std::string::npos, run.err);
}

BOOST_AUTO_TEST_CASE(tiny_coordinates_give_the_labels_of_the_unscaled_mesh) {
  // Scaling by a power of two is exact, and every step of the segmentation is relative to the
  // mesh's size: 2^-300 (about 5e-91) must give the labels of the unscaled mesh, bit for bit.
  // The degeneracy test squared the cross product of the edges, which underflowed to 0 there
  // ("every face of the mesh is degenerate").
  Sandbox box;
  shapes::Soup soup = shapes::subdivided_octahedron(6);
  const std::string unscaled =
      box.write("octahedron.off", tool_test::off_text(soup.points, soup.triangles));
  for (auto &p : soup.points)
    p = shapes::Point(std::ldexp(p.x(), -300), std::ldexp(p.y(), -300), std::ldexp(p.z(), -300));
  const std::string scaled =
      box.write("tiny.off", tool_test::off_text(soup.points, soup.triangles));
  const nlohmann::json a = expect_success(box, unscaled, "--charts 6", 288, "unscaled");
  const std::string labels = read_file(box.out("result.seg"));
  const nlohmann::json b = expect_success(box, scaled, "--charts 6", 288, "scaled by 2^-300");
  BOOST_TEST(read_file(box.out("result.seg")) == labels);
  BOOST_TEST(b["degenerate_faces"].get<int>() == 0);
  BOOST_TEST(b["modes"].get<int>() == a["modes"].get<int>());
}

BOOST_AUTO_TEST_CASE(repairable_input_gives_the_documented_result) {
  Sandbox box;
  // isolated vertices: removed and reported, labels still one per input face
  const std::string isolated =
      box.write("isolated.off", "OFF\n6 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 5 5\n6 6 6\n"
                                "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  nlohmann::json json = expect_success(box, isolated, "--charts 2", 4, "isolated vertices");
  BOOST_TEST(has_repair(json, "removed 2 vertices used by no face"), json.dump());
  BOOST_TEST(json["faces"].get<double>() == 4);
  BOOST_TEST(json["charts"].get<double>() == 2);
  // the repair is reported on stderr too
  Run run = box.segment(quote(isolated) + " -o " + quote(box.out("r.ply")));
  BOOST_TEST(run.status == 0);
  BOOST_TEST(run.err.find("repaired: removed 2 vertices used by no face") != std::string::npos,
             run.err);

  // a single triangle: 1 face, 1 chart, whatever N_c asks for
  const std::string triangle =
      box.write("triangle.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  for (const char *charts : {"1", "20", "1000000"}) {
    json = expect_success(box, triangle, std::string("--charts ") + charts, 1, "single triangle");
    BOOST_TEST(json["faces"].get<double>() == 1);
    BOOST_TEST(json["charts"].get<double>() == 1);
    BOOST_TEST(json["repairs"].empty(), json.dump());
  }
  // single triangle with --hg/--hn given, literal, and without mean shift
  for (const char *options :
       {"--hg 0.5 --hn 0.5", "--literal", "--no-mean-shift", "--distance mcgim"})
    expect_success(box, triangle, options, 1, std::string("single triangle ") + options);
  // The chart cost recorded: the default, the paper's eq. 3 under --literal unless one is given
  // (by --chart-cost or its earlier name --distance).
  for (const auto &[options, distance] : std::vector<std::pair<std::string, std::string>>{
           {"", "crease-concavity"},
           {"--literal", "feature"},
           {"--chart-cost mcgim", "mcgim"},
           {"--distance auto", "auto"},
           {"--literal --chart-cost crease", "crease"},
           {"--literal --distance crease", "crease"}}) {
    json = expect_success(box, triangle, options, 1, "single triangle " + options);
    BOOST_TEST(json["parameters"]["distance"].get<std::string>() == distance, options);
  }
  const std::string to_triangle = quote(triangle) + " -o " + quote(box.out("t.ply")) + " --quiet ";
  expect_error(box.segment(to_triangle + "--chart-cost crease --distance crease"),
               "--distance is --chart-cost's earlier name: give one of them", "both names");
  expect_error(box.segment(to_triangle + "--distance creases"),
               "--chart-cost must be crease-concavity, feature, crease, mcgim or auto, not "
               "'creases'",
               "a cost by no name");

  // a triangle in OBJ, STL and PLY
  expect_success(box, box.write("triangle.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "", 1,
                 "OBJ triangle");
  expect_success(box,
                 box.write("triangle.stl",
                           "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                           "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n"),
                 "", 1, "STL triangle");
  expect_success(
      box,
      box.write("triangle.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
      "", 1, "PLY triangle");

  // a degenerate face among good ones: dropped, reported, and still labelled
  const std::string with_degenerate =
      box.write("with_degenerate.off", "OFF\n4 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                       "3 0 2 1\n3 0 1 3\n3 1 1 2\n3 0 3 2\n3 1 2 3\n");
  json = expect_success(box, with_degenerate, "--charts 4", 5, "degenerate face");
  BOOST_TEST(has_repair(json, "dropped 1 degenerate face"), json.dump());
  // a zero-area face kept among good ones
  const std::string with_zero_area =
      box.write("with_zero_area.off",
                "OFF\n5 3 0\n0 0 0\n2 0 0\n0 1 0\n1 0 0\n3 0 0\n3 0 1 2\n3 0 3 1\n3 1 3 4\n");
  json = expect_success(box, with_zero_area, "--charts 2", 3, "zero-area faces");
  BOOST_TEST(has_repair(json, "zero-area face"), json.dump());
  // quads and CRLF
  const std::string quads =
      box.write("quads_crlf.off",
                "OFF\r\n8 6 0\r\n0 0 0\r\n1 0 0\r\n1 1 0\r\n0 1 0\r\n0 0 1\r\n1 0 1\r\n1 1 1\r\n"
                "0 1 1\r\n4 0 3 2 1\r\n4 4 5 6 7\r\n4 0 1 5 4\r\n4 1 2 6 5\r\n4 2 3 7 6\r\n"
                "4 3 0 4 7\r\n");
  json = expect_success(box, quads, "--charts 6", 6, "quads with CRLF");
  BOOST_TEST(json["faces"].get<double>() == 12);
  BOOST_TEST(has_repair(json, "triangulated 6 non-triangle faces into 12 triangles"), json.dump());
}

BOOST_AUTO_TEST_CASE(automatic_chart_count) {
  // The clean octahedron's faces, each cut into 36 triangles, meet at 70.5 degrees (normals
  // 1.15 apart, above h_n = 0.3), each a patch of one eighth: eight charts, and the
  // statistics say why.
  Sandbox box;
  const shapes::Soup soup = shapes::subdivided_octahedron(6);
  const std::string octa =
      box.write("octahedron.off", tool_test::off_text(soup.points, soup.triangles));
  nlohmann::json json = expect_success(box, octa, "--charts auto", 288, "auto");
  BOOST_TEST(json["charts"].get<double>() == 8);
  BOOST_TEST(json["parameters"]["charts"].get<std::string>() == "auto");
  BOOST_TEST(json["parameters"]["max_charts"].get<double>() == 50);
  BOOST_TEST(json["chart_count"]["chosen"].get<double>() == 8);
  BOOST_TEST(json["chart_count"]["patches"].get<double>() == 8);
  // A face's inradius, 0.41, is under h_g (3 mean edges, 0.71), but the octahedron is clean
  // (its faces' inner edges join coplanar triangles): every patch of the area counts, none
  // through the rule for narrow patches that creases bound. With `--seeding paper` the depths
  // decide, and each face counts as such a patch.
  BOOST_TEST(json["chart_count"]["narrow_crease_patches"].get<double>() == 0);
  json = expect_success(box, octa, "--charts auto --seeding paper", 288, "auto, paper seeding");
  BOOST_TEST(json["charts"].get<double>() == 8);
  BOOST_TEST(json["chart_count"]["narrow_crease_patches"].get<double>() == 8);
  json = expect_success(box, octa, "--charts auto", 288, "auto");
  BOOST_TEST(json["chart_count"]["smallest_counted_share"].get<double>() == 0.125,
             boost::test_tools::tolerance(1e-9));
  BOOST_TEST(json["chart_count"]["feature_threshold"].get<double>() == 0.3);
  json = expect_success(box, octa, "--charts auto --max-charts 3", 288, "auto, at most 3");
  BOOST_TEST(json["charts"].get<double>() == 3);
  BOOST_TEST(json["chart_count"]["counted_patches"].get<double>() == 8);
  json = expect_success(box, octa, "--charts 8", 288, "fixed");
  BOOST_TEST(!json.contains("chart_count"));
  BOOST_TEST(json["parameters"]["charts"].get<double>() == 8);

  const std::string base = quote(octa) + " -o " + quote(box.out("o.ply")) + " --quiet ";
  const std::pair<const char *, const char *> refused[] = {
      {"--charts auto --max-charts 0", "--max-charts must be at least 1"},
      {"--charts auto --max-charts -2", "--max-charts must be a non-negative integer"},
      {"--charts 5 --max-charts 5", "--max-charts and --patch-share need --charts auto"},
      {"--patch-share 0.5", "need --charts auto"},
      {"--charts auto --patch-share 0", "--patch-share must be in (0, 1]"},
      {"--charts auto --patch-share 1.5", "--patch-share must be in (0, 1]"},
      {"--charts AUTO", "--charts must be a positive integer or 'auto', not 'AUTO'"},
      {"--charts 3x", "--charts must be a positive integer or 'auto', not '3x'"}};
  for (const auto &[options, needle] : refused)
    expect_error(box.segment(base + options), needle, options);
}

BOOST_AUTO_TEST_CASE(chart_counts_at_the_extremes) {
  Sandbox box;
  const std::string octa = box.write("octahedron.off", octahedron);
  Run run = box.segment(quote(octa) + " -o " + quote(box.out("o.ply")) + " --charts 0 --quiet");
  expect_error(run, "--charts must be at least 1", "N_c = 0");
  run = box.segment(quote(octa) + " -o " + quote(box.out("o.ply")) + " --charts -3 --quiet");
  expect_error(run, "charts", "N_c = -3");
  run = box.segment(quote(octa) + " -o " + quote(box.out("o.ply")) + " --charts many --quiet");
  expect_error(run, "charts", "N_c = many");
  // Boost.Program_options wraps negative values of unsigned options: they must be refused,
  // in every spelling; and thread counts TBB cannot create (it hung or threw bad_alloc).
  for (const char *option :
       {"--charts -3", "--charts=-3", "-n -3", "-n-3", "--seed -1", "--threads -1",
        "--max-iterations -1", "--charts 99999999999999999999999"}) {
    run = box.segment(quote(octa) + " -o " + quote(box.out("o.ply")) + " " + option + " --quiet");
    expect_error(
        run, std::string(option).find("-n") == 0 ? "--charts" : std::string(option).substr(0, 7),
        option);
  }
  for (const char *option : {"--threads 4097", "--threads 2147483648", "--threads 4294967295"}) {
    run = box.segment(quote(octa) + " -o " + quote(box.out("o.ply")) + " " + option + " --quiet");
    expect_error(run, "--threads must be at most", option);
  }
  expect_success(box, octa, "--threads 1 --charts 3", 8, "one thread");
  expect_success(box, octa, "--threads 64 --charts 3", 8, "64 threads");
  // no Lloyd iteration allowed after the paper's seeding iterations: stops at the limit, still
  // with every chart (feature seeding places every seed at once, and this octahedron settles)
  nlohmann::json limit_json =
      expect_success(box, octa, "--max-iterations 0 --charts 4 --seeding paper", 8, "limit 0");
  BOOST_TEST(limit_json["charts"].get<double>() == 4);
  BOOST_TEST(limit_json["stop_reason"].get<std::string>() == "limit");
  limit_json = expect_success(box, octa, "--max-iterations 1 --charts 4 --literal", 8, "limit 1");
  BOOST_TEST(limit_json["charts"].get<double>() == 4);
  BOOST_TEST(!fs::exists(box.out("o.ply")));

  // N_c greater than the number of faces: one chart per face
  for (const char *charts : {"8", "9", "1000", "18446744073709551615"}) {
    const nlohmann::json json = expect_success(box, octa, std::string("--charts ") + charts, 8,
                                               std::string("N_c = ") + charts);
    BOOST_TEST(json["charts"].get<double>() == 8, charts);
  }
  // N_c smaller than the number of connected components: one chart per component
  std::string two = "OFF\n12 16 0\n";
  for (int shift : {0, 5})
    for (const char *p : {"1 0 0", "-1 0 0", "0 1 0", "0 -1 0", "0 0 1", "0 0 -1"}) {
      std::istringstream in(p);
      double x, y, z;
      in >> x >> y >> z;
      two += std::to_string(x + shift) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
    }
  const char *faces[] = {"0 2 4", "2 1 4", "1 3 4", "3 0 4", "2 0 5", "1 2 5", "3 1 5", "0 3 5"};
  for (int shift : {0, 6})
    for (const char *f : faces) {
      std::istringstream in(f);
      int a, b, c;
      in >> a >> b >> c;
      two += "3 " + std::to_string(a + shift) + " " + std::to_string(b + shift) + " " +
             std::to_string(c + shift) + "\n";
    }
  const std::string pair = box.write("two_octahedra.off", two);
  for (const char *charts : {"1", "2"}) {
    const nlohmann::json json = expect_success(box, pair, std::string("--charts ") + charts, 16,
                                               std::string("two components, N_c = ") + charts);
    BOOST_TEST(json["charts"].get<double>() == 2, charts);
    const std::vector<long> labels = read_labels(box.out("result.seg"));
    BOOST_TEST(labels.size() == 16u);
    for (int f = 1; f < 8; ++f) {
      BOOST_TEST(labels[f] == labels[0]);
      BOOST_TEST(labels[8 + f] == labels[8]);
    }
    BOOST_TEST(labels[0] != labels[8]);
  }
  const nlohmann::json json =
      expect_success(box, pair, "--charts 5", 16, "two components, N_c = 5");
  BOOST_TEST(json["charts"].get<double>() == 5);
}

BOOST_AUTO_TEST_CASE(bandwidths_out_of_range) {
  Sandbox box;
  const std::string octa = box.write("octahedron.off", octahedron);
  for (const char *option : {"--hg", "--hn"}) {
    for (const char *value :
         {"0", "-0", "-1", "-1e-300", "nan", "NaN", "-nan", "inf", "-inf", "1e999", "abc", "''"}) {
      const std::string what = std::string(option) + " " + value;
      const Run run =
          box.segment(quote(octa) + " -o " + quote(box.out("o.ply")) + " " + what + " --quiet");
      expect_error(run, option, what);
    }
    BOOST_TEST(!fs::exists(box.out("o.ply")));
    // so large that every face is every face's neighbour: valid, documented, and finishes
    for (const char *value : {"2", "1e6", "1e100", "1e300", "1.7e308", "1e-300"}) {
      const std::string what = std::string(option) + " " + value;
      const nlohmann::json json = expect_success(box, octa, what + " --charts 4", 8, what);
      BOOST_TEST(json["charts"].get<double>() == 4, what);
    }
  }
  // both huge at once, and both tiny
  expect_success(box, octa, "--hg 1e300 --hn 1e300 --charts 3", 8, "both huge");
  expect_success(box, octa, "--hg 1e-300 --hn 1e-300 --charts 3", 8, "both tiny");
  expect_success(box, octa, "--hg 1e300 --hn 1e300 --charts 3 --literal", 8, "both huge, literal");
}

BOOST_AUTO_TEST_CASE(output_paths_that_must_be_refused) {
  Sandbox box;
  const std::string octa = box.write("octahedron.off", octahedron);
  // the output is the input file, under its own name or another spelling
  Run run = box.segment(quote(octa) + " -o " + quote(octa) + " --quiet");
  expect_error(run, "is the input file", "output = input");
  const std::string other_spelling =
      (box.dir / "." / ".." / box.dir.filename() / "octahedron.off").string();
  run = box.segment(quote(octa) + " -o " + quote(other_spelling) + " --quiet");
  expect_error(run, "is the input file", "output = input, other spelling");
  fs::create_symlink(box.dir / "octahedron.off", box.scratch / "link.off");
  run = box.segment(quote(octa) + " -o " + quote(box.out("link.off")) + " --quiet");
  expect_error(run, "is the input file", "output = symlink to input");
  fs::create_hard_link(box.dir / "octahedron.off", box.dir / "hardlink.off");
  run = box.segment(quote(octa) + " -o " + quote(box.path("hardlink.off")) + " --quiet");
  expect_error(run, "is the input file", "output = hard link to input");
  for (const char *option : {"--labels", "--stats"}) {
    run = box.segment(quote(octa) + " -o " + quote(box.out("o.ply")) + " " + option + " " +
                      quote(octa) + " --quiet");
    expect_error(run, "is the input file", std::string(option) + " = input");
  }
  // --png writes PNG only: a .png name that is the input, through a symlink
  fs::create_symlink(box.dir / "octahedron.off", box.scratch / "input.png");
  run = box.segment(quote(octa) + " -o " + quote(box.out("o.ply")) + " --png " +
                    quote(box.out("input.png")) + " --quiet");
  expect_error(run, "is the input file", "--png = input");
  // an output format that is not written
  run = box.segment(quote(octa) + " -o " + quote(box.out("o.obj")) + " --quiet");
  expect_error(run, "must end in .ply or .off", "output .obj");
  // a missing folder, a directory, a folder that cannot be written
  run = box.segment(quote(octa) + " -o " + quote(box.out("missing/o.ply")) + " --quiet");
  expect_error(run, "does not exist", "missing folder");
  fs::create_directories(box.scratch / "folder.ply");
  run = box.segment(quote(octa) + " -o " + quote(box.out("folder.ply")) + " --quiet");
  expect_error(run, "it is a directory", "output is a directory");
  run = box.segment(quote(octa) + " -o " + quote(box.out("o.ply")) + " --labels " +
                    quote(box.out("missing/o.seg")) + " --quiet");
  expect_error(run, "does not exist", "labels in a missing folder");
  BOOST_TEST(!fs::exists(box.out("o.ply")), "nothing is written when a later output is refused");

  // a folder without write permission (root ignores permissions: then /proc, where nothing
  // can be created, stands in)
  const fs::path readonly = box.dir / "readonly";
  fs::create_directories(readonly);
  fs::permissions(readonly, fs::perms::owner_read | fs::perms::owner_exec);
  const bool enforced = access(readonly.c_str(), W_OK) != 0;
  const std::string unwritable =
      enforced ? (readonly / "o.ply").string() : std::string("/proc/msseg_test_o.ply");
  run = box.segment(quote(octa) + " -o " + quote(unwritable) + " --quiet");
  expect_error(run, "cannot write", "unwritable folder");
  BOOST_TEST(!fs::exists(unwritable));
  fs::permissions(readonly, fs::perms::owner_all);
}
