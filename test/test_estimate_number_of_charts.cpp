// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The automatic chart count (msseg/estimate_number_of_charts.h, and
// `automatic_number_of_charts` of `segment_mesh`): shapes whose patch count is known by
// construction, the patch-area rule on hand-picked areas, the bound and the refusals.
#define BOOST_TEST_MODULE estimate_number_of_charts
#include <boost/test/unit_test.hpp>

#include "shapes.h"
#include "smoothing_shapes.h"

#include <msseg/estimate_number_of_charts.h>
#include <msseg/segment_mesh.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>

#include <boost/property_map/property_map.hpp>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

namespace mp = msseg::parameters;
using smoothing_shapes::Mesh;

namespace {

/// the cube of `make_cube(n)` pushed onto the sphere about its centre: smooth, no feature.
Mesh make_sphere(int n) {
  Mesh mesh = smoothing_shapes::make_cube(n);
  const smoothing_shapes::Point centre(0.5, 0.5, 0.5);
  for (auto v : mesh.vertices()) {
    const smoothing_shapes::Vector d = mesh.point(v) - centre;
    mesh.point(v) = centre + d / std::sqrt(d.squared_length());
  }
  return mesh;
}

/// a closed surface of revolution about z, z = 2 cos t and radius sin t (1 - depth
/// exp(-(cos t / 0.4)^2)) for t in [0, pi]: two round lobes joined by a smooth waist, which is
/// concave along the meridians. `rings` rings of `segments` vertices between the poles.
Mesh make_dumbbell(int rings, int segments, double depth) {
  Mesh mesh;
  std::vector<std::vector<Mesh::Vertex_index>> ring(rings + 1);
  for (int i = 0; i <= rings; ++i) {
    const double t = smoothing_shapes::pi * i / rings, c = std::cos(t);
    const double r = std::sin(t) * (1 - depth * std::exp(-(c / 0.4) * (c / 0.4)));
    const int count = i == 0 || i == rings ? 1 : segments;
    for (int j = 0; j < count; ++j) {
      const double a = 2 * smoothing_shapes::pi * j / segments;
      ring[i].push_back(
          mesh.add_vertex(smoothing_shapes::Point(r * std::cos(a), r * std::sin(a), 2 * c)));
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const int k = (j + 1) % segments;
      auto at = [&](int row, int col) { return ring[row][ring[row].size() == 1 ? 0 : col]; };
      if (i > 0)
        mesh.add_face(at(i, j), at(i + 1, j), at(i, k));
      if (i + 1 < rings)
        mesh.add_face(at(i, k), at(i + 1, j), at(i + 1, k));
    }
  return mesh;
}

/// the charts `segment_mesh` grows with the automatic count, at most `maximum`, in face
/// order; fills `stats`.
template <class G, class NamedParameters>
std::vector<std::size_t> automatic_charts(const G &g, std::size_t maximum,
                                          msseg::Segmentation_statistics &stats,
                                          const NamedParameters &np) {
  std::map<typename boost::graph_traits<G>::face_descriptor, std::size_t> store;
  const std::size_t count =
      msseg::segment_mesh(g, maximum, boost::make_assoc_property_map(store),
                          mp::automatic_number_of_charts(true, mp::statistics(&stats, np)));
  std::vector<std::size_t> chart;
  for (auto f : faces(g))
    chart.push_back(store[f]);
  BOOST_TEST(count == stats.charts);
  BOOST_TEST(std::set<std::size_t>(chart.begin(), chart.end()).size() == count);
  return chart;
}

std::size_t automatic_count(const Mesh &mesh) {
  msseg::Segmentation_statistics stats;
  automatic_charts(mesh, 50, stats, CGAL::parameters::default_values());
  return stats.charts;
}

} // namespace

BOOST_AUTO_TEST_CASE(patch_areas_count_while_each_holds_its_share_of_the_mean_chart) {
  // Areas 40, 30, 20, 5, 5 of 100. With share 0.1, five charts have a mean of 20, and the
  // smallest patch, 5, is above its tenth: all five count. With share 0.3 the fifth would need
  // 0.3 x 20 = 6, the fourth 0.3 x 25 = 7.5, the third 0.3 x 33.3 = 10 <= 20: three count.
  msseg::Chart_count_estimate e;
  BOOST_TEST(msseg::internal::count_significant_patches({5, 40, 20, 30, 5}, 0.1, e) == 5u);
  BOOST_TEST(e.smallest_counted_share == 0.05);
  BOOST_TEST(msseg::internal::count_significant_patches({5, 40, 20, 30, 5}, 0.3, e) == 3u);
  BOOST_TEST(e.smallest_counted_share == 0.2);
  BOOST_TEST(e.largest_uncounted_share == 0.05);
  // Twenty equal patches (an icosahedron) count in full whatever the share up to 1; a patch
  // far below its share does not hide the larger ones after it in the order.
  BOOST_TEST(msseg::internal::count_significant_patches(std::vector<double>(20, 1.), 1., e) == 20u);
  BOOST_TEST(msseg::internal::count_significant_patches({1, 97, 1, 1}, 0.1, e) == 1u);
}

BOOST_AUTO_TEST_CASE(patches_count_when_deep_and_large_enough) {
  // Areas 40, 30, 20, 5, 5 of 100 and depths 3, 3, 0.5, 2, 1: with least depth 1 and least area
  // 5, the patch of depth 0.5 is left out, the other four count; with least area 10, three.
  msseg::Chart_count_estimate e;
  const std::vector<double> area = {40, 30, 20, 5, 5}, depth = {3, 3, 0.5, 2, 1};
  const std::vector<char> no_crease(5, 0);
  const msseg::internal::Least_patch_depth one{1., 1.};
  BOOST_TEST(msseg::internal::count_patches_with_interior(area, depth, no_crease, one, 5., e) ==
             4u);
  BOOST_TEST(e.smallest_counted_share == 0.05);
  BOOST_TEST(e.largest_uncounted_share == 0.2);
  BOOST_TEST(msseg::internal::count_patches_with_interior(area, depth, no_crease, one, 10., e) ==
             2u);
  BOOST_TEST(e.smallest_counted_share == 0.3);
  // No patch deep enough: none counts (the estimate then falls back on the areas alone).
  const msseg::internal::Least_patch_depth four{4., 4.};
  BOOST_TEST(msseg::internal::count_patches_with_interior(area, depth, no_crease, four, 0., e) ==
             0u);
  BOOST_TEST(e.smallest_counted_share == 0.);
  BOOST_TEST(e.largest_uncounted_share == 0.4);
  // The patch of depth 0.5 bounded by creases counts from depth 0.4 on, the others need 1.
  const std::vector<char> third_creased = {0, 0, 1, 0, 0};
  BOOST_TEST(msseg::internal::count_patches_with_interior(area, depth, third_creased, {1., 0.4}, 5.,
                                                          e) == 5u);
  BOOST_TEST(e.narrow_crease_patches == 1u);
  BOOST_TEST(msseg::internal::count_patches_with_interior(area, depth, third_creased, {1., 0.6}, 5.,
                                                          e) == 4u);
  BOOST_TEST(e.narrow_crease_patches == 0u);
}

/// the faces of `make_plane(n)` whose centroid lies at x below `width` cells: a strip along
/// the border x = 0.
std::vector<std::uint32_t> strip_labels(const Mesh &plane, int n, int width) {
  std::vector<std::uint32_t> label;
  for (auto f : plane.faces()) {
    double x = 0;
    for (auto v : vertices_around_face(halfedge(f, plane), plane))
      x += plane.point(v).x() / 3;
    label.push_back(x < double(width) / n ? 1u : 0u);
  }
  return label;
}

BOOST_AUTO_TEST_CASE(a_patch_depth_is_its_distance_from_the_other_patches) {
  // A strip `width` cells wide along the border x = 0 of a unit plane of n x n cells: the mesh
  // border is not a patch boundary, so the strip's deepest face is on it, d = `width` cells
  // from the other patch; the rest's deepest is d = n - width cells away, at x = 1. Paths
  // through the centroids are no shorter than the straight line, less the third of a cell by
  // which a centroid sits inside its cell, and cross a column of cells in two steps, of sqrt 2
  // / 3 and sqrt 5 / 3 cells (1.22 in all): the depth is within [d - 1, 1.22 d] cells.
  const int n = 24;
  const Mesh plane = smoothing_shapes::make_plane(n);
  const auto data = msseg::internal::collect_face_data(plane, CGAL::parameters::default_values());
  const auto graph = msseg::internal::build_dual_graph(plane, CGAL::parameters::default_values());
  for (int width : {2, 6}) {
    const auto depth =
        msseg::internal::patch_depths_and_faces(graph, data, strip_labels(plane, n, width), 2)
            .depth;
    const double cell = 1. / n;
    for (const auto &[patch, d] : {std::make_pair(1, width), std::make_pair(0, n - width)}) {
      BOOST_TEST(depth[patch] >= (d - 1) * cell, "width " << width << " patch " << patch);
      BOOST_TEST(depth[patch] <= 1.22 * d * cell, "width " << width << " patch " << patch);
    }
  }
  // One patch: no boundary, infinitely deep.
  const auto whole = msseg::internal::patch_depths_and_faces(
                         graph, data, std::vector<std::uint32_t>(num_faces(plane), 0u), 1)
                         .depth;
  BOOST_TEST(std::isinf(whole[0]));
}

BOOST_AUTO_TEST_CASE(a_strip_narrower_than_the_window_is_no_chart) {
  // The plane above, its strip given a normal 45 degrees off (0.77 from the rest, over h_n =
  // 0.3) that turns concavely across the boundary, so steps 1 and 2 keep two patches. With h_g
  // three cells, a strip two cells wide has no face whose window lies inside it: one chart,
  // though it holds 8 % of the area (the share rule alone would count it). Six cells wide it
  // has: two charts. The plane is clean, where the count would give the strip its raw normal
  // back: feature_seeding(false) keeps the normals given.
  const int n = 24;
  const Mesh plane = smoothing_shapes::make_plane(n);
  for (int width : {2, 6}) {
    const std::vector<std::uint32_t> strip = strip_labels(plane, n, width);
    std::vector<smoothing_shapes::Vector> normal;
    for (std::uint32_t s : strip)
      normal.push_back(s ? smoothing_shapes::Vector(std::sqrt(0.5), 0, std::sqrt(0.5))
                         : smoothing_shapes::Vector(0, 0, 1));
    const auto e = msseg::estimate_number_of_charts(
        plane, boost::make_iterator_property_map(normal.begin(), get(CGAL::face_index, plane)), 50,
        mp::normal_bandwidth(0.3, mp::geometric_bandwidth(3. / n, mp::feature_seeding(false))));
    BOOST_TEST(e.patches == 2u, "width " << width);
    BOOST_TEST(e.number_of_charts == (width == 2 ? 1u : 2u), "width " << width);
  }
}

BOOST_AUTO_TEST_CASE(a_narrow_face_between_creases_is_a_chart) {
  // A slab of 6 x 6 x 1 unit voxels, 4 x 4 cells a unit square: its four sides are a unit (4
  // cells) high, so their deepest faces are about half a unit from the top and bottom, under
  // h_g (3 mean edges, 0.85 units): no window fits in a side. But every edge around a side is
  // a 90-degree crease of the input, raw normals sqrt 2 apart, over h_n: each side counts, as
  // it is more than a mean edge (0.28) deep, and the slab has its 6 faces. Noise of a fifth of
  // an edge leaves the sides' boundary edges creases, raw normals over h_n apart (the rule lets
  // one in twenty not be). The faces of `make_plane`'s strip above have one raw normal: there
  // the narrow patch stays out.
  std::set<std::array<int, 3>> voxels;
  for (int x = 0; x < 6; ++x)
    for (int y = 0; y < 6; ++y)
      voxels.insert({x, y, 0});
  for (double noise : {0., 0.2}) {
    shapes::Soup slab = shapes::voxel_solid(voxels, 4);
    if (noise > 0)
      shapes::add_noise(slab, noise * shapes::mean_edge_length(slab), 3);
    msseg::Segmentation_statistics stats;
    automatic_charts(shapes::to_mesh<shapes::Surface_mesh>(slab), 50, stats,
                     CGAL::parameters::default_values());
    BOOST_TEST(stats.charts == 6u, "noise " << noise);
    // On the clean slab every patch of the area counts, however narrow: none needs the rule.
    BOOST_TEST(stats.chart_count.narrow_crease_patches == (noise > 0 ? 4u : 0u), "noise " << noise);
  }
}

BOOST_AUTO_TEST_CASE(a_clean_cube_has_six_charts_a_sphere_and_a_plane_one) {
  const Mesh cube = smoothing_shapes::make_cube(8);
  BOOST_TEST(automatic_count(cube) == 6u);
  BOOST_TEST(automatic_count(make_sphere(10)) == 1u);
  BOOST_TEST(automatic_count(smoothing_shapes::make_plane(16)) == 1u);
  // A cube of 4 x 4 cells a face: its faces are 0.5 deep, below h_g (3 mean edges, 0.85), so
  // no face's window fits in a patch; on a clean mesh that does not matter, every patch of the
  // area counts: six. With feature seeding off, the depths decide: creases bound each face all
  // along, and each is more than a mean edge (0.28) deep, so the crease rule counts all six.
  msseg::Segmentation_statistics coarse;
  automatic_charts(smoothing_shapes::make_cube(4), 50, coarse, CGAL::parameters::default_values());
  BOOST_TEST(coarse.charts == 6u);
  BOOST_TEST(coarse.chart_count.narrow_crease_patches == 0u);
  automatic_charts(smoothing_shapes::make_cube(4), 50, coarse, mp::feature_seeding(false));
  BOOST_TEST(coarse.charts == 6u);
  BOOST_TEST(coarse.chart_count.narrow_crease_patches == 6u);
  // At 2 x 2 cells (stage 1's window then covers the cube, so its exact normals are given) no
  // face is a mean edge (0.57) deep: the depths say nothing, and the areas alone decide: six
  // sixths.
  const Mesh tiny = smoothing_shapes::make_cube(2);
  std::vector<smoothing_shapes::Vector> exact;
  for (auto f : faces(tiny))
    exact.push_back(CGAL::Polygon_mesh_processing::compute_face_normal(f, tiny));
  const auto e = msseg::estimate_number_of_charts(
      tiny, boost::make_iterator_property_map(exact.begin(), get(CGAL::face_index, tiny)), 50);
  BOOST_TEST(e.number_of_charts == 6u);
  BOOST_TEST(e.narrow_crease_patches == 0u);

  // The statistics say why: the cube's filtered normals form six patches of one sixth each,
  // bounded where the normals differ by sqrt 2, above the threshold h_n.
  msseg::Segmentation_statistics stats;
  automatic_charts(cube, 50, stats, CGAL::parameters::default_values());
  const msseg::Chart_count_estimate &c = stats.chart_count;
  BOOST_TEST(c.number_of_charts == 6u);
  BOOST_TEST(c.patches == 6u);
  BOOST_TEST(c.counted_patches == 6u);
  BOOST_TEST(c.maximum == 50u);
  BOOST_TEST(c.feature_threshold == stats.normal_bandwidth);
  BOOST_TEST(c.smallest_counted_share == 1. / 6, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(c.largest_uncounted_share == 0.);
}

BOOST_AUTO_TEST_CASE(a_clean_CAD_export_has_its_faces_however_its_quads_are_split) {
  // A stepped shaft as a CAD system exports it: 32 slivers around, one row per face of the
  // profile (bottom disc, cylinder, chamfer, step, cylinder, top disc). h_g (3 mean edges, about
  // 2 units) spans most of the part, and stage 1 leaves one mode; the input's creases, exact on
  // a clean mesh, give the 6 faces back, as the charts, with either diagonal in every quad.
  const std::vector<shapes::Profile_point> profile = {{0, 0},   {1, 0},     {1, 1.9}, {0.9, 2},
                                                      {0.6, 2}, {0.6, 3.5}, {0, 3.5}};
  shapes::Soup shaft = shapes::revolved_profile(profile, 32, 10.);
  shapes::Soup flipped = shaft; // each quad (a, b, c) + (a, c, d) split as (a, b, d) + (b, c, d)
  for (std::size_t t = 0; t + 1 < flipped.triangles.size(); ++t) {
    auto &one = flipped.triangles[t], &two = flipped.triangles[t + 1];
    if (flipped.true_face[t] == flipped.true_face[t + 1] && one[0] == two[0] && one[2] == two[1]) {
      const std::size_t a = one[0], b = one[1], c = one[2], d = two[2];
      one = {a, b, d};
      two = {b, c, d};
      ++t;
    }
  }
  BOOST_REQUIRE(flipped.triangles != shaft.triangles);
  for (const shapes::Soup *soup : {&shaft, &flipped}) {
    msseg::Segmentation_statistics stats;
    const std::vector<std::size_t> chart =
        automatic_charts(shapes::to_mesh<shapes::Surface_mesh>(*soup), 50, stats,
                         CGAL::parameters::default_values());
    BOOST_TEST(stats.charts == 6u);
    std::map<int, std::set<std::size_t>> charts_of_face;
    std::map<std::size_t, std::set<int>> faces_of_chart;
    for (std::size_t f = 0; f < chart.size(); ++f) {
      charts_of_face[soup->true_face[f]].insert(chart[f]);
      faces_of_chart[chart[f]].insert(soup->true_face[f]);
    }
    for (const auto &[face, charts] : charts_of_face)
      BOOST_TEST(charts.size() == 1u, "face " << face);
    for (const auto &[c, faces] : faces_of_chart)
      BOOST_TEST(faces.size() == 1u, "chart " << c);
  }
}

BOOST_AUTO_TEST_CASE(a_smooth_concave_waist_keeps_two_lobes_apart) {
  // Without a waist the surface (an ellipsoid) is convex: mean shift cuts it into bands, and
  // every band boundary is joined. Waists of depth 0.45 and 0.6 turn the meridian's normal by
  // 41 and 57 degrees (0.70 and 0.95 apart, over twice h_n = 0.3), concavely: the boundaries
  // there stay, and the lobes are two charts (the minima rule). Without the concavity test
  // both come out as one chart. (A waist of depth 0.3 turns by 24 degrees, spread so wide that
  // mean shift does not cut it: one chart, not asked here.)
  for (double depth : {0., 0.45, 0.6}) {
    msseg::Segmentation_statistics stats;
    automatic_charts(make_dumbbell(60, 48, depth), 50, stats, CGAL::parameters::default_values());
    BOOST_TEST(stats.charts == (depth == 0 ? 1u : 2u), "depth " << depth);
    BOOST_TEST(stats.chart_count.jumps > stats.chart_count.patches, "depth " << depth);
  }
}

BOOST_AUTO_TEST_CASE(noisy_polyhedra_have_their_face_count) {
  // Noise of a fifth of an edge tilts face normals by about 10 degrees; mean shift brings each
  // face back to its plane's mode, and the planes meet at 70 (octahedron) or 90 degrees. The
  // steps' unit faces are 10 cells wide: half a unit deep, over h_g (3 mean edges, 0.34).
  shapes::Soup octahedron = shapes::subdivided_octahedron(16);
  shapes::add_noise(octahedron, 0.2 * shapes::mean_edge_length(octahedron), 1);
  shapes::Soup steps = shapes::steps(10);
  shapes::add_noise(steps, 0.2 * shapes::mean_edge_length(steps), 2);
  for (const auto &[soup, faces] : {std::make_pair(&octahedron, 8), std::make_pair(&steps, 10)}) {
    const auto sm = shapes::to_mesh<shapes::Surface_mesh>(*soup);
    const auto poly = shapes::to_mesh<shapes::Polyhedron>(*soup);
    msseg::Segmentation_statistics a, b;
    const auto charts_sm = automatic_charts(sm, 50, a, CGAL::parameters::default_values());
    const auto charts_poly = automatic_charts(poly, 50, b, CGAL::parameters::default_values());
    BOOST_TEST(a.charts == std::size_t(faces));
    BOOST_TEST(b.charts == std::size_t(faces)); // every FaceGraph model counts alike
    BOOST_TEST(charts_sm == charts_poly);
  }
}

BOOST_AUTO_TEST_CASE(the_upper_bound_is_respected_and_the_count_is_thread_independent) {
  const Mesh cube = smoothing_shapes::make_cube(8);
  msseg::Segmentation_statistics stats;
  automatic_charts(cube, 4, stats, CGAL::parameters::default_values());
  BOOST_TEST(stats.charts == 4u);
  BOOST_TEST(stats.chart_count.counted_patches == 6u); // found six, kept to the bound
  BOOST_TEST(stats.chart_count.maximum == 4u);

  shapes::Soup noisy = shapes::l_block(4);
  shapes::add_noise(noisy, 0.3 * shapes::mean_edge_length(noisy), 3);
  const auto mesh = shapes::to_mesh<shapes::Surface_mesh>(noisy);
  std::vector<std::size_t> one, two;
  {
#ifdef CGAL_LINKED_WITH_TBB
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
#endif
    one = automatic_charts(mesh, 50, stats, CGAL::parameters::default_values());
  }
  {
#ifdef CGAL_LINKED_WITH_TBB
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
#endif
    two = automatic_charts(mesh, 50, stats, CGAL::parameters::default_values());
  }
  BOOST_TEST(one == two);
}

BOOST_AUTO_TEST_CASE(a_larger_patch_share_gives_fewer_charts) {
  // The clean L-block of three unit voxels has 8 planar faces of areas 3, 3, 2, 2, 1, 1, 1, 1
  // (14 in all), each half a unit deep, over h_g (3 mean edges, 0.3 at 12 cells a unit). At
  // most 8 charts have a mean area of 1.75: share 0.5 asks 0.875, and all eight count; share
  // 0.6 asks 1.05, and the four unit faces are left out.
  const auto mesh = shapes::to_mesh<shapes::Surface_mesh>(shapes::l_block(12));
  msseg::Segmentation_statistics fine, coarse;
  automatic_charts(mesh, 8, fine, mp::minimum_patch_share(0.5));
  automatic_charts(mesh, 8, coarse, mp::minimum_patch_share(0.6));
  BOOST_TEST(fine.charts == 8u);
  BOOST_TEST(fine.chart_count.smallest_counted_share == 1. / 14,
             boost::test_tools::tolerance(1e-9));
  BOOST_TEST(coarse.charts == 4u);
  BOOST_TEST(coarse.chart_count.patches == 8u);
  BOOST_TEST(coarse.chart_count.largest_uncounted_share == 1. / 14,
             boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(bad_parameters_are_refused) {
  const Mesh cube = smoothing_shapes::make_cube(2);
  std::vector<smoothing_shapes::Vector> normal(num_faces(cube), smoothing_shapes::Vector(0, 0, 1));
  auto normals = boost::make_iterator_property_map(normal.begin(), get(CGAL::face_index, cube));
  BOOST_CHECK_THROW(msseg::estimate_number_of_charts(cube, normals, 0), std::invalid_argument);
  for (double share : {0., -0.1, 1.5, std::numeric_limits<double>::quiet_NaN()})
    BOOST_CHECK_THROW(
        msseg::estimate_number_of_charts(cube, normals, 10, mp::minimum_patch_share(share)),
        std::invalid_argument);
  BOOST_CHECK_THROW(msseg::estimate_number_of_charts(cube, normals, 10, mp::normal_bandwidth(0.)),
                    std::invalid_argument);
  std::vector<std::size_t> chart(num_faces(cube));
  auto chart_map = boost::make_iterator_property_map(chart.begin(), get(CGAL::face_index, cube));
  BOOST_CHECK_THROW(msseg::segment_mesh(cube, 0, chart_map, mp::automatic_number_of_charts(true)),
                    std::invalid_argument);
  BOOST_CHECK_THROW(
      msseg::segment_mesh(cube, 5, chart_map,
                          mp::automatic_number_of_charts(true, mp::minimum_patch_share(2.))),
      std::invalid_argument);
  // One constant normal field is one patch, whatever the shape, as long as the count keeps the
  // normals given; on this clean cube feature seeding gives five faces their raw normals back.
  BOOST_TEST(msseg::estimate_number_of_charts(cube, normals, 10, mp::feature_seeding(false))
                 .number_of_charts == 1u);
  BOOST_TEST(msseg::estimate_number_of_charts(cube, normals, 10).number_of_charts == 6u);
}
