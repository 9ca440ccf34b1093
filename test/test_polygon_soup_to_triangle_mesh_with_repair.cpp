// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// polygon_soup_to_triangle_mesh_with_repair on soups built so that every repair step has one
// known thing to do: the counts, the action lines, the face map and the output point map.
#define BOOST_TEST_MODULE polygon_soup_to_triangle_mesh_with_repair
#include <boost/test/unit_test.hpp>

#include <msseg/io/add_removed_input_faces.h>
#include <msseg/io/polygon_soup_to_triangle_mesh_with_repair.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Polygons = std::vector<std::vector<std::size_t>>;

// a unit square split into two triangles, plus an apex over it: corners 0-3, apex 4.
const std::vector<Point> square_and_apex = {Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0),
                                            Point(0, 1, 0), Point(0.5, 0.5, 1)};

} // namespace

BOOST_AUTO_TEST_CASE(polygon_soup_to_triangle_mesh_with_repair_every_step) {
  std::vector<Point> points = square_and_apex;
  points.push_back(Point(1, 0, 0)); // 5: a copy of vertex 1, merged (step 1)
  points.push_back(Point(7, 7, 7)); // 6: used by no face (step 5)
  const Polygons polygons = {
      {0, 1, 4},    // kept: triangle 0
      {1, 2, 4},    // kept: triangle 1
      {2, 3, 4},    // kept: triangle 2
      {3, 0, 4},    // kept: triangle 3
      {0, 3, 2, 5}, // the base as a quad through the copy of 1: triangles 4 and 5 (step 3)
      {4, 1, 0},    // triangle 0 reversed: a duplicate, labelled like its twin (step 4)
      {5, 1, 2},    // collapses to (1 2) once 5 merges into 1: dropped (step 2)
  };
  Mesh mesh;
  const msseg::io::Mesh_repair_report report =
      msseg::io::polygon_soup_to_triangle_mesh_with_repair(points, polygons, mesh);
  BOOST_CHECK_EQUAL(report.input_vertices, 7u);
  BOOST_CHECK_EQUAL(report.input_faces, 7u);
  BOOST_CHECK_EQUAL(report.merged_duplicate_vertices, 1u);
  BOOST_CHECK_EQUAL(report.dropped_degenerate_faces, 1u);
  BOOST_CHECK_EQUAL(report.triangulated_faces, 1u);
  BOOST_CHECK_EQUAL(report.triangles_from_polygons, 2u);
  BOOST_CHECK_EQUAL(report.removed_duplicate_faces, 1u);
  BOOST_CHECK_EQUAL(report.removed_isolated_vertices, 1u);
  BOOST_CHECK_EQUAL(report.reversed_faces, 0u); // the quad (0 3 2 1) faces down, as it should
  BOOST_CHECK_EQUAL(report.zero_area_faces, 0u);
  BOOST_CHECK_EQUAL(num_faces(mesh), 6u);
  BOOST_CHECK_EQUAL(num_vertices(mesh), 5u);
  BOOST_CHECK(CGAL::is_closed(mesh));
  // the dropped (1 2) maps to the lowest triangle sharing edge 1-2: triangle 1
  BOOST_CHECK(report.input_face_to_face == std::vector<std::size_t>({0, 1, 2, 3, 4, 0, 1}));
  // and back: the quad's two triangles name it; the duplicate and the dropped face own none
  BOOST_CHECK(report.face_to_input_face == std::vector<std::size_t>({0, 1, 2, 3, 4, 4}));
  BOOST_CHECK(report.dropped_input_faces == std::vector<std::size_t>({6}));
  BOOST_CHECK(report.actions ==
              std::vector<std::string>(
                  {"merged 1 vertex with the coordinates of an earlier vertex",
                   "dropped 1 degenerate face (fewer than 3 distinct vertices, or a vertex met "
                   "twice), each labelled like a neighbouring face",
                   "triangulated 1 non-triangle face into 2 triangles",
                   "removed 1 duplicate face (same vertices as an earlier face), each labelled "
                   "like its twin",
                   "removed 1 vertex used by no face"}));
}

namespace {

// the triangles of `mesh` as vertex indices, each rotated to start at its lowest.
Polygons triangles_of(const Mesh &mesh) {
  Polygons triangles;
  for (auto f : faces(mesh)) {
    triangles.emplace_back();
    for (auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh))
      triangles.back().push_back(std::size_t(v));
    std::rotate(triangles.back().begin(),
                std::min_element(triangles.back().begin(), triangles.back().end()),
                triangles.back().end());
  }
  return triangles;
}

} // namespace

BOOST_AUTO_TEST_CASE(a_pentagon_whose_projection_crosses_itself_gets_a_fan) {
  // Seen along its normal, this non-planar pentagon crosses itself; CGAL 5.5's constrained
  // triangulation crashed on it. It gets the fan from its first vertex instead.
  const std::vector<Point> points = {Point(2, 2, 1), Point(1, 1, 1), Point(0, 2, 0), Point(0, 0, 0),
                                     Point(1, 2, 1)};
  Mesh mesh;
  const msseg::io::Mesh_repair_report report =
      msseg::io::polygon_soup_to_triangle_mesh_with_repair(points, Polygons{{0, 1, 2, 3, 4}}, mesh);
  BOOST_CHECK_EQUAL(report.triangulated_faces, 1u);
  BOOST_REQUIRE_EQUAL(num_faces(mesh), 3u);
  BOOST_CHECK(triangles_of(mesh) == Polygons({{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}));
}

// whether `triangles` triangulate the polygon 0, 1, ..., n - 1 with its orientation: n - 2
// triangles, each side of the polygon in one of them and in its direction, each other edge in
// two, once each way.
bool triangulates_polygon(const Polygons &triangles, std::size_t n) {
  std::map<std::pair<std::size_t, std::size_t>, int> directed;
  for (const std::vector<std::size_t> &t : triangles)
    for (std::size_t k = 0; k < 3; ++k)
      ++directed[{t[k], t[(k + 1) % 3]}];
  for (std::size_t i = 0; i < n; ++i)
    if (directed[{i, (i + 1) % n}] != 1 || directed.count({(i + 1) % n, i}))
      return false;
  for (const auto &[edge, count] : directed) {
    const bool side = edge.second == (edge.first + 1) % n;
    if (count != 1 || (!side && directed.count({edge.second, edge.first}) != 1))
      return false;
  }
  return triangles.size() == n - 2;
}

BOOST_AUTO_TEST_CASE(pentagons_that_broke_CGALs_triangulation_are_triangulated) {
  // The fuzzer's finds (test/fuzz/regressions/triangulate_*), on which CGAL 5.5's
  // triangulate_face() crashed a release build: corner 0 projects onto corner 2 along the
  // normal it computes; a corner 1e16 away from the others.
  for (const std::vector<Point> &points :
       {std::vector<Point>{Point(1, 0, 1), Point(0, 1, 2), Point(0, 0, 1), Point(0, 0, 0),
                           Point(0, 1, 1)},
        std::vector<Point>{Point(1, 3, 1), Point(4, 1, 2), Point(1, 1, 0), Point(0, 0, 0),
                           Point(4, 46744073709551615., 1)}}) {
    Mesh mesh;
    const msseg::io::Mesh_repair_report report =
        msseg::io::polygon_soup_to_triangle_mesh_with_repair(points, Polygons{{0, 1, 2, 3, 4}},
                                                             mesh);
    BOOST_CHECK_EQUAL(report.triangulated_faces, 1u);
    BOOST_CHECK(CGAL::is_valid_polygon_mesh(mesh));
    BOOST_CHECK(triangulates_polygon(triangles_of(mesh), 5));
  }
}

BOOST_AUTO_TEST_CASE(a_non_convex_hexagon_is_triangulated_inside) {
  // An L in the plane z = 0, area 3, listed from the corner (2, 0), which cannot see the corner
  // (1, 2): the fan from it would hold a clockwise triangle. Every triangle must turn
  // counterclockwise, and their areas add up to 3.
  const std::vector<Point> points = {Point(2, 0, 0), Point(2, 1, 0), Point(1, 1, 0),
                                     Point(1, 2, 0), Point(0, 2, 0), Point(0, 0, 0)};
  Mesh mesh;
  msseg::io::polygon_soup_to_triangle_mesh_with_repair(points, Polygons{{0, 1, 2, 3, 4, 5}}, mesh);
  const Polygons triangles = triangles_of(mesh);
  BOOST_CHECK(triangulates_polygon(triangles, 6));
  double area = 0;
  for (const std::vector<std::size_t> &t : triangles) {
    const Kernel::Vector_3 n =
        CGAL::cross_product(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]);
    BOOST_TEST(n.z() > 0);
    area += n.z() / 2;
  }
  BOOST_TEST(area == 3., boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(polygon_soup_to_triangle_mesh_with_repair_vertex_point_map) {
  // The points go to the map given as `vertex_point_map`, not to the mesh's own.
  const Polygons polygons = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {0, 3, 2}, {0, 2, 1}};
  Mesh mesh;
  std::map<Mesh::Vertex_index, Point> store;
  boost::associative_property_map<std::map<Mesh::Vertex_index, Point>> vpm(store);
  const msseg::io::Mesh_repair_report report = msseg::io::polygon_soup_to_triangle_mesh_with_repair(
      square_and_apex, polygons, mesh, CGAL::parameters::vertex_point_map(vpm));
  BOOST_CHECK(report.empty());
  BOOST_REQUIRE_EQUAL(store.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) // no repair renumbers vertices: vertex i is point i
    BOOST_CHECK(store.at(Mesh::Vertex_index(static_cast<Mesh::size_type>(i))) ==
                square_and_apex[i]);
}

BOOST_AUTO_TEST_CASE(polygon_soup_to_triangle_mesh_with_repair_errors) {
  Mesh mesh;
  auto message = [&](const std::vector<Point> &points, const Polygons &polygons) {
    try {
      msseg::io::polygon_soup_to_triangle_mesh_with_repair(points, polygons, mesh);
    } catch (const msseg::io::Input_error &e) {
      return std::string(e.what());
    }
    return std::string();
  };
  BOOST_CHECK_EQUAL(message({}, {{0, 1, 2}}), "no vertices");
  BOOST_CHECK_EQUAL(message(square_and_apex, {}), "no faces");
  BOOST_CHECK_EQUAL(message(square_and_apex, {{0, 1, 5}}),
                    "face 0 has vertex index 5, out of range (5 vertices)");
  BOOST_CHECK_EQUAL(message(square_and_apex, {{0, 1, 1}, {2, 2}}),
                    "every face is degenerate (2 faces with fewer than 3 distinct vertices)");
  BOOST_CHECK_EQUAL(message({Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0)}, {{0, 1, 2}}),
                    "every face has zero area (1 face with collinear vertices)");
}

// add_removed_input_faces (msseg/io/add_removed_input_faces.h), tested here to spare a test
// module: the closed pyramid's six faces, then a reversed copy of face 1 (a duplicate) and a
// face with a repeated index (degenerate): each removed face comes back as a face of its own,
// the duplicate with its twin's corners, the degenerate one with no area.
BOOST_AUTO_TEST_CASE(add_removed_input_faces_gives_every_input_face_a_face) {
  const Polygons polygons = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4},
                             {0, 2, 1}, {0, 3, 2}, {4, 2, 1}, {0, 0, 4}};
  Mesh mesh;
  const msseg::io::Mesh_repair_report report =
      msseg::io::polygon_soup_to_triangle_mesh_with_repair(square_and_apex, polygons, mesh);
  BOOST_REQUIRE_EQUAL(report.removed_duplicate_faces, 1u);
  BOOST_REQUIRE_EQUAL(report.dropped_degenerate_faces, 1u);
  BOOST_REQUIRE_EQUAL(mesh.number_of_faces(), 6u);
  const std::size_t vertices = mesh.number_of_vertices();
  const std::vector<std::size_t> face_input = msseg::io::add_removed_input_faces(mesh, report);
  BOOST_REQUIRE_EQUAL(mesh.number_of_faces(), 8u);
  BOOST_CHECK_EQUAL(mesh.number_of_vertices(), vertices + 6);
  const std::vector<std::size_t> expected_rows = {6, 7};
  BOOST_CHECK_EQUAL_COLLECTIONS(face_input.begin(), face_input.begin() + 6,
                                report.face_to_input_face.begin(), report.face_to_input_face.end());
  BOOST_CHECK_EQUAL_COLLECTIONS(face_input.begin() + 6, face_input.end(), expected_rows.begin(),
                                expected_rows.end());
  auto corners = [&](std::size_t f) {
    std::vector<Point> points;
    for (auto v : vertices_around_face(mesh.halfedge(Mesh::Face_index(Mesh::size_type(f))), mesh))
      points.push_back(mesh.point(v));
    std::sort(points.begin(), points.end());
    return points;
  };
  const std::vector<Point> twin = corners(report.input_face_to_face[6]), copy = corners(6);
  BOOST_CHECK(copy == twin);
  const std::vector<Point> degenerate = corners(7);
  BOOST_CHECK(degenerate[0] == degenerate[1] && degenerate[1] == degenerate[2]);
}

// The repair's own test of an oriented manifold (the skip of step 6, and the check after it)
// must agree with CGAL's `is_polygon_soup_a_polygon_mesh()` on every kind of soup.
BOOST_AUTO_TEST_CASE(oriented_manifold_test_agrees_with_CGAL) {
  using Triangles = std::vector<std::array<std::size_t, 3>>;
  const Triangles tetrahedron = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  Triangles flipped = tetrahedron;
  std::swap(flipped[3][0], flipped[3][1]);
  Triangles fin = tetrahedron; // a third face on edge 0-1
  fin.push_back({1, 0, 4});
  Triangles pinched = tetrahedron; // a second tetrahedron sharing vertex 0 only
  for (const auto &t : tetrahedron)
    pinched.push_back(
        {t[0] == 0 ? 0 : t[0] + 3, t[1] == 0 ? 0 : t[1] + 3, t[2] == 0 ? 0 : t[2] + 3});
  const Triangles open_fan = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
  const Triangles bowtie = {{0, 1, 2}, {0, 3, 4}}; // two triangles meeting at vertex 0
  const Triangles twin = {{0, 1, 2}, {0, 1, 2}};
  const std::vector<std::pair<const char *, Triangles>> soups = {
      {"tetrahedron", tetrahedron},     {"one face flipped", flipped}, {"fin", fin},
      {"pinched vertex", pinched},      {"open fan", open_fan},        {"bowtie", bowtie},
      {"the same triangle twice", twin}};
  for (const auto &[name, triangles] : soups) {
    std::size_t vertices = 0;
    for (const auto &t : triangles)
      vertices = std::max({vertices, t[0] + 1, t[1] + 1, t[2] + 1});
    BOOST_TEST(msseg::io::internal::is_oriented_manifold_triangle_soup(vertices, triangles) ==
                   CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(triangles),
               name);
  }
}
