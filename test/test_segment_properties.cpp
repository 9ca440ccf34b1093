// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Property test over many generated meshes (issue 6): random noisy polyhedra from shapes.h
// (subdivided octahedra, random manifold voxel solids, planes), random N_c, random bandwidths,
// random seeds, all drawn from fixed RNG seeds. For `literal(true)` and for the default, each
// run must
//   - label every face, with ids contiguous in [0, count - 1] and every chart edge-connected;
//   - be deterministic (the same input twice gives the same labels and statistics);
//   - give the same labels on CGAL::Surface_mesh and CGAL::Polyhedron_3;
//   - stop with a stop reason, within the iteration limit.
// Then termination on shapes that invite oscillation: a sphere and a flat disc, N_c > 1.
// Last, the statistics' one list (segmentation_statistics.h) names every member once.
#define BOOST_TEST_MODULE segment_properties
#include <boost/test/unit_test.hpp>

#include "segmentation_checks.h"
#include "shapes.h"

#include <msseg/segment_mesh.h>
#include <msseg/segmentation_statistics.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

using namespace shapes;
namespace mp = msseg::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

/// a random face-connected set of `count` voxels whose surface is a manifold (no two voxels
/// meet along an edge or at a vertex only), cut into k x k cells per square. Draws again until
/// the surface is a polygon mesh; after 100 tries, a single cube.
Soup random_voxel_solid(std::mt19937 &rng, int count, int k) {
  const std::array<std::array<int, 3>, 6> steps = {
      {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::vector<std::array<int, 3>> list{{0, 0, 0}};
    std::set<std::array<int, 3>> voxels(list.begin(), list.end());
    while (int(voxels.size()) < count) {
      std::array<int, 3> v =
          list[std::uniform_int_distribution<std::size_t>(0, list.size() - 1)(rng)];
      const auto &d = steps[std::uniform_int_distribution<int>(0, 5)(rng)];
      for (int c = 0; c < 3; ++c)
        v[c] += d[c];
      if (voxels.insert(v).second)
        list.push_back(v);
    }
    Soup soup = voxel_solid(voxels, k);
    if (PMP::is_polygon_soup_a_polygon_mesh(soup.triangles))
      return soup;
  }
  return cube(k);
}

struct Case {
  std::string name;
  Soup soup;
  std::size_t charts = 1;
  double hg = 0, hn = 0; // 0: the library's default
  unsigned seed = 0;
};

std::string describe(const Case &c) {
  std::ostringstream s;
  s << c.name << " (" << c.soup.triangles.size() << " faces, N_c " << c.charts << ", h_g "
    << (c.hg > 0 ? std::to_string(c.hg) : "default") << ", h_n "
    << (c.hn > 0 ? std::to_string(c.hn) : "default") << ", seed " << c.seed << ")";
  return s.str();
}

/// the generated cases, the same on every run.
std::vector<Case> generated_cases() {
  std::mt19937 rng(20050613);
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  auto integer = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  std::vector<Case> cases;
  for (int i = 0; i < 36; ++i) {
    Case c;
    const int kind = i % 3;
    if (kind == 0) {
      const int n = integer(1, 9);
      c.soup = subdivided_octahedron(n);
      c.name = "octahedron(" + std::to_string(n) + ")";
    } else if (kind == 1) {
      const int voxels = integer(1, 9), k = integer(1, 3);
      c.soup = random_voxel_solid(rng, voxels, k);
      c.name = "voxels(" + std::to_string(voxels) + ", " + std::to_string(k) + ")";
    } else {
      const int n = integer(1, 16);
      c.soup = plane(n);
      c.name = "plane(" + std::to_string(n) + ")";
    }
    const double noise = integer(0, 3) == 0 ? 0. : uniform(0.02, 0.45);
    const unsigned noise_seed = unsigned(rng());
    if (noise > 0)
      add_noise(c.soup, noise, noise_seed);
    c.name += ", noise " + std::to_string(noise);
    const std::size_t faces = c.soup.triangles.size();
    // N_c from 1 to a bit more than the faces, biased to small values.
    const int pick = integer(0, 9);
    c.charts = pick == 0
                   ? faces + std::size_t(integer(0, 5))
                   : std::size_t(1 + integer(0, std::min<int>(int(faces), pick < 6 ? 8 : 40) - 1));
    if (integer(0, 3) > 0)
      c.hg = std::exp(uniform(std::log(0.01), std::log(0.5)));
    if (integer(0, 3) > 0)
      c.hn = std::exp(uniform(std::log(0.05), std::log(2.5)));
    c.seed = unsigned(integer(0, 1000));
    cases.push_back(std::move(c));
  }
  return cases;
}

struct Result {
  std::vector<std::size_t> chart; // per face, in faces() order
  std::size_t count = 0;
  msseg::Segmentation_statistics stats;
};

template <class NP> Result run_surface_mesh(const Surface_mesh &mesh, std::size_t n, const NP &np) {
  Result r;
  r.chart.assign(num_faces(mesh), std::size_t(-1));
  auto map = boost::make_iterator_property_map(r.chart.begin(), get(CGAL::face_index, mesh));
  r.count = msseg::segment_mesh(mesh, n, map, mp::statistics(&r.stats, np));
  return r;
}

template <class NP> Result run_polyhedron(const Polyhedron &mesh, std::size_t n, const NP &np) {
  Result r;
  std::map<Polyhedron::Facet_const_handle, std::size_t> store;
  r.count = msseg::segment_mesh(mesh, n, boost::make_assoc_property_map(store),
                                mp::statistics(&r.stats, np));
  for (auto f : faces(mesh)) {
    auto it = store.find(f);
    r.chart.push_back(it == store.end() ? std::size_t(-1) : it->second);
  }
  return r;
}

/// the number of charts segment_mesh aims at: N_c raised to the number of connected
/// components, lowered to the number of faces.
std::size_t expected_target(const Surface_mesh &mesh, std::size_t n) {
  std::vector<std::size_t> component(num_faces(mesh));
  const std::size_t components = PMP::connected_components(
      mesh, boost::make_iterator_property_map(component.begin(), get(CGAL::face_index, mesh)));
  return std::min<std::size_t>(std::max(n, components), num_faces(mesh));
}

/// stopped for a reason, and no later than the iteration limit allows: seeding takes at most
/// target - 1 iterations, then at most `limit` more.
void check_termination(const msseg::Segmentation_statistics &stats, std::size_t target,
                       std::size_t limit, const std::string &what) {
  BOOST_TEST((stats.stop_reason != msseg::Stop_reason::not_run), what);
  BOOST_TEST(stats.iterations >= 1u, what);
  BOOST_TEST(stats.iterations <= target - 1 + limit, what << ": " << stats.iterations
                                                          << " iterations, stop "
                                                          << msseg::to_string(stats.stop_reason));
  if (stats.stop_reason == msseg::Stop_reason::iteration_limit)
    BOOST_TEST(stats.iterations >= limit, what);
}

bool same_statistics(const msseg::Segmentation_statistics &a,
                     const msseg::Segmentation_statistics &b) {
  return a.modes == b.modes && a.degenerate_faces == b.degenerate_faces &&
         a.pruned_faces == b.pruned_faces && a.charts == b.charts && a.iterations == b.iterations &&
         a.stop_reason == b.stop_reason && a.removed_seeds == b.removed_seeds &&
         a.removed_noise_charts == b.removed_noise_charts &&
         a.geometric_bandwidth == b.geometric_bandwidth && a.normal_bandwidth == b.normal_bandwidth;
}

template <class NP>
void check_case(const Case &c, const Surface_mesh &sm, const Polyhedron &poly, const NP &np,
                const std::string &mode) {
  const std::string what = describe(c) + ", " + mode;
  const Result first = run_surface_mesh(sm, c.charts, np);
  // every face labelled, ids contiguous, charts edge-connected
  BOOST_TEST_REQUIRE(first.count >= 1u, what);
  BOOST_TEST(first.count <= num_faces(sm), what);
  BOOST_TEST(std::all_of(first.chart.begin(), first.chart.end(),
                         [&](std::size_t l) { return l < first.count; }),
             what << ": a face is unlabelled or out of range");
  BOOST_TEST(checks::charts_are_contiguous_and_connected(sm, first.chart, first.count), what);
  const std::size_t target = expected_target(sm, c.charts);
  BOOST_TEST(first.count <= target, what);
  BOOST_TEST(first.stats.charts == first.count, what);
  check_termination(first.stats, target, msseg::Chart_growing_defaults::maximum_growth_iterations,
                    what);

  // deterministic: the same mesh again, and a mesh rebuilt from the same soup
  const Result again = run_surface_mesh(sm, c.charts, np);
  BOOST_TEST(again.chart == first.chart, what << ": second run differs");
  BOOST_TEST(again.count == first.count, what);
  BOOST_TEST(same_statistics(again.stats, first.stats), what << ": statistics differ");
  const Surface_mesh rebuilt = to_mesh<Surface_mesh>(c.soup);
  BOOST_TEST(run_surface_mesh(rebuilt, c.charts, np).chart == first.chart,
             what << ": rebuilt mesh differs");

  // Surface_mesh and Polyhedron_3 agree
  const Result other = run_polyhedron(poly, c.charts, np);
  BOOST_TEST(other.chart == first.chart, what << ": Polyhedron_3 differs from Surface_mesh");
  BOOST_TEST(other.count == first.count, what);
  BOOST_TEST(same_statistics(other.stats, first.stats), what << ": Polyhedron_3 statistics differ");
}

template <class NP>
void check_case_with_bandwidths(const Case &c, const Surface_mesh &sm, const Polyhedron &poly,
                                const NP &np, const std::string &mode) {
  if (c.hg > 0 && c.hn > 0)
    check_case(c, sm, poly, mp::geometric_bandwidth(c.hg, mp::normal_bandwidth(c.hn, np)), mode);
  else if (c.hg > 0)
    check_case(c, sm, poly, mp::geometric_bandwidth(c.hg, np), mode);
  else if (c.hn > 0)
    check_case(c, sm, poly, mp::normal_bandwidth(c.hn, np), mode);
  else
    check_case(c, sm, poly, np, mode);
}

/// the unit sphere: a subdivided octahedron with every vertex projected onto it.
Soup sphere(int n) {
  Soup soup = subdivided_octahedron(n);
  for (Point &p : soup.points) {
    const Vector v = p - CGAL::ORIGIN;
    p = CGAL::ORIGIN + v / std::sqrt(v.squared_length());
  }
  return soup;
}

/// a flat disc: the plane grid, centred, with each square ring mapped to a circle.
Soup disc(int n) {
  Soup soup = plane(n);
  for (Point &p : soup.points) {
    const double x = 2 * p.x() - 1, y = 2 * p.y() - 1;
    const double r = std::max(std::abs(x), std::abs(y)), len = std::sqrt(x * x + y * y);
    p = len > 0 ? Point(x * r / len, y * r / len, 0.) : Point(0., 0., 0.);
  }
  return soup;
}

/// A member as a list of statistics visits it: its name, and where it lies in the struct.
struct Listed_field {
  std::string name;
  std::size_t offset, size, alignment;
  msseg::Statistic_kind kind;
};

/// the fields that `for_each` (a `for_each_*field` of segmentation_statistics.h) visits in `s`.
template <class Statistics, class ForEach>
std::vector<Listed_field> listed_fields(const Statistics &s, ForEach for_each) {
  std::vector<Listed_field> out;
  for_each(s, [&](const char *name, const auto &value, msseg::Statistic_kind kind) {
    using T = std::decay_t<decltype(value)>;
    const std::size_t offset =
        std::size_t(reinterpret_cast<const char *>(&value) - reinterpret_cast<const char *>(&s));
    out.push_back({name, offset, sizeof(T), alignof(T), kind});
  });
  return out;
}

std::size_t round_up(std::size_t n, std::size_t alignment) {
  return (n + alignment - 1) / alignment * alignment;
}

/// checks that `fields` are the members of a struct of `size` bytes aligned to `alignment`, in
/// any order: taken by offset, each lies where the previous one's end puts it, and the last
/// one ends the struct, with no name twice. A member left out of the list leaves a gap.
void check_members_listed(std::vector<Listed_field> fields, std::size_t size, std::size_t alignment,
                          const std::string &what) {
  std::sort(fields.begin(), fields.end(),
            [](const Listed_field &a, const Listed_field &b) { return a.offset < b.offset; });
  std::size_t end = 0;
  std::set<std::string> names;
  for (const Listed_field &f : fields) {
    BOOST_TEST(names.insert(f.name).second, what << ": " << f.name << " listed twice");
    BOOST_TEST(f.offset == round_up(end, f.alignment),
               what << ": " << f.name << " at byte " << f.offset << ", not where the member before"
                    << " it ends (" << end << "): a member is left out or listed twice");
    end = f.offset + f.size;
  }
  BOOST_TEST(round_up(end, alignment) == size,
             what << ": the members after byte " << end << " of " << size << " are not listed");
}

} // namespace

BOOST_AUTO_TEST_CASE(random_meshes_keep_the_invariants) {
  const std::vector<Case> cases = generated_cases();
  std::size_t faces = 0;
  std::map<std::string, std::size_t> stops;
  for (const Case &c : cases) {
    const Surface_mesh sm = to_mesh<Surface_mesh>(c.soup);
    const Polyhedron poly = to_mesh<Polyhedron>(c.soup);
    BOOST_TEST_REQUIRE(num_faces(sm) == c.soup.triangles.size(), describe(c));
    BOOST_TEST_REQUIRE(num_faces(poly) == c.soup.triangles.size(), describe(c));
    faces += num_faces(sm);
    const auto base = CGAL::parameters::random_seed(c.seed);
    check_case_with_bandwidths(c, sm, poly, base, "default");
    check_case_with_bandwidths(c, sm, poly, mp::literal(true, base), "literal");
    msseg::Segmentation_statistics stats;
    checks::segment(sm, c.charts, mp::statistics(&stats, base));
    ++stops[msseg::to_string(stats.stop_reason)];
  }
  std::ostringstream s;
  for (const auto &st : stops)
    s << " " << st.first << " " << st.second;
  BOOST_TEST_MESSAGE(cases.size() << " meshes, " << faces
                                  << " faces in all; stop reasons:" << s.str());
}

BOOST_AUTO_TEST_CASE(random_voxel_solids_are_manifold_and_varied) {
  // the generator itself: manifold surfaces, several distinct shapes
  std::mt19937 rng(7);
  std::set<std::size_t> sizes;
  for (int i = 0; i < 20; ++i) {
    const Soup soup = random_voxel_solid(rng, 2 + i % 8, 1);
    BOOST_TEST(PMP::is_polygon_soup_a_polygon_mesh(soup.triangles));
    const Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
    BOOST_TEST(CGAL::is_valid_polygon_mesh(mesh));
    BOOST_TEST(CGAL::is_closed(mesh));
    sizes.insert(num_faces(mesh));
  }
  BOOST_TEST(sizes.size() >= 5u);
}

BOOST_AUTO_TEST_CASE(sphere_and_flat_disc_terminate_within_the_limit) {
  // No feature anywhere: every edge cost is about epsilon (disc) or the same small turn
  // (sphere), so seeds have nowhere to settle. Each run must stop for a reason, no later
  // than the limit allows.
  struct Shape {
    const char *name;
    Soup soup;
  };
  std::vector<Shape> shapes_list = {{"sphere", sphere(12)},
                                    {"noisy sphere", sphere(12)},
                                    {"disc", disc(24)},
                                    {"noisy disc", disc(24)},
                                    {"square plane", plane(20)}};
  add_noise(shapes_list[1].soup, 0.2, 11);
  add_noise(shapes_list[3].soup, 0.2, 12);
  std::map<std::string, std::size_t> stops;
  for (const Shape &s : shapes_list) {
    const Surface_mesh mesh = to_mesh<Surface_mesh>(s.soup);
    for (std::size_t n : {2u, 3u, 5u, 8u, 13u, 30u})
      for (std::size_t limit : {1u, 4u, 100u})
        for (bool literal : {false, true})
          for (unsigned seed : {0u, 5u}) {
            std::ostringstream what;
            what << s.name << " (" << num_faces(mesh) << " faces), N_c " << n << ", limit " << limit
                 << (literal ? ", literal" : "") << ", seed " << seed;
            msseg::Segmentation_statistics stats;
            std::size_t count = 0;
            const auto chart = checks::segment(
                mesh, n,
                mp::statistics(
                    &stats, mp::maximum_growth_iterations(
                                limit, mp::literal(literal, CGAL::parameters::random_seed(seed)))),
                &count);
            what << ": " << count << " charts, " << stats.iterations << " iterations ("
                 << msseg::to_string(stats.stop_reason) << "), " << stats.removed_seeds
                 << " removed seeds";
            // Seeds removed near the limit are replaced when the iterations stop; only the
            // charts merged away as noise are missing.
            BOOST_TEST(count + stats.removed_noise_charts == n, what.str());
            BOOST_TEST(stats.charts == count, what.str());
            BOOST_TEST(checks::charts_are_contiguous_and_connected(mesh, chart, count), what.str());
            check_termination(stats, n, limit, what.str());
            ++stops[std::string(s.name) + " " + msseg::to_string(stats.stop_reason)];
          }
  }
  for (const auto &st : stops)
    BOOST_TEST_MESSAGE(st.first << ": " << st.second << " runs");
}

// The one list of the statistics, which the tool's --stats and Python's dict write: every
// member of both structs, once each (segmentation_statistics.h). A member added
// without its line in the list fails here, unless it is small enough to fit in the padding
// after `stop_reason` (4 bytes before an 8-byte member); the keys themselves are checked
// against the tool's by python/tests/test_segment.py.
BOOST_AUTO_TEST_CASE(statistics_lists_name_every_member) {
  const msseg::Segmentation_statistics stats;
  const std::vector<Listed_field> all =
      listed_fields(stats, [](const auto &s, auto visit) { msseg::for_each_field(s, visit); });
  check_members_listed(all, sizeof stats, alignof(msseg::Segmentation_statistics),
                       "Segmentation_statistics");
  BOOST_TEST(all.size() == 16u);
  const std::vector<Listed_field> stage_1 = listed_fields(
      stats, [](const auto &s, auto visit) { msseg::for_each_mean_shift_field(s, visit); });
  const std::vector<Listed_field> stage_2 = listed_fields(
      stats, [](const auto &s, auto visit) { msseg::for_each_growth_field(s, visit); });
  BOOST_TEST(stage_1.size() + stage_2.size() == all.size());
  BOOST_TEST((stage_1.back().offset < stage_2.front().offset)); // stage 1's members first
  for (const Listed_field &f : all) {
    // --stats writes a time under "seconds" as its name without "_seconds".
    const bool seconds_name =
        f.name.size() > 8 && f.name.compare(f.name.size() - 8, 8, "_seconds") == 0;
    BOOST_TEST(seconds_name == (f.kind == msseg::Statistic_kind::seconds), f.name);
  }
  const msseg::Chart_count_estimate estimate;
  const std::vector<Listed_field> chart_count =
      listed_fields(estimate, [](const auto &c, auto visit) { msseg::for_each_field(c, visit); });
  check_members_listed(chart_count, sizeof estimate, alignof(msseg::Chart_count_estimate),
                       "Chart_count_estimate");
  BOOST_TEST(chart_count.size() == 10u);
}
