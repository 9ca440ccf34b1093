// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// msseg::parameterize_charts and its steps (cut_charts_to_disks, pack_charts) and
// msseg::compute_atlas_metrics, on shapes whose atlas is known exactly: a cube's faces are
// squares, a prism's side unrolls isometrically once cut along one edge path, and a spiral
// ramp of three turns flattens onto itself; a chart packed into another's notch beats any box
// packing.
#define BOOST_TEST_MODULE parameterize_charts
#include <boost/test/unit_test.hpp>

#include "shapes.h"

#include <msseg/atlas_metrics.h>
#include <msseg/cut_charts_to_disks.h>
#include <msseg/pack_charts.h>
#include <msseg/parameterize_charts.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <vector>

namespace {

namespace mp = msseg::parameters;
using shapes::Kernel;
using shapes::Point;
using shapes::Polyhedron;
using shapes::Soup;
using shapes::Surface_mesh;
using Point_2 = Kernel::Point_2;

/// The atlas of a mesh: chart per face and UV per halfedge, in std::maps so that any FaceGraph
/// works.
template <class Mesh> struct Atlas {
  using face_descriptor = typename boost::graph_traits<Mesh>::face_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<Mesh>::halfedge_descriptor;
  using edge_descriptor = typename boost::graph_traits<Mesh>::edge_descriptor;
  std::map<face_descriptor, std::size_t> chart_store;
  std::map<halfedge_descriptor, Point_2> uv_store;
  std::map<edge_descriptor, bool> seam_store;
  boost::associative_property_map<std::map<face_descriptor, std::size_t>> chart{chart_store};
  boost::associative_property_map<std::map<halfedge_descriptor, Point_2>> uv{uv_store};
  boost::associative_property_map<std::map<edge_descriptor, bool>> seam{seam_store};
};

/// the mesh of `soup` with each face's chart set to its `true_face`.
template <class Mesh> Mesh mesh_with_charts(const Soup &soup, Atlas<Mesh> &atlas) {
  Mesh mesh = shapes::to_mesh<Mesh>(soup);
  // polygon_soup_to_polygon_mesh keeps the triangles' order.
  std::size_t i = 0;
  for (auto f : faces(mesh))
    atlas.chart_store[f] = std::size_t(soup.true_face[i++]);
  return mesh;
}

/// the UV of vertex `v` in each chart around it: chart -> UV (all corners of `v` in one chart
/// must share it).
template <class Mesh>
std::map<std::size_t, Point_2>
uv_by_chart(const Mesh &mesh, Atlas<Mesh> &atlas,
            typename boost::graph_traits<Mesh>::vertex_descriptor v) {
  std::map<std::size_t, Point_2> result;
  for (auto h : halfedges_around_target(halfedge(v, mesh), mesh)) {
    if (is_border(h, mesh))
      continue;
    const std::size_t c = atlas.chart_store[face(h, mesh)];
    const Point_2 p = atlas.uv_store[h];
    const auto it = result.emplace(c, p);
    if (!it.second)
      BOOST_TEST((it.first->second == p), "corners of one vertex in one chart share their UV");
  }
  return result;
}

/// a spiral ramp: the annulus 1 <= r <= 1.3 swept `turns` times around the z axis while it
/// climbs 0.3 per turn, so that the turns lie apart in 3-D. Intrinsically it is almost the flat
/// annulus covered `turns` times, so that its flattening (nearly an isometry) overlaps itself.
Soup spiral_ramp(int turns, int steps_per_turn) {
  Soup soup;
  const int n = turns * steps_per_turn;
  for (int i = 0; i <= n; ++i) {
    const double phi = 2 * CGAL_PI * i / steps_per_turn, z = 0.3 * i / steps_per_turn;
    for (const double r : {1.0, 1.3})
      soup.points.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  for (int i = 0; i < n; ++i) {
    const std::size_t a = 2 * i, b = a + 1, c = a + 2, d = a + 3;
    soup.triangles.push_back({a, c, d});
    soup.triangles.push_back({a, d, b});
    soup.true_face.insert(soup.true_face.end(), 2, 0);
  }
  return soup;
}

/// a torus of `around` x `along` quads, without the last quad (one boundary loop, genus 1).
Soup torus_with_a_hole(int around, int along) {
  Soup soup;
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < along; ++j) {
      const double u = 2 * CGAL_PI * i / around, v = 2 * CGAL_PI * j / along;
      soup.points.emplace_back((2 + 0.7 * std::cos(v)) * std::cos(u),
                               (2 + 0.7 * std::cos(v)) * std::sin(u), 0.7 * std::sin(v));
    }
  auto at = [&](int i, int j) { return std::size_t((i % around) * along + (j % along)); };
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < along; ++j) {
      if (i == around - 1 && j == along - 1)
        continue;
      soup.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      soup.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      soup.true_face.insert(soup.true_face.end(), 2, 0);
    }
  return soup;
}

template <class Mesh> void check_cube() {
  const Soup soup = shapes::cube(4); // the unit cube, each face a 4 x 4 grid
  Atlas<Mesh> atlas;
  const Mesh mesh = mesh_with_charts(soup, atlas);
  msseg::Atlas_statistics stats;
  const std::size_t n = msseg::parameterize_charts(
      mesh, atlas.chart, atlas.uv, mp::seam_edge_map(atlas.seam, mp::atlas_statistics(&stats)));
  BOOST_TEST(n == 6u);
  BOOST_TEST(stats.charts_cut == 0u);
  BOOST_TEST(stats.parameterizations == 6u); // each face flattened once, none split
  // Every chart is its face up to one similarity, and all six share the scale: for any two
  // vertices of a chart, |uv_a - uv_b| = s |p_a - p_b| with the same s.
  std::vector<std::pair<Point, std::map<std::size_t, Point_2>>> vertex_uv;
  for (auto v : vertices(mesh))
    vertex_uv.emplace_back(get(CGAL::vertex_point, mesh, v), uv_by_chart(mesh, atlas, v));
  double scale = -1;
  std::size_t pairs = 0;
  for (std::size_t a = 0; a < vertex_uv.size(); ++a)
    for (std::size_t b = a + 1; b < vertex_uv.size(); ++b)
      for (const auto &[chart, uv_a] : vertex_uv[a].second) {
        const auto it = vertex_uv[b].second.find(chart);
        if (it == vertex_uv[b].second.end())
          continue;
        const double ratio =
            std::sqrt(CGAL::squared_distance(uv_a, it->second) /
                      CGAL::squared_distance(vertex_uv[a].first, vertex_uv[b].first));
        if (scale < 0)
          scale = ratio;
        BOOST_TEST(ratio == scale, boost::test_tools::tolerance(1e-9));
        ++pairs;
      }
  BOOST_TEST(pairs > 0u);
  // Six unit squares in a 1024-texel atlas, 2 texels apart: the scale is the packing's.
  BOOST_TEST(scale * 1024 == stats.texels_per_unit, boost::test_tools::tolerance(1e-9));
  for (const auto &[h, p] : atlas.uv_store)
    if (!is_border(h, mesh)) {
      BOOST_TEST(p.x() >= 2.0 / 1024);
      BOOST_TEST(p.y() >= 2.0 / 1024);
      BOOST_TEST(p.x() <= 1 - 2.0 / 1024);
      BOOST_TEST(p.y() <= 1 - 2.0 / 1024);
    }
  const msseg::Atlas_metrics metrics = msseg::compute_atlas_metrics(mesh, atlas.chart, atlas.uv);
  BOOST_TEST(metrics.charts == 6u);
  BOOST_TEST(metrics.flipped_triangles == 0u);
  BOOST_TEST(metrics.overlapping_triangle_pairs == 0u);
  BOOST_TEST(metrics.l2_stretch == 1.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(metrics.linf_stretch == 1.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(metrics.angle_distortion < 1e-6);
  BOOST_TEST(metrics.packing_efficiency == 6 * scale * scale, boost::test_tools::tolerance(1e-9));
  // The seams are the cube's 12 edges, all creases; the mesh's edges: 6 faces x 40 grid edges
  // of 1/4, less the 12 x 4 on the cube's edges that two faces share, and 6 x 16 diagonals of
  // sqrt(2)/4.
  const double all_edges = (6 * 40 - 12 * 4) * 0.25 + 6 * 16 * std::sqrt(2.0) / 4;
  BOOST_TEST(metrics.seam_length_ratio == 12 / all_edges, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(metrics.seam_share_on_creases == 1.0);
  std::size_t seams = 0;
  for (const auto &[e, on] : atlas.seam_store)
    seams += on ? 1 : 0;
  BOOST_TEST(seams == 12u * 4u);
  // The gutter: each chart is an axis-aligned square (its own minimum-area rectangle), and any
  // two lie at least 2 texels apart along u or along v.
  std::map<std::size_t, std::array<double, 4>> box; // chart -> u_min, v_min, u_max, v_max
  for (const auto &[h, p] : atlas.uv_store)
    if (!is_border(h, mesh)) {
      auto it = box.emplace(atlas.chart_store[face(h, mesh)],
                            std::array<double, 4>{{p.x(), p.y(), p.x(), p.y()}})
                    .first;
      it->second = {{std::min(it->second[0], p.x()), std::min(it->second[1], p.y()),
                     std::max(it->second[2], p.x()), std::max(it->second[3], p.y())}};
    }
  BOOST_TEST(box.size() == 6u);
  double closest = HUGE_VAL;
  for (const auto &[a, p] : box)
    for (const auto &[b, q] : box)
      if (a < b)
        closest = std::min(closest, std::max(std::max(q[0] - p[2], p[0] - q[2]),
                                             std::max(q[1] - p[3], p[1] - q[3])));
  BOOST_TEST(closest * 1024 >= 2 - 1e-9);
}

} // namespace

BOOST_AUTO_TEST_CASE(parameterize_charts_cube_faces_are_equal_squares_surface_mesh) {
  check_cube<Surface_mesh>();
}

BOOST_AUTO_TEST_CASE(parameterize_charts_cube_faces_are_equal_squares_polyhedron) {
  check_cube<Polyhedron>();
}

BOOST_AUTO_TEST_CASE(cut_charts_to_disks_cuts_a_prism_side_along_its_height) {
  // The side of a 24-sided prism (radius 1, height 2, 8 rows) is an annulus: it must be cut,
  // and the shortest path between its rims is a vertical edge path of length 2 (8 edges). Cut
  // there, it unrolls isometrically: planar quads, no stretch.
  const Soup soup = shapes::capped_cylinder(24, 8, 3);
  Atlas<Surface_mesh> atlas;
  const Surface_mesh mesh = mesh_with_charts(soup, atlas);
  msseg::Atlas_statistics stats;
  const std::size_t n =
      msseg::parameterize_charts(mesh, atlas.chart, atlas.uv, mp::atlas_statistics(&stats));
  BOOST_TEST(n == 3u);
  BOOST_TEST(stats.charts_cut == 1u);
  BOOST_TEST(stats.cut_edges == 8u);
  BOOST_TEST(stats.cut_length == 2.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(stats.closed_charts_split == 0u);
  BOOST_TEST(stats.splits_for_flips + stats.splits_for_stretch + stats.splits_for_overlaps == 0u);
  const msseg::Atlas_metrics metrics = msseg::compute_atlas_metrics(mesh, atlas.chart, atlas.uv);
  BOOST_TEST(metrics.flipped_triangles == 0u);
  BOOST_TEST(metrics.overlapping_triangle_pairs == 0u);

  // The same through cut_charts_to_disks alone, on a Polyhedron_3.
  Atlas<Polyhedron> poly_atlas;
  const Polyhedron poly = mesh_with_charts(soup, poly_atlas);
  msseg::Atlas_statistics poly_stats;
  BOOST_TEST(msseg::cut_charts_to_disks(
                 poly, poly_atlas.chart,
                 mp::seam_edge_map(poly_atlas.seam, mp::atlas_statistics(&poly_stats))) == 3u);
  BOOST_TEST(poly_stats.cut_edges == 8u);
  std::size_t seams = 0;
  for (const auto &[e, on] : poly_atlas.seam_store)
    seams += on ? 1 : 0;
  BOOST_TEST(seams == 2u * 24u + 8u); // the two rims and the cut
}

BOOST_AUTO_TEST_CASE(parameterize_charts_splits_a_closed_chart) {
  // The whole cube as one chart has no boundary: it is split in two, then flattened.
  Soup soup = shapes::cube(4);
  std::fill(soup.true_face.begin(), soup.true_face.end(), 0);
  Atlas<Surface_mesh> atlas;
  const Surface_mesh mesh = mesh_with_charts(soup, atlas);
  msseg::Atlas_statistics stats;
  const std::size_t n =
      msseg::parameterize_charts(mesh, atlas.chart, atlas.uv, mp::atlas_statistics(&stats));
  BOOST_TEST(stats.closed_charts_split == 1u);
  BOOST_TEST(n >= 2u);
  const msseg::Atlas_metrics metrics = msseg::compute_atlas_metrics(mesh, atlas.chart, atlas.uv);
  BOOST_TEST(metrics.flipped_triangles == 0u);
  BOOST_TEST(metrics.overlapping_triangle_pairs == 0u);
  BOOST_TEST(metrics.charts == n);
}

BOOST_AUTO_TEST_CASE(cut_charts_to_disks_cuts_the_handle_of_a_holed_torus) {
  // One boundary loop and genus 1: the tree-cotree cut makes it a disk without a split.
  const Soup soup = torus_with_a_hole(24, 12);
  Atlas<Surface_mesh> atlas;
  const Surface_mesh mesh = mesh_with_charts(soup, atlas);
  msseg::Atlas_statistics stats;
  BOOST_TEST(msseg::cut_charts_to_disks(mesh, atlas.chart, mp::atlas_statistics(&stats)) == 1u);
  BOOST_TEST(stats.charts_cut == 1u);
  BOOST_TEST(stats.closed_charts_split + stats.disk_rule_splits == 0u);
  // Cutting a torus open needs two loops, around and along: at least 12 + 24 edges... less the
  // hole's edges that the cut may run along: at least the shorter loop.
  BOOST_TEST(stats.cut_edges >= 12u);
}

namespace {

/// A unit square of 10 x 10 cells whose vertices jump up to 0.2 (two cells) in z: LSCM folds
/// some of its spikes over (flipped triangles).
Soup jumpy_square() {
  Soup soup = shapes::plane(10);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jump(-0.2, 0.2);
  for (Point &p : soup.points)
    p = Point(p.x(), p.y(), jump(rng));
  return soup;
}

/// the statistics of the atlas of `soup` without a stretch limit, after checking that splits
/// left at least two charts and no flipped or overlapping triangle.
msseg::Atlas_statistics atlas_after_splits(const Soup &soup) {
  Atlas<Surface_mesh> atlas;
  const Surface_mesh mesh = mesh_with_charts(soup, atlas);
  msseg::Atlas_statistics stats;
  const std::size_t n = msseg::parameterize_charts(
      mesh, atlas.chart, atlas.uv,
      mp::maximum_stretch(std::numeric_limits<double>::infinity(), mp::atlas_statistics(&stats)));
  BOOST_TEST(n >= 2u);
  const msseg::Atlas_metrics metrics = msseg::compute_atlas_metrics(mesh, atlas.chart, atlas.uv);
  BOOST_TEST(metrics.flipped_triangles == 0u);
  BOOST_TEST(metrics.overlapping_triangle_pairs == 0u);
  return stats;
}

} // namespace

BOOST_AUTO_TEST_CASE(parameterize_charts_splits_a_ribbon_that_overlaps_itself) {
  // Flattened, 3 turns of the ramp cover the annulus about 3 times: one chart overlaps itself,
  // so it must be split, and the atlas ends with no overlap.
  BOOST_TEST(atlas_after_splits(spiral_ramp(3, 40)).splits_for_overlaps >= 1u);
}

BOOST_AUTO_TEST_CASE(parameterize_charts_splits_a_chart_with_flipped_triangles) {
  // The jumpy square's chart is split until no piece flips.
  BOOST_TEST(atlas_after_splits(jumpy_square()).splits_for_flips >= 1u);
}

BOOST_AUTO_TEST_CASE(parameterize_charts_is_the_same_under_each_concurrency_tag) {
  // The jumpy square of the test above takes several rounds of flattening and splitting, the
  // step that runs in parallel: Sequential_tag must give the default tag's atlas bit for bit
  // (without TBB the default is sequential too, and this holds trivially).
  const Soup soup = jumpy_square();
  Atlas<Surface_mesh> parallel, sequential;
  const Surface_mesh mesh = mesh_with_charts(soup, parallel);
  mesh_with_charts(soup, sequential);
  msseg::Atlas_statistics stats;
  const std::size_t n =
      msseg::parameterize_charts(mesh, parallel.chart, parallel.uv, mp::atlas_statistics(&stats));
  BOOST_TEST_REQUIRE(stats.parameterizations > stats.input_charts); // more than one round
  BOOST_TEST(
      msseg::parameterize_charts<CGAL::Sequential_tag>(mesh, sequential.chart, sequential.uv) == n);
  BOOST_TEST((sequential.chart_store == parallel.chart_store));
  BOOST_TEST((sequential.uv_store == parallel.uv_store));
}

BOOST_AUTO_TEST_CASE(pack_charts_puts_a_chart_in_the_notch_of_another) {
  // Chart 0, a 3 x 3 square of unit cells without the middle column's top two cells (area 7);
  // chart 1, a square of side 1/2 elsewhere. Their UVs are their plane coordinates. Packed as
  // boxes, the 3 x 3 box and the 1/2 box cannot share a square of side below 3.5, so no box
  // packing exceeds 7.25 / 3.5^2 = 0.592; by outlines the small square goes into the notch, and
  // both fit a square of side 3 (less the gutter's texels: 7.25 / 9 (1020 / 1024)^2 = 0.80).
  Soup soup;
  std::map<std::array<double, 3>, std::size_t> index; // the cells share their corners
  auto point = [&](double x, double y, double z) {
    const auto it = index.emplace(std::array<double, 3>{{x, y, z}}, soup.points.size());
    if (it.second)
      soup.points.emplace_back(x, y, z);
    return it.first->second;
  };
  auto cell = [&](double x, double y, double side, int chart) {
    const std::size_t a = point(x, y, chart), b = point(x + side, y, chart),
                      c = point(x + side, y + side, chart), d = point(x, y + side, chart);
    soup.triangles.push_back({a, b, c});
    soup.triangles.push_back({a, c, d});
    soup.true_face.insert(soup.true_face.end(), 2, chart);
  };
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      if (x != 1 || y == 0)
        cell(x, y, 1, 0);
  cell(10, 0, 0.5, 1);
  Atlas<Surface_mesh> atlas;
  const Surface_mesh mesh = mesh_with_charts(soup, atlas);
  for (auto f : faces(mesh))
    for (auto h : halfedges_around_face(halfedge(f, mesh), mesh))
      atlas.uv_store[h] = Point_2(mesh.point(target(h, mesh)).x(), mesh.point(target(h, mesh)).y());
  BOOST_TEST(num_vertices(mesh) == 16u + 4u);
  const double efficiency = msseg::pack_charts(mesh, atlas.chart, atlas.uv);
  BOOST_TEST(efficiency > 7.25 / (3.5 * 3.5));
  BOOST_TEST(efficiency <= 7.25 / 9 * (1020.0 / 1024) * (1020.0 / 1024));
  const msseg::Atlas_metrics metrics = msseg::compute_atlas_metrics(mesh, atlas.chart, atlas.uv);
  BOOST_TEST(metrics.overlapping_triangle_pairs == 0u);
  BOOST_TEST(metrics.flipped_triangles == 0u);
  BOOST_TEST(metrics.l2_stretch == 1.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(metrics.packing_efficiency == efficiency, boost::test_tools::tolerance(1e-9));
}
