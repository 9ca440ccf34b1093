// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#define BOOST_TEST_MODULE smooth_mesh_with_mean_shift
#include <boost/test/unit_test.hpp>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Random.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include "smoothing_shapes.h"

#include <msseg/smooth_mesh_with_mean_shift.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace {

using namespace smoothing_shapes;

/// the cube of `make_cube(n)` pushed onto the unit sphere: smooth, no features.
Mesh make_sphere(int n) {
  Mesh mesh = make_cube(n);
  for (Vertex v : mesh.vertices()) {
    const Vector d = mesh.point(v) - Point(0.5, 0.5, 0.5);
    mesh.point(v) = CGAL::ORIGIN + d / std::sqrt(d.squared_length());
  }
  return mesh;
}

double angle_in_degrees(const Vector &a, const Vector &b) {
  return std::acos(std::max(-1.0, std::min(1.0, a * b))) * 180 / pi;
}

/// the share of the area whose normal lies within `degrees` of the side it belongs to.
double area_share_near_sides(const Mesh &mesh, const Mesh &clean, double degrees) {
  double near = 0, total = 0;
  for (Face f : mesh.faces()) {
    const double a = face_area(mesh, f);
    total += a;
    if (angle_in_degrees(face_normal(mesh, f), face_normal(clean, f)) <= degrees)
      near += a;
  }
  return near / total;
}

/// the mean and the largest |dihedral angle - 90 degrees| over the cube's crease edges.
std::pair<double, double> crease_deviation(const Mesh &mesh, const Mesh &clean) {
  double sum = 0, largest = 0;
  int count = 0;
  for (auto e : mesh.edges()) {
    const auto h = mesh.halfedge(e);
    const Face f = mesh.face(h), g = mesh.face(mesh.opposite(h));
    if (face_normal(clean, f) * face_normal(clean, g) > 0.5)
      continue; // not a crease of the cube
    const double d = std::abs(angle_in_degrees(face_normal(mesh, f), face_normal(mesh, g)) - 90);
    sum += d;
    largest = std::max(largest, d);
    ++count;
  }
  return {sum / count, largest};
}

double mean_displacement(const Mesh &before, const Mesh &after) {
  double total = 0;
  for (Vertex v : before.vertices())
    total += std::sqrt(CGAL::squared_distance(before.point(v), after.point(v)));
  return total / double(before.number_of_vertices());
}

Mesh noisy_cube(const Mesh &clean, unsigned int seed) {
  Mesh mesh = clean;
  add_noise(mesh, 0.15 * mean_edge_length(clean), seed);
  return mesh;
}

} // namespace

BOOST_AUTO_TEST_CASE(smooth_mesh_with_mean_shift_noisy_cube_gets_flat_sides_and_sharp_creases) {
  const Mesh clean = make_cube(10);
  const Mesh noisy = noisy_cube(clean, 11);
  Mesh mesh = noisy;
  const std::size_t modes = msseg::smooth_mesh_with_mean_shift(mesh);
  const double within5_before = area_share_near_sides(noisy, clean, 5);
  const double within5 = area_share_near_sides(mesh, clean, 5),
               within2 = area_share_near_sides(mesh, clean, 2);
  const auto creases_before = crease_deviation(noisy, clean);
  const auto creases = crease_deviation(mesh, clean);
  BOOST_TEST_MESSAGE("cube: " << modes << " modes; area within 5 deg " << within5_before << " -> "
                              << within5 << ", within 2 deg " << within2
                              << "; crease |dihedral - 90| mean " << creases_before.first << " -> "
                              << creases.first << ", max " << creases_before.second << " -> "
                              << creases.second);
  BOOST_TEST(modes == 6u);
  BOOST_TEST(within5_before < 0.5);
  BOOST_TEST(within5 >= 0.95);
  BOOST_TEST(within2 >= 0.95);
  BOOST_TEST(creases.first < 2.0);
  BOOST_TEST(creases.second < 5.0);
}

/// the area-weighted mean angle, in degrees, between each face normal and the clean one.
double mean_normal_error(const Mesh &mesh, const Mesh &clean) {
  double sum = 0, total = 0;
  for (Face f : mesh.faces()) {
    const double a = face_area(clean, f);
    sum += a * angle_in_degrees(face_normal(mesh, f), face_normal(clean, f));
    total += a;
  }
  return sum / total;
}

BOOST_AUTO_TEST_CASE(smooth_mesh_with_mean_shift_repeats_rounds_while_h_n_is_widened) {
  namespace mp = msseg::parameters;
  const Mesh clean = make_cube(10);
  // Mild noise: the adaptive h_n stays at its floor, so the default is exactly one round.
  {
    const Mesh noisy = noisy_cube(clean, 11);
    Mesh by_default = noisy, one_round = noisy;
    msseg::Segmentation_statistics stats;
    msseg::smooth_mesh_with_mean_shift(by_default, mp::statistics(&stats));
    BOOST_TEST(stats.normal_bandwidth == msseg::Mean_shift_defaults::normal_bandwidth);
    msseg::smooth_mesh_with_mean_shift(
        one_round, mp::normal_bandwidth(msseg::Mean_shift_defaults::normal_bandwidth));
    BOOST_TEST((std::equal(by_default.points().begin(), by_default.points().end(),
                           one_round.points().begin())));
  }
  // Noise of 0.6 mean edges per coordinate: h_n is widened, and the later, narrower rounds
  // must do better than one round with that first h_n (the one a single round would use).
  Mesh noisy = clean;
  add_noise(noisy, 0.6 * mean_edge_length(clean), 11);
  auto normals = noisy.add_property_map<Face, Vector>("f:filtered").first;
  msseg::Segmentation_statistics first;
  msseg::mean_shift_face_normals(noisy, normals, mp::statistics(&first));
  noisy.remove_property_map(normals);
  BOOST_TEST_REQUIRE(first.normal_bandwidth > msseg::Mean_shift_defaults::normal_bandwidth);
  Mesh by_default = noisy, one_round = noisy;
  msseg::smooth_mesh_with_mean_shift(by_default);
  msseg::smooth_mesh_with_mean_shift(one_round, mp::normal_bandwidth(first.normal_bandwidth));
  const double before = mean_normal_error(noisy, clean),
               after = mean_normal_error(by_default, clean),
               after_one = mean_normal_error(one_round, clean);
  BOOST_TEST_MESSAGE("cube, noise 0.6: first h_n " << first.normal_bandwidth << "; normal error "
                                                   << before << " -> " << after_one
                                                   << " (one round), " << after << " (default)");
  BOOST_TEST(after < after_one);
}

BOOST_AUTO_TEST_CASE(smooth_mesh_with_mean_shift_larger_normal_bandwidth_smooths_more) {
  // Figure 3 of the paper: h_n = 0.2, 0.5, 1.0 at a fixed h_g. On a smooth noisy surface, a
  // larger h_n averages more normals together, so the vertices move further from the input.
  // (The mode count is not asserted: region pruning makes it non-monotone in h_n.)
  const Mesh sphere = make_sphere(12);
  Mesh noisy = sphere;
  add_noise(noisy, 0.15 * mean_edge_length(sphere), 5);
  std::vector<double> moved;
  std::vector<std::size_t> modes;
  for (double h_n : {0.2, 0.5, 1.0}) {
    Mesh mesh = noisy;
    modes.push_back(msseg::smooth_mesh_with_mean_shift(
        mesh,
        msseg::parameters::normal_bandwidth(h_n, msseg::parameters::geometric_bandwidth(0.1))));
    moved.push_back(mean_displacement(noisy, mesh));
    BOOST_TEST_MESSAGE("sphere, h_n " << h_n << ": " << modes.back() << " modes, mean displacement "
                                      << moved.back() / mean_edge_length(sphere) << " mean edges");
  }
  BOOST_TEST(moved[1] > 1.1 * moved[0]);
  BOOST_TEST(moved[2] > 1.1 * moved[1]);
}

BOOST_AUTO_TEST_CASE(smooth_mesh_with_mean_shift_is_mean_shift_then_fit) {
  const Mesh noisy = noisy_cube(make_cube(6), 3);
  Mesh by_hand = noisy, smoothed = noisy;
  auto normals = get(CGAL::dynamic_face_property_t<Vector>(), by_hand);
  msseg::mean_shift_face_normals(by_hand, normals);
  msseg::fit_vertices_to_face_normals(by_hand, normals);
  msseg::smooth_mesh_with_mean_shift(smoothed);
  bool identical = true;
  for (Vertex v : noisy.vertices())
    identical = identical && by_hand.point(v) == smoothed.point(v);
  BOOST_TEST(identical);
}

BOOST_AUTO_TEST_CASE(smooth_mesh_with_mean_shift_iteration_parameters_do_not_clash) {
  const Mesh noisy = noisy_cube(make_cube(6), 4);
  // number_of_iterations goes to the mean shift only: its default value changes nothing, where
  // it would change the result if it also set the fitting iterations (default 20).
  Mesh by_default = noisy, with_mean_shift_cap = noisy;
  msseg::smooth_mesh_with_mean_shift(by_default);
  msseg::smooth_mesh_with_mean_shift(
      with_mean_shift_cap,
      CGAL::parameters::number_of_iterations(msseg::Mean_shift_defaults::number_of_iterations));
  bool identical = true;
  for (Vertex v : noisy.vertices())
    identical = identical && by_default.point(v) == with_mean_shift_cap.point(v);
  BOOST_TEST(identical);

  // number_of_fitting_iterations(0) filters the normals but moves nothing.
  Mesh unmoved = noisy;
  msseg::smooth_mesh_with_mean_shift(unmoved, msseg::parameters::number_of_fitting_iterations(0));
  BOOST_TEST(mean_displacement(noisy, unmoved) == 0.0);

  // ... and more fitting iterations move the vertices further.
  Mesh few = noisy, many = noisy;
  msseg::smooth_mesh_with_mean_shift(few, msseg::parameters::number_of_fitting_iterations(2));
  msseg::smooth_mesh_with_mean_shift(many, msseg::parameters::number_of_fitting_iterations(20));
  BOOST_TEST(mean_displacement(noisy, many) > mean_displacement(noisy, few));
}

BOOST_AUTO_TEST_CASE(smooth_mesh_with_mean_shift_is_deterministic) {
  const Mesh noisy = noisy_cube(make_cube(8), 9);
  Mesh first = noisy, second = noisy;
  msseg::smooth_mesh_with_mean_shift(first);
  msseg::smooth_mesh_with_mean_shift(second);
  bool identical = true;
  for (Vertex v : noisy.vertices())
    identical = identical && first.point(v) == second.point(v);
  BOOST_TEST(identical);
}

BOOST_AUTO_TEST_CASE(smooth_mesh_with_mean_shift_surface_mesh_and_polyhedron_agree) {
  Mesh mesh = noisy_cube(make_cube(8), 7);
  Polyhedron poly;
  std::map<Vertex, Polyhedron::Vertex_handle> to_poly;
  CGAL::copy_face_graph(
      mesh, poly,
      CGAL::parameters::vertex_to_vertex_output_iterator(std::inserter(to_poly, to_poly.end())));
  const std::size_t mesh_modes = msseg::smooth_mesh_with_mean_shift(mesh);
  const std::size_t poly_modes = msseg::smooth_mesh_with_mean_shift(poly);
  double d = 0;
  for (Vertex v : mesh.vertices())
    d = std::max(d, std::sqrt(CGAL::squared_distance(mesh.point(v), to_poly.at(v)->point())));
  BOOST_TEST(mesh_modes == poly_modes);
  BOOST_TEST(d < 1e-9);
}

BOOST_AUTO_TEST_CASE(smooth_mesh_with_mean_shift_bad_input_throws) {
  Mesh empty;
  BOOST_CHECK_THROW(msseg::smooth_mesh_with_mean_shift(empty), std::invalid_argument);

  Mesh quads;
  Vertex a = quads.add_vertex(Point(0, 0, 0)), b = quads.add_vertex(Point(1, 0, 0)),
         c = quads.add_vertex(Point(1, 1, 0)), d = quads.add_vertex(Point(0, 1, 0));
  quads.add_face(a, b, c, d);
  BOOST_CHECK_THROW(msseg::smooth_mesh_with_mean_shift(quads), std::invalid_argument);

  Mesh cube = make_cube(3);
  BOOST_CHECK_THROW(
      msseg::smooth_mesh_with_mean_shift(cube, msseg::parameters::normal_bandwidth(-1.0)),
      std::invalid_argument);
}
