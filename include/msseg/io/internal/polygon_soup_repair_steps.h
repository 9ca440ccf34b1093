// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The steps of `polygon_soup_to_triangle_mesh_with_repair()`, one function each, in the order
// it runs them. Each counts what it did in the report and adds its line to `report.actions`.
// Steps 1, 5 and part of 2 call the functions CGAL's `repair_polygon_soup()` is made of. Its
// other functions cannot keep the face map: `remove_invalid_polygons_in_polygon_soup()` and
// `merge_duplicate_polygons_in_polygon_soup()` erase polygons (shifting the rest) and
// `split_pinched_polygons_in_polygon_soup()` appends pieces at the end, each returning only a
// count, so nothing says which input polygon became which triangle. Steps 2 and 4 are msseg's.
#ifndef MSSEG_IO_INTERNAL_POLYGON_SOUP_REPAIR_STEPS_H
#define MSSEG_IO_INTERNAL_POLYGON_SOUP_REPAIR_STEPS_H

#include <msseg/io/Mesh_repair_report.h>
#include <msseg/io/input_error.h>
#include <msseg/io/internal/text_cursor.h>
#include <msseg/io/internal/triangles_around_vertices.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace msseg::io {
namespace internal {

using Triangle = std::array<std::size_t, 3>;
using Polygons = std::vector<std::vector<std::size_t>>;
constexpr std::size_t no_face = std::numeric_limits<std::size_t>::max();

/// adds the line `before + plural(n, noun) + after` to `report.actions` when `n > 0`.
inline void add_action(Mesh_repair_report &report, std::size_t n, const std::string &before,
                       const std::string &noun, const std::string &after) {
  if (n > 0)
    report.actions.push_back(before + plural(n, noun) + after);
}

/// the triangles of every polygon: polygon i became `triangles[first[i] .. first[i + 1])`.
struct Polygon_triangles {
  std::vector<Triangle> triangles;
  std::vector<std::size_t> first{0};
};

/// throws `Input_error` for an empty soup, an index out of range, or a NaN, infinite or
/// beyond `max_coordinate` coordinate: what no repair can fix.
template <class Point>
void check_polygon_soup(const std::vector<Point> &points, const Polygons &polygons,
                        double max_coordinate) {
  if (points.empty())
    throw Input_error("no vertices");
  if (polygons.empty())
    throw Input_error("no faces");
  for (std::size_t i = 0; i < polygons.size(); ++i)
    for (std::size_t index : polygons[i])
      if (index >= points.size()) {
        // show a negative index read into size_t (OBJ, PLY) as written
        const std::string shown = index > std::numeric_limits<std::size_t>::max() / 2
                                      ? "-" + std::to_string(std::size_t(0) - index)
                                      : std::to_string(index);
        throw Input_error("face " + std::to_string(i) + " has vertex index " + shown +
                          ", out of range (" + plural(points.size(), "vertex") + ")");
      }
  for (std::size_t v = 0; v < points.size(); ++v)
    for (int c = 0; c < 3; ++c) {
      const double x = CGAL::to_double(points[v][c]);
      if (std::isnan(x))
        throw Input_error("vertex " + std::to_string(v) + " has a NaN coordinate");
      if (std::isinf(x))
        throw Input_error("vertex " + std::to_string(v) + " has an infinite coordinate");
      if (std::abs(x) > max_coordinate) {
        std::ostringstream s;
        s << "vertex " << v << " has coordinate " << x << ", beyond the supported magnitude "
          << max_coordinate << " (rescale the mesh)";
        throw Input_error(s.str());
      }
    }
}

/// throws `Input_error` when the bounding box of `points` (those of the faces) is smaller than
/// `min_extent` on its longest side: squared areas and distances would lose their digits.
template <class Point> void check_extent(const std::vector<Point> &points, double min_extent) {
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const Point &p : points)
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], CGAL::to_double(p[c]));
      hi[c] = std::max(hi[c], CGAL::to_double(p[c]));
    }
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if (extent < min_extent) {
    std::ostringstream s;
    s << "the mesh is " << extent << " across (its bounding box's longest side), below the "
      << "supported size " << min_extent << " (rescale the mesh)";
    throw Input_error(s.str());
  }
}

/// step 1: merges vertices with identical coordinates. CGAL's merge renumbers vertices but
/// keeps polygon order and count, so polygon i is still input face i.
template <class Point>
void merge_duplicate_vertices(std::vector<Point> &points, Polygons &polygons,
                              Mesh_repair_report &report) {
  // CGAL's std::map costs more than sorting a copy; with no duplicate it would change nothing
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  const typename Kernel::Less_xyz_3 less = Kernel().less_xyz_3_object();
  std::vector<Point> sorted(points);
  std::sort(sorted.begin(), sorted.end(), less);
  if (std::adjacent_find(sorted.begin(), sorted.end(), [&](const Point &a, const Point &b) {
        return !less(a, b);
      }) == sorted.end())
    return;
  report.merged_duplicate_vertices =
      CGAL::Polygon_mesh_processing::merge_duplicate_points_in_polygon_soup(points, polygons);
  add_action(report, report.merged_duplicate_vertices, "merged ", "vertex",
             " with the coordinates of an earlier vertex");
}

/// step 2: removes consecutive repeated vertices from each polygon, and returns, ascending,
/// the polygons then left with fewer than 3 vertices or meeting a vertex twice (pinched),
/// which are dropped. Throws `Input_error` when every polygon is.
inline std::vector<std::size_t> drop_degenerate_polygons(Polygons &polygons,
                                                         Mesh_repair_report &report) {
  // Our own loop: CGAL 5.5 does this inside repair_polygon_soup() only, with no public call.
  for (std::vector<std::size_t> &polygon : polygons)
    for (std::size_t k = 0; polygon.size() > 1 && k < polygon.size();) {
      if (polygon[k] == polygon[(k + 1) % polygon.size()])
        polygon.erase(polygon.begin() + static_cast<std::ptrdiff_t>(k));
      else
        ++k;
    }
  std::vector<std::size_t> dropped;
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const std::vector<std::size_t> &p = polygons[i];
    if (p.size() == 3) { // most polygons: no sorted copy
      if (p[0] == p[1] || p[1] == p[2] || p[0] == p[2])
        dropped.push_back(i);
      continue;
    }
    std::vector<std::size_t> sorted(p);
    std::sort(sorted.begin(), sorted.end());
    if (sorted.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      dropped.push_back(i);
  }
  report.dropped_degenerate_faces = dropped.size();
  if (dropped.size() == polygons.size())
    throw Input_error("every face is degenerate (" + plural(dropped.size(), "face") +
                      " with fewer than 3 distinct vertices)");
  add_action(report, dropped.size(), "dropped ", "degenerate face",
             " (fewer than 3 distinct vertices, or a vertex met twice), each labelled like a "
             "neighbouring face");
  return dropped;
}

/// the constrained Delaunay triangulation of `polygon` (at least 5 distinct indices into
/// `points`) in the plane of its Newell normal, oriented like the polygon; empty when it cannot
/// be a triangulation of the polygon: a degenerate projection, two corners projected to one
/// point, or two sides that cross or touch. CGAL 5.5's `triangulate_face()` crashed on each of
/// these: its projection traits decide with rounded predicates, which contradict one another on
/// such polygons (test/fuzz/regressions/triangulate_*). Here the corners are projected once, and
/// the 2D triangulation decides with exact predicates and throws where the sides meet.
template <class Point>
std::vector<Triangle> triangulate_projected_polygon(const std::vector<Point> &points,
                                                    const std::vector<std::size_t> &polygon) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
  using Cdt =
      CGAL::Constrained_Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<Vb, Fb>,
                                                 CGAL::No_constraint_intersection_tag>;
  using Vector = std::array<double, 3>;
  const std::size_t n = polygon.size();
  const auto corner = [&](std::size_t i) { // relative to corner 0, for precision
    const Point &p = points[polygon[i]], &o = points[polygon[0]];
    return Vector{{CGAL::to_double(p.x()) - CGAL::to_double(o.x()),
                   CGAL::to_double(p.y()) - CGAL::to_double(o.y()),
                   CGAL::to_double(p.z()) - CGAL::to_double(o.z())}};
  };
  const auto cross = [](const Vector &a, const Vector &b) {
    return Vector{
        {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
  };
  const auto dot = [](const Vector &a, const Vector &b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  const auto unit = [&](Vector a) {
    const double length = std::sqrt(dot(a, a));
    for (double &c : a)
      c = length > 0 && std::isfinite(length) ? c / length : 0.;
    return a;
  };
  Vector normal{{0., 0., 0.}}; // Newell's: the sum of the cross products around the polygon
  for (std::size_t i = 0; i < n; ++i) {
    const Vector c = cross(corner(i), corner((i + 1) % n));
    for (int k = 0; k < 3; ++k)
      normal[k] += c[k];
  }
  normal = unit(normal);
  if (dot(normal, normal) == 0.)
    return {};
  // u, v with u x v = normal: the polygon turns counterclockwise in (u, v).
  const std::size_t least = std::abs(normal[0]) <= std::abs(normal[1])
                                ? (std::abs(normal[0]) <= std::abs(normal[2]) ? 0 : 2)
                                : (std::abs(normal[1]) <= std::abs(normal[2]) ? 1 : 2);
  Vector axis{{0., 0., 0.}};
  axis[least] = 1.;
  const Vector u = unit(cross(normal, axis)), v = cross(normal, u);
  Cdt cdt;
  std::vector<typename Cdt::Vertex_handle> corners;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector c = corner(i);
    const double x = dot(c, u), y = dot(c, v);
    if (!std::isfinite(x) || !std::isfinite(y))
      return {};
    corners.push_back(cdt.insert(K::Point_2(x, y)));
    corners.back()->info() = i;
  }
  if (cdt.number_of_vertices() != n || cdt.dimension() != 2)
    return {};
  try {
    for (std::size_t i = 0; i < n; ++i)
      cdt.insert_constraint(corners[i], corners[(i + 1) % n]);
  } catch (const typename Cdt::Intersection_of_constraints_exception &) {
    return {};
  }
  // The faces outside: reached from the infinite face without crossing a side.
  std::set<typename Cdt::Face_handle> outside{cdt.infinite_face()};
  std::vector<typename Cdt::Face_handle> stack{cdt.infinite_face()};
  while (!stack.empty()) {
    const typename Cdt::Face_handle f = stack.back();
    stack.pop_back();
    for (int i = 0; i < 3; ++i)
      if (!f->is_constrained(i) && outside.insert(f->neighbor(i)).second)
        stack.push_back(f->neighbor(i));
  }
  std::vector<Triangle> triangles;
  for (typename Cdt::Face_handle f : cdt.finite_face_handles())
    if (!outside.count(f))
      triangles.push_back(Triangle{{polygon[f->vertex(0)->info()], polygon[f->vertex(1)->info()],
                                    polygon[f->vertex(2)->info()]}});
  if (triangles.size() != n - 2)
    return {};
  return triangles;
}

/// triangulates the polygon `polygon` (distinct indices into `points`, at least 4), keeping its
/// orientation: a quadrilateral by CGAL's `triangulate_face()` (the diagonal whose triangles'
/// normals agree best), a larger polygon by `triangulate_projected_polygon()`, so that
/// non-convex polygons work; a fan from the first vertex where these fail.
template <class Point>
std::vector<Triangle> triangulate_polygon(const std::vector<Point> &points,
                                          const std::vector<std::size_t> &polygon) {
  std::vector<Triangle> triangles;
  if (polygon.size() > 4) {
    triangles = triangulate_projected_polygon(points, polygon);
  } else {
    typedef CGAL::Surface_mesh<Point> Small_mesh;
    Small_mesh small;
    std::vector<typename Small_mesh::Vertex_index> vertices;
    for (std::size_t index : polygon)
      vertices.push_back(small.add_vertex(points[index]));
    typename Small_mesh::Face_index f = CGAL::Euler::add_face(vertices, small);
    if (f != Small_mesh::null_face() && CGAL::Polygon_mesh_processing::triangulate_face(f, small))
      for (typename Small_mesh::Face_index g : small.faces()) {
        Triangle t;
        std::size_t k = 0;
        for (typename Small_mesh::Vertex_index v :
             CGAL::vertices_around_face(small.halfedge(g), small))
          t[k++] = polygon[static_cast<std::size_t>(v)]; // small's vertex i is polygon[i]
        triangles.push_back(t);
      }
  }
  if (triangles.size() == polygon.size() - 2)
    return triangles;
  triangles.clear();
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
    triangles.push_back(Triangle{{polygon[0], polygon[i], polygon[i + 1]}});
  return triangles;
}

/// step 3: the triangles of every polygon but the `dropped` ones (ascending), which get
/// none; polygons with more than 3 vertices go through `triangulate_polygon()`. CGAL 5.5 has
/// no soup triangulation (`triangulate_polygons()` came with 6.0).
template <class Point>
Polygon_triangles triangulate_polygons(const std::vector<Point> &points, const Polygons &polygons,
                                       const std::vector<std::size_t> &dropped,
                                       Mesh_repair_report &report) {
  Polygon_triangles result;
  result.triangles.reserve(polygons.size());
  result.first.reserve(polygons.size() + 1);
  std::vector<std::size_t>::const_iterator next_dropped = dropped.begin();
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const std::vector<std::size_t> &polygon = polygons[i];
    if (next_dropped != dropped.end() && *next_dropped == i) {
      ++next_dropped;
    } else if (polygon.size() == 3) {
      result.triangles.push_back(Triangle{{polygon[0], polygon[1], polygon[2]}});
    } else {
      const std::vector<Triangle> pieces = triangulate_polygon(points, polygon);
      result.triangles.insert(result.triangles.end(), pieces.begin(), pieces.end());
      ++report.triangulated_faces;
      report.triangles_from_polygons += pieces.size();
    }
    result.first.push_back(result.triangles.size());
  }
  if (report.triangulated_faces > 0)
    report.actions.push_back("triangulated " +
                             plural(report.triangulated_faces, "non-triangle face") + " into " +
                             plural(report.triangles_from_polygons, "triangle"));
  return result;
}

/// step 4: the triangles of `pieces` (indices below `number_of_points`) without those that
/// have the same three vertices as an earlier one (either orientation). Sets
/// `report.input_face_to_face[i]` to the triangle that polygon i's first triangle became
/// (itself or its twin), `no_face` for a dropped polygon, and `report.face_to_input_face`.
inline std::vector<Triangle> remove_duplicate_triangles(const Polygon_triangles &pieces,
                                                        std::size_t number_of_points,
                                                        Mesh_repair_report &report) {
  const std::size_t polygons = pieces.first.size() - 1;
  report.input_face_to_face.assign(polygons, no_face);
  const std::vector<std::size_t> twin =
      first_triangles_with_same_vertices(number_of_points, pieces.triangles);
  std::vector<std::size_t> kept(pieces.triangles.size()); // piece -> triangle
  std::vector<Triangle> triangles;
  triangles.reserve(pieces.triangles.size());
  report.face_to_input_face.clear();
  std::size_t polygon = 0; // the polygon of piece p
  for (std::size_t p = 0; p < pieces.triangles.size(); ++p) {
    while (pieces.first[polygon + 1] <= p)
      ++polygon;
    if (twin[p] == p) {
      kept[p] = triangles.size();
      triangles.push_back(pieces.triangles[p]);
      report.face_to_input_face.push_back(polygon);
    } else {
      kept[p] = kept[twin[p]];
      ++report.removed_duplicate_faces;
    }
  }
  for (std::size_t i = 0; i < polygons; ++i)
    if (pieces.first[i] < pieces.first[i + 1])
      report.input_face_to_face[i] = kept[pieces.first[i]];
  add_action(report, report.removed_duplicate_faces, "removed ", "duplicate face",
             " (same vertices as an earlier face), each labelled like its twin");
  return triangles;
}

/// step 2, continued once the triangles are known: maps each `dropped` polygon to the
/// lowest-index triangle that shares one of its edges, else one of its vertices, else to 0.
inline void map_dropped_polygons_to_neighbours(const Polygons &polygons,
                                               const std::vector<std::size_t> &dropped,
                                               const std::vector<Triangle> &triangles,
                                               std::size_t number_of_points,
                                               std::vector<std::size_t> &input_face_to_face) {
  if (dropped.empty())
    return;
  std::vector<std::vector<std::size_t>> triangles_at(number_of_points); // ascending
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (std::size_t v : triangles[t])
      triangles_at[v].push_back(t);
  for (std::size_t i : dropped) {
    const std::vector<std::size_t> &polygon = polygons[i];
    std::size_t best = no_face;
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const std::size_t a = polygon[k], b = polygon[(k + 1) % polygon.size()];
      for (std::size_t t : triangles_at[a])
        if (a != b && t < best && std::count(triangles[t].begin(), triangles[t].end(), b) > 0)
          best = t;
    }
    for (std::size_t v : polygon)
      if (best == no_face && !triangles_at[v].empty())
        best = triangles_at[v].front();
    input_face_to_face[i] = best == no_face ? 0 : best;
  }
}

/// step 5: removes the vertices no triangle uses. CGAL's function only renumbers vertices:
/// triangle i stays triangle i.
template <class Point>
void remove_isolated_vertices(std::vector<Point> &points, std::vector<Triangle> &triangles,
                              Mesh_repair_report &report) {
  report.removed_isolated_vertices =
      CGAL::Polygon_mesh_processing::remove_isolated_points_in_polygon_soup(points, triangles);
  add_action(report, report.removed_isolated_vertices, "removed ", "vertex", " used by no face");
}

/// counts what `orient_polygon_soup()` does.
struct Orientation_counter : CGAL::Polygon_mesh_processing::Default_orientation_visitor {
  Mesh_repair_report *report;
  std::shared_ptr<std::set<std::pair<std::size_t, std::size_t>>> edges; // CGAL copies visitors
  explicit Orientation_counter(Mesh_repair_report &r)
      : report(&r), edges(std::make_shared<std::set<std::pair<std::size_t, std::size_t>>>()) {}
  // called once per face of the edge: count each edge once
  void non_manifold_edge(std::size_t a, std::size_t b, std::size_t) {
    if (edges->insert(std::minmax(a, b)).second)
      ++report->non_manifold_edges;
  }
  void non_manifold_vertex(std::size_t, std::size_t) { ++report->non_manifold_vertices; }
  void duplicated_vertex(std::size_t, std::size_t) { ++report->added_vertex_copies; }
  void polygon_orientation_reversed(std::size_t) { ++report->reversed_faces; }
};

/// step 6: orients each component consistently with `orient_polygon_soup()`, which cuts
/// non-manifold edges and splits pinched vertices by copying vertices, flips triangles, but
/// never moves one.
template <class Point>
void orient_triangle_soup(std::vector<Point> &points, std::vector<Triangle> &triangles,
                          Mesh_repair_report &report) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  if (is_oriented_manifold_triangle_soup(points.size(), triangles))
    return; // CGAL would reverse, cut and split nothing
  Orientation_counter counter(report);
  PMP::orient_polygon_soup(points, triangles, CGAL::parameters::visitor(counter));
  add_action(report, report.reversed_faces, "reversed ", "face",
             " to orient each component consistently");
  add_action(report, report.non_manifold_edges, "cut ", "non-manifold edge",
             " (3 or more faces) apart");
  if (report.non_manifold_vertices > 0)
    report.actions.push_back("split " +
                             plural(report.non_manifold_vertices, "non-manifold vertex") +
                             ", adding " + plural(report.added_vertex_copies, "vertex copy"));
  // The test of PMP::is_polygon_soup_a_polygon_mesh(), on flat arrays: CGAL's took as long as
  // the orientation itself (doc/robustness.md).
  if (!is_oriented_manifold_triangle_soup(points.size(), triangles))
    throw std::logic_error("msseg: the oriented soup is not a polygon mesh");
}

/// counts the triangles of zero area (collinear vertices), which are kept; throws
/// `Input_error` when every triangle has zero area.
template <class Point>
void count_zero_area_triangles(const std::vector<Point> &points,
                               const std::vector<Triangle> &triangles, Mesh_repair_report &report) {
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  const typename Kernel::Collinear_3 collinear = Kernel().collinear_3_object();
  for (const Triangle &t : triangles)
    if (collinear(points[t[0]], points[t[1]], points[t[2]]))
      ++report.zero_area_faces;
  if (report.zero_area_faces == triangles.size())
    throw Input_error("every face has zero area (" + plural(triangles.size(), "face") +
                      " with collinear vertices)");
  add_action(report, report.zero_area_faces, "kept ", "zero-area face", " (collinear vertices)");
}

} // namespace internal
} // namespace msseg::io

#endif // MSSEG_IO_INTERNAL_POLYGON_SOUP_REPAIR_STEPS_H
