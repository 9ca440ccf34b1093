// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Scoring labels given per face of the input: the faces the repair removed put back, each as
// a face of its own, so that every input face is scored with its own label (issue 28).
#ifndef MSSEG_IO_ADD_REMOVED_INPUT_FACES_H
#define MSSEG_IO_ADD_REMOVED_INPUT_FACES_H

#include <msseg/io/Mesh_repair_report.h>

#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <vector>

namespace msseg::io {

/// adds to `mesh`, the repaired mesh that `report` describes, an isolated triangle for each
/// input face the repair removed, in input order: a copy of the face it maps to for a
/// duplicate, a zero-area triangle at a corner of the face it maps to for a dropped degenerate
/// one. Returns, for every face of `mesh` after the call in index order, the input face whose
/// label it carries: `report.face_to_input_face`, then the removed input faces.
template <class Point>
std::vector<std::size_t> add_removed_input_faces(CGAL::Surface_mesh<Point> &mesh,
                                                 const Mesh_repair_report &report) {
  using Mesh = CGAL::Surface_mesh<Point>;
  std::vector<std::size_t> face_input = report.face_to_input_face;
  std::vector<bool> represented(report.input_face_to_face.size(), false), dropped = represented;
  for (std::size_t input : face_input)
    represented[input] = true;
  for (std::size_t input : report.dropped_input_faces)
    dropped[input] = true;
  for (std::size_t input = 0; input < represented.size(); ++input) {
    if (represented[input])
      continue;
    const typename Mesh::Face_index twin(
        typename Mesh::size_type(report.input_face_to_face[input]));
    std::vector<Point> corner_points;
    for (auto v : vertices_around_face(mesh.halfedge(twin), mesh))
      corner_points.push_back(mesh.point(v));
    if (dropped[input]) // a degenerate face has no area: three copies of one corner
      corner_points.assign(3, corner_points.front());
    std::vector<typename Mesh::Vertex_index> corners;
    for (const Point &p : corner_points)
      corners.push_back(mesh.add_vertex(p));
    mesh.add_face(corners);
    face_input.push_back(input);
  }
  return face_input;
}

/// the label of every face of a mesh completed by `add_removed_input_faces()`, whose result is
/// `face_input`, from `input_labels`, one per input face.
inline std::vector<std::size_t>
labels_of_input_faces(const std::vector<std::size_t> &face_input,
                      const std::vector<std::size_t> &input_labels) {
  std::vector<std::size_t> labels;
  labels.reserve(face_input.size());
  for (std::size_t input : face_input)
    labels.push_back(input_labels[input]);
  return labels;
}

} // namespace msseg::io

#endif
