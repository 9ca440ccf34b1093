// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The quality benchmark's generated mechanical parts (issue 27): turned and prismatic parts
// drawn from a seed, tessellated either finely (to be densified by isotropic remeshing) or as a
// CAD system's STL export, every triangle labelled with the construction face it lies on.
#ifndef MSSEG_BENCH_QUALITY_PARTS_H
#define MSSEG_BENCH_QUALITY_PARTS_H

#include "quality_shapes.h"

#include <cstddef>
#include <string>
#include <vector>

namespace quality {

/// How a part's curved faces are divided.
enum class Tessellation {
  /// a degree per step around every circle and along every arc; planar faces with no interior
  /// points (densify() then remeshes it all)
  fine,
  /// a chord tolerance drawn per part, 16 to 48 segments per full circle; cylinders as strips
  /// of slivers spanning their length, planar faces with no interior points, as STL exports are
  cad_export
};

/// Triangles, each with the construction face (a plane, a cylinder, a cone, a torus section)
/// it lies on, numbered from 0.
struct Labeled_soup {
  Triangle_soup soup;
  std::vector<std::size_t> face;
  std::size_t faces = 0;
};

/// A generated part: what it is, and its tessellation.
struct Generated_part {
  std::string description; ///< e.g. "shaft, 3 sections, 74.2 long, through bore, 2 chamfers"
  std::size_t densified_faces = 12000; ///< about how many faces densify() should give, drawn
                                       ///< from 8,000 to 15,000
  Labeled_soup soup;
};

/// turned part number `index`: a random solid of revolution about z (stepped shaft, annular
/// shoulders, chamfers, grooves, fillets and rounds, a through or blind bore). The same index
/// gives the same part in every tessellation.
Generated_part turned_part(unsigned index, Tessellation tessellation);

/// prismatic part number `index`: a plate, an L or U bracket, or a flange, extruded along z,
/// with through holes, a bolt circle, blind pockets, counterbores, rounded or chamfered
/// corners and, on flanges, a raised hub.
Generated_part prismatic_part(unsigned index, Tessellation tessellation);

/// A mesh with one label per face.
struct Labeled_mesh {
  Mesh mesh;
  std::vector<std::size_t> label;
};

/// the mesh of `soup`, face f carrying `soup.face[f]`.
Labeled_mesh labeled_mesh_of(const Labeled_soup &soup);

/// remeshes `part` isotropically (CGAL::Polygon_mesh_processing::isotropic_remeshing) to about
/// `target_faces` triangles, the construction faces as its `face_patch_map` and the edges
/// between them constrained, so that every new face keeps its exact label.
Labeled_mesh densify(const Labeled_mesh &part, std::size_t target_faces);

/// the reference patch of every face of `part` (a clean tessellation): its construction face,
/// where two construction faces whose shared boundary turns by less than `angle_degrees` on
/// `part` (the mean over its edges, by length) are one patch, as a crease-based reference must
/// see them: a fillet and its tangent sides, unless the fillet is so narrow for the mesh that its
/// rows turn by more. Patches are numbered from 0 in the order of their first face.
std::vector<std::size_t> tangent_patches(const Labeled_mesh &part, double angle_degrees);

/// merges every patch of `labels` with fewer than `least_faces` faces or less than
/// `least_share` of the area into the neighbour it shares the longest boundary with, smallest
/// first, until none is left (or one patch remains); labels are renumbered from 0 in the order
/// of their first face.
std::vector<std::size_t> merge_tiny_patches(const Mesh &mesh, std::vector<std::size_t> labels,
                                            std::size_t least_faces, double least_share);

/// labels renumbered 0, 1, ... in the order of their first face.
std::vector<std::size_t> compact_labels(const std::vector<std::size_t> &labels);

} // namespace quality

#endif
