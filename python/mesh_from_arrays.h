// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The meshes the module works on: built from arrays or read from a file with the repair
// the tool applies, and turned back into arrays and a report dict.
#ifndef MSSEG_PYTHON_MESH_FROM_ARRAYS_H
#define MSSEG_PYTHON_MESH_FROM_ARRAYS_H

#include "array_conversion.h"
#include "mesh_io.h"

#include <pybind11/pybind11.h>

#include <string>

namespace msseg_python {

using msseg_tool::Loaded_mesh;

/// the repaired triangle mesh of `soup`, with the link from the soup's faces to the mesh's;
/// throws `msseg::io::Input_error` (raised as ValueError) for an empty soup, an index out of
/// range, NaN or infinite coordinates, or only degenerate faces.
Loaded_mesh mesh_from_soup(Soup soup);

/// the mesh file `path` loaded as `msseg segment` loads it; throws `msseg_tool::Usage_error`
/// with the tool's message.
Loaded_mesh mesh_from_file(const std::string &path);

/// the positions (n x 3 float64) of the mesh's vertices, in index order.
py::array_t<double> vertex_array(const Mesh &mesh);

/// the vertex indices (m x 3 int64) of the mesh's faces, in index order, each in the order
/// the mesh was built from, so that `mesh_from_soup()` rebuilds the same mesh.
py::array_t<long long> face_array(const Mesh &mesh);

/// the repair report as a dict: every count, `actions`, and `input_face_to_face`.
py::dict report_dict(const Loaded_mesh &loaded);

} // namespace msseg_python

#endif
