// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact mesh output: every coordinate written reads back bit for bit, faces keep their order
// and vertex indices. PLY is binary little-endian (raw doubles) or text; text numbers are the
// shortest form that reads back exactly (std::to_chars).
#ifndef MSSEG_TOOL_MESH_WRITERS_H
#define MSSEG_TOOL_MESH_WRITERS_H

#include "mesh_io.h"

#include <CGAL/IO/Color.h>

#include <cstddef>
#include <string>
#include <vector>

namespace msseg_tool {

/// What is written per face besides its vertices; either may be null. Both are indexed by
/// face index.
struct Face_attributes {
  const std::vector<CGAL::IO::Color> *colors =
      nullptr; ///< PLY: uchar red, green, blue, alpha; OFF: r g b
  const std::vector<std::size_t> *charts = nullptr; ///< PLY only: int chart
};

/// the extensions `write_mesh` writes: .ply, .off and .obj (.stl through CGAL).
bool is_writable_mesh_extension(const std::string &extension);

/// the bytes of `mesh` in the format of `extension` (".ply", ".off", ".obj" or ".stl"): PLY
/// binary unless `ascii`; STL through CGAL, whose binary form holds floats. Throws
/// `Usage_error` for another extension.
std::string mesh_bytes(const std::string &extension, const Mesh &mesh, bool ascii,
                       const Face_attributes &attributes = {});

/// writes `mesh` to `path` alone, atomically (`Output_files`), in the format of its extension.
/// A run with several outputs adds them all to one `Output_files` and writes `mesh_bytes()`.
void write_mesh(const std::string &path, const Mesh &mesh, bool ascii,
                const Face_attributes &attributes = {});

} // namespace msseg_tool

#endif
