// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The quality benchmark's synthetic solids: flat-faced polyhedra and polycubes, refined by a
// barycentric lattice, with their exact face labels; plus the mesh edits the cases share
// (vertex noise, 1-to-4 midpoint split).
#ifndef MSSEG_BENCH_QUALITY_SHAPES_H
#define MSSEG_BENCH_QUALITY_SHAPES_H

#include "mesh_io.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace quality {

using msseg_tool::Mesh;
using msseg_tool::Point;
using Vector = msseg_tool::Kernel::Vector_3;

/// Triangles over indexed points, oriented outwards.
struct Triangle_soup {
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

/// A flat-faced solid: its coarse triangulation and the lattice count that refines it.
struct Flat_solid {
  std::string name;
  Triangle_soup coarse;
  int lattice = 1; ///< every coarse triangle becomes lattice^2 triangles
};

/// octahedron (lattice 21: the 3,528 faces of the paper's Fig. 4), icosahedron, cube,
/// L-block and three steps, each refined to 2,000-3,600 faces.
std::vector<Flat_solid> flat_solids();

/// A refined solid: the mesh, each face's true planar face, and each face's true unit normal.
struct Labeled_solid {
  Mesh mesh;
  std::vector<std::size_t> face_label;
  std::vector<Vector> true_normal;
  std::size_t faces_of_solid = 0; ///< the number of planar faces
};

/// refines `solid` and labels its faces by the coplanar patches of the coarse triangulation.
Labeled_solid refine(const Flat_solid &solid);

/// the mesh of a soup whose triangles keep their order as face indices.
Mesh mesh_of(const Triangle_soup &soup);

/// moves each vertex by a uniform random point of the ball of radius
/// `fraction` times the mean edge length; the same `seed` gives the same mesh.
void add_vertex_noise(Mesh &mesh, double fraction, unsigned seed);

/// moves each vertex by a Gaussian offset whose three coordinates have standard deviation
/// `fraction` times the mean edge length (about 2.2 times the amplitude of the ball noise of the
/// same fraction).
void add_gaussian_vertex_noise(Mesh &mesh, double fraction, unsigned seed);

/// splits every triangle into four at its edge midpoints (the surface does not change);
/// `parent[f]` is the face of `mesh` that new face `f` lies in.
Mesh split_in_four(const Mesh &mesh, std::vector<std::size_t> &parent);

} // namespace quality

#endif
