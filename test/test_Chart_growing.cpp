// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#define BOOST_TEST_MODULE Chart_growing
#include <boost/test/unit_test.hpp>

#include "segmentation_checks.h"
#include "shapes.h"

#include <msseg/Chart_growing.h>
#include <msseg/Crease_chart_cost.h>
#include <msseg/Mcgim_chart_cost.h>
#include <msseg/internal/concurrent_growth.h>
#include <msseg/internal/raw_normal_roughness.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Random.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <vector>

using namespace shapes;
namespace mp = msseg::parameters;

namespace {

using Growth = msseg::Chart_growing<Surface_mesh>;
using Concurrency = CGAL::Parallel_if_available_tag;

Soup noisy_octahedron(double noise) {
  Soup soup = subdivided_octahedron(21);
  add_noise(soup, noise, 2005);
  return soup;
}

template <class G> std::vector<std::size_t> charts_of(const G &growth, const Surface_mesh &mesh) {
  std::vector<std::size_t> chart(num_faces(mesh));
  growth.write_charts(
      boost::make_iterator_property_map(chart.begin(), get(CGAL::face_index, mesh)));
  return chart;
}

Point centroid(const Surface_mesh &mesh, Surface_mesh::Face_index f) {
  auto h = mesh.halfedge(f);
  return CGAL::centroid(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                        mesh.point(mesh.target(mesh.next(h))));
}

/// each face's eq. 5 depth: the shortest centroid path, inside its chart, to a face of the
/// chart's boundary (beside another chart or the mesh border). Written apart from the library.
std::vector<double> chart_depths(const Surface_mesh &mesh, const std::vector<std::size_t> &chart) {
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::vector<double> depth(num_faces(mesh), std::numeric_limits<double>::infinity());
  for (auto f : faces(mesh)) {
    bool boundary = false;
    for (auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh))
      boundary = boundary || is_border(opposite(h, mesh), mesh) ||
                 chart[face(opposite(h, mesh), mesh)] != chart[f];
    if (boundary) {
      depth[f] = 0;
      queue.emplace(0., f);
    }
  }
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    const Surface_mesh::Face_index f(static_cast<Surface_mesh::size_type>(i));
    if (d > depth[f])
      continue;
    for (auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh)) {
      if (is_border(opposite(h, mesh), mesh))
        continue;
      const auto g = face(opposite(h, mesh), mesh);
      const double through =
          d + std::sqrt(CGAL::squared_distance(centroid(mesh, f), centroid(mesh, g)));
      if (chart[g] == chart[f] && through < depth[g]) {
        depth[g] = through;
        queue.emplace(through, g);
      }
    }
  }
  return depth;
}

} // namespace

BOOST_AUTO_TEST_CASE(converged_seeds_are_the_most_interior_faces_of_their_charts) {
  // Once the seeds stop moving, Phase 2 has put each on a deepest face of its own chart, and
  // the charts are those grown from them; the farthest faces of Phase 1 lie on chart borders.
  for (const Soup &soup : {noisy_octahedron(0.2), cube(6), l_block(5)}) {
    const Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
    auto normals = get(CGAL::dynamic_face_property_t<Vector>(), mesh);
    msseg::mean_shift_face_normals(mesh, normals);
    Growth growth(mesh, normals);
    const std::size_t wanted = *std::max_element(soup.true_face.begin(), soup.true_face.end()) + 1;
    BOOST_TEST((growth.run(wanted) == msseg::Stop_reason::converged));
    const std::vector<std::size_t> chart = charts_of(growth, mesh);
    const std::vector<double> depth = chart_depths(mesh, chart);
    std::vector<double> deepest(growth.number_of_charts(), 0.);
    for (auto f : faces(mesh))
      deepest[chart[f]] = std::max(deepest[chart[f]], depth[f]);
    const double tolerance = 1e-9; // rounding of equal-length paths; the shapes span about 1
    for (auto s : growth.seeds()) {
      BOOST_TEST(depth[s] > 0.); // not on a chart border
      BOOST_TEST(depth[s] >= deepest[chart[s]] - tolerance);
    }
  }
}

BOOST_AUTO_TEST_CASE(partial_regrowth_gives_the_charts_of_a_full_growth) {
  // Each iteration regrows only the charts whose seed moved. Ties go to the lower chart index,
  // so that must equal a growth from scratch, also on a clean cube, whose grid is full of ties.
  for (const Soup &soup : {noisy_octahedron(0.3), cube(6)}) {
    Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
    auto normals = mesh.add_property_map<Surface_mesh::Face_index, Vector>("f:n").first;
    msseg::mean_shift_face_normals(mesh, normals);
    for (int setting : {0, 1, 2}) {
      // The default, which places every seed at once; the paper's seeding, which adds one
      // seed per iteration: 11 iterations at least; and the paper to the letter.
      const bool literal = setting == 2, feature_seeding = setting == 0;
      Growth growth(mesh, normals, mp::literal(literal, mp::feature_seeding(feature_seeding)));
      growth.initialize(12);
      std::size_t compared = 0, differ = 0;
      do {
        Growth partial = growth, full = growth;
        partial.regrow();
        full.grow();
        differ += charts_of(partial, mesh) != charts_of(full, mesh);
        ++compared;
      } while (growth.step());
      BOOST_TEST(differ == 0u,
                 differ << " of " << compared << " iterations differ, setting " << setting);
      BOOST_TEST(compared >= (feature_seeding ? 1u : 11u));
    }
  }
}

BOOST_AUTO_TEST_CASE(threads_growing_parts_of_the_charts_give_the_labels_of_one_dijkstra) {
  // Phase 1 on several threads: each grows some charts into the one label array. Whatever part
  // a chart is in and however the threads interleave, every face must get the (distance,
  // chart) of one Dijkstra from all seeds, to the bit: on a clean cube, whose grid is full of
  // equal distances between charts, and on a noisy octahedron.
  namespace in = msseg::internal;
  std::size_t compared = 0, differ = 0;
  for (const Soup &soup : {noisy_octahedron(0.3), cube(12)}) {
    const Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
    const auto np = CGAL::parameters::default_values();
    const in::Face_data data = in::collect_face_data(mesh, np);
    const in::Dual_graph graph = in::build_dual_graph(mesh, np);
    std::vector<double> weight(num_edges(graph));
    in::for_each_arc<Concurrency>(graph, [&](std::uint32_t u, std::uint32_t v, std::size_t e) {
      weight[e] = (data.normal[u] - data.normal[v]).norm() + 1e-5;
    });
    CGAL::Random random(7);
    for (int trial = 0; trial < 12; ++trial) {
      std::vector<std::uint32_t> seeds;
      while (seeds.size() < 16) {
        const auto f = std::uint32_t(random.get_int(0, int(data.size())));
        if (std::find(seeds.begin(), seeds.end(), f) == seeds.end())
          seeds.push_back(f);
      }
      std::vector<in::Chart_label> one(data.size(), in::unreached_label);
      for (std::uint32_t k = 0; k < seeds.size(); ++k)
        one[seeds[k]] = in::Chart_label{0., k};
      std::vector<in::Chart_label> several = one;
      in::dijkstra_growth<in::Settling_order::by_value>(
          graph, seeds, one, in::Chart_label_less(),
          [&](const in::Chart_label &l, std::uint32_t, std::uint32_t, std::size_t e) {
            return in::Chart_label{l.distance + weight[e], l.chart};
          },
          [](std::uint32_t, std::uint32_t) { return true; }, [](std::uint32_t) {});
      // Parts as Phase 1 cuts them, or charts dealt out at random.
      const std::size_t parts = 2 + std::size_t(trial % 3);
      std::vector<std::vector<std::uint32_t>> part =
          in::split_sources_by_chart(seeds, several, data.centroid, {}, parts);
      if (trial % 2 == 1) {
        part.assign(parts, {});
        for (std::uint32_t s : seeds)
          part[std::size_t(random.get_int(0, int(parts)))].push_back(s);
      }
      in::grow_parts_concurrently<Concurrency>(graph, part, several, weight);
      for (std::size_t f = 0; f < data.size(); ++f)
        differ += one[f].distance != several[f].distance || one[f].chart != several[f].chart;
      ++compared;
    }
  }
  BOOST_TEST(compared == 24u);
  BOOST_TEST(differ == 0u, differ << " face labels differ over " << compared << " growths");
}

BOOST_AUTO_TEST_CASE(a_mesh_large_enough_for_threads_grows_the_same_charts_on_one_and_two) {
  // 141,512 faces, above `concurrent_growth_minimum`, so that with two threads the full and
  // partial regrowths of these iterations run on both.
  Soup soup = subdivided_octahedron(133);
  add_noise(soup, 0.3, 2005);
  Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
  using Growth_of_faces =
      msseg::internal::Seeded_growth<msseg::Crease_and_concavity_chart_cost, Concurrency>;
  BOOST_TEST_REQUIRE(num_faces(mesh) >= Growth_of_faces::concurrent_growth_minimum);
  auto normals = mesh.add_property_map<Surface_mesh::Face_index, Vector>("f:n").first;
  for (auto f : faces(mesh))
    normals[f] = CGAL::Polygon_mesh_processing::compute_face_normal(f, mesh);
  std::vector<std::vector<std::size_t>> charts;
  for (int threads : {1, 2}) {
#ifdef CGAL_LINKED_WITH_TBB
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
#else
    (void)threads; // one thread without TBB
#endif
    Growth growth(mesh, normals);
    growth.initialize(10);
    for (int i = 0; i < 8 && growth.step(); ++i) {
    }
    growth.regrow();
    charts.push_back(charts_of(growth, mesh));
  }
  BOOST_TEST((charts[0] == charts[1]));
}

BOOST_AUTO_TEST_CASE(charts_split_into_parts_stay_whole_and_balanced) {
  // Eight charts of 10 x 10 cells tile a 40 x 20 grid, each with the same sources. Two parts
  // must take the four charts on either side of the cut across the longer side, x = 20, all
  // of a chart's sources in one part.
  namespace in = msseg::internal;
  std::vector<in::Chart_label> label;
  std::vector<Eigen::Vector3d> centroid;
  std::vector<std::uint32_t> sources;
  for (int x = 0; x < 40; ++x)
    for (int y = 0; y < 20; ++y) {
      const std::uint32_t chart = std::uint32_t((x / 10) * 2 + y / 10);
      if (x % 10 == 5 || y % 10 == 5)
        sources.push_back(std::uint32_t(label.size()));
      label.push_back(in::Chart_label{1., chart});
      centroid.push_back(Eigen::Vector3d(x + 0.5, y + 0.5, 0.));
    }
  const auto part = in::split_sources_by_chart(sources, label, centroid, {}, 2);
  BOOST_TEST_REQUIRE(part.size() == 2u);
  for (std::size_t p = 0; p < 2; ++p) {
    std::set<std::uint32_t> charts;
    for (std::uint32_t s : part[p]) {
      charts.insert(label[s].chart);
      BOOST_TEST((centroid[s].x() < 20.) == (p == 0)); // the cut runs across x, the long side
    }
    BOOST_TEST(charts.size() == 4u);
  }
}

BOOST_AUTO_TEST_CASE(the_radix_heap_pops_in_key_order) {
  // Dijkstra pushes keys no smaller than the last popped; the heap must hand every entry back
  // in non-decreasing key order, across ties, -0, the smallest denormal and huge keys.
  using Entry = std::pair<double, int>;
  const auto key_of = [](const Entry &e) { return e.first; };
  msseg::internal::Radix_heap<Entry, decltype(key_of)> heap(key_of);
  CGAL::Random random(3);
  std::vector<double> keys = {-0., 0., std::ldexp(1., -1074), 1., 1., 1e300};
  int pushed = 0, popped = 0;
  for (double k : keys)
    heap.push(Entry(k, pushed++));
  double last = -1;
  while (!heap.empty()) {
    const Entry top = heap.pop();
    ++popped;
    BOOST_TEST(top.first >= last);
    last = top.first;
    if (pushed < 2000 && last < 1e300) // a Dijkstra-like front: keys at and above the last one
      for (int n = random.get_int(1, 3); n > 0; --n)
        heap.push(
            Entry(last + (random.get_int(0, 4) == 0 ? 0. : random.get_double(0, 2)), pushed++));
  }
  BOOST_TEST(popped == pushed);
  BOOST_TEST(pushed > 1000);
}

/// charts grown by hop count from `seeds` over `graph`, ties to the lower chart index.
std::vector<msseg::internal::Chart_label> hop_charts(const msseg::internal::Dual_graph &graph,
                                                     const std::vector<std::uint32_t> &seeds) {
  std::vector<msseg::internal::Chart_label> label(num_vertices(graph),
                                                  msseg::internal::unreached_label);
  std::vector<std::uint32_t> front;
  for (std::uint32_t k = 0; k < seeds.size(); ++k) {
    label[seeds[k]] = {0., k};
    front.push_back(seeds[k]);
  }
  for (double hops = 1; !front.empty(); ++hops) {
    std::vector<std::uint32_t> next;
    for (std::uint32_t u : front)
      for (auto e : make_iterator_range(out_edges(u, graph))) {
        const std::uint32_t v = target(e, graph);
        if (label[v].distance > hops ||
            (label[v].distance == hops && label[v].chart > label[u].chart)) {
          if (label[v].distance > hops)
            next.push_back(v);
          label[v] = {hops, label[u].chart};
        }
      }
    front = next;
  }
  return label;
}

BOOST_AUTO_TEST_CASE(partial_phase_2_gives_the_depths_of_a_full_measure) {
  // Phase 2 measures again only the depths that the faces which changed chart can change.
  // Over a run of moving seeds, every depth must equal that of a measure from scratch, on an
  // open plane, a closed cube, and a cube that starts as one chart without a boundary.
  namespace mi = msseg::internal;
  for (const Soup &soup : {plane(12), cube(6), noisy_octahedron(0.3)}) {
    const Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
    const auto np = CGAL::parameters::default_values();
    const mi::Dual_graph graph = mi::build_dual_graph(mesh, np);
    const mi::Face_data data = mi::collect_face_data(mesh, np);
    mi::Chart_interiors<Concurrency> partial(graph, data.centroid);
    CGAL::Random random(11);
    std::vector<std::uint32_t> seeds(1, 0);
    std::size_t rounds = 0, differ = 0;
    for (; rounds < 24; ++rounds) {
      if (rounds == 1 || rounds == 2)
        for (int k = 0; k < 5; ++k)
          seeds.push_back(std::uint32_t(random.get_int(0, int(num_faces(mesh)))));
      for (std::uint32_t &s : seeds) // a random walk of up to three steps
        for (int step = random.get_int(0, 4); step > 0; --step)
          s = target(
              *std::next(out_edges(s, graph).first, random.get_int(0, int(out_degree(s, graph)))),
              graph);
      const std::vector<mi::Chart_label> labels = hop_charts(graph, seeds);
      mi::Chart_interiors<Concurrency> full(graph, data.centroid);
      partial.most_interior_faces(graph, labels, seeds);
      full.most_interior_faces(graph, labels, seeds);
      differ += partial.depths() != full.depths();
    }
    BOOST_TEST(differ == 0u, differ << " of " << rounds << " rounds differ");
  }
}

BOOST_AUTO_TEST_CASE(removing_charts_gives_the_charts_and_depths_of_a_fresh_start) {
  // Seed repair removes charts: the others keep their order under new indices, and only the
  // removed charts' faces are grown over again. Charts and depths must equal growing and
  // measuring from the remaining seeds alone.
  namespace mi = msseg::internal;
  for (const Soup &soup : {noisy_octahedron(0.3), cube(6)}) {
    const Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
    const auto np = CGAL::parameters::default_values();
    const mi::Dual_graph graph = mi::build_dual_graph(mesh, np);
    const mi::Face_data data = mi::collect_face_data(mesh, np);
    const auto make_growth = [&] {
      return mi::Seeded_growth<msseg::Crease_chart_cost, Concurrency>(
          graph, data.normal, data.centroid, msseg::Crease_chart_cost(), 1e-3);
    };
    CGAL::Random random(7);
    std::size_t rounds = 0, differ = 0;
    for (; rounds < 8; ++rounds) {
      std::vector<std::uint32_t> seeds;
      while (seeds.size() < 12) {
        const auto f = std::uint32_t(random.get_int(0, int(num_faces(mesh))));
        if (std::find(seeds.begin(), seeds.end(), f) == seeds.end())
          seeds.push_back(f);
      }
      auto growth = make_growth();
      growth.grow(graph, seeds);
      mi::Chart_interiors<Concurrency> interiors(graph, data.centroid);
      interiors.most_interior_faces(graph, growth.labels(), seeds);
      std::vector<std::uint32_t> kept, new_index(seeds.size(), mi::no_index);
      for (std::size_t k = 0; k < seeds.size(); ++k)
        if (k == 0 || random.get_int(0, 3) != 0) { // chart 0 always stays
          new_index[k] = std::uint32_t(kept.size());
          kept.push_back(seeds[k]);
        }
      growth.remove_charts(graph, new_index, kept);
      interiors.renumber_charts(new_index);
      auto fresh = make_growth();
      fresh.grow(graph, kept);
      mi::Chart_interiors<Concurrency> fresh_interiors(graph, data.centroid);
      interiors.most_interior_faces(graph, growth.labels(), kept);
      fresh_interiors.most_interior_faces(graph, fresh.labels(), kept);
      bool same = interiors.depths() == fresh_interiors.depths();
      for (std::size_t f = 0; same && f < num_faces(mesh); ++f)
        same = growth.labels()[f].chart == fresh.labels()[f].chart &&
               growth.labels()[f].distance == fresh.labels()[f].distance;
      differ += !same;
    }
    BOOST_TEST(differ == 0u, differ << " of " << rounds << " rounds differ");
  }
}

BOOST_AUTO_TEST_CASE(chart_dependent_cost_regrows_fully_and_alike) {
  // MCGIM's cost follows the settling order; growth must still be reproducible, and a
  // regrowth must give the charts of a growth from scratch.
  using Mcgim_growth = msseg::Chart_growing<Surface_mesh, msseg::Mcgim_chart_cost>;
  const Surface_mesh mesh = to_mesh<Surface_mesh>(noisy_octahedron(0.2));
  auto normals = get(CGAL::dynamic_face_property_t<Vector>(), mesh);
  msseg::mean_shift_face_normals(mesh, normals);
  Mcgim_growth a(mesh, normals, mp::chart_cost(msseg::Mcgim_chart_cost())), b = a;
  a.run(8);
  b.run(8);
  BOOST_TEST(charts_of(a, mesh) == charts_of(b, mesh));
  Mcgim_growth partial = a, full = a;
  partial.regrow();
  full.grow();
  BOOST_TEST(charts_of(partial, mesh) == charts_of(full, mesh));
  BOOST_TEST(a.number_of_charts() == 8u);
}

namespace {

/// whether `patch` is `reference` up to a renumbering, and numbered by lowest face.
bool same_partition_by_lowest_face(const std::vector<std::uint32_t> &patch,
                                   const std::vector<int> &reference) {
  std::map<int, std::uint32_t> patch_of;
  std::set<std::uint32_t> used;
  std::uint32_t next = 0;
  for (std::size_t f = 0; f < patch.size(); ++f) {
    const auto [it, first] = patch_of.emplace(reference[f], patch[f]);
    if (first && (patch[f] != next++ || !used.insert(patch[f]).second))
      return false;
    if (it->second != patch[f])
      return false;
  }
  return true;
}

/// the mesh of a soup, with the dual graph and face data that stage 2 builds from it.
struct Graph_and_data {
  explicit Graph_and_data(const Soup &soup)
      : mesh(to_mesh<Surface_mesh>(soup)),
        graph(msseg::internal::build_dual_graph(mesh, CGAL::parameters::default_values())),
        data(msseg::internal::collect_face_data(mesh, CGAL::parameters::default_values())) {}
  Surface_mesh mesh;
  msseg::internal::Dual_graph graph;
  msseg::internal::Face_data data;
};

} // namespace

BOOST_AUTO_TEST_CASE(the_weakest_boundaries_merge_first_and_small_noisy_patches_before_faces) {
  // A cube of 4 x 4 x 2 triangles a side, with its raw normals as filtered normals: a boundary
  // inside a side has no jump, one along a cube edge a jump of sqrt(2), one around a face whose
  // normal is flipped a jump of 2.
  namespace mi = msseg::internal;
  const Soup soup = cube(4);
  const Graph_and_data cube_graph(soup);
  const mi::Dual_graph &graph = cube_graph.graph;
  const mi::Face_data &data = cube_graph.data;
  const std::size_t faces = data.size();
  BOOST_REQUIRE_EQUAL(faces, 6u * 32u);
  // Each side in two halves (its first 16 triangles, then the rest): the 6 jumpless boundaries
  // go first, leaving exactly the sides.
  std::vector<std::uint32_t> halves(faces);
  std::vector<int> seen_on_side(6, 0);
  for (std::size_t f = 0; f < faces; ++f)
    halves[f] = std::uint32_t(2 * soup.true_face[f] + (seen_on_side[soup.true_face[f]]++ >= 16));
  std::vector<std::uint32_t> patch = halves;
  BOOST_TEST(mi::merge_weakest_boundaries(graph, data, data.normal, patch, 12, 6, 0., 0., 0.) ==
             6u);
  BOOST_TEST(same_partition_by_lowest_face(patch, soup.true_face));
  // Asked for more patches than there are: none merges, they are only renumbered.
  patch = halves;
  BOOST_TEST(mi::merge_weakest_boundaries(graph, data, data.normal, patch, 12, 20, 0., 0., 0.) ==
             12u);
  std::vector<int> halves_reference(halves.begin(), halves.end());
  BOOST_TEST(same_partition_by_lowest_face(patch, halves_reference));

  // The 6 sides, and one triangle inside side 0 flipped, a patch of its own (a noise spot):
  // 1/32 of a side's area, bounded by a jump of 2.
  std::size_t spot = faces;
  for (std::size_t f = 0, k = 0; f < faces && spot == faces; ++f)
    if (soup.true_face[f] == 0 && k++ == 10) // square (1, 1) of the 4 x 4: inside the side
      spot = f;
  std::vector<mi::Vector3> normal = data.normal;
  normal[spot] = -normal[spot];
  std::vector<std::uint32_t> sides_and_spot(faces);
  for (std::size_t f = 0; f < faces; ++f)
    sides_and_spot[f] = f == spot ? 6u : std::uint32_t(soup.true_face[f]);
  // On a clean mesh (noise 0) size does not count: a cube edge (sqrt(2)) is weaker than the
  // spot's boundary (2), so two sides merge and the spot stays a patch of one face.
  patch = sides_and_spot;
  BOOST_TEST(mi::merge_weakest_boundaries(graph, data, normal, patch, 7, 6, 1., 0., 0.) == 6u);
  BOOST_TEST(std::count(patch.begin(), patch.end(), patch[spot]) == 1);
  // On a noisy one (noise 1) with a side's area as the least area of a face of the part, the
  // spot's boundary weighs 2 / 32 < sqrt(2): the spot joins side 0, leaving the sides.
  patch = sides_and_spot;
  BOOST_TEST(mi::merge_weakest_boundaries(graph, data, normal, patch, 7, 6, 1., 0., 1.) == 6u);
  BOOST_TEST(same_partition_by_lowest_face(patch, soup.true_face));
  // The same by faces rather than area: the spot has 1 of a side's 32.
  patch = sides_and_spot;
  BOOST_TEST(mi::merge_weakest_boundaries(graph, data, normal, patch, 7, 6, 0., 32., 1.) == 6u);
  BOOST_TEST(same_partition_by_lowest_face(patch, soup.true_face));
}

BOOST_AUTO_TEST_CASE(a_fillet_merges_before_a_crease_of_the_same_turn_where_raw_turns_are_trusted) {
  // An L-shaped prism of 8 planar sides, with its raw normals as filtered normals: every
  // boundary is a 90-degree turn, a filtered jump of sqrt(2). The raw normals of one row of
  // faces along one edge then turn half-way, as a fillet's would, while the filtered normals
  // still jump at once (stage 1's picture of a fillet narrower than its window).
  namespace mi = msseg::internal;
  const Soup soup = l_block(2);
  Graph_and_data block(soup);
  const mi::Dual_graph &graph = block.graph;
  mi::Face_data &data = block.data;
  const std::vector<mi::Vector3> filtered = data.normal;
  const std::vector<std::uint32_t> sides(soup.true_face.begin(), soup.true_face.end());
  BOOST_REQUIRE_EQUAL(*std::max_element(sides.begin(), sides.end()), 7u);
  std::set<std::pair<std::uint32_t, std::uint32_t>> adjacent;
  for (auto e : make_iterator_range(edges(graph)))
    if (sides[source(e, graph)] < sides[target(e, graph)])
      adjacent.emplace(sides[source(e, graph)], sides[target(e, graph)]);
  BOOST_REQUIRE_EQUAL(adjacent.size(), 18u);
  // Not the first pair in index order, so that no tie-break could merge it first.
  const auto fillet = *adjacent.rbegin();
  const auto first_face_of = [&](std::uint32_t side) {
    return std::size_t(std::find(sides.begin(), sides.end(), side) - sides.begin());
  };
  const mi::Vector3 half_way =
      (filtered[first_face_of(fillet.first)] + filtered[first_face_of(fillet.second)]).normalized();
  std::uint32_t across_u = 0, across_v = 0;
  for (auto e : make_iterator_range(edges(graph))) {
    const std::uint32_t u = source(e, graph), v = target(e, graph);
    if (sides[u] == fillet.first && sides[v] == fillet.second) {
      data.normal[u] = half_way;
      across_u = u;
      across_v = v;
    }
  }
  // The raw jump is 2 sin(22.5 degrees) = 0.765 against the filtered sqrt(2).
  const double crease = std::sqrt(2.), raw = 2 * std::sin(CGAL_PI / 8);
  BOOST_TEST(mi::boundary_jump(data, filtered, across_u, across_v, 0.5) ==
                 crease * std::sqrt(raw / crease),
             boost::test_tools::tolerance(1e-9));
  BOOST_TEST(mi::boundary_jump(data, filtered, across_u, across_v, 0.) == crease,
             boost::test_tools::tolerance(1e-12));
  // Merged to 7 with the exponent of a noisy mesh: the fillet goes first (1.04 against sqrt(2)
  // for every other boundary), and no other pair of sides merges.
  std::vector<std::uint32_t> patch = sides;
  BOOST_TEST(mi::merge_weakest_boundaries(graph, data, filtered, patch, 8, 7, 0., 0., 1., 0.5) ==
             7u);
  for (const auto &[a, b] : adjacent)
    BOOST_TEST((patch[first_face_of(a)] == patch[first_face_of(b)]) ==
               (std::make_pair(a, b) == fillet));
}

BOOST_AUTO_TEST_CASE(raw_normals_are_rough_under_vertex_noise_and_smooth_on_clean_shapes) {
  // On a plane or inside a cube's side every face's normal is its neighbours' mean: roughness 0.
  // A wall triangle of a cylinder of 48 facets has one neighbour in the next facet, turned by
  // 2 pi / 48, and two in its own: its normal is about a third of that turn from their mean,
  // below the noisy range however coarse the facets. Vertex noise of 0.4 mean edges tilts faces
  // by tenths of a radian each; of 0.02, by hundredths.
  namespace mi = msseg::internal;
  const auto roughness_of = [](const Soup &soup) {
    const Graph_and_data shape(soup);
    return mi::raw_normal_roughness(shape.graph, shape.data);
  };
  BOOST_TEST(roughness_of(plane(12)) == 0., boost::test_tools::tolerance(1e-12));
  BOOST_TEST(roughness_of(cube(6)) == 0., boost::test_tools::tolerance(1e-12));
  BOOST_TEST(roughness_of(capped_cylinder(48, 24, 4)) < 2 * CGAL_PI / 48 / 2);
  BOOST_TEST(mi::rough_share(roughness_of(capped_cylinder(48, 24, 4))) == 0.);
  Soup noisy = plane(24), slightly = plane(24);
  add_noise(noisy, 0.4, 7);
  add_noise(slightly, 0.02, 7);
  BOOST_TEST(mi::rough_share(roughness_of(noisy)) == 1.);
  BOOST_TEST(mi::rough_share(roughness_of(slightly)) == 0.);
  BOOST_TEST(mi::rough_share(0.125) == 0.5, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(a_non_positive_epsilon_is_refused) {
  // With a zero edge cost, faces tie with their seed and no face is farther: asking for 5
  // charts on a plane would silently give 1.
  const Surface_mesh mesh = to_mesh<Surface_mesh>(plane(6));
  auto normals = get(CGAL::dynamic_face_property_t<Vector>(), mesh);
  for (auto f : faces(mesh))
    put(normals, f, Vector(0, 0, 1));
  for (double epsilon : {0., -1., std::numeric_limits<double>::quiet_NaN()})
    BOOST_CHECK_THROW(Growth(mesh, normals, mp::chart_distance_epsilon(epsilon)),
                      std::invalid_argument);
  Growth growth(mesh, normals);
  growth.run(5);
  BOOST_TEST(growth.number_of_charts() == 5u);
}

BOOST_AUTO_TEST_CASE(the_iterations_stop_once_one_moves_less_than_the_settled_share) {
  // On a sphere nothing pins the seeds, so the paper's seeding wanders for many iterations
  // once all 12 seeds are placed. The first iteration that can be compared with the one
  // before (same seeds counted, Phase 1 of both) moves less than all of the area, so a
  // settled share of 1 stops exactly there, two iterations after the last seed was placed.
  Soup soup = subdivided_octahedron(14);
  for (Point &p : soup.points)
    p = CGAL::ORIGIN + (p - CGAL::ORIGIN) / std::sqrt((p - CGAL::ORIGIN).squared_length());
  const Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
  auto normals = get(CGAL::dynamic_face_property_t<Vector>(), mesh);
  CGAL::Polygon_mesh_processing::compute_face_normals(mesh, normals);
  const auto run = [&](double share, std::size_t &placed) {
    Growth growth(mesh, normals, mp::feature_seeding(false, mp::settled_area_share(share)));
    placed = 0;
    const msseg::Stop_reason reason = growth.run(12, [&](const Growth &g) {
      if (placed == 0 && g.number_of_charts() == 12)
        placed = g.iterations();
      return true;
    });
    return std::make_pair(reason, growth.iterations());
  };
  std::size_t placed_all = 0, placed_off = 0;
  const auto off = run(0., placed_off);
  const auto all = run(1., placed_all);
  BOOST_TEST((off.first != msseg::Stop_reason::settled));
  BOOST_TEST(off.second > placed_off + 2); // so that stopping early can show
  BOOST_TEST((all.first == msseg::Stop_reason::settled));
  BOOST_TEST(placed_all == placed_off);
  BOOST_TEST(all.second == placed_all + 2);
  // literal: no settled stop unless asked for.
  Growth literal(mesh, normals, mp::literal(true));
  BOOST_TEST((literal.run(12) != msseg::Stop_reason::settled));
  for (double share : {-0.1, 1.5, std::numeric_limits<double>::quiet_NaN()})
    BOOST_CHECK_THROW(Growth(mesh, normals, mp::settled_area_share(share)), std::invalid_argument);
}

namespace {

/// The charts of a 2-chart run over a 24 x 24 plane (1,152 faces), with vertex noise of
/// `noise` mean edges (0: none) and given normals +z, but for the `island_faces` faces nearest
/// the centre: (0.6, 0, 0.8). At h_n 1.2 that tilt, 0.63 from +z, is a feature (a jump of half
/// h_n or more bounds a region) that the raw normals do not contradict (they lie under h_n
/// from the given ones, checked with a margin), so the island is a region of its own.
struct Island_run {
  std::vector<std::size_t> chart;
  std::vector<std::size_t> island;
  std::size_t charts = 0, removed_noise_charts = 0;
};

Island_run grow_plane_with_island(std::size_t island_faces, double noise) {
  Soup soup = plane(24);
  if (noise > 0)
    add_noise(soup, noise, 7);
  const Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
  std::vector<std::pair<double, std::size_t>> by_distance;
  for (auto f : faces(mesh))
    by_distance.emplace_back(CGAL::squared_distance(centroid(mesh, f), Point(0.5, 0.5, 0.)),
                             std::size_t(f));
  std::sort(by_distance.begin(), by_distance.end());
  Island_run run;
  auto normals = get(CGAL::dynamic_face_property_t<Vector>(), mesh);
  for (auto f : faces(mesh))
    put(normals, f, Vector(0, 0, 1));
  for (std::size_t k = 0; k < island_faces; ++k) {
    run.island.push_back(by_distance[k].second);
    put(normals, Surface_mesh::Face_index(by_distance[k].second), Vector(0.6, 0, 0.8));
  }
  // On the island and the faces beside it, the raw normals lie under h_n less a margin from
  // the given ones, so that `recover_narrow_features` moves none of them across the island's
  // boundary (at h_n 0.8 it did, by a different number of faces with another compiler). Faces
  // farther out may take a neighbour's normal: +z again.
  double farthest = 0;
  const auto measure = [&](Surface_mesh::Face_index f) {
    const Vector raw = CGAL::Polygon_mesh_processing::compute_face_normal(f, mesh);
    farthest = std::max(farthest, std::sqrt((raw - get(normals, f)).squared_length()));
  };
  for (std::size_t k = 0; k < island_faces; ++k) {
    const Surface_mesh::Face_index f(by_distance[k].second);
    measure(f);
    for (auto g : faces_around_face(mesh.halfedge(f), mesh))
      if (g != Surface_mesh::null_face())
        measure(g);
  }
  BOOST_REQUIRE_LT(farthest, 1.15); // 0.05 below h_n, far beyond any rounding
  Growth growth(mesh, normals, mp::normal_bandwidth(1.2));
  growth.run(2);
  run.chart = charts_of(growth, mesh);
  run.charts = growth.number_of_charts();
  run.removed_noise_charts = growth.removed_noise_charts();
  return run;
}

} // namespace

BOOST_AUTO_TEST_CASE(a_chart_too_small_for_a_face_of_a_noisy_part_joins_its_neighbours) {
  // Feature seeding gives the island its own seed, the only one of its region, which seed
  // repair never removes. The mean edge is about 1/24 and h_g 3 of them, so a disc of radius
  // h_g holds about 57 faces of the grid; a tenth of the mean chart is 58.
  // Vertex noise of 0.3 mean edges: no raw edge coplanar (noise level 1) and a raw-normal
  // roughness of 0.2 (share 1). 6 faces, under 20 and less area than the disc: noise, merged
  // into the plane, and counted.
  const Island_run spot = grow_plane_with_island(6, 0.3);
  BOOST_TEST(spot.charts == 1u);
  BOOST_TEST(spot.removed_noise_charts == 1u);
  BOOST_TEST(std::count(spot.chart.begin(), spot.chart.end(), 0u) == long(spot.chart.size()));
  // 30 faces: a face of the part, which keeps its chart, exactly.
  const Island_run face = grow_plane_with_island(30, 0.3);
  BOOST_TEST(face.charts == 2u);
  BOOST_TEST(face.removed_noise_charts == 0u);
  for (std::size_t f = 0; f < face.chart.size(); ++f) {
    const bool in_island = std::count(face.island.begin(), face.island.end(), f) > 0;
    BOOST_TEST((face.chart[f] == face.chart[face.island[0]]) == in_island, "face " << f);
  }
  // No coplanar edge but smooth raw normals (noise of 0.05 mean edges, roughness 0.03): a
  // clean natural shape's case, where a small chart is a fine feature. The 6 faces stay, as
  // on the plane without noise, where every raw edge is coplanar (noise level 0).
  for (double noise : {0.05, 0.}) {
    const Island_run clean = grow_plane_with_island(6, noise);
    BOOST_TEST(clean.charts == 2u, "noise " << noise);
    BOOST_TEST(clean.removed_noise_charts == 0u, "noise " << noise);
    BOOST_TEST(std::count(clean.chart.begin(), clean.chart.end(), clean.chart[clean.island[0]]) ==
                   6,
               "noise " << noise);
  }
}
