// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Loading and writing meshes for the command-line tool.
#ifndef MSSEG_TOOL_MESH_IO_H
#define MSSEG_TOOL_MESH_IO_H

#include "exit_codes.h"

#include <msseg/io/read_triangle_mesh_with_repair.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstddef>
#include <string>
#include <vector>

namespace msseg_tool {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

/// A mesh as loaded, with the link back to the faces of the input file.
struct Loaded_mesh {
  Mesh mesh;
  /// for the k-th face of the input file, the index of the mesh face that carries its label.
  std::vector<std::size_t> input_face_to_face;
  /// one line per repair applied while loading; empty when the file loaded as it is.
  std::vector<std::string> repairs;
  /// the repairs counted one by one (`repairs` is `report.actions`, `input_face_to_face` is
  /// `report.input_face_to_face`).
  msseg::io::Mesh_repair_report report;
};

/// reads `path` (OFF, OBJ, PLY or STL) with `msseg::io::read_triangle_mesh_with_repair()`;
/// throws `Usage_error` with its one-line message on failure (see doc/robustness.md).
Loaded_mesh load_mesh(const std::string &path);

/// the labels of the input file's faces, in the input file's order.
template <class FaceLabel>
std::vector<FaceLabel> labels_of_input_faces(const Loaded_mesh &loaded,
                                             const std::vector<FaceLabel> &face_labels) {
  std::vector<FaceLabel> labels;
  labels.reserve(loaded.input_face_to_face.size());
  for (std::size_t f : loaded.input_face_to_face)
    labels.push_back(face_labels[f]);
  return labels;
}

} // namespace msseg_tool

#endif
