// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Times msseg's two stages against CGAL's VSA and SDF on one mesh and prints one Markdown
// table row. Run one process per mesh (bench/run_bench.sh) so that peak memory is per mesh.
// With --tool, it also times the whole `msseg segment` process on the mesh (reading and
// writing included), with its own peak memory, against VSA in the same run.
//
// usage: bench_segmenters MESH [--charts N] [--loop-subdivide K] [--no-vsa] [--no-sdf]
//                             [--tool MSSEG] [--header]
#include "allocator_setup.h"
#include "mesh_io.h"
#include "peak_memory.h"
#include "segmentation_methods.h"
#include "thread_limit.h"

#include <msseg/grow_charts.h>
#include <msseg/mean_shift_face_normals.h>

#include <CGAL/IO/PLY.h>
#include <CGAL/Real_timer.h>
#include <CGAL/subdivision_method_3.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace {

using msseg_tool::Mesh;
using Vector = msseg_tool::Kernel::Vector_3;

using msseg_tool::peak_resident_megabytes;

struct Stage_times {
  double mean_shift = 0, growth = 0;
  msseg::Segmentation_statistics stats;
};

Stage_times run_ours(const Mesh &mesh, std::size_t charts, int threads) {
  const Thread_limit limit{std::size_t(threads)};
  Stage_times t;
  Mesh copy = mesh;
  auto normals = copy.add_property_map<Mesh::Face_index, Vector>("f:filtered").first;
  auto chart = copy.add_property_map<Mesh::Face_index, std::size_t>("f:chart").first;
  CGAL::Real_timer timer;
  timer.start();
  msseg::mean_shift_face_normals(copy, normals, msseg::parameters::statistics(&t.stats));
  t.mean_shift = timer.time();
  timer.reset();
  msseg::grow_charts(copy, normals, charts, chart, msseg::parameters::statistics(&t.stats));
  t.growth = timer.time();
  return t;
}

/// `msseg segment` as a user runs it, timed from outside: 2 threads, output in binary PLY.
struct Whole_process {
  double seconds = 0, read = 0, write = 0, growth = 0, peak_megabytes = 0;
  std::size_t iterations = 0;
};

Whole_process run_tool(const std::string &tool, const std::string &mesh, std::size_t charts) {
  const std::string scratch =
      (std::filesystem::temp_directory_path() / ("bench_segmenters_" + std::to_string(getpid())))
          .string();
  const std::string command = "'" + tool + "' segment '" + mesh + "' -o '" + scratch +
                              ".ply' --charts " + std::to_string(charts) +
                              " --threads 2 --quiet --stats '" + scratch + ".json'";
  CGAL::Real_timer timer;
  timer.start();
  if (std::system(command.c_str()) != 0)
    throw std::runtime_error("failed: " + command);
  Whole_process w;
  w.seconds = timer.time();
  std::ifstream in(scratch + ".json");
  const nlohmann::json stats = nlohmann::json::parse(in);
  w.read = stats["seconds"]["read"];
  w.write = stats["seconds"]["write"];
  w.growth = stats["seconds"]["growth"];
  w.peak_megabytes = stats["peak_resident_megabytes"];
  w.iterations = stats["iterations"];
  std::filesystem::remove(scratch + ".ply");
  std::filesystem::remove(scratch + ".json");
  return w;
}

std::string ratio(bool measured, double value) {
  return measured ? std::to_string(value).substr(0, 5) : "-";
}

} // namespace

int main(int argc, char **argv) {
  // VSA, SDF and the tool all run under the tool's allocator settings.
  msseg_tool::restart_with_malloc_tunables(argv);
  if (argc < 2) {
    std::cerr << "usage: bench_segmenters MESH [--charts N] [--loop-subdivide K] [--no-vsa] "
                 "[--no-sdf] [--tool MSSEG] [--header]\n";
    return 2;
  }
  std::size_t charts = 30;
  int subdivide = 0;
  bool vsa = true, sdf = true, header = false;
  std::string tool;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--charts") && i + 1 < argc)
      charts = std::stoul(argv[++i]);
    else if (!std::strcmp(argv[i], "--loop-subdivide") && i + 1 < argc)
      subdivide = std::stoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--no-vsa"))
      vsa = false;
    else if (!std::strcmp(argv[i], "--no-sdf"))
      sdf = false;
    else if (!std::strcmp(argv[i], "--tool") && i + 1 < argc)
      tool = argv[++i];
    else if (!std::strcmp(argv[i], "--header"))
      header = true;
  }
  if (header)
    std::cout << "| mesh | faces | whole (s) | whole / VSA | read+write share | peak MB (whole) | "
                 "stage 1, 2 thr (s) | stage 1, 1 thr (s) | stage-1 speed-up | stage 2 (s) | "
                 "growth ns / face & it | ours (s) | VSA (s) | ours / VSA | SDF (s) | ours / SDF | "
                 "peak MB (ours) | MS its / face | neighbours / face & it | Lloyd its | stop |\n"
                 "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
                 "---|\n";
  msseg_tool::Loaded_mesh loaded = msseg_tool::load_mesh(argv[1]);
  Mesh &mesh = loaded.mesh;
  std::string name = argv[1];
  name = name.substr(name.find_last_of('/') + 1);
  if (subdivide > 0) {
    CGAL::Subdivision_method_3::Loop_subdivision(mesh,
                                                 CGAL::parameters::number_of_iterations(subdivide));
    name += " (Loop x" + std::to_string(subdivide) + ")";
  }

  // The whole process reads a file: the subdivided mesh is written exactly first.
  Whole_process whole;
  if (!tool.empty()) {
    std::string input = argv[1];
    if (subdivide > 0) {
      input = (std::filesystem::temp_directory_path() /
               ("bench_segmenters_input_" + std::to_string(getpid()) + ".ply"))
                  .string();
      CGAL::IO::write_PLY(input, mesh, CGAL::parameters::use_binary_mode(true)); // exact
    }
    whole = run_tool(tool, input, charts);
    if (subdivide > 0)
      std::filesystem::remove(input);
  }

  const Stage_times two = run_ours(mesh, charts, 2);
  const Stage_times one = run_ours(mesh, charts, 1);
  const double peak = peak_resident_megabytes();
  const double ours = two.mean_shift + two.growth;

  msseg_tool::Method_settings settings;
  settings.charts = charts;
  double vsa_seconds = 0, sdf_seconds = 0;
  if (vsa)
    vsa_seconds = msseg_tool::run_method("vsa", mesh, settings).seconds;
  if (sdf)
    sdf_seconds = msseg_tool::run_method("sdf", mesh, settings).seconds;

  const std::size_t faces = num_faces(mesh);
  const bool timed = !tool.empty();
  char row[1024];
  std::snprintf(
      row, sizeof row,
      "| %s | %zu | %s | %s | %s | %s | %.2f | %.2f | %.2fx | %.2f | %.1f | %.2f | %s | %s | %s "
      "| %s | %.0f | %.1f | %.0f | %zu | %s |",
      name.c_str(), faces, ratio(timed, whole.seconds).c_str(),
      ratio(timed && vsa, whole.seconds / vsa_seconds).c_str(),
      ratio(timed, (whole.read + whole.write) / whole.seconds).c_str(),
      ratio(timed, whole.peak_megabytes).c_str(), two.mean_shift, one.mean_shift,
      one.mean_shift / two.mean_shift, two.growth,
      1e9 * two.growth / double(faces) / double(std::max<std::size_t>(two.stats.iterations, 1)),
      ours, ratio(vsa, vsa_seconds).c_str(), ratio(vsa, ours / vsa_seconds).c_str(),
      ratio(sdf, sdf_seconds).c_str(), ratio(sdf, ours / sdf_seconds).c_str(), peak,
      two.stats.mean_shift_iterations, two.stats.neighbours_per_face, two.stats.iterations,
      msseg::to_string(two.stats.stop_reason));
  std::cout << row << std::endl;
  return 0;
}
