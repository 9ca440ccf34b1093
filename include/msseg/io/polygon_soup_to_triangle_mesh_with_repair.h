// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Repairing a polygon soup into a triangle mesh, keeping for every polygon the face of the
// mesh that carries its label. doc/robustness.md lists every repair and every error.
#ifndef MSSEG_IO_POLYGON_SOUP_TO_TRIANGLE_MESH_WITH_REPAIR_H
#define MSSEG_IO_POLYGON_SOUP_TO_TRIANGLE_MESH_WITH_REPAIR_H

#include <msseg/io/Mesh_repair_report.h>
#include <msseg/io/input_error.h>
#include <msseg/io/internal/polygon_soup_repair_steps.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

namespace msseg::io {

/// coordinates beyond this magnitude are rejected: products of up to six coordinates
/// (squared areas, squared kernel distances, covariance entries) must stay below DBL_MAX.
constexpr double max_input_coordinate = 1e50;
/// meshes whose longest bounding-box side is below this are rejected: squared distances
/// between neighbouring faces (a thousandth of the size, on a mesh of a million faces) must
/// stay far above the smallest normal double, 2.2e-308 (here 1e-206). CGAL's fandisk, 1 across,
/// keeps its labels scaled down to 2^-520 and loses them from 2^-525 on (doc/robustness.md).
constexpr double min_input_extent = 1e-100;

/// builds the triangle mesh `mesh` from a polygon soup, repairing it, and returns what it
/// changed; `report.input_face_to_face[k]` is the index, in `faces(mesh)` order, of the mesh
/// face that carries the label of the k-th polygon of `polygons`, and
/// `report.face_to_input_face[f]` the polygon that mesh face `f` comes from.
///
/// The repairs, in order (each counted in the report, with one line in `report.actions`):
/// 1. vertices with identical coordinates are merged
///    (`CGAL::Polygon_mesh_processing::merge_duplicate_points_in_polygon_soup()`, which keeps
///    the polygons in place);
/// 2. consecutive repeated vertices are removed from each polygon; a polygon left with fewer
///    than 3 vertices, or meeting a vertex twice (pinched), is dropped and maps to the
///    lowest-index kept triangle that shares one of its edges, else one of its vertices,
///    else to face 0;
/// 3. polygons with more than 3 vertices are triangulated (`triangulate_face()`); the
///    polygon maps to its first triangle;
/// 4. a triangle with the same three vertices as an earlier one (either orientation) is
///    removed, and maps to that earlier triangle (its twin);
/// 5. the vertices no triangle uses are removed
///    (`CGAL::Polygon_mesh_processing::remove_isolated_points_in_polygon_soup()`);
/// 6. `orient_polygon_soup()` orients each component consistently, cutting non-manifold
///    edges and splitting pinched vertices by copying vertices (it never reorders triangles);
/// 7. `polygon_soup_to_polygon_mesh()` adds the triangles in order, so triangle i is face i.
///
/// Zero-area triangles with distinct vertices are kept and counted (`zero_area_faces`).
///
/// \tparam PolygonMesh a model of `MutableFaceGraph` whose faces iterate in insertion order
///         from empty (`CGAL::Surface_mesh`, `CGAL::Polyhedron_3`); it is cleared first.
/// \tparam Point a point type of a \cgal kernel, convertible to the point type of `mesh`.
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters".
///
/// \param points the points of the soup.
/// \param polygons the polygons of the soup, as indices into `points`.
/// \param mesh the output mesh.
/// \param np an optional sequence of named parameters among the ones listed below.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `mesh`,
///                           held outside `mesh` (clearing a `Surface_mesh` removes its
///                           property maps)}
///     \cgalParamType{a model of `WritablePropertyMap` with
///                    `boost::graph_traits<PolygonMesh>::%vertex_descriptor` as key type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws msseg::io::Input_error with a one-line message for an empty soup, an index out of
///         range, a NaN, infinite or too large coordinate (see `max_input_coordinate`), a
///         soup whose every polygon is degenerate, one whose every triangle has zero area, or
///         one too small to compute with (see `min_input_extent`).
template <class PolygonMesh, class Point,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Mesh_repair_report polygon_soup_to_triangle_mesh_with_repair(
    std::vector<Point> points, std::vector<std::vector<std::size_t>> polygons, PolygonMesh &mesh,
    const NamedParameters &np = CGAL::parameters::default_values()) {
  Mesh_repair_report report;
  report.input_vertices = points.size();
  report.input_faces = polygons.size();
  internal::check_polygon_soup(points, polygons, max_input_coordinate);
  internal::merge_duplicate_vertices(points, polygons, report); // 1
  const std::vector<std::size_t> dropped =
      internal::drop_degenerate_polygons(polygons, report); // 2
  const internal::Polygon_triangles pieces =
      internal::triangulate_polygons(points, polygons, dropped, report); // 3
  std::vector<internal::Triangle> triangles =
      internal::remove_duplicate_triangles(pieces, points.size(), report); // 4
  internal::map_dropped_polygons_to_neighbours(polygons, dropped, triangles, points.size(),
                                               report.input_face_to_face); // 2, now 4 is done
  report.dropped_input_faces = dropped;
  internal::remove_isolated_vertices(points, triangles, report); // 5
  internal::check_extent(points, min_input_extent);
  internal::orient_triangle_soup(points, triangles, report); // 6
  internal::count_zero_area_triangles(points, triangles, report);

  // 7. Triangles are added in order: triangle i becomes the i-th face of faces(mesh).
  CGAL::clear(mesh);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(
      points, triangles, mesh, CGAL::parameters::default_values(), np);
  if (num_faces(mesh) != triangles.size())
    throw std::logic_error("msseg: polygon_soup_to_polygon_mesh dropped faces");
  return report;
}

} // namespace msseg::io

#endif // MSSEG_IO_POLYGON_SOUP_TO_TRIANGLE_MESH_WITH_REPAIR_H
