// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The package over every FaceGraph model CGAL's BGL adapts, over three kernels, and with
// either concurrency tag: the same charts, to the face, in one translation unit.
#define BOOST_TEST_MODULE genericity
#include <boost/test/unit_test.hpp>

#include "shapes.h"

#include <msseg/metrics/segmentation_metrics.h>
#include <msseg/segment_mesh.h>
#include <msseg/smooth_mesh_with_mean_shift.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Linear_cell_complex_for_combinatorial_map.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/boost/graph/graph_traits_Linear_cell_complex_for_combinatorial_map.h>
#ifdef MSSEG_TEST_WITH_OPENMESH
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#endif

#include <boost/property_map/vector_property_map.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using Cartesian = CGAL::Simple_cartesian<double>;
template <class K> using Surface_mesh = CGAL::Surface_mesh<typename K::Point_3>;
using Polyhedron = CGAL::Polyhedron_3<Epick>;
using Lcc = CGAL::Linear_cell_complex_for_bgl_combinatorial_map_helper<
    2, 3, CGAL::Linear_cell_complex_traits<3, Epick>>::type;
#ifdef MSSEG_TEST_WITH_OPENMESH
// Double coordinates: OpenMesh's default point is three floats.
struct Double_traits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using Open_mesh = OpenMesh::TriMesh_ArrayKernelT<Double_traits>;
#endif

namespace mp = msseg::parameters;

/// a noisy L-shaped block (8 planar faces, 2,800 triangles), and a noisy octahedron moved
/// away from it (8 faces, 512 triangles), in one soup or as the block alone.
shapes::Soup block_and_octahedron(bool with_octahedron) {
  shapes::Soup soup = shapes::l_block(10);
  shapes::add_noise(soup, 0.2, 29);
  if (!with_octahedron)
    return soup;
  shapes::Soup octahedron = shapes::subdivided_octahedron(8);
  shapes::add_noise(octahedron, 0.2, 30);
  const std::size_t offset = soup.points.size();
  for (const shapes::Point &p : octahedron.points)
    soup.points.emplace_back(p.x() + 5, p.y(), p.z());
  for (std::array<std::size_t, 3> t : octahedron.triangles)
    soup.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return soup;
}

/// `soup` as a `Mesh` whose points are of `Point`, vertices and faces in the soup's order.
template <class Mesh, class Point = typename Epick::Point_3>
Mesh build_mesh(const shapes::Soup &soup) {
  std::vector<Point> points;
  for (const shapes::Point &p : soup.points)
    points.emplace_back(p.x(), p.y(), p.z());
  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, soup.triangles, mesh);
  return mesh;
}

#ifdef MSSEG_TEST_WITH_OPENMESH
/// OpenMesh's own construction (CGAL's point map for OpenMesh writes floats), with the corners
/// of triangle i listed from corner i % 3: the same faces, which the other models start at
/// another corner.
Open_mesh to_open_mesh(const shapes::Soup &soup) {
  Open_mesh mesh;
  std::vector<Open_mesh::VertexHandle> vertex;
  for (const shapes::Point &p : soup.points)
    vertex.push_back(mesh.add_vertex(Open_mesh::Point(p.x(), p.y(), p.z())));
  for (std::size_t i = 0; i < soup.triangles.size(); ++i) {
    const std::array<std::size_t, 3> &t = soup.triangles[i];
    mesh.add_face(vertex[t[i % 3]], vertex[t[(i + 1) % 3]], vertex[t[(i + 2) % 3]]);
  }
  return mesh;
}
#endif

/// `msseg::segment_mesh<ConcurrencyTag>` on any FaceGraph: one chart id per face, by face
/// index.
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class FaceGraph>
std::vector<std::size_t> charts_of(const FaceGraph &g, bool automatic) {
  const auto fim = CGAL::get_initialized_face_index_map(g);
  boost::vector_property_map<std::size_t, decltype(fim)> chart(num_faces(g), fim);
  msseg::segment_mesh<ConcurrencyTag>(g, automatic ? 20 : 9, chart,
                                      mp::automatic_number_of_charts(automatic).random_seed(5u));
  std::vector<std::size_t> by_index(num_faces(g));
  for (auto f : faces(g))
    by_index[get(fim, f)] = chart[f];
  return by_index;
}

/// the benchmark's four metrics of labelling `a` against `b` (by face index) on any FaceGraph,
/// as one vector.
template <class FaceGraph>
std::vector<double> metrics_of(const FaceGraph &g, const std::vector<std::size_t> &a,
                               const std::vector<std::size_t> &b) {
  const auto fim = CGAL::get_initialized_face_index_map(g);
  const msseg::Segmentation_metrics m =
      msseg::segmentation_metrics(g, boost::make_iterator_property_map(a.begin(), fim),
                                  boost::make_iterator_property_map(b.begin(), fim));
  return {m.cut_discrepancy.value_or(-1),
          m.hamming.rm,
          m.hamming.rf,
          m.rand_index,
          m.consistency.gce,
          m.consistency.lce};
}

/// stage 1's filtered normals on any FaceGraph, by face index.
template <class FaceGraph> std::vector<Epick::Vector_3> filtered_normals_of(const FaceGraph &g) {
  const auto fim = CGAL::get_initialized_face_index_map(g);
  std::vector<Epick::Vector_3> normal(num_faces(g), CGAL::NULL_VECTOR);
  msseg::mean_shift_face_normals(g, boost::make_iterator_property_map(normal.begin(), fim));
  return normal;
}

std::size_t count_charts(const std::vector<std::size_t> &chart) {
  return chart.empty() ? 0 : *std::max_element(chart.begin(), chart.end()) + 1;
}

} // namespace

BOOST_AUTO_TEST_CASE(segment_mesh_gives_the_same_charts_on_every_face_graph_model) {
  // Each model lists the soup's vertices and faces in its order, so every face has the same
  // index, and the segmentation must be the same to the face, whichever corner a model
  // starts a face at (OpenMesh's are rotated).
  const shapes::Soup soup = block_and_octahedron(false);
  const auto surface_mesh = build_mesh<Surface_mesh<Epick>>(soup);
  const auto polyhedron = build_mesh<Polyhedron>(soup);
  const auto lcc = build_mesh<Lcc>(soup);
#ifdef MSSEG_TEST_WITH_OPENMESH
  const Open_mesh open_mesh = to_open_mesh(soup);
#else
  BOOST_TEST_MESSAGE("OpenMesh not found at configuration: TriMesh_ArrayKernelT left out");
#endif
  std::vector<std::size_t> reference[2];
  for (const bool automatic : {false, true}) {
    reference[automatic] = charts_of(surface_mesh, automatic);
    // The block's 8 faces with a fixed count of 9; found automatically, 8.
    BOOST_TEST(count_charts(reference[automatic]) == (automatic ? 8u : 9u));
    BOOST_TEST((charts_of(polyhedron, automatic) == reference[automatic]),
               "Polyhedron_3, auto " << automatic);
#ifdef MSSEG_TEST_WITH_OPENMESH
    BOOST_TEST((charts_of(open_mesh, automatic) == reference[automatic]),
               "OpenMesh TriMesh_ArrayKernelT, auto " << automatic);
#endif
    BOOST_TEST((charts_of(lcc, automatic) == reference[automatic]),
               "Linear_cell_complex_for_combinatorial_map, auto " << automatic);
  }
  // Stage 1 reads each face from its lowest vertex index on, so even its filtered normals,
  // which the order of every sum changes, are the same to the bit.
  const std::vector<Epick::Vector_3> normals = filtered_normals_of(surface_mesh);
  BOOST_TEST((filtered_normals_of(polyhedron) == normals));
  BOOST_TEST((filtered_normals_of(lcc) == normals));
  // The metrics between the two segmentations: CGAL's face areas and edge lengths, the same
  // to the bit where faces start at the same corner, and to rounding on OpenMesh's.
  const std::vector<double> metrics = metrics_of(surface_mesh, reference[0], reference[1]);
  BOOST_TEST(metrics[3] < 1.); // nine charts against eight: not the same segmentation
  BOOST_TEST((metrics_of(polyhedron, reference[0], reference[1]) == metrics));
  BOOST_TEST((metrics_of(lcc, reference[0], reference[1]) == metrics));
#ifdef MSSEG_TEST_WITH_OPENMESH
  BOOST_TEST((filtered_normals_of(open_mesh) == normals));
  const std::vector<double> on_open_mesh = metrics_of(open_mesh, reference[0], reference[1]);
  for (std::size_t i = 0; i < metrics.size(); ++i)
    BOOST_TEST(std::abs(on_open_mesh[i] - metrics[i]) <= 1e-12, // metrics in [0, 1]; some 0
               "metric " << i << ": " << on_open_mesh[i] << " against " << metrics[i]);
#endif
}

BOOST_AUTO_TEST_CASE(a_face_filtered_graph_segments_as_its_component_alone) {
  // The block's faces and vertices come first in the two-part soup, so a Face_filtered_graph
  // of its component indexes them as the block alone does.
  auto both = build_mesh<Surface_mesh<Epick>>(block_and_octahedron(true));
  auto component = both.add_property_map<Surface_mesh<Epick>::Face_index, std::size_t>("f:c").first;
  BOOST_TEST_REQUIRE(CGAL::Polygon_mesh_processing::connected_components(both, component) == 2u);
  const Surface_mesh<Epick>::Face_index first = *faces(both).begin();
  const CGAL::Face_filtered_graph<Surface_mesh<Epick>> block_of_both(both, component[first],
                                                                     component);
  const auto block = build_mesh<Surface_mesh<Epick>>(block_and_octahedron(false));
  BOOST_TEST_REQUIRE(num_faces(block_of_both) == num_faces(block));
  for (const bool automatic : {false, true})
    BOOST_TEST((charts_of(block_of_both, automatic) == charts_of(block, automatic)),
               "auto " << automatic);
}

BOOST_AUTO_TEST_CASE(segment_mesh_gives_the_same_charts_with_every_kernel) {
  // Every stage computes in double from `CGAL::to_double` of the coordinates, and a double
  // read into any of these kernels converts back to itself: the charts cannot differ.
  const shapes::Soup soup = block_and_octahedron(true);
  for (const bool automatic : {false, true}) {
    const std::vector<std::size_t> epick =
        charts_of(build_mesh<Surface_mesh<Epick>, Epick::Point_3>(soup), automatic);
    BOOST_TEST((charts_of(build_mesh<Surface_mesh<Cartesian>, Cartesian::Point_3>(soup),
                          automatic) == epick),
               "Simple_cartesian<double>, auto " << automatic);
    BOOST_TEST(
        (charts_of(build_mesh<Surface_mesh<Epeck>, Epeck::Point_3>(soup), automatic) == epick),
        "Exact_predicates_exact_constructions_kernel, auto " << automatic);
  }
}

/// the vertex positions of `g`, in vertex order, as doubles.
template <class FaceGraph> std::vector<shapes::Point> points_of(const FaceGraph &g) {
  std::vector<shapes::Point> points;
  const auto vpm = CGAL::get_const_property_map(CGAL::vertex_point, g);
  for (auto v : vertices(g)) {
    const auto p = get(vpm, v);
    points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  return points;
}

BOOST_AUTO_TEST_CASE(smoothing_moves_the_vertices_alike_on_every_model) {
  // One round (h_n given): the same positions to the bit on Surface_mesh, Polyhedron_3 and
  // the linear cell complex. CGAL's point map for OpenMesh stores each update as floats, so
  // there the positions agree to float rounding only: 20 updates of relative error 2^-24 on
  // coordinates below 3 stay below 20 * 3 * 2^-24 < 4e-6.
  const shapes::Soup soup = block_and_octahedron(false);
  auto surface_mesh = build_mesh<Surface_mesh<Epick>>(soup);
  auto polyhedron = build_mesh<Polyhedron>(soup);
  auto lcc = build_mesh<Lcc>(soup);
  const auto np = mp::normal_bandwidth(0.4);
  msseg::smooth_mesh_with_mean_shift(surface_mesh, np);
  msseg::smooth_mesh_with_mean_shift(polyhedron, np);
  msseg::smooth_mesh_with_mean_shift(lcc, np);
  const std::vector<shapes::Point> smoothed = points_of(surface_mesh);
  BOOST_TEST((points_of(polyhedron) == smoothed));
  BOOST_TEST((points_of(lcc) == smoothed));
  double moved = 0;
  for (std::size_t i = 0; i < smoothed.size(); ++i)
    moved = std::max(moved, std::sqrt(CGAL::squared_distance(soup.points[i], smoothed[i])));
  BOOST_TEST(moved > 1e-2); // the noise, up to 0.2 of a mean edge of 0.11, is smoothed away
#ifdef MSSEG_TEST_WITH_OPENMESH
  Open_mesh open_mesh = to_open_mesh(soup);
  msseg::smooth_mesh_with_mean_shift(open_mesh, np);
  const std::vector<shapes::Point> on_open_mesh = points_of(open_mesh);
  double apart = 0;
  for (std::size_t i = 0; i < smoothed.size(); ++i)
    apart = std::max(apart, std::sqrt(CGAL::squared_distance(on_open_mesh[i], smoothed[i])));
  BOOST_TEST(apart < 4e-6, "OpenMesh's float positions " << apart << " away");
#endif
}

#ifdef CGAL_LINKED_WITH_TBB
BOOST_AUTO_TEST_CASE(sequential_and_parallel_tags_give_the_same_charts) {
  // 141,512 faces: with two threads or more, Phase 1 grows its large regrowths on several at
  // once (`Seeded_growth::concurrent_growth_minimum`), here against one thread throughout.
  shapes::Soup soup = shapes::subdivided_octahedron(133);
  shapes::add_noise(soup, 0.3, 2005);
  const auto mesh = build_mesh<Surface_mesh<Epick>>(soup);
  const std::vector<std::size_t> parallel = charts_of<CGAL::Parallel_tag>(mesh, false);
  BOOST_TEST((charts_of<CGAL::Sequential_tag>(mesh, false) == parallel));
  // 9 asked of 8 faces: the ninth chart is too small to be a face of the part, and merges away.
  BOOST_TEST(count_charts(parallel) == 8u);
}
#endif
