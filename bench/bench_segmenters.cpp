// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Times msseg's two stages against CGAL's VSA and SDF on one mesh and prints one Markdown
// table row. Run one process per mesh (bench/run_bench.sh) so that peak memory is per mesh.
//
// usage: bench_segmenters MESH [--charts N] [--loop-subdivide K] [--no-vsa] [--no-sdf] [--header]
#include "mesh_io.h"
#include "segmentation_methods.h"

#include <msseg/grow_charts.h>
#include <msseg/mean_shift_face_normals.h>

#include <CGAL/Real_timer.h>
#include <CGAL/subdivision_method_3.h>

#include <tbb/global_control.h>

#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include <sys/resource.h>

namespace {

using msseg_tool::Mesh;
using Vector = msseg_tool::Kernel::Vector_3;

double peak_resident_megabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0; // kilobytes on Linux
}

struct Stage_times {
  double mean_shift = 0, growth = 0;
  msseg::Segmentation_statistics stats;
};

Stage_times run_ours(const Mesh &mesh, std::size_t charts, int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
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

} // namespace

int main(int argc, char **argv) {
  if (argc < 2) {
    std::cerr << "usage: bench_segmenters MESH [--charts N] [--loop-subdivide K] [--no-vsa] "
                 "[--no-sdf] [--header]\n";
    return 2;
  }
  std::size_t charts = 30;
  int subdivide = 0;
  bool vsa = true, sdf = true, header = false;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--charts") && i + 1 < argc)
      charts = std::stoul(argv[++i]);
    else if (!std::strcmp(argv[i], "--loop-subdivide") && i + 1 < argc)
      subdivide = std::stoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--no-vsa"))
      vsa = false;
    else if (!std::strcmp(argv[i], "--no-sdf"))
      sdf = false;
    else if (!std::strcmp(argv[i], "--header"))
      header = true;
  }
  if (header)
    std::cout << "| mesh | faces | stage 1, 2 thr (s) | stage 1, 1 thr (s) | stage-1 speed-up | "
                 "stage 2 (s) | ours (s) | us / face | VSA (s) | ours / VSA | SDF (s) | "
                 "ours / SDF | peak MB (ours) | MS its / face | neighbours / face & it | "
                 "Lloyd its | stop |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
                 "---|---|---|\n";
  msseg_tool::Loaded_mesh loaded = msseg_tool::load_mesh(argv[1]);
  Mesh &mesh = loaded.mesh;
  std::string name = argv[1];
  name = name.substr(name.find_last_of('/') + 1);
  if (subdivide > 0) {
    CGAL::Subdivision_method_3::Loop_subdivision(mesh,
                                                 CGAL::parameters::number_of_iterations(subdivide));
    name += " (Loop x" + std::to_string(subdivide) + ")";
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
  char row[1024];
  std::snprintf(
      row, sizeof row,
      "| %s | %zu | %.2f | %.2f | %.2fx | %.2f | %.2f | %.2f | %s | %s | %s | %s | %.0f | "
      "%.1f | %.0f | %zu | %s |",
      name.c_str(), faces, two.mean_shift, one.mean_shift, one.mean_shift / two.mean_shift,
      two.growth, ours, 1e6 * ours / double(faces),
      vsa ? std::to_string(vsa_seconds).substr(0, 5).c_str() : "-",
      vsa ? std::to_string(ours / vsa_seconds).substr(0, 5).c_str() : "-",
      sdf ? std::to_string(sdf_seconds).substr(0, 5).c_str() : "-",
      sdf ? std::to_string(ours / sdf_seconds).substr(0, 5).c_str() : "-", peak,
      two.stats.mean_shift_iterations, two.stats.neighbours_per_face, two.stats.iterations,
      msseg::to_string(two.stats.stop_reason));
  std::cout << row << std::endl;
  return 0;
}
