// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Meshes and measures shared by the smoothing tests: grids, cubes, noise, face normals.
#ifndef MSSEG_TEST_SMOOTHING_SHAPES_H
#define MSSEG_TEST_SMOOTHING_SHAPES_H

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Random.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace smoothing_shapes {

typedef CGAL::Simple_cartesian<double> K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Face_index Face;

const double pi = 3.14159265358979323846;

/// an n x n grid of squares on [0,1]^2 at z = 0, each cut into two triangles.
inline Mesh make_plane(int n) {
  Mesh mesh;
  std::vector<Vertex> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      v.push_back(mesh.add_vertex(Point(double(i) / n, double(j) / n, 0)));
  auto id = [n](int i, int j) { return std::size_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      mesh.add_face(v[id(i, j)], v[id(i + 1, j)], v[id(i + 1, j + 1)]);
      mesh.add_face(v[id(i, j)], v[id(i + 1, j + 1)], v[id(i, j + 1)]);
    }
  return mesh;
}

/// the cube [0,1]^3 with each side an n x n grid of squares cut into triangles, outward.
inline Mesh make_cube(int n) {
  Mesh mesh;
  std::map<std::array<int, 3>, Vertex> lattice;
  auto vertex = [&](std::array<int, 3> p) {
    auto it = lattice.find(p);
    if (it != lattice.end())
      return it->second;
    Vertex v = mesh.add_vertex(Point(double(p[0]) / n, double(p[1]) / n, double(p[2]) / n));
    lattice.emplace(p, v);
    return v;
  };
  // For each side: the fixed axis, its value, and in-plane axes u, v with u x v outward.
  const int sides[6][4] = {{0, n, 1, 2}, {0, 0, 2, 1}, {1, n, 2, 0},
                           {1, 0, 0, 2}, {2, n, 0, 1}, {2, 0, 1, 0}};
  for (const auto &s : sides)
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        auto corner = [&](int da, int db) {
          std::array<int, 3> p;
          p[s[0]] = s[1];
          p[s[2]] = a + da;
          p[s[3]] = b + db;
          return vertex(p);
        };
        const Vertex c00 = corner(0, 0), c10 = corner(1, 0), c11 = corner(1, 1), c01 = corner(0, 1);
        mesh.add_face(c00, c10, c11);
        mesh.add_face(c00, c11, c01);
      }
  return mesh;
}

inline double mean_edge_length(const Mesh &mesh) {
  double total = 0;
  for (auto e : mesh.edges())
    total += std::sqrt(
        CGAL::squared_distance(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1))));
  return total / double(mesh.number_of_edges());
}

/// moves each vertex by a vector uniform in [-amplitude, amplitude]^3 (z only if `z_only`).
template <class G> void add_noise(G &g, double amplitude, unsigned int seed, bool z_only = false) {
  CGAL::Random rng(seed);
  auto vpm = get(CGAL::vertex_point, g);
  for (auto v : vertices(g)) {
    const double dx = rng.get_double(-amplitude, amplitude),
                 dy = rng.get_double(-amplitude, amplitude),
                 dz = rng.get_double(-amplitude, amplitude);
    put(vpm, v, get(vpm, v) + (z_only ? Vector(0, 0, dz) : Vector(dx, dy, dz)));
  }
}

template <class G>
Vector face_normal(const G &g, typename boost::graph_traits<G>::face_descriptor f) {
  auto vpm = get(CGAL::vertex_point, g);
  auto h = halfedge(f, g);
  const Point p = get(vpm, source(h, g)), q = get(vpm, target(h, g)),
              r = get(vpm, target(next(h, g), g));
  const Vector n = CGAL::cross_product(q - p, r - p);
  const double l = std::sqrt(n.squared_length());
  return l > 0 ? n / l : CGAL::NULL_VECTOR;
}

template <class G>
double face_area(const G &g, typename boost::graph_traits<G>::face_descriptor f) {
  auto vpm = get(CGAL::vertex_point, g);
  auto h = halfedge(f, g);
  return std::sqrt(CGAL::squared_area(get(vpm, source(h, g)), get(vpm, target(h, g)),
                                      get(vpm, target(next(h, g), g))));
}

/// the coordinate axis (with sign) nearest to `n`.
inline Vector nearest_axis(const Vector &n) {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(n[i]) > std::abs(n[k]))
      k = i;
  double c[3] = {0, 0, 0};
  c[k] = n[k] > 0 ? 1 : -1;
  return Vector(c[0], c[1], c[2]);
}

} // namespace smoothing_shapes

#endif
