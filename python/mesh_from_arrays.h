// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The meshes the module works on: built from arrays or read from a file with the repair of
// `msseg::io` (the tool's too), and turned back into arrays and a report dict.
#ifndef MSSEG_PYTHON_MESH_FROM_ARRAYS_H
#define MSSEG_PYTHON_MESH_FROM_ARRAYS_H

#include "array_conversion.h"

#include <msseg/io/Mesh_repair_report.h>

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace msseg_python {

/// A repaired mesh and its report, whose `input_face_to_face` links the rows of `F` (or the
/// faces of a file) to the mesh's faces.
struct Loaded_mesh {
  Mesh mesh;
  msseg::io::Mesh_repair_report report;
};

/// the repaired triangle mesh of `soup`; throws `msseg::io::Input_error` (raised as
/// ValueError) for an empty soup, an index out of range, NaN or infinite coordinates, or only
/// degenerate faces.
Loaded_mesh mesh_from_soup(Soup soup);

/// the mesh file `path` loaded and repaired as `msseg segment` loads it; throws
/// `msseg::io::Input_error` with the message the tool prints.
Loaded_mesh mesh_from_file(const std::string &path);

/// per row of the input (in input order), the value of the mesh face that carries it.
template <class T>
std::vector<T> values_of_input_rows(const Loaded_mesh &loaded, const std::vector<T> &per_face) {
  std::vector<T> values;
  values.reserve(loaded.report.input_face_to_face.size());
  for (std::size_t f : loaded.report.input_face_to_face)
    values.push_back(per_face[f]);
  return values;
}

/// the positions (n x 3 float64) of the mesh's vertices, in index order.
py::array_t<double> vertex_array(const Mesh &mesh);

/// the vertex indices (m x 3 int64) of the mesh's faces, in index order, each in the order
/// the mesh was built from, so that `mesh_from_soup()` rebuilds the same mesh.
py::array_t<long long> face_array(const Mesh &mesh);

/// the repair report as a dict: every count, `actions`, and `input_face_to_face`.
py::dict report_dict(const Loaded_mesh &loaded);

} // namespace msseg_python

#endif
