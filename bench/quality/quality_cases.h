// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The quality benchmark's CAD cases: CGAL's mechanical meshes densified with their creases
// kept, and their crease patches as the reference.
#ifndef MSSEG_BENCH_QUALITY_CASES_H
#define MSSEG_BENCH_QUALITY_CASES_H

#include "quality_shapes.h"

#include <cstddef>
#include <string>
#include <vector>

namespace quality {

/// the CGAL data meshes used as CAD parts: fandisk, joint, pinion, rotor, anchor, part.
const std::vector<std::string> &cad_part_names();

/// the faces a densified part is remeshed to, about.
constexpr std::size_t densified_faces = 12000;

/// loads `meshes_dir/name.off` and remeshes it isotropically to about `densified_faces`
/// triangles, its sharp edges (25 degrees) constrained so that the creases stay where they
/// are; throws `std::runtime_error` if the file is missing or unreadable.
Mesh densified_part(const std::string &meshes_dir, const std::string &name);

/// the crease patches of `mesh`: faces flood-filled across edges whose normals turn by less
/// than `angle_degrees` (CGAL::Polygon_mesh_processing::sharp_edges_segmentation).
std::vector<std::size_t> crease_patches(const Mesh &mesh, double angle_degrees);

/// whether the two meshes have the same faces on the same vertex indices.
bool same_faces(const Mesh &a, const Mesh &b);

} // namespace quality

#endif
