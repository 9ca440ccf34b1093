// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh_from_arrays.h"

#include <msseg/io/polygon_soup_to_triangle_mesh_with_repair.h>
#include <msseg/io/read_triangle_mesh_with_repair.h>

#include <pybind11/stl.h>

namespace msseg_python {

Loaded_mesh mesh_from_soup(Soup soup) {
  Loaded_mesh loaded;
  loaded.report = msseg::io::polygon_soup_to_triangle_mesh_with_repair(
      std::move(soup.points), std::move(soup.polygons), loaded.mesh);
  return loaded;
}

Loaded_mesh mesh_from_file(const std::string &path) {
  Loaded_mesh loaded;
  loaded.report = msseg::io::read_triangle_mesh_with_repair(path, loaded.mesh);
  return loaded;
}

py::array_t<double> vertex_array(const Mesh &mesh) {
  return rows_of_three(mesh.number_of_vertices(), [&](std::size_t i, double *out) {
    const Point &p = mesh.point(Mesh::Vertex_index(Mesh::size_type(i)));
    out[0] = p.x();
    out[1] = p.y();
    out[2] = p.z();
  });
}

py::array_t<long long> face_array(const Mesh &mesh) {
  py::array_t<long long> result({py::ssize_t(mesh.number_of_faces()), py::ssize_t(3)});
  long long *out = result.mutable_data();
  for (Mesh::Face_index f : mesh.faces()) {
    // Euler::add_face() makes halfedge(f) the one that ends at the face's first vertex.
    for (Mesh::Vertex_index v : vertices_around_face(mesh.halfedge(f), mesh))
      *out++ = static_cast<long long>(v.idx());
  }
  return result;
}

py::dict report_dict(const Loaded_mesh &loaded) {
  const msseg::io::Mesh_repair_report &r = loaded.report;
  py::dict d;
  d["input_vertices"] = r.input_vertices;
  d["input_faces"] = r.input_faces;
  d["merged_duplicate_vertices"] = r.merged_duplicate_vertices;
  d["dropped_degenerate_faces"] = r.dropped_degenerate_faces;
  d["triangulated_faces"] = r.triangulated_faces;
  d["triangles_from_polygons"] = r.triangles_from_polygons;
  d["removed_duplicate_faces"] = r.removed_duplicate_faces;
  d["removed_isolated_vertices"] = r.removed_isolated_vertices;
  d["reversed_faces"] = r.reversed_faces;
  d["non_manifold_edges"] = r.non_manifold_edges;
  d["non_manifold_vertices"] = r.non_manifold_vertices;
  d["added_vertex_copies"] = r.added_vertex_copies;
  d["zero_area_faces"] = r.zero_area_faces;
  d["actions"] = r.actions;
  d["input_face_to_face"] = vector_to_array<long long>(r.input_face_to_face);
  return d;
}

} // namespace msseg_python
