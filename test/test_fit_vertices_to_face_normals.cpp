// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#define BOOST_TEST_MODULE fit_vertices_to_face_normals
#include <boost/test/unit_test.hpp>

#include "smoothing_shapes.h"

#include <msseg/fit_vertices_to_face_normals.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Random.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

namespace {

using namespace smoothing_shapes;

/// a face map holding, for each face, the coordinate axis nearest to its normal.
template <class G> auto nearest_axis_normals(const G &g) {
  auto normals = get(CGAL::dynamic_face_property_t<Vector>(), g);
  for (auto f : faces(g))
    put(normals, f, nearest_axis(face_normal(g, f)));
  return normals;
}

/// the share of the area whose normal lies within `degrees` of the nearest axis.
template <class G> double area_share_near_axes(const G &g, double degrees) {
  double near = 0, total = 0;
  for (auto f : faces(g)) {
    const Vector n = face_normal(g, f);
    const double a = face_area(g, f);
    total += a;
    if (n * nearest_axis(n) >= std::cos(degrees * pi / 180))
      near += a;
  }
  return near / total;
}

double max_distance_to_mean_plane_z(const Mesh &mesh) {
  double mean = 0;
  for (auto v : mesh.vertices())
    mean += mesh.point(v).z();
  mean /= double(mesh.number_of_vertices());
  double d = 0;
  for (auto v : mesh.vertices())
    d = std::max(d, std::abs(mesh.point(v).z() - mean));
  return d;
}

template <class G> bool all_finite(const G &g) {
  for (auto v : vertices(g)) {
    const Point p = get(CGAL::vertex_point, g, v);
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      return false;
  }
  return true;
}

std::vector<Point> points_of(const Mesh &mesh) {
  std::vector<Point> points;
  for (auto v : mesh.vertices())
    points.push_back(mesh.point(v));
  return points;
}

double max_displacement(const std::vector<Point> &before, const Mesh &mesh) {
  double d = 0;
  std::size_t k = 0;
  for (auto v : mesh.vertices())
    d = std::max(d, std::sqrt(CGAL::squared_distance(before[k++], mesh.point(v))));
  return d;
}

} // namespace

BOOST_AUTO_TEST_CASE(fit_vertices_to_face_normals_noisy_plane_flattens) {
  Mesh mesh = make_plane(20);
  const double h = mean_edge_length(mesh);
  add_noise(mesh, 0.15 * h, 1);
  const double before = max_distance_to_mean_plane_z(mesh);
  auto up = get(CGAL::dynamic_face_property_t<Vector>(), mesh);
  for (Face f : mesh.faces())
    put(up, f, Vector(0, 0, 1));
  msseg::fit_vertices_to_face_normals(mesh, up);
  const double after = max_distance_to_mean_plane_z(mesh);
  BOOST_TEST_MESSAGE("plane: max distance to mean plane " << before / h << " -> " << after / h
                                                          << " mean edges");
  BOOST_TEST(before > 0.1 * h);
  // High frequencies go first; after the default 20 iterations about 0.024 h is left (measured).
  BOOST_TEST(after < 0.04 * h);
  BOOST_TEST(after < before / 4);
  BOOST_TEST(all_finite(mesh));
}

BOOST_AUTO_TEST_CASE(fit_vertices_to_face_normals_moves_only_along_target_normals) {
  Mesh mesh = make_plane(10);
  add_noise(mesh, 0.02, 2);
  const std::vector<Point> before = points_of(mesh);
  auto up = get(CGAL::dynamic_face_property_t<Vector>(), mesh);
  for (Face f : mesh.faces())
    put(up, f, Vector(0, 0, 2)); // not unit: the function normalises
  msseg::fit_vertices_to_face_normals(mesh, up, CGAL::parameters::number_of_iterations(5));
  std::size_t k = 0;
  bool tangential_unchanged = true;
  for (Vertex v : mesh.vertices()) {
    tangential_unchanged = tangential_unchanged && mesh.point(v).x() == before[k].x() &&
                           mesh.point(v).y() == before[k].y();
    ++k;
  }
  BOOST_TEST(tangential_unchanged); // exactly: the step is a multiple of (0, 0, 1)
}

BOOST_AUTO_TEST_CASE(fit_vertices_to_face_normals_own_normals_are_a_fixed_point) {
  Mesh mesh = make_cube(6);
  // A curved, irregular mesh: the cube pushed onto the unit sphere, then shaken.
  for (Vertex v : mesh.vertices()) {
    const Vector d = mesh.point(v) - Point(0.5, 0.5, 0.5);
    mesh.point(v) = CGAL::ORIGIN + d / std::sqrt(d.squared_length());
  }
  add_noise(mesh, 0.03, 3);
  const std::vector<Point> before = points_of(mesh);
  auto own = get(CGAL::dynamic_face_property_t<Vector>(), mesh);
  for (Face f : mesh.faces())
    put(own, f, face_normal(mesh, f));
  msseg::fit_vertices_to_face_normals(mesh, own, CGAL::parameters::number_of_iterations(50));
  BOOST_TEST(max_displacement(before, mesh) < 1e-12);
}

BOOST_AUTO_TEST_CASE(fit_vertices_to_face_normals_noisy_cube_recovers_sides) {
  Mesh mesh = make_cube(8);
  const double h = mean_edge_length(mesh);
  add_noise(mesh, 0.15 * h, 4);
  auto targets = nearest_axis_normals(mesh);
  const double before = area_share_near_axes(mesh, 5);
  msseg::fit_vertices_to_face_normals(mesh, targets, CGAL::parameters::number_of_iterations(100));
  const double after = area_share_near_axes(mesh, 1);
  BOOST_TEST_MESSAGE("cube, exact targets: area within 5 deg " << before << ", after: within 1 deg "
                                                               << after);
  BOOST_TEST(before < 0.6);
  BOOST_TEST(after > 0.99);
}

BOOST_AUTO_TEST_CASE(fit_vertices_to_face_normals_more_iterations_flatten_more) {
  const Mesh noisy = [] {
    Mesh m = make_plane(20);
    add_noise(m, 0.01, 5);
    return m;
  }();
  std::vector<double> deviation;
  for (unsigned int iterations : {0u, 1u, 5u, 20u}) {
    Mesh mesh = noisy;
    auto up = get(CGAL::dynamic_face_property_t<Vector>(), mesh);
    for (Face f : mesh.faces())
      put(up, f, Vector(0, 0, 1));
    msseg::fit_vertices_to_face_normals(mesh, up,
                                        CGAL::parameters::number_of_iterations(iterations));
    deviation.push_back(max_distance_to_mean_plane_z(mesh));
  }
  BOOST_TEST(deviation[0] == max_distance_to_mean_plane_z(noisy)); // 0 iterations: untouched
  BOOST_TEST(deviation[1] < deviation[0]);
  BOOST_TEST(deviation[2] < deviation[1]);
  BOOST_TEST(deviation[3] < deviation[2]);
}

BOOST_AUTO_TEST_CASE(fit_vertices_to_face_normals_constrained_vertices_stay) {
  Mesh mesh = make_plane(10);
  add_noise(mesh, 0.02, 6);
  const std::vector<Point> before = points_of(mesh);
  auto up = get(CGAL::dynamic_face_property_t<Vector>(), mesh);
  for (Face f : mesh.faces())
    put(up, f, Vector(0, 0, 1));
  auto pinned = mesh.add_property_map<Vertex, bool>("v:pinned", false).first;
  for (Vertex v : mesh.vertices())
    pinned[v] = mesh.is_border(v);
  msseg::fit_vertices_to_face_normals(mesh, up,
                                      CGAL::parameters::vertex_is_constrained_map(pinned));
  bool border_fixed = true, interior_moved = false;
  std::size_t k = 0;
  for (Vertex v : mesh.vertices()) {
    if (pinned[v])
      border_fixed = border_fixed && mesh.point(v) == before[k];
    else
      interior_moved = interior_moved || mesh.point(v) != before[k];
    ++k;
  }
  BOOST_TEST(border_fixed);
  BOOST_TEST(interior_moved);
}

BOOST_AUTO_TEST_CASE(fit_vertices_to_face_normals_degenerate_input_gives_no_nan) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  { // a zero-area face, a null target normal and a NaN target normal in an otherwise fine mesh
    Mesh mesh = make_plane(4);
    Vertex a = mesh.add_vertex(Point(2, 0, 0)), b = mesh.add_vertex(Point(3, 0, 0)),
           c = mesh.add_vertex(Point(4, 0, 0));
    Face sliver = mesh.add_face(a, b, c);
    auto targets = get(CGAL::dynamic_face_property_t<Vector>(), mesh);
    for (Face f : mesh.faces())
      put(targets, f, Vector(0.1, 0, 1));
    put(targets, sliver, Vector(0, 0, 1));
    put(targets, *mesh.faces().begin(), CGAL::NULL_VECTOR);
    put(targets, *std::next(mesh.faces().begin()), Vector(nan, 0, 1));
    msseg::fit_vertices_to_face_normals(mesh, targets);
    BOOST_TEST(all_finite(mesh));
    BOOST_TEST(mesh.point(a) == Point(2, 0, 0)); // its only face has no area: it stays
  }
  { // every face degenerate: nothing moves
    Mesh mesh;
    Vertex a = mesh.add_vertex(Point(1, 1, 1)), b = mesh.add_vertex(Point(1, 1, 1)),
           c = mesh.add_vertex(Point(1, 1, 1));
    mesh.add_face(a, b, c);
    auto targets = get(CGAL::dynamic_face_property_t<Vector>(), mesh);
    put(targets, *mesh.faces().begin(), Vector(0, 0, 1));
    msseg::fit_vertices_to_face_normals(mesh, targets);
    BOOST_TEST(all_finite(mesh));
    BOOST_TEST(mesh.point(a) == Point(1, 1, 1));
  }
}

BOOST_AUTO_TEST_CASE(fit_vertices_to_face_normals_surface_mesh_and_polyhedron_agree) {
  Mesh mesh = make_cube(6);
  add_noise(mesh, 0.15 * mean_edge_length(mesh), 7);
  Polyhedron poly;
  std::map<Vertex, Polyhedron::Vertex_handle> to_poly;
  CGAL::copy_face_graph(
      mesh, poly,
      CGAL::parameters::vertex_to_vertex_output_iterator(std::inserter(to_poly, to_poly.end())));
  msseg::fit_vertices_to_face_normals(mesh, nearest_axis_normals(mesh));
  msseg::fit_vertices_to_face_normals(poly, nearest_axis_normals(poly));
  double d = 0;
  for (Vertex v : mesh.vertices())
    d = std::max(d, std::sqrt(CGAL::squared_distance(mesh.point(v), to_poly.at(v)->point())));
  BOOST_TEST(to_poly.size() == mesh.number_of_vertices());
  BOOST_TEST(d < 1e-12);
}

BOOST_AUTO_TEST_CASE(fit_vertices_to_face_normals_bad_input_throws) {
  Mesh empty;
  auto none = get(CGAL::dynamic_face_property_t<Vector>(), empty);
  BOOST_CHECK_THROW(msseg::fit_vertices_to_face_normals(empty, none), std::invalid_argument);

  Mesh quads;
  Vertex a = quads.add_vertex(Point(0, 0, 0)), b = quads.add_vertex(Point(1, 0, 0)),
         c = quads.add_vertex(Point(1, 1, 0)), d = quads.add_vertex(Point(0, 1, 0));
  quads.add_face(a, b, c, d);
  auto targets = get(CGAL::dynamic_face_property_t<Vector>(), quads);
  try {
    msseg::fit_vertices_to_face_normals(quads, targets);
    BOOST_ERROR("a quad mesh was accepted");
  } catch (const std::invalid_argument &e) {
    const std::string message = e.what();
    BOOST_TEST(message.find("non-triangle") != std::string::npos);
    BOOST_TEST(message.find('\n') == std::string::npos);
  }
}
