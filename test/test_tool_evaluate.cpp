// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// msseg evaluate on the six-face strip of test_segmentation_metrics.cpp, written as OFF with
// its .seg files: values read back from the table and from --json, and exit status 2 for bad
// .seg files.
#define BOOST_TEST_MODULE test_tool_evaluate
#include <boost/test/unit_test.hpp>

#include "tool_sandbox.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace {

// Faces 2c = (b_c, b_c+1, t_c) and 2c+1 = (b_c+1, t_c+1, t_c) of three unit columns, with
// b_c = (c, 0, 0) as vertex 2c and t_c = (c, 1, 0) as vertex 2c+1; all of area 1/2.
const char *const strip_off = "OFF\n8 6 0\n"
                              "0 0 0\n0 1 0\n1 0 0\n1 1 0\n2 0 0\n2 1 0\n3 0 0\n3 1 0\n"
                              "3 0 2 1\n3 2 3 1\n3 2 4 3\n3 4 5 3\n3 4 6 5\n3 6 7 5\n";
const double strip_radius = (std::sqrt(50.) + std::sqrt(26.) + std::sqrt(2.)) / 18;

using tool_test::Run;

struct Files : tool_test::Sandbox {
  Files() : Sandbox("test_tool_evaluate") {
    write("strip.off", strip_off);
    write("s.seg", "0\n0\n1\n1\n2\n2\n");
    write("r.seg", "0\n1\n3\n2\n2\n2\n");
    write("one.seg", "4\n4\n4\n4\n4\n4\n");
  }
  Run evaluate(const std::string &arguments) const { return run("evaluate", arguments); }
};

/// the mean column of the table row `name`; NaN for n/a.
double table_mean(const std::string &out, const std::string &name) {
  std::istringstream lines(out);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string first, mean;
    if (words >> first >> mean && first == name)
      return mean == "n/a" ? std::nan("") : std::stod(mean);
  }
  BOOST_FAIL("no row " << name << " in\n" << out);
  return 0;
}

void check_close(double value, double expected, double tolerance) {
  BOOST_TEST(std::abs(value - expected) <= tolerance, value << " vs " << expected);
}

} // namespace

BOOST_AUTO_TEST_CASE(evaluate_prints_the_issue_values) {
  Files files;
  const Run run = files.evaluate(files.path("strip.off") + " " + files.path("s.seg") + " " +
                                 files.path("r.seg"));
  BOOST_TEST_REQUIRE(run.status == 0, run.err);
  // The table has four decimals.
  check_close(table_mean(run.out, "Rm"), 1. / 6, 6e-5);
  check_close(table_mean(run.out, "Rf"), 1. / 3, 6e-5);
  check_close(table_mean(run.out, "HD"), 1. / 4, 6e-5);
  check_close(table_mean(run.out, "1-RI"), 4. / 15, 6e-5);
  check_close(table_mean(run.out, "GCE"), 2. / 9, 6e-5);
  check_close(table_mean(run.out, "LCE"), 1. / 12, 6e-5);
  check_close(table_mean(run.out, "CD"), 0.25 / strip_radius, 6e-5);
}

BOOST_AUTO_TEST_CASE(evaluate_json_per_reference_and_mean) {
  Files files;
  const std::string json_path = files.path("out.json");
  // References: r, the segmentation itself, and one segment (no cut, so no CD).
  const Run run = files.evaluate(files.path("strip.off") + " " + files.path("s.seg") + " " +
                                 files.path("r.seg") + " " + files.path("s.seg") + " " +
                                 files.path("one.seg") + " --json " + json_path);
  BOOST_TEST_REQUIRE(run.status == 0, run.err);
  const nlohmann::json json = Files::read_json(json_path);
  BOOST_TEST(json["faces"].get<double>() == 6.);
  BOOST_TEST(json["segments"].get<double>() == 3.);
  BOOST_TEST_REQUIRE(json["references"].size() == 3u);

  const nlohmann::json &first = json["references"][0]["metrics"];
  check_close(first["hamming_rm"].get<double>(), 1. / 6, 1e-12);
  check_close(first["hamming_rf"].get<double>(), 1. / 3, 1e-12);
  check_close(first["one_minus_rand_index"].get<double>(), 4. / 15, 1e-12);
  check_close(first["global_consistency_error"].get<double>(), 2. / 9, 1e-12);
  check_close(first["local_consistency_error"].get<double>(), 1. / 12, 1e-12);
  check_close(first["cut_discrepancy"].get<double>(), 0.25 / strip_radius, 1e-12);

  // Against one segment: Rm = 2/3 (the best segment covers a third), Rf = 0, and no CD.
  const nlohmann::json &third = json["references"][2];
  BOOST_TEST(third["path"].get<std::string>() == files.path("one.seg"));
  BOOST_TEST(third["metrics"]["cut_discrepancy"].is_null());
  check_close(third["metrics"]["hamming_rm"].get<double>(), 2. / 3, 1e-12);
  check_close(third["metrics"]["hamming_rf"].get<double>(), 0, 1e-12);

  // Means over the three references; CD over the two where it is defined.
  const nlohmann::json &mean = json["mean"];
  check_close(mean["hamming_rm"].get<double>(), (1. / 6 + 0 + 2. / 3) / 3, 1e-12);
  check_close(mean["hamming_rf"].get<double>(), (1. / 3 + 0 + 0) / 3, 1e-12);
  check_close(mean["cut_discrepancy"].get<double>(), 0.25 / strip_radius / 2, 1e-12);
  // 1 - RI against one segment: the 3 pairs inside segments agree, the other 12 do not.
  check_close(mean["one_minus_rand_index"].get<double>(), (4. / 15 + 0 + 12. / 15) / 3, 1e-12);
  BOOST_TEST(run.out.find("CD is defined for 2 of 3 references") != std::string::npos, run.out);
}

BOOST_AUTO_TEST_CASE(evaluate_rejects_a_malformed_seg) {
  Files files;
  const std::string bad = files.write("bad.seg", "0\n1\nx\n2\n2\n2\n");
  const Run run = files.evaluate(files.path("strip.off") + " " + files.path("s.seg") + " " + bad);
  BOOST_TEST(run.status == 2);
  BOOST_TEST(run.err.find(bad) != std::string::npos, run.err);
  BOOST_TEST(run.err.find("line 3") != std::string::npos, run.err);
  BOOST_TEST(run.err.find('\n') == run.err.size() - 1, run.err); // one line
}

BOOST_AUTO_TEST_CASE(evaluate_rejects_a_line_count_mismatch) {
  Files files;
  const std::string short_seg = files.write("short.seg", "0\n0\n1\n1\n2\n");
  Run run = files.evaluate(files.path("strip.off") + " " + short_seg + " " + files.path("r.seg"));
  BOOST_TEST(run.status == 2);
  BOOST_TEST(run.err.find(short_seg) != std::string::npos, run.err);
  BOOST_TEST(run.err.find("6 faces") != std::string::npos, run.err);
  const std::string long_seg = files.write("long.seg", "0\n0\n1\n1\n2\n2\n2\n");
  run = files.evaluate(files.path("strip.off") + " " + files.path("s.seg") + " " + long_seg);
  BOOST_TEST(run.status == 2);
  BOOST_TEST(run.err.find("line 7") != std::string::npos, run.err);
  const std::string negative = files.write("negative.seg", "0\n0\n-1\n1\n2\n2\n");
  run = files.evaluate(files.path("strip.off") + " " + files.path("s.seg") + " " + negative);
  BOOST_TEST(run.status == 2);
  BOOST_TEST(run.err.find("negative") != std::string::npos, run.err);
}

BOOST_AUTO_TEST_CASE(evaluate_usage) {
  Files files;
  Run run = files.evaluate("--help");
  BOOST_TEST(run.status == 0);
  BOOST_TEST(run.out.find("--json") != std::string::npos);
  run = files.evaluate(files.path("strip.off") + " " + files.path("s.seg"));
  BOOST_TEST(run.status == 2);
  BOOST_TEST(run.err.find("missing REFERENCE.seg") != std::string::npos, run.err);
  run = files.evaluate(files.path("strip.off") + " " + files.path("s.seg") + " " +
                       files.path("r.seg") + " --no-such-option");
  BOOST_TEST(run.status == 2);
  run = files.evaluate(files.path("missing.off") + " " + files.path("s.seg") + " " +
                       files.path("r.seg"));
  BOOST_TEST(run.status == 2);
  BOOST_TEST(run.err.find("missing.off") != std::string::npos, run.err);
}

BOOST_AUTO_TEST_CASE(evaluate_scores_every_row_of_the_file) {
  // The unit cube, two triangles a side (rows 0-11), then each row again reversed (rows
  // 12-23): loading removes the 12 duplicates, yet their labels must count. The reference
  // labels each row by its side; the prediction agrees on rows 0-11 and gives rows 12-23 the
  // next side's label. Scoring the 24 rows: each reference side (4 rows) meets two predicted
  // segments in 2 rows each, and so does each predicted segment, so HD = Rm = Rf = 1 - 12/24;
  // 1 - RI = (36 + 36 - 2 x 12) / C(24, 2) = 4 / 23. Scoring the mesh's 12 faces alone gave 0.
  Files files;
  std::string off = "OFF\n8 24 0\n";
  for (int x = 0; x < 2; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 2; ++z)
        off += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
  const int quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  std::string rows, reversed, reference, prediction, shifted;
  for (int side = 0; side < 6; ++side) {
    const int *q = quads[side];
    for (const auto &t : {std::array<int, 3>{q[0], q[1], q[2]}, {q[0], q[2], q[3]}}) {
      rows += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " +
              std::to_string(t[2]) + "\n";
      reversed += "3 " + std::to_string(t[2]) + " " + std::to_string(t[1]) + " " +
                  std::to_string(t[0]) + "\n";
      reference += std::to_string(side) + "\n";
      shifted += std::to_string((side + 1) % 6) + "\n";
    }
  }
  files.write("cube_twice.off", off + rows + reversed);
  files.write("reference.seg", reference + reference);
  files.write("prediction.seg", reference + shifted);
  const Run run =
      files.evaluate(files.path("cube_twice.off") + " " + files.path("prediction.seg") + " " +
                     files.path("reference.seg") + " --json " + files.path("cube.json"));
  BOOST_TEST_REQUIRE(run.status == 0, run.err);
  const nlohmann::json json = Files::read_json(files.path("cube.json"));
  BOOST_TEST(json["faces"].get<int>() == 24);
  BOOST_TEST(json["faces_removed_by_loading"].get<int>() == 12);
  const nlohmann::json &mean = json["mean"];
  check_close(mean["hamming_distance"].get<double>(), 0.5, 1e-12);
  check_close(mean["hamming_rm"].get<double>(), 0.5, 1e-12);
  check_close(mean["hamming_rf"].get<double>(), 0.5, 1e-12);
  check_close(mean["one_minus_rand_index"].get<double>(), 4. / 23, 1e-12);
  BOOST_TEST(mean["global_consistency_error"].get<double>() > 0);
  // Against itself, every row agrees: 0 everywhere.
  const Run same = files.evaluate(files.path("cube_twice.off") + " " + files.path("reference.seg") +
                                  " " + files.path("reference.seg"));
  BOOST_TEST_REQUIRE(same.status == 0, same.err);
  check_close(table_mean(same.out, "1-RI"), 0, 1e-12);
  check_close(table_mean(same.out, "HD"), 0, 1e-12);
  BOOST_TEST(same.out.find("24 faces (12 that loading removed, as duplicate or degenerate, each "
                           "scored as a face of its own)") != std::string::npos,
             same.out);
}
