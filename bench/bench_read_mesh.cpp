// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// msseg's reading and repair (include/msseg/io) against what CGAL 5.5 offers for the same job:
// `CGAL::IO::read_polygon_soup()`, then `repair_polygon_soup()`, `orient_polygon_soup()` and
// `polygon_soup_to_polygon_mesh()`. Prints one Markdown row per mesh, the best of K runs of
// each step (doc/robustness.md, "msseg's code or CGAL's").
//
// usage: bench_read_mesh MESH... [--repeat K]
//        bench_read_mesh --cgal-only FILE   CGAL's reader and repair alone, for hostile files
//                                           (bench/io_robustness.sh runs it in a subprocess)
#include <msseg/io/read_triangle_mesh_with_repair.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace {

using Point = CGAL::Simple_cartesian<double>::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Polygons = std::vector<std::vector<std::size_t>>;
namespace PMP = CGAL::Polygon_mesh_processing;

/// the best of `repeat` timings of `run`, in seconds.
double best_of(int repeat, const std::function<void()> &run) {
  double best = 1e300;
  for (int i = 0; i < repeat; ++i) {
    CGAL::Real_timer timer;
    timer.start();
    run();
    best = std::min(best, timer.time());
  }
  return best;
}

std::string read_bytes(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  return msseg::io::internal::read_all_bytes(in);
}

/// CGAL's reader, then its repair, orientation and mesh building, on `path`; prints what each
/// step gave (or the exception), for a file that may be hostile.
int cgal_only(const std::string &path) {
  std::vector<Point> points;
  Polygons polygons;
  try {
    const bool ok =
        CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
    std::printf("read_polygon_soup: %s, %zu points, %zu polygons\n", ok ? "true" : "false",
                points.size(), polygons.size());
    if (!ok)
      return 1;
    PMP::repair_polygon_soup(points, polygons);
    std::printf("repair_polygon_soup: %zu points, %zu polygons left\n", points.size(),
                polygons.size());
    const bool oriented = PMP::orient_polygon_soup(points, polygons);
    Mesh mesh;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
    std::printf("orient_polygon_soup: %s; mesh of %zu faces\n", oriented ? "true" : "false",
                std::size_t(mesh.number_of_faces()));
  } catch (const std::exception &e) {
    std::printf("exception: %s\n", e.what());
    return 2;
  }
  return 0;
}

void row(const std::string &path, int repeat) {
  const std::string type =
      msseg::io::internal::lower_extension(std::filesystem::path(path).extension().string());
  std::string upper = type;
  for (char &c : upper)
    c = char(std::toupper(static_cast<unsigned char>(c)));

  // Reading: the file into a soup.
  std::vector<Point> cgal_points, our_points;
  Polygons cgal_polygons, our_polygons;
  const double cgal_read = best_of(repeat, [&] {
    cgal_points.clear();
    cgal_polygons.clear();
    if (!CGAL::IO::read_polygon_soup(path, cgal_points, cgal_polygons))
      throw std::runtime_error("CGAL cannot read " + path);
  });
  const double our_read = best_of(repeat, [&] {
    our_points.clear();
    our_polygons.clear();
    msseg::io::internal::read_checked_polygon_soup(read_bytes(path), type, upper, our_points,
                                                   our_polygons);
  });
  const bool same_soup = cgal_points == our_points && cgal_polygons == our_polygons;

  // Repair: the soup into a triangle mesh.
  std::size_t cgal_faces = 0, our_faces = 0;
  const double cgal_repair = best_of(repeat, [&] {
    std::vector<Point> points = cgal_points;
    Polygons polygons = cgal_polygons;
    PMP::repair_polygon_soup(points, polygons);
    PMP::orient_polygon_soup(points, polygons);
    Mesh mesh;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
    cgal_faces = mesh.number_of_faces();
  });
  // The orientation alone, which msseg skips when the soup is already an oriented manifold.
  const double cgal_orient = best_of(repeat, [&] {
    std::vector<Point> points = cgal_points;
    Polygons polygons = cgal_polygons;
    PMP::orient_polygon_soup(points, polygons);
  });
  const double our_repair = best_of(repeat, [&] {
    Mesh mesh;
    msseg::io::polygon_soup_to_triangle_mesh_with_repair(our_points, our_polygons, mesh);
    our_faces = mesh.number_of_faces();
  });
  std::printf("| %s | %zu | %.3f | %.3f | %s | %.3f | %.3f | %.3f | %zu | %zu |\n",
              std::filesystem::path(path).filename().c_str(), cgal_polygons.size(), cgal_read,
              our_read, same_soup ? "yes" : "no", cgal_repair, cgal_orient, our_repair, cgal_faces,
              our_faces);
}

} // namespace

int main(int argc, char **argv) {
  std::vector<std::string> meshes;
  int repeat = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--cgal-only" && i + 1 < argc)
      return cgal_only(argv[i + 1]);
    if (a == "--repeat" && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else
      meshes.push_back(a);
  }
  if (meshes.empty()) {
    std::cerr << "usage: bench_read_mesh MESH... [--repeat K] | --cgal-only FILE\n";
    return 2;
  }
  std::printf("| mesh | faces | CGAL read (s) | msseg read (s) | same soup | CGAL repair + orient "
              "+ mesh (s) | CGAL orient alone (s) | msseg repair + mesh (s) | CGAL faces | msseg "
              "faces |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string &mesh : meshes)
    row(mesh, repeat);
  return 0;
}
