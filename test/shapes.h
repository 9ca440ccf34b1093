// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Synthetic shapes for the tests: subdivided polyhedra and voxel solids, with known planar
// faces, and reproducible vertex noise.
#ifndef MSSEG_TEST_SHAPES_H
#define MSSEG_TEST_SHAPES_H

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <tuple>
#include <vector>

namespace shapes {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Surface_mesh = CGAL::Surface_mesh<Point>;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;

/// A triangle soup with, per triangle, the id of the planar face it lies on.
struct Soup {
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<int> true_face;
};

/// deduplicates points by an exact integer key.
struct Point_index {
  std::map<std::tuple<long, long, long>, std::size_t> index;
  std::size_t operator()(Soup &soup, long a, long b, long c, const Point &p) {
    auto it = index.emplace(std::make_tuple(a, b, c), soup.points.size());
    if (it.second)
      soup.points.push_back(p);
    return it.first->second;
  }
};

/// the regular octahedron |x|+|y|+|z| = 1, each face cut into n^2 triangles.
inline Soup subdivided_octahedron(int n) {
  Soup soup;
  Point_index index;
  const int s[2] = {-1, 1};
  int face_id = 0;
  for (int sx : s)
    for (int sy : s)
      for (int sz : s) {
        // lattice point (i, j, k) with i + j + k = n on this face
        auto vid = [&](int i, int j, int k) {
          return index(soup, sx * i, sy * j, sz * k,
                       Point(sx * double(i) / n, sy * double(j) / n, sz * double(k) / n));
        };
        const bool flip = (sx * sy * sz) < 0; // keep outward orientation
        auto add = [&](std::size_t a, std::size_t b, std::size_t c) {
          if (flip)
            std::swap(b, c);
          soup.triangles.push_back({a, b, c});
          soup.true_face.push_back(face_id);
        };
        for (int i = 0; i < n; ++i)
          for (int j = 0; j + i < n; ++j) {
            const int k = n - i - j;
            add(vid(i, j, k), vid(i + 1, j, k - 1), vid(i, j + 1, k - 1));
            if (i + j + 1 < n)
              add(vid(i + 1, j, k - 1), vid(i + 1, j + 1, k - 2), vid(i, j + 1, k - 1));
          }
        ++face_id;
      }
  return soup;
}

/// the surface of a union of unit voxels, each exposed square cut into k x k cells of two
/// triangles. Planar face ids come from a flood fill over coplanar adjacent squares.
inline Soup voxel_solid(const std::set<std::array<int, 3>> &voxels, int k) {
  Soup soup;
  Point_index index;
  struct Square {
    std::array<int, 3> v;
    int axis, side;
  };
  std::vector<Square> squares;
  for (const auto &v : voxels)
    for (int axis = 0; axis < 3; ++axis)
      for (int side : {-1, 1}) {
        std::array<int, 3> w = v;
        w[axis] += side;
        if (!voxels.count(w))
          squares.push_back({v, axis, side});
      }
  // Planar faces: squares on one plane (axis, side, level) joined across shared edges.
  std::map<std::tuple<int, int, int, int, int>, int> square_at; // axis side level u v
  std::vector<int> parent(squares.size());
  for (std::size_t i = 0; i < squares.size(); ++i) {
    parent[i] = int(i);
    const Square &q = squares[i];
    const int u = (q.axis + 1) % 3, w = (q.axis + 2) % 3;
    square_at[{q.axis, q.side, q.v[q.axis], q.v[u], q.v[w]}] = int(i);
  }
  std::function<int(int)> find = [&](int i) {
    return parent[i] == i ? i : parent[i] = find(parent[i]);
  };
  for (std::size_t i = 0; i < squares.size(); ++i) {
    const Square &q = squares[i];
    const int u = (q.axis + 1) % 3, w = (q.axis + 2) % 3;
    for (auto d : {std::make_pair(1, 0), std::make_pair(0, 1)}) {
      auto it = square_at.find({q.axis, q.side, q.v[q.axis], q.v[u] + d.first, q.v[w] + d.second});
      if (it != square_at.end())
        parent[find(int(i))] = find(it->second);
    }
  }
  std::map<int, int> face_of_root;
  for (std::size_t i = 0; i < squares.size(); ++i) {
    const Square &q = squares[i];
    const int face_id = face_of_root.emplace(find(int(i)), int(face_of_root.size())).first->second;
    const int u = (q.axis + 1) % 3, w = (q.axis + 2) % 3;
    const int plane = q.v[q.axis] + (q.side > 0 ? 1 : 0);
    auto vid = [&](int a, int b) { // lattice coords in units of 1/k
      std::array<long, 3> c;
      c[q.axis] = long(plane) * k;
      c[u] = long(q.v[u]) * k + a;
      c[w] = long(q.v[w]) * k + b;
      return index(soup, c[0], c[1], c[2],
                   Point(double(c[0]) / k, double(c[1]) / k, double(c[2]) / k));
    };
    for (int a = 0; a < k; ++a)
      for (int b = 0; b < k; ++b) {
        std::size_t p00 = vid(a, b), p10 = vid(a + 1, b), p11 = vid(a + 1, b + 1),
                    p01 = vid(a, b + 1);
        // (u, w, axis) is right-handed, so u x w points along +axis.
        if (q.side > 0) {
          soup.triangles.push_back({p00, p10, p11});
          soup.triangles.push_back({p00, p11, p01});
        } else {
          soup.triangles.push_back({p00, p11, p10});
          soup.triangles.push_back({p00, p01, p11});
        }
        soup.true_face.push_back(face_id);
        soup.true_face.push_back(face_id);
      }
  }
  return soup;
}

inline Soup cube(int k) {
  return voxel_solid({{0, 0, 0}}, k);
}

/// an L-shaped prism of 3 voxels (8 planar faces).
inline Soup l_block(int k) {
  return voxel_solid({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, k);
}

/// a staircase of three steps (12 planar faces... counted by the flood fill).
inline Soup steps(int k) {
  return voxel_solid({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 0, 1}, {2, 0, 1}, {2, 0, 2}}, k);
}

/// a flat square grid of n x n cells in the plane z = 0, two triangles per cell.
inline Soup plane(int n) {
  Soup soup;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      soup.points.emplace_back(double(i) / n, double(j) / n, 0.);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const std::size_t a = i * (n + 1) + j, b = a + n + 1;
      soup.triangles.push_back({a, b, b + 1});
      soup.triangles.push_back({a, b + 1, a + 1});
      soup.true_face.push_back(0);
      soup.true_face.push_back(0);
    }
  return soup;
}

/// the closed cylinder of radius 1 and height 2 on the z axis: the side (true face 0) cut into
/// `around` x `along` quads, each cap (1 on top, 2 below) into `rings` rings of `around` cells.
inline Soup capped_cylinder(int around, int along, int rings) {
  Soup soup;
  const auto at = [&](double r, int i, double z) {
    const double a = 2 * CGAL_PI * i / around;
    soup.points.emplace_back(r * std::cos(a), r * std::sin(a), z);
    return soup.points.size() - 1;
  };
  // Outward-facing quads a, b, c, d (counter-clockwise seen from outside), as two triangles.
  const auto quad = [&](std::size_t a, std::size_t b, std::size_t c, std::size_t d, int face) {
    soup.triangles.push_back({a, b, c});
    soup.triangles.push_back({a, c, d});
    soup.true_face.insert(soup.true_face.end(), 2, face);
  };
  // side[j][i]: the side's vertex at angle step i and height step j; the caps share its rims.
  std::vector<std::vector<std::size_t>> side(along + 1);
  for (int j = 0; j <= along; ++j)
    for (int i = 0; i < around; ++i)
      side[j].push_back(at(1, i, 2. * j / along));
  for (int j = 0; j < along; ++j)
    for (int i = 0; i < around; ++i)
      quad(side[j][i], side[j][(i + 1) % around], side[j + 1][(i + 1) % around], side[j + 1][i], 0);
  for (const bool top : {true, false}) {
    const double z = top ? 2 : 0;
    const int face = top ? 1 : 2;
    std::vector<std::size_t> outer = top ? side[along] : side[0];
    for (int r = rings - 1; r >= 1; --r) {
      std::vector<std::size_t> inner;
      for (int i = 0; i < around; ++i)
        inner.push_back(at(double(r) / rings, i, z));
      for (int i = 0; i < around; ++i) {
        const int k = (i + 1) % around;
        if (top)
          quad(inner[i], outer[i], outer[k], inner[k], face);
        else
          quad(inner[k], outer[k], outer[i], inner[i], face);
      }
      outer = inner;
    }
    const std::size_t centre = soup.points.size();
    soup.points.emplace_back(0, 0, z);
    for (int i = 0; i < around; ++i) {
      const int k = (i + 1) % around;
      soup.triangles.push_back(top ? std::array<std::size_t, 3>{centre, outer[i], outer[k]}
                                   : std::array<std::size_t, 3>{centre, outer[k], outer[i]});
      soup.true_face.push_back(face);
    }
  }
  return soup;
}

/// A point (r, z) of a profile in the half plane r >= 0, revolved about the z axis.
struct Profile_point {
  double r, z;
};

/// the closed solid of revolution of the polyline `profile`, which starts and ends on the axis
/// (r = 0) and runs so that the solid lies to its left in the (r, z) half plane, seen with r to
/// the right and z upwards, e.g. {0, 0} -> {1, 0} -> {1, 2} -> {0, 2}. Segment s (from point s to
/// s + 1) is true face s; it is cut into rows about `edge` long and `around` steps around.
inline Soup revolved_profile(const std::vector<Profile_point> &profile, int around, double edge) {
  Soup soup;
  std::vector<std::vector<std::size_t>> ring_of_point;
  const auto ring = [&](double r, double z) {
    std::vector<std::size_t> ring;
    if (r <= 0) {
      soup.points.emplace_back(0., 0., z);
      ring.push_back(soup.points.size() - 1);
      return ring;
    }
    for (int i = 0; i < around; ++i) {
      const double a = 2 * CGAL_PI * i / around;
      soup.points.emplace_back(r * std::cos(a), r * std::sin(a), z);
      ring.push_back(soup.points.size() - 1);
    }
    return ring;
  };
  std::vector<std::size_t> previous = ring(profile[0].r, profile[0].z);
  for (std::size_t s = 0; s + 1 < profile.size(); ++s) {
    const Profile_point a = profile[s], b = profile[s + 1];
    const int rows = std::max(1, int(std::lround(std::hypot(b.r - a.r, b.z - a.z) / edge)));
    for (int j = 1; j <= rows; ++j) {
      const double t = double(j) / rows;
      const std::vector<std::size_t> next = ring(a.r + t * (b.r - a.r), a.z + t * (b.z - a.z));
      // Moving along the profile with the solid on the left, the outside is on the right: the
      // quad (previous i, previous i+1, next i+1, next i) is counter-clockwise seen from it.
      for (int i = 0; i < around; ++i) {
        const std::size_t p0 = previous[previous.size() == 1 ? 0 : i],
                          p1 = previous[previous.size() == 1 ? 0 : (i + 1) % around],
                          n0 = next[next.size() == 1 ? 0 : i],
                          n1 = next[next.size() == 1 ? 0 : (i + 1) % around];
        if (p0 != p1) {
          soup.triangles.push_back({p0, p1, n1});
          soup.true_face.push_back(int(s));
        }
        if (n0 != n1) {
          soup.triangles.push_back({p0, n1, n0});
          soup.true_face.push_back(int(s));
        }
      }
      previous = next;
    }
  }
  return soup;
}

/// the profile of a stepped shaft: bottom cap, wide cylinder (radius 1), shoulder ring, narrow
/// cylinder (radius 0.55) and top cap, five faces bounded by creases.
inline std::vector<Profile_point> stepped_shaft_profile() {
  return {{0, 0}, {1, 0}, {1, 1.6}, {0.55, 1.6}, {0.55, 2.8}, {0, 2.8}};
}

inline double mean_edge_length(const Soup &soup) {
  double sum = 0;
  for (const auto &t : soup.triangles)
    for (int e = 0; e < 3; ++e)
      sum += std::sqrt(CGAL::squared_distance(soup.points[t[e]], soup.points[t[(e + 1) % 3]]));
  return sum / (3.0 * soup.triangles.size());
}

/// moves every vertex by a random vector of length up to `amplitude` times the mean edge.
inline void add_noise(Soup &soup, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1., 1.);
  const double scale = amplitude * mean_edge_length(soup);
  for (Point &p : soup.points) {
    Vector d;
    do
      d = Vector(unit(rng), unit(rng), unit(rng));
    while (d.squared_length() > 1. || d.squared_length() == 0.);
    p = p + scale * d;
  }
}

template <class Mesh> Mesh to_mesh(const Soup &soup) {
  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(soup.points, soup.triangles, mesh);
  return mesh;
}

} // namespace shapes

#endif
