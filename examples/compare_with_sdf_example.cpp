// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Segments one mesh with msseg and with CGAL's SDF segmentation, then scores each against the
// other with the Princeton benchmark's metrics.
// Usage: compare_with_sdf_example [mesh.off] [number_of_charts] [sdf_clusters]
//! [compare]
#include <CGAL/Real_timer.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/mesh_segmentation.h>

#include <msseg/metrics/segmentation_metrics.h>
#include <msseg/segment_mesh.h>

#include <iostream>

using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Face = Mesh::Face_index;

int main(int argc, char **argv) {
  const std::string path = argc > 1 ? argv[1] : MSSEG_CGAL_DATA_DIR "/meshes/camel.off";
  const std::size_t charts = argc > 2 ? std::stoul(argv[2]) : 10;
  const std::size_t clusters = argc > 3 ? std::stoul(argv[3]) : 5;
  Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(path, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << path << "\n";
    return 1;
  }

  // msseg: mean shift, then region growing.
  CGAL::Real_timer timer;
  timer.start();
  auto ours = mesh.add_property_map<Face, std::size_t>("f:ours").first;
  const std::size_t our_count = msseg::segment_mesh(mesh, charts, ours);
  const double our_seconds = timer.time();

  // CGAL's SDF: shape diameter values, then graph-cut clustering.
  timer.reset();
  auto sdf = mesh.add_property_map<Face, double>("f:sdf").first;
  auto theirs = mesh.add_property_map<Face, std::size_t>("f:sdf_segment").first;
  CGAL::sdf_values(mesh, sdf);
  const std::size_t sdf_count = CGAL::segmentation_from_sdf_values(mesh, sdf, theirs, clusters);
  const double sdf_seconds = timer.time();

  // Each scored against the other: the metrics are not symmetric in Rm and Rf.
  const msseg::Segmentation_metrics m = msseg::segmentation_metrics(mesh, ours, theirs);
  std::cout << path << ", " << num_faces(mesh) << " faces\n"
            << "msseg: " << our_count << " charts in " << our_seconds << " s\n"
            << "SDF:   " << sdf_count << " segments in " << sdf_seconds << " s\n"
            << "msseg against SDF: HD " << m.hamming.distance << " (Rm " << m.hamming.rm << ", Rf "
            << m.hamming.rf << "), 1 - RI " << 1 - m.rand_index << ", GCE " << m.consistency.gce
            << ", LCE " << m.consistency.lce << "\n";
}
//! [compare]
