// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Segments a mesh into charts and prints the chart sizes.
// Usage: segment_mesh_example [mesh.off] [number_of_charts]
//! [segment]
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <msseg/Crease_chart_cost.h>
#include <msseg/segment_mesh.h>

#include <iostream>

using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char **argv) {
  const std::string path = argc > 1 ? argv[1] : MSSEG_CGAL_DATA_DIR "/meshes/fandisk.off";
  const std::size_t wanted = argc > 2 ? std::stoul(argv[2]) : 20;
  Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(path, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << path << "\n";
    return 1;
  }
  auto chart = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:chart").first;
  msseg::Segmentation_statistics stats;
  const std::size_t count =
      msseg::segment_mesh(mesh, wanted, chart,
                          msseg::parameters::chart_cost(msseg::Crease_chart_cost(),
                                                        msseg::parameters::statistics(&stats)));
  std::vector<std::size_t> size(count, 0);
  for (auto f : faces(mesh))
    ++size[chart[f]];
  std::cout << count << " charts from " << stats.modes << " modes, " << stats.iterations
            << " iterations (" << msseg::to_string(stats.stop_reason) << ")\nfaces per chart:";
  for (std::size_t s : size)
    std::cout << " " << s;
  std::cout << "\n";
}
//! [segment]
