// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Phase 1 on one and on two threads (doc/performance.md, "Portable Phase 1"), on cached
// stage-1 normals: one full growth from 30 seeds split into two parts and grown into shared
// labels, against the one-thread engine, then `Chart_growing::run(30)`. Prints one line per
// round, with hashes of the labels so that runs can be compared.
//
// usage: phase1_threads MESH [--loop-subdivide K] [--rounds R]
// built on demand: cmake --build build --target phase1_threads
#include <msseg/Chart_growing.h>
#include <msseg/internal/concurrent_growth.h>
#include <msseg/mean_shift_face_normals.h>

#include <CGAL/Real_timer.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/subdivision_method_3.h>

#include <tbb/global_control.h>

#include <time.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Cost = msseg::Crease_and_concavity_chart_cost;
namespace in = msseg::internal;

double thread_cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

template <class Labels> unsigned long long hash_of(const Labels &labels) {
  std::uint64_t hash = 1469598103934665603ull; // FNV-1a over the charts
  for (const auto &l : labels)
    hash = (hash ^ std::uint64_t(l)) * 1099511628211ull;
  return (unsigned long long)hash;
}

} // namespace

int main(int argc, char **argv) {
  Mesh mesh;
  if (argc < 2 || !CGAL::IO::read_polygon_mesh(argv[1], mesh)) {
    std::fprintf(stderr, "usage: phase1_threads MESH [--loop-subdivide K] [--rounds R]\n");
    return 2;
  }
  int loops = 0, rounds = 3;
  for (int a = 2; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--loop-subdivide"))
      loops = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--rounds"))
      rounds = std::atoi(argv[a + 1]);
  }
  if (loops > 0)
    CGAL::Subdivision_method_3::Loop_subdivision(mesh,
                                                 CGAL::parameters::number_of_iterations(loops));
  auto normals = mesh.add_property_map<Mesh::Face_index, Kernel::Vector_3>("f:n").first;
  msseg::mean_shift_face_normals(mesh, normals);
  const auto np = CGAL::parameters::default_values();
  const in::Face_data data = in::collect_face_data(mesh, np);
  const in::Dual_graph graph = in::build_dual_graph(mesh, np);
  const std::vector<Eigen::Vector3d> normal = in::face_normal_vectors(mesh, normals, np);
  std::vector<double> weight(num_edges(graph));
  in::for_each_arc<CGAL::Sequential_tag>(graph, [&](std::uint32_t u, std::uint32_t v,
                                                    std::size_t e) {
    weight[e] =
        Cost()(msseg::Chart_cost_edge{normal[u], normal[v], data.centroid[u], data.centroid[v]}) +
        1e-5;
  });
  std::vector<std::uint32_t> seeds; // 30 seeds spread over the face indices
  for (std::uint64_t k = 0; k < 30; ++k)
    seeds.push_back(std::uint32_t(k * 2654435761u % data.size()));
  std::vector<in::Chart_label> start(data.size(), in::unreached_label);
  for (std::uint32_t k = 0; k < seeds.size(); ++k)
    start[seeds[k]] = in::Chart_label{0., k};
  const auto parts = in::split_sources_by_chart(seeds, start, data.centroid, {}, 2);
  std::printf("%zu faces\n", data.size());
  for (int r = 0; r < rounds; ++r) {
    std::vector<in::Chart_label> one = start;
    double t = thread_cpu_seconds();
    in::grow_with_weights(graph, seeds, one, weight);
    const double exclusive = thread_cpu_seconds() - t;
    double shared[2] = {0, 0}, run[2] = {0, 0};
    bool same = true;
    unsigned long long charts[2] = {0, 0};
    for (int threads : {1, 2}) {
      const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                      std::size_t(threads));
      std::vector<in::Chart_label> several = start;
      CGAL::Real_timer wall;
      t = thread_cpu_seconds();
      wall.start();
      in::grow_parts_concurrently<CGAL::Parallel_tag>(graph, parts, several, weight);
      // One thread: its CPU time, the cost of the shared labels; two: the wall time.
      shared[threads - 1] = threads == 1 ? thread_cpu_seconds() - t : wall.time();
      for (std::size_t f = 0; f < one.size(); ++f)
        same = same && one[f].distance == several[f].distance && one[f].chart == several[f].chart;
      msseg::Chart_growing<Mesh, Cost, CGAL::Parallel_tag> growing(mesh, normals);
      wall.reset();
      growing.run(30);
      run[threads - 1] = wall.time();
      std::vector<std::size_t> chart(num_faces(mesh));
      growing.write_charts(
          boost::make_iterator_property_map(chart.begin(), get(CGAL::face_index, mesh)));
      charts[threads - 1] = hash_of(chart);
    }
    std::printf("round %d: growth, 1 thread, %.1f ms CPU alone, %.1f ms CPU in 2 shared parts; "
                "2 threads %.1f ms; labels %s; run(30) %.2f s on 1 thread, %.2f s on 2; "
                "charts %016llx %016llx\n",
                r, 1000 * exclusive, 1000 * shared[0], 1000 * shared[1],
                same ? "identical" : "DIFFER", run[0], run[1], charts[0], charts[1]);
    std::fflush(stdout);
  }
}
