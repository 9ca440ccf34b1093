// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// What the tool writes (issue 28): outputs that resolve to one file are refused before any
// work, whatever the spelling (the same path, ./ and .., symlinks, hard links) and whatever the
// options; every output is written atomically, and only once every output of the run is ready,
// so a failed write (a file size limit, a full tmpfs) leaves every existing file as it was and
// no temporary file behind, exits 1, and names the system's reason. Each subcommand is tried.
#define BOOST_TEST_MODULE test_tool_outputs
#include <boost/test/unit_test.hpp>

#include "tool_sandbox.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using tool_test::Run;

const char *const tetrahedron = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

std::string quote(const std::string &path) {
  return "'" + path + "'";
}

/// a 12 x 12 grid of unit squares on a bent sheet (z = |x - 6|), two triangles each: 288
/// faces, and two creases' worth of charts for the segmenters.
std::string grid_off() {
  const int n = 12;
  std::string off =
      "OFF\n" + std::to_string((n + 1) * (n + 1)) + " " + std::to_string(2 * n * n) + " 0\n";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      off += std::to_string(i) + " " + std::to_string(j) + " " + std::to_string(std::abs(i - 6)) +
             "\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      off += "3 " + std::to_string(a) + " " + std::to_string(a + 1) + " " +
             std::to_string(a + n + 2) + "\n3 " + std::to_string(a) + " " +
             std::to_string(a + n + 2) + " " + std::to_string(a + n + 1) + "\n";
    }
  return off;
}

struct Sandbox : tool_test::Sandbox {
  Sandbox() : tool_test::Sandbox("test_tool_outputs") {
    write("tetrahedron.off", tetrahedron);
    write("grid.off", grid_off());
    std::string labels; // 288 faces, two labels
    for (int f = 0; f < 288; ++f)
      labels += f % 24 < 12 ? "0\n" : "1\n";
    write("grid.seg", labels);
  }

  /// every entry of the output folder (files and their bytes, folders as "<dir>").
  std::map<std::string, std::string> outputs() const {
    std::map<std::string, std::string> entries;
    for (const auto &entry : fs::recursive_directory_iterator(scratch))
      if (entry.path().filename() != "stdout.txt" && entry.path().filename() != "stderr.txt")
        entries[entry.path().string()] =
            entry.is_directory() ? std::string("<dir>") : read(entry.path().string());
    return entries;
  }

  /// runs `msseg SUBCOMMAND ARGUMENTS` under a file size limit of `bytes` (RLIMIT_FSIZE, with
  /// SIGXFSZ ignored when `ignore_signal`, so that write(2) fails with EFBIG). Its stderr goes
  /// through a pipe, which the limit does not cut; its stdout is dropped.
  Run run_limited(std::size_t bytes, const std::string &subcommand, const std::string &arguments,
                  bool ignore_signal = true) const {
    const std::string script = path("limited.sh");
    std::ofstream(script) << "set -o pipefail\n"
                          << (ignore_signal ? "trap '' XFSZ\n" : "") << "prlimit --fsize=" << bytes
                          << ":" << bytes << " '" << MSSEG_TOOL_PATH << "' " << subcommand << " "
                          << arguments << " 2>&1 >/dev/null </dev/null | cat > '"
                          << path("stderr.txt") << "'\n";
    const int raw = std::system(("timeout -k 5 300 bash '" + script + "'").c_str());
    Run result;
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    result.err = read(path("stderr.txt"));
    return result;
  }
};

/// writes "previous <name>" to each output of `names` in the output folder; returns the paths.
std::vector<std::string> previous_outputs(const Sandbox &box,
                                          const std::vector<std::string> &names) {
  std::vector<std::string> paths;
  for (const std::string &name : names) {
    paths.push_back(box.out(name));
    std::ofstream(paths.back(), std::ios::binary) << "previous " << name;
  }
  return paths;
}

/// exit status 2 and one line on stderr, "msseg SUBCOMMAND: error: ...", containing `needle`.
void expect_refusal(const Run &run, const std::string &subcommand, const std::string &needle,
                    const std::string &what) {
  BOOST_TEST(run.status == 2, what << ": status " << run.status << ", stderr: " << run.err);
  BOOST_TEST(run.err.find('\n') == run.err.size() - 1, what << ": not one line: " << run.err);
  BOOST_TEST(run.err.rfind("msseg " + subcommand + ": error: ", 0) == 0, what << ": " << run.err);
  BOOST_TEST(run.err.find(needle) != std::string::npos,
             what << ": expected '" << needle << "' in: " << run.err);
}

/// a failed write: exit status 1, one line naming the file that failed and `reason`, every
/// output as it was before the run and no other file in the output folder.
void expect_write_failure(const Run &run, const std::string &subcommand,
                          const std::map<std::string, std::string> &before,
                          const std::map<std::string, std::string> &after,
                          const std::string &reason, const std::string &what) {
  BOOST_TEST(run.status == 1, what << ": status " << run.status << ", stderr: " << run.err);
  BOOST_TEST(run.err.rfind("msseg " + subcommand + ": error: cannot write '", 0) == 0,
             what << ": " << run.err);
  BOOST_TEST(run.err.find(reason) != std::string::npos,
             what << ": expected the reason '" << reason << "' in: " << run.err);
  BOOST_TEST(run.err.find('\n') == run.err.size() - 1, what << ": not one line: " << run.err);
  BOOST_TEST((after == before), what << ": an output changed, or a file was left behind");
}

} // namespace

BOOST_AUTO_TEST_CASE(outputs_that_are_one_file_are_refused_before_any_work) {
  Sandbox box;
  const std::string in = quote(box.path("grid.off"));
  fs::create_directories(box.scratch / "sub");
  std::ofstream(box.out("existing.ply")) << "previous";
  fs::create_hard_link(box.out("existing.ply"), box.out("hard.seg"));
  fs::create_symlink(box.out("o.ply"), box.out("dangling.seg")); // o.ply does not exist yet
  fs::create_symlink(box.out("existing.ply"), box.out("link.json"));
  const std::string o = box.out("o.ply");
  const std::vector<std::pair<std::string, std::string>> clashes = {
      {"-o " + quote(o) + " --labels " + quote(o), "--labels '" + o + "' and -o"},
      {"-o " + quote(o) + " --labels " + quote(box.out("a.seg")) + " --stats " +
           quote(box.out("a.seg")),
       "are the same file"},
      {"-o " + quote(o) + " --stats " + quote(box.out("p.png")) + " --png " +
           quote(box.out("p.png")),
       "are the same file"},
      {"-o " + quote(o) + " --labels " + quote((box.scratch / "." / "o.ply").string()),
       "are the same file"},
      {"-o " + quote(o) + " --stats " + quote((box.scratch / "sub" / ".." / "o.ply").string()),
       "are the same file"},
      {"-o " + quote(o) + " --labels " + quote(box.out("dangling.seg")), "are the same file"},
      {"-o " + quote(box.out("existing.ply")) + " --labels " + quote(box.out("hard.seg")),
       "are the same file"},
      {"-o " + quote(box.out("existing.ply")) + " --stats " + quote(box.out("link.json")),
       "are the same file"},
  };
  for (const auto &[options, needle] : clashes) {
    const auto before = box.outputs();
    // Without --quiet: a refusal after any work would print "msseg: reading" first.
    const Run run = box.run("segment", in + " " + options);
    expect_refusal(run, "segment", needle, options);
    BOOST_TEST((box.outputs() == before), options << ": an output was written");
  }
  // --png writes PNG only, under any name
  expect_refusal(box.run("segment", in + " -o " + quote(o) + " --png " + quote(o)), "segment",
                 "--png must end in .png", "--png out.ply");

  // evaluate: --json on an input, under another name; compare: --json on a --save-labels file
  fs::create_symlink(box.path("grid.seg"), box.out("pred.json"));
  const std::string seg = quote(box.path("grid.seg"));
  expect_refusal(
      box.run("evaluate", in + " " + seg + " " + seg + " --json " + quote(box.out("pred.json"))),
      "evaluate", "is the input file", "evaluate --json = prediction");
  expect_refusal(box.run("compare", in + " --methods ours,vsa --save-labels " +
                                        quote(box.out("labels")) + " --json " +
                                        quote(box.out("labels/vsa.seg"))),
                 "compare", "are the same file", "compare --json = a --save-labels file");
  BOOST_TEST(!fs::exists(box.out("labels")), "the --save-labels folder was made");
  // render and smooth: -o on the input through a symlink
  fs::create_symlink(box.path("grid.off"), box.out("input.png"));
  expect_refusal(box.run("render", in + " -o " + quote(box.out("input.png"))), "render",
                 "is the input file", "render -o = input");
  fs::create_symlink(box.path("grid.off"), box.out("input.off"));
  expect_refusal(box.run("smooth", in + " -o " + quote(box.out("input.off"))), "smooth",
                 "is the input file", "smooth -o = input");
  BOOST_TEST(Sandbox::read(box.path("grid.off")).rfind("OFF", 0) == 0);
}

BOOST_AUTO_TEST_CASE(atlas_outputs_that_are_one_file_are_refused_before_any_work) {
  Sandbox box;
  const std::string in = quote(box.path("grid.off"));
  const std::string x = box.out("x.obj");
  std::ofstream(x) << "previous";
  std::ofstream(box.out("p.png")) << "previous";
  const std::vector<std::pair<std::string, std::string>> clashes = {
      {"-o " + quote(x) + " --stats " + quote(x), "--stats '" + x + "' and -o"},
      {"-o " + quote(x) + " --stats " + quote((box.scratch / "." / "x.obj").string()),
       "are the same file"},
      {"-o " + quote(x) + " --png " + quote(box.out("p.png")) + " --checker " +
           quote(box.out("p.png")),
       "are the same file"},
      {"-o " + quote(x) + " --checker " + quote(box.out("p.png")) + " --stats " +
           quote(box.out("p.png")),
       "are the same file"},
      {"-o " + quote(box.out("input.obj")), "is the input file"},
  };
  fs::create_symlink(box.path("grid.off"), box.out("input.obj"));
  for (const auto &[options, needle] : clashes) {
    const auto before = box.outputs();
    // Without --quiet: a refusal after any work would print "msseg: reading" first.
    const Run run = box.run("atlas", in + " " + options);
    expect_refusal(run, "atlas", needle, options);
    BOOST_TEST((box.outputs() == before), options << ": an output was written");
  }
  // --png and --checker write PNG only, under any name
  expect_refusal(box.run("atlas", in + " -o " + quote(x) + " --png " + quote(x)), "atlas",
                 "--png must end in .png", "atlas --png x.obj");
  expect_refusal(box.run("atlas", in + " -o " + quote(x) + " --checker " + quote(x)), "atlas",
                 "--checker must end in .png", "atlas --checker x.obj");
  BOOST_TEST(Sandbox::read(x) == "previous");
  BOOST_TEST(Sandbox::read(box.path("grid.off")).rfind("OFF", 0) == 0);
}

BOOST_AUTO_TEST_CASE(render_writes_png_only) {
  Sandbox box;
  const Run run =
      box.run("render", quote(box.path("tetrahedron.off")) + " -o " + quote(box.out("r.jpg")));
  expect_refusal(run, "render", "-o must end in .png", "render -o r.jpg");
  BOOST_TEST(!fs::exists(box.out("r.jpg")));
}

BOOST_AUTO_TEST_CASE(a_successful_run_replaces_its_outputs_and_leaves_nothing_else) {
  Sandbox box;
  const std::vector<std::string> paths =
      previous_outputs(box, {"t.ply", "t.seg", "t.json", "t.png"});
  const Run run =
      box.run("segment", quote(box.path("tetrahedron.off")) + " -o " + quote(paths[0]) +
                             " --labels " + quote(paths[1]) + " --stats " + quote(paths[2]) +
                             " --png " + quote(paths[3]) + " --charts 2 --quiet");
  BOOST_TEST_REQUIRE(run.status == 0, run.err);
  const auto after = box.outputs();
  BOOST_TEST(after.size() == 4u, "only the four outputs are in the folder");
  BOOST_TEST(after.at(paths[0]).rfind("ply\n", 0) == 0);
  BOOST_TEST(after.at(paths[1]).size() == 8u); // 4 labels of one digit
  BOOST_TEST(Sandbox::read_json(paths[2])["charts"].get<int>() == 2);
  BOOST_TEST(after.at(paths[3]).compare(1, 3, "PNG") == 0);
  // a new file gets the usual mode (mkstemp makes 0600): readable by the group as umask allows
  const mode_t mask = umask(0);
  umask(mask);
  fs::remove(paths[0]);
  BOOST_TEST_REQUIRE(
      box.run("segment", quote(box.path("tetrahedron.off")) + " -o " + quote(paths[0]) + " --quiet")
          .status == 0);
  BOOST_TEST(int(fs::status(paths[0]).permissions()) == int(0666 & ~mask));
}

BOOST_AUTO_TEST_CASE(a_file_size_limit_changes_no_output) {
  Sandbox box;
  const std::string tet = quote(box.path("tetrahedron.off"));
  const std::vector<std::string> paths =
      previous_outputs(box, {"t.ply", "t.seg", "t.json", "t.png"});
  const std::string all = " -o " + quote(paths[0]) + " --labels " + quote(paths[1]) + " --stats " +
                          quote(paths[2]) + " --png " + quote(paths[3]);
  // The sizes of the four outputs, from a run without a limit, elsewhere.
  const std::string sized = " -o " + quote(box.path("s.ply")) + " --labels " +
                            quote(box.path("s.seg")) + " --stats " + quote(box.path("s.json")) +
                            " --png " + quote(box.path("s.png"));
  BOOST_TEST_REQUIRE(box.run("segment", tet + sized + " --charts 2 --quiet").status == 0);
  std::map<std::string, std::size_t> size;
  for (const char *ext : {"ply", "seg", "json", "png"})
    size[ext] = fs::file_size(box.path(std::string("s.") + ext));

  // The outputs are written in the order -o, --labels, --png, --stats, each to its temporary
  // file. A limit that lets the smaller ones through makes a later one fail: the ones before
  // it were written, yet no output may change.
  BOOST_TEST_REQUIRE(size["png"] > std::max({size["ply"], size["seg"], size["json"]}));
  BOOST_TEST_REQUIRE(size["json"] > std::max(size["ply"], size["seg"]));
  const std::string no_png =
      " -o " + quote(paths[0]) + " --labels " + quote(paths[1]) + " --stats " + quote(paths[2]);
  const struct {
    std::string options;
    std::size_t limit;
    std::string failing;
  } cases[] = {{all, size["seg"], "t.ply"},                                        // the mesh
               {all, std::max({size["ply"], size["seg"], size["json"]}), "t.png"}, // --png
               {no_png, std::max(size["ply"], size["seg"]), "t.json"}};            // --stats
  for (const auto &c : cases) {
    // Each case starts from the old files: a case that replaced them would hide the next one's.
    previous_outputs(box, {"t.ply", "t.seg", "t.json", "t.png"});
    const auto before = box.outputs();
    const Run run = box.run_limited(c.limit, "segment", tet + c.options + " --charts 2 --quiet");
    expect_write_failure(run, "segment", before, box.outputs(), "File too large",
                         "segment, " + c.failing + " beyond the limit");
    BOOST_TEST(run.err.find(c.failing + "'") != std::string::npos,
               c.failing << " is the output named: " << run.err);
  }
  // Without SIGXFSZ ignored by the caller: the tool ignores it itself, and reports EFBIG.
  const auto before = box.outputs();
  const Run run = box.run_limited(64, "segment", tet + all + " --quiet", false);
  expect_write_failure(run, "segment", before, box.outputs(), "File too large",
                       "segment, SIGXFSZ not ignored by the caller");
}

BOOST_AUTO_TEST_CASE(every_subcommand_writes_atomically) {
  Sandbox box;
  const std::string grid = quote(box.path("grid.off"));
  const std::string seg = quote(box.path("grid.seg"));
  const std::vector<std::string> paths =
      previous_outputs(box, {"s.off", "e.json", "c.json", "r.png", "a.obj"});
  fs::create_directories(box.scratch / "labels");
  previous_outputs(box, {"labels/ours.seg"});
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"smooth", grid + " -o " + quote(paths[0]) + " --quiet"},
      {"evaluate", grid + " " + seg + " " + seg + " --json " + quote(paths[1])},
      {"compare", grid + " --methods ours --charts 2 --reference " + seg + " --save-labels " +
                      quote(box.out("labels")) + " --json " + quote(paths[2])},
      {"render", grid + " " + seg + " -o " + quote(paths[3])},
      {"atlas", grid + " -o " + quote(paths[4]) + " --charts 2 --quiet"},
  };
  for (const auto &[subcommand, arguments] : runs) {
    const auto before = box.outputs();
    const Run run = box.run_limited(200, subcommand, arguments);
    expect_write_failure(run, subcommand, before, box.outputs(), "File too large",
                         subcommand + " under a 200-byte limit");
  }
}

BOOST_AUTO_TEST_CASE(a_full_tmpfs_changes_no_output) {
  // A tmpfs of 64 KiB, filled but for one page, mounted over an empty folder in a user and
  // mount namespace of its own (unshare), where the machine allows it.
  Sandbox box;
  fs::create_directories(box.scratch / "tmpfs");
  const std::string dir = (box.scratch / "tmpfs").string();
  const std::string script = box.path("tmpfs.sh");
  std::ofstream(script) << "mount -t tmpfs -o size=64k tmpfs '" << dir << "' || exit 77\n"
                        << "printf previous > '" << dir << "/o.ply'\n"
                        << "head -c 61440 /dev/zero > '" << dir << "/fill' 2>/dev/null\n"
                        << "'" << MSSEG_TOOL_PATH << "' segment '" << box.path("grid.off")
                        << "' -o '" << dir << "/o.ply' --quiet 2>'" << box.path("err.txt") << "'\n"
                        << "echo \"status $?\"\nls -A '" << dir << "'\ncat '" << dir << "/o.ply'\n";
  const int raw = std::system(
      ("unshare -rm sh '" + script + "' >'" + box.path("out.txt") + "' 2>/dev/null").c_str());
  const int status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  if (status != 0) {
    BOOST_TEST_MESSAGE("no tmpfs here (unshare or mount refused, status "
                       << status << "): the file size limit above stands in");
    return;
  }
  const std::string out = Sandbox::read(box.path("out.txt"));
  const std::string err = Sandbox::read(box.path("err.txt"));
  BOOST_TEST(out == "status 1\nfill\no.ply\nprevious", out);
  BOOST_TEST(err.rfind("msseg segment: error: cannot write '" + dir + "/o.ply': ", 0) == 0, err);
  BOOST_TEST(err.find("No space left on device") != std::string::npos, err);
}
