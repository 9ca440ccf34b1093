// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// msseg compare on a unit cube written by the test, as 192 triangles and as 96 quads (which
// loading triangulates into 192 mesh faces): the table, --json, --save-labels files (one line
// per input face, in the input's order), --reference metrics, and exit status 2 for bad
// options.
#define BOOST_TEST_MODULE test_tool_compare
#include <boost/test/unit_test.hpp>

#include "tool_sandbox.h"

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// The unit cube's corners, and its sides in the order x = 0, x = 1, y = 0, y = 1, z = 0, z = 1,
// outward oriented, as corner ids.
const double cube_corners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                   {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const int cube_sides[6][4] = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4},
                              {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};
// Each side is a grid of 4 x 4 quads. (A cube of 12 triangles is no test of ours: most of its
// edges are creases, so the adaptive h_n, 1.5 x the median normal difference, exceeds 2 and
// mean shift merges all six normals.) Grid points are multiples of 1/4, exact in binary, so
// the points that sides share are equal and loading merges them.
const int grid = 4;
const std::size_t quads_per_side = grid * grid;

/// the cube as OFF: side s is quads [16 s, 16 s + 16), or with `triangles`, triangles
/// [32 s, 32 s + 32) (each quad split into two).
std::string cube_off(bool triangles) {
  std::ostringstream points, polygons;
  std::size_t n_points = 0, n_faces = 0;
  for (const auto &side : cube_sides) {
    const double *a = cube_corners[side[0]];
    const double *b = cube_corners[side[1]];
    const double *d = cube_corners[side[3]];
    const std::size_t first = n_points;
    for (int i = 0; i <= grid; ++i)
      for (int j = 0; j <= grid; ++j, ++n_points) {
        for (int k = 0; k < 3; ++k)
          points << (k ? " " : "") << a[k] + (b[k] - a[k]) * i / grid + (d[k] - a[k]) * j / grid;
        points << "\n";
      }
    const auto id = [&](int i, int j) { return first + std::size_t(i * (grid + 1) + j); };
    for (int i = 0; i < grid; ++i)
      for (int j = 0; j < grid; ++j) {
        // a -> b is the first, a -> d the second direction: (i, j), (i+1, j), (i+1, j+1),
        // (i, j+1) runs like a, b, c, d, outward.
        const std::size_t p = id(i, j), q = id(i + 1, j), r = id(i + 1, j + 1), t = id(i, j + 1);
        if (triangles) {
          polygons << "3 " << p << ' ' << q << ' ' << r << "\n3 " << p << ' ' << r << ' ' << t
                   << "\n";
          n_faces += 2;
        } else {
          polygons << "4 " << p << ' ' << q << ' ' << r << ' ' << t << "\n";
          ++n_faces;
        }
      }
  }
  return "OFF\n" + std::to_string(n_points) + " " + std::to_string(n_faces) + " 0\n" +
         points.str() + polygons.str();
}

/// one segment per side, for `faces_per_side` consecutive faces each, with the side's id
/// from `ids`.
std::string sides_seg(std::size_t faces_per_side, const std::vector<int> &ids) {
  std::string seg;
  for (int id : ids)
    for (std::size_t f = 0; f < faces_per_side; ++f)
      seg += std::to_string(id) + "\n";
  return seg;
}

using tool_test::Run;

struct Files : tool_test::Sandbox {
  Files() : Sandbox("test_tool_compare") {
    write("cube.off", cube_off(true));
    write("quads.off", cube_off(false));
    // The human segmentation of the triangle cube: one segment per side.
    write("sides.seg", sides_seg(2 * quads_per_side, {0, 1, 2, 3, 4, 5}));
    // The quad cube's sides, in its input order, with other ids than the methods use.
    write("quad_sides.seg", sides_seg(quads_per_side, {7, 3, 9, 1, 4, 0}));
  }
  Run compare(const std::string &arguments) const { return run("compare", arguments); }
};

/// the labels of a .seg file, one per line; fails the test on a line that is not a number.
std::vector<long> read_labels(const std::string &path) {
  std::ifstream in(path);
  BOOST_TEST_REQUIRE(bool(in), "cannot read " << path);
  std::vector<long> labels;
  std::string line;
  while (std::getline(in, line)) {
    std::size_t used = 0;
    const long label = std::stol(line, &used);
    BOOST_TEST_REQUIRE(used == line.size(), "line '" << line << "' of " << path);
    labels.push_back(label);
  }
  return labels;
}

std::size_t distinct(const std::vector<long> &labels) {
  return std::set<long>(labels.begin(), labels.end()).size();
}

/// true when `a` and `b` are the same partition (equal up to renaming labels).
bool same_partition(const std::vector<long> &a, const std::vector<long> &b) {
  if (a.size() != b.size())
    return false;
  std::map<long, long> a_to_b, b_to_a;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a_to_b.emplace(a[i], b[i]).first->second != b[i])
      return false;
    if (b_to_a.emplace(b[i], a[i]).first->second != a[i])
      return false;
  }
  return true;
}

/// the words of the table row that starts with `name`; fails the test if there is none.
std::vector<std::string> table_row(const std::string &out, const std::string &name) {
  std::istringstream lines(out);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::vector<std::string> row;
    for (std::string w; words >> w;)
      row.push_back(w);
    if (!row.empty() && row[0] == name)
      return row;
  }
  BOOST_FAIL("no row " << name << " in\n" << out);
  return {};
}

} // namespace

BOOST_AUTO_TEST_CASE(compare_saves_the_labels_of_every_method) {
  Files files;
  const std::string labels = files.path("labels");
  const std::string json_path = files.path("out.json");
  const Run run = files.compare(
      files.path("cube.off") + " --charts 6 --methods ours,ours-no-ms,sharp" + " --reference " +
      files.path("sides.seg") + " --save-labels " + labels + " --json " + json_path);
  BOOST_TEST_REQUIRE(run.status == 0, run.err);
  BOOST_TEST(run.out.find("192 faces; 6 charts asked") != std::string::npos, run.out);

  // One file per method run, none for the others; 192 lines each.
  std::set<std::string> written;
  for (const auto &entry : fs::directory_iterator(labels))
    written.insert(entry.path().filename().string());
  BOOST_TEST((written == std::set<std::string>{"ours.seg", "ours-no-ms.seg", "sharp.seg"}));
  const std::vector<long> sides = read_labels(files.path("sides.seg"));
  for (const std::string method : {"ours", "ours-no-ms", "sharp"}) {
    const std::vector<long> seg = read_labels(labels + "/" + method + ".seg");
    BOOST_TEST(seg.size() == 192u, method);
    // Six charts asked on six flat sides: every method finds exactly the sides.
    BOOST_TEST(distinct(seg) == 6u, method);
    BOOST_TEST(same_partition(seg, sides), method);
    // The table's segment column and the metrics against the sides: all zero.
    const std::vector<std::string> row = table_row(run.out, method);
    BOOST_TEST_REQUIRE(row.size() == 10u, run.out); // name, seconds, segments, 7 metrics
    BOOST_TEST(row[2] == "6", method);
    for (std::size_t i = 4; i < row.size(); ++i) // HD, Rm, Rf, 1-RI, GCE, LCE
      BOOST_TEST(std::stod(row[i]) == 0., method << " column " << i << "\n" << run.out);
  }

  const nlohmann::json json = Files::read_json(json_path);
  BOOST_TEST(json["faces"].get<double>() == 192.);
  BOOST_TEST(json["charts"].get<double>() == 6.);
  BOOST_TEST(json["distance"].get<std::string>() == "crease-concavity");
  const nlohmann::json *sharp = nullptr;
  for (const nlohmann::json &method : json["methods"])
    if (method["method"] == "sharp")
      sharp = &method;
  BOOST_TEST_REQUIRE(sharp != nullptr, json.dump());
  BOOST_TEST((*sharp)["segments"].get<double>() == 6.);
  BOOST_TEST((*sharp)["metrics"]["hamming_distance"].get<double>() == 0.);
  BOOST_TEST((*sharp)["metrics"]["one_minus_rand_index"].get<double>() == 0.);
  BOOST_TEST((*sharp)["labels"].get<std::string>() == labels + "/sharp.seg");
}

BOOST_AUTO_TEST_CASE(compare_labels_follow_the_input_faces) {
  // 96 quads load as 192 triangles; the saved labels have one line per quad, in the file's
  // order: side s is lines [16 s, 16 s + 16).
  Files files;
  const std::string labels = files.path("quad_labels");
  const Run run = files.compare(files.path("quads.off") + " --methods sharp,ours --charts 6" +
                                " --save-labels " + labels);
  BOOST_TEST_REQUIRE(run.status == 0, run.err);
  BOOST_TEST(run.out.find("96 faces; 6 charts asked") != std::string::npos, run.out);
  const std::vector<long> quad_sides = read_labels(files.path("quad_sides.seg"));
  for (const std::string method : {"sharp", "ours"}) {
    const std::vector<long> seg = read_labels(labels + "/" + method + ".seg");
    BOOST_TEST(seg.size() == 96u, method);
    BOOST_TEST(same_partition(seg, quad_sides), method);
    BOOST_TEST(table_row(run.out, method)[2] == "6", method); // over the 192 mesh faces
  }
}

BOOST_AUTO_TEST_CASE(compare_distance_option) {
  Files files;
  const Run run = files.compare(files.path("cube.off") + " --charts 6 --methods ours" +
                                " --distance crease --save-labels " + files.path("crease"));
  BOOST_TEST_REQUIRE(run.status == 0, run.err);
  BOOST_TEST(run.out.find("ours with --chart-cost crease") != std::string::npos, run.out);
  const std::vector<long> seg = read_labels(files.path("crease") + "/ours.seg");
  BOOST_TEST(seg.size() == 192u);
  BOOST_TEST(same_partition(seg, read_labels(files.path("sides.seg"))));
}

BOOST_AUTO_TEST_CASE(compare_usage) {
  Files files;
  const std::string cube = files.path("cube.off");
  Run run = files.compare("--help");
  BOOST_TEST(run.status == 0);
  BOOST_TEST(run.out.find("--save-labels DIR") != std::string::npos, run.out);
  BOOST_TEST(run.out.find("--distance") != std::string::npos, run.out);

  run = files.compare(cube + " --no-such-option");
  BOOST_TEST(run.status == 2);
  BOOST_TEST(run.err.find("no-such-option") != std::string::npos, run.err);
  run = files.compare(cube + " --methods ours,nope");
  BOOST_TEST(run.status == 2);
  BOOST_TEST(run.err.find("'nope'") != std::string::npos, run.err);
  run = files.compare(cube + " --distance mcgim");
  BOOST_TEST(run.status == 2);
  run = files.compare(cube + " --charts 0");
  BOOST_TEST(run.status == 2);
  run = files.compare("");
  BOOST_TEST(run.status == 2);
  BOOST_TEST(run.err.find("missing MESH") != std::string::npos, run.err);
  run = files.compare(files.path("missing.off"));
  BOOST_TEST(run.status == 2);
  BOOST_TEST(run.err.find("missing.off") != std::string::npos, run.err);

  // --save-labels on a file, and a reference with the wrong line count.
  run = files.compare(cube + " --methods sharp --save-labels " + cube);
  BOOST_TEST(run.status == 2);
  BOOST_TEST(run.err.find("not a folder") != std::string::npos, run.err);
  BOOST_TEST(Files::read(cube) == cube_off(true)); // the input is untouched
  const std::string short_seg = files.write("short.seg", "0\n0\n1\n");
  run = files.compare(cube + " --methods sharp --reference " + short_seg + " --save-labels " +
                      files.path("never"));
  BOOST_TEST(run.status == 2);
  BOOST_TEST(run.err.find(short_seg) != std::string::npos, run.err);
  BOOST_TEST(!fs::exists(files.path("never"))); // no folder made for a run that failed
}

BOOST_AUTO_TEST_CASE(benchmark_on_a_one_model_folder) {
  // A PSB folder with the cube as model 1 (Human), its sides as the one human segmentation,
  // and 6 segments asked: ours (with --distance crease) and sharp both find the sides.
  Files files;
  const fs::path psb = files.dir / "psb";
  fs::create_directories(psb / "off");
  fs::create_directories(psb / "seg" / "Benchmark" / "1");
  files.write("psb/off/1.off", cube_off(true));
  files.write("psb/seg/Benchmark/1/1_0.seg", sides_seg(2 * quads_per_side, {0, 1, 2, 3, 4, 5}));
  files.write("psb/nSeg-ByModel.txt", "6\n");
  const std::string tool = std::string("'") + MSSEG_TOOL_PATH + "' benchmark " + psb.string();
  const std::string out = files.path("bench.txt");
  int raw = std::system(
      (tool + " --methods ours,sharp --chart-cost crease >'" + out + "' 2>/dev/null").c_str());
  BOOST_TEST_REQUIRE((WIFEXITED(raw) && WEXITSTATUS(raw) == 0));
  const std::string text = Files::read(out);
  BOOST_TEST(text.find("ours and ours-no-ms with --chart-cost crease") != std::string::npos, text);
  // The overall table's rows: method, models, seconds, segments, CD, HD, ...
  const std::size_t overall = text.find("overall\n");
  BOOST_TEST_REQUIRE(overall != std::string::npos, text);
  for (const std::string method : {"ours", "sharp"}) {
    const std::vector<std::string> row = table_row(text.substr(overall), method);
    BOOST_TEST_REQUIRE(row.size() == 11u, text);
    BOOST_TEST(row[1] == "1", method);
    BOOST_TEST(row[3] == "6.0", method);
    BOOST_TEST(std::stod(row[5]) == 0., method << "\n" << text); // HD
  }
  raw = std::system((tool + " --distance mcgim >/dev/null 2>&1").c_str());
  BOOST_TEST((WIFEXITED(raw) && WEXITSTATUS(raw) == 2));
}
