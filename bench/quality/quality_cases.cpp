// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "quality_cases.h"

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace quality {

namespace PMP = CGAL::Polygon_mesh_processing;

const std::vector<std::string> &cad_part_names() {
  static const std::vector<std::string> names = {"fandisk", "joint",  "pinion",
                                                 "rotor",   "anchor", "part"};
  return names;
}

Mesh densified_part(const std::string &meshes_dir, const std::string &name) {
  const std::string path = meshes_dir + "/" + name + ".off";
  if (!std::filesystem::exists(path))
    throw std::runtime_error("missing CAD part '" + path + "'");
  Mesh mesh = msseg_tool::load_mesh(path).mesh;
  // An equilateral triangle of edge L has area sqrt(3)/4 L^2.
  const double area = PMP::area(mesh);
  const double target = std::sqrt(4 * area / (std::sqrt(3.) * double(densified_faces)));
  auto sharp = mesh.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  PMP::detect_sharp_edges(mesh, 25., sharp);
  PMP::isotropic_remeshing(
      faces(mesh), target, mesh,
      CGAL::parameters::number_of_iterations(3).edge_is_constrained_map(sharp));
  mesh.remove_property_map(sharp);
  mesh.collect_garbage();
  return mesh;
}

std::vector<std::size_t> crease_patches(const Mesh &mesh, double angle_degrees) {
  Mesh copy = mesh; // the edge marks are stored in the mesh
  auto sharp = copy.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  std::vector<std::size_t> patch(num_faces(copy), 0);
  PMP::sharp_edges_segmentation(
      copy, angle_degrees, sharp,
      boost::make_iterator_property_map(patch.begin(), get(CGAL::face_index, copy)));
  return patch;
}

bool same_faces(const Mesh &a, const Mesh &b) {
  if (num_faces(a) != num_faces(b) || num_vertices(a) != num_vertices(b))
    return false;
  for (auto f : faces(a)) {
    auto ha = halfedge(f, a), hb = halfedge(f, b);
    for (int k = 0; k < 3; ++k, ha = next(ha, a), hb = next(hb, b))
      if (std::size_t(target(ha, a)) != std::size_t(target(hb, b)))
        return false;
  }
  return true;
}

} // namespace quality
