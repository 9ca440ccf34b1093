// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// What loading a mesh changed: counts, one line per repair, and the link from every face of
// the file to the mesh face that carries its label. doc/robustness.md lists every repair.
#ifndef MSSEG_IO_MESH_REPAIR_REPORT_H
#define MSSEG_IO_MESH_REPAIR_REPORT_H

#include <cstddef>
#include <string>
#include <vector>

namespace msseg::io {

/// what `read_triangle_mesh_with_repair()` and `polygon_soup_to_triangle_mesh_with_repair()`
/// changed, counted; `actions` has one line per repair that happened (what and how many), in
/// the order they were applied.
struct Mesh_repair_report {
  std::size_t input_vertices = 0; ///< vertices in the file
  std::size_t input_faces = 0;    ///< faces in the file
  /// vertices with the same coordinates as an earlier one, merged into it.
  std::size_t merged_duplicate_vertices = 0;
  /// faces with fewer than 3 distinct vertices (repeated index, collapsed after merging,
  /// fewer than 3 indices) or pinched polygons (a vertex met twice); they map to a neighbour.
  std::size_t dropped_degenerate_faces = 0;
  std::size_t triangulated_faces = 0;      ///< faces with more than 3 vertices
  std::size_t triangles_from_polygons = 0; ///< triangles those faces became
  /// triangles with the same three vertices as an earlier one (either orientation).
  std::size_t removed_duplicate_faces = 0;
  std::size_t removed_isolated_vertices = 0; ///< vertices used by no kept face
  std::size_t reversed_faces = 0;            ///< faces flipped to orient each component
  std::size_t non_manifold_edges = 0;        ///< edges with more than 2 faces, cut apart
  std::size_t non_manifold_vertices = 0;     ///< pinched vertices, split
  std::size_t added_vertex_copies = 0;       ///< vertices added to cut or split the above
  /// kept triangles of zero area (distinct but collinear vertices); downstream handles them.
  std::size_t zero_area_faces = 0;
  std::vector<std::string> actions;
  /// for the k-th face of the file (or polygon of the soup), the index, in `faces(mesh)`
  /// order, of the mesh face that carries its label; `input_faces` entries.
  std::vector<std::size_t> input_face_to_face;
  /// for each mesh face, in `faces(mesh)` order, the face of the file it comes from: the
  /// polygon it is a triangle of (the first one, for a triangle several faces repeat).
  std::vector<std::size_t> face_to_input_face;
  /// the faces of the file dropped as degenerate, ascending; `input_face_to_face` maps each to
  /// a neighbouring mesh face.
  std::vector<std::size_t> dropped_input_faces;

  /// `true` when the file loaded as it is.
  bool empty() const { return actions.empty(); }
  /// the actions on one line, or "no repairs".
  std::string summary() const {
    if (actions.empty())
      return "no repairs";
    std::string line;
    for (const std::string &a : actions)
      line += (line.empty() ? "" : "; ") + a;
    return line;
  }
};

} // namespace msseg::io

#endif // MSSEG_IO_MESH_REPAIR_REPORT_H
