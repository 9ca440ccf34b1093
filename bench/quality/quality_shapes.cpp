// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "quality_shapes.h"

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/point_generators_3.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace quality {

namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

Triangle_soup triangles_of(const Mesh &mesh) {
  Triangle_soup soup;
  for (auto v : vertices(mesh))
    soup.points.push_back(mesh.point(v));
  for (auto f : faces(mesh)) {
    std::array<std::size_t, 3> t;
    int k = 0;
    for (auto v : vertices_around_face(halfedge(f, mesh), mesh))
      t[k++] = std::size_t(v);
    soup.triangles.push_back(t);
  }
  return soup;
}

// Convex solids are the hull of their corners; CGAL orients the hull outwards.
Triangle_soup convex_solid(const std::vector<Point> &corners) {
  Mesh hull;
  CGAL::convex_hull_3(corners.begin(), corners.end(), hull);
  return triangles_of(hull);
}

std::vector<Point> icosahedron_corners() {
  const double phi = (1 + std::sqrt(5.)) / 2;
  std::vector<Point> corners;
  for (double a : {-1., 1.})
    for (double b : {-phi, phi}) {
      corners.emplace_back(0, a, b);
      corners.emplace_back(a, b, 0);
      corners.emplace_back(b, 0, a);
    }
  return corners;
}

// The exposed unit squares of a set of unit cells, two triangles each.
Triangle_soup polycube(const std::vector<std::array<int, 3>> &cells) {
  const std::set<std::array<int, 3>> solid(cells.begin(), cells.end());
  Triangle_soup soup;
  std::map<std::array<int, 3>, std::size_t> corner_index;
  auto corner = [&](const std::array<int, 3> &c) {
    auto inserted = corner_index.emplace(c, soup.points.size());
    if (inserted.second)
      soup.points.emplace_back(c[0], c[1], c[2]);
    return inserted.first->second;
  };
  for (const auto &cell : solid)
    for (int axis = 0; axis < 3; ++axis)
      for (int dir : {-1, 1}) {
        std::array<int, 3> beyond = cell;
        beyond[axis] += dir;
        if (solid.count(beyond))
          continue;
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        std::array<std::size_t, 4> quad; // counter-clockwise seen from +axis
        for (int k = 0; k < 4; ++k) {
          std::array<int, 3> c = cell;
          c[axis] += dir > 0 ? 1 : 0;
          c[u] += (k == 1 || k == 2) ? 1 : 0;
          c[v] += k >= 2 ? 1 : 0;
          quad[k] = corner(c);
        }
        if (dir > 0) {
          soup.triangles.push_back({quad[0], quad[1], quad[2]});
          soup.triangles.push_back({quad[0], quad[2], quad[3]});
        } else {
          soup.triangles.push_back({quad[0], quad[2], quad[1]});
          soup.triangles.push_back({quad[0], quad[3], quad[2]});
        }
      }
  return soup;
}

// Cuts each triangle (a, b, c) at the points (i a + j b + k c) / n, i + j + k = n. A lattice
// point is keyed by its nonzero weights on the coarse corners, so that triangles sharing an
// edge share its points exactly.
Triangle_soup lattice_subdivision(const Triangle_soup &coarse, int n,
                                  std::vector<std::size_t> &parent) {
  Triangle_soup fine;
  std::map<std::array<std::size_t, 6>, std::size_t> index;
  for (std::size_t t = 0; t < coarse.triangles.size(); ++t) {
    const auto &corner = coarse.triangles[t];
    auto point = [&](int j, int k) {
      const int w[3] = {n - j - k, j, k};
      std::array<std::pair<std::size_t, int>, 3> weights;
      for (int c = 0; c < 3; ++c)
        weights[c] = {w[c] ? corner[c] : std::size_t(-1), w[c]};
      std::sort(weights.begin(), weights.end());
      const std::array<std::size_t, 6> key = {weights[0].first, std::size_t(weights[0].second),
                                              weights[1].first, std::size_t(weights[1].second),
                                              weights[2].first, std::size_t(weights[2].second)};
      auto inserted = index.emplace(key, fine.points.size());
      if (inserted.second) {
        Vector sum = CGAL::NULL_VECTOR;
        for (int c = 0; c < 3; ++c)
          sum = sum + (w[c] / double(n)) * (coarse.points[corner[c]] - CGAL::ORIGIN);
        fine.points.push_back(CGAL::ORIGIN + sum);
      }
      return inserted.first->second;
    };
    for (int j = 0; j < n; ++j)
      for (int k = 0; j + k < n; ++k) {
        fine.triangles.push_back({point(j, k), point(j + 1, k), point(j, k + 1)});
        parent.push_back(t);
        if (j + k + 1 < n) {
          fine.triangles.push_back({point(j + 1, k), point(j + 1, k + 1), point(j, k + 1)});
          parent.push_back(t);
        }
      }
  }
  return fine;
}

} // namespace

std::vector<Flat_solid> flat_solids() {
  std::vector<Point> octahedron, cube;
  for (double s : {-1., 1.}) {
    octahedron.insert(octahedron.end(), {Point(s, 0, 0), Point(0, s, 0), Point(0, 0, s)});
    for (double t : {-1., 1.})
      for (double r : {-1., 1.})
        cube.emplace_back(s, t, r);
  }
  return {
      {"octahedron", convex_solid(octahedron), 21},
      {"icosahedron", convex_solid(icosahedron_corners()), 11},
      {"cube", convex_solid(cube), 14},
      {"L-block", polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), 9},
      {"steps", polycube({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 0, 1}, {2, 0, 1}, {2, 0, 2}}), 7}};
}

Mesh mesh_of(const Triangle_soup &soup) {
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(soup.points, soup.triangles, mesh);
  return mesh;
}

Labeled_solid refine(const Flat_solid &solid) {
  // Coplanar coarse triangles meet at 0 degrees, distinct faces at 40 degrees or more.
  Mesh coarse = mesh_of(solid.coarse);
  auto sharp = coarse.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  std::vector<std::size_t> coarse_label(num_faces(coarse));
  Labeled_solid out;
  out.faces_of_solid = PMP::sharp_edges_segmentation(
      coarse, 1.0, sharp,
      boost::make_iterator_property_map(coarse_label.begin(), get(CGAL::face_index, coarse)));
  std::vector<std::size_t> parent;
  out.mesh = mesh_of(lattice_subdivision(solid.coarse, solid.lattice, parent));
  for (std::size_t t : parent) {
    out.face_label.push_back(coarse_label[t]);
    out.true_normal.push_back(PMP::compute_face_normal(Mesh::Face_index(t), coarse));
  }
  return out;
}

namespace {
double mean_edge_length(const Mesh &mesh) {
  double length = 0;
  for (auto e : edges(mesh))
    length += PMP::edge_length(e, mesh);
  return length / double(num_edges(mesh));
}
} // namespace

void add_gaussian_vertex_noise(Mesh &mesh, double fraction, unsigned seed) {
  const double sigma = fraction * mean_edge_length(mesh);
  CGAL::Random random(seed);
  // Box-Muller on CGAL::Random, so the mesh is the same whatever the standard library.
  const auto gaussian = [&] {
    const double u = 1. - random.get_double(), v = random.get_double();
    return sigma * std::sqrt(-2. * std::log(u)) * std::cos(2. * CGAL_PI * v);
  };
  for (auto v : vertices(mesh)) {
    const double x = gaussian(), y = gaussian(), z = gaussian();
    mesh.point(v) = mesh.point(v) + Vector(x, y, z);
  }
}

void add_vertex_noise(Mesh &mesh, double fraction, unsigned seed) {
  const double length = mean_edge_length(mesh);
  CGAL::Random random(seed);
  CGAL::Random_points_in_sphere_3<Point> offsets(fraction * length, random);
  for (auto v : vertices(mesh))
    mesh.point(v) = mesh.point(v) + (*offsets++ - CGAL::ORIGIN);
}

Mesh split_in_four(const Mesh &mesh, std::vector<std::size_t> &parent) {
  Triangle_soup soup = triangles_of(mesh);
  std::vector<std::size_t> midpoint(num_edges(mesh));
  for (auto e : edges(mesh)) {
    midpoint[std::size_t(e)] = soup.points.size();
    soup.points.push_back(CGAL::midpoint(mesh.point(source(e, mesh)), mesh.point(target(e, mesh))));
  }
  soup.triangles.clear();
  parent.clear();
  for (auto f : faces(mesh)) {
    std::array<std::size_t, 3> c, m; // corners, and the midpoint of the edge after each corner
    int k = 0;
    for (auto h : halfedges_around_face(halfedge(f, mesh), mesh)) {
      c[k] = std::size_t(source(h, mesh));
      m[k++] = midpoint[std::size_t(edge(h, mesh))];
    }
    for (const auto &t : {std::array<std::size_t, 3>{c[0], m[0], m[2]},
                          std::array<std::size_t, 3>{m[0], c[1], m[1]},
                          std::array<std::size_t, 3>{m[2], m[1], c[2]}, m}) {
      soup.triangles.push_back(t);
      parent.push_back(std::size_t(f));
    }
  }
  return mesh_of(soup);
}

} // namespace quality
