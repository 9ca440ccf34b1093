// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#define BOOST_TEST_MODULE mean_shift_face_normals
#include <boost/test/unit_test.hpp>

#include "shapes.h"

#include <msseg/internal/grid_cells.h>
#include <msseg/internal/mode_clustering.h>
#include <msseg/internal/window_groups.h>
#include <msseg/mean_shift_face_normals.h>

#include <CGAL/Random.h>
#include <CGAL/boost/graph/properties.h>
#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

using namespace shapes;
namespace tt = boost::test_tools;

namespace {

using Normal_map = Surface_mesh::Property_map<Surface_mesh::Face_index, Vector>;

double angle_degrees(const Vector &a, const Vector &b) {
  const double c = a * b / std::sqrt(a.squared_length() * b.squared_length());
  return std::acos(std::max(-1., std::min(1., c))) * 180. / CGAL_PI;
}

std::vector<Vector> filtered(const Surface_mesh &mesh, std::size_t *modes, double h_g_rel = -1,
                             double h_n = 0.3, bool literal = false) {
  Surface_mesh copy = mesh;
  Normal_map normals = copy.add_property_map<Surface_mesh::Face_index, Vector>("f:filtered").first;
  std::size_t m = 0;
  if (h_g_rel > 0)
    m = msseg::mean_shift_face_normals(copy, normals,
                                       msseg::parameters::geometric_bandwidth(
                                           h_g_rel, msseg::parameters::normal_bandwidth(
                                                        h_n, msseg::parameters::literal(literal))));
  else
    m = msseg::mean_shift_face_normals(copy, normals, msseg::parameters::normal_bandwidth(h_n));
  if (modes)
    *modes = m;
  std::vector<Vector> out;
  for (auto f : faces(copy))
    out.push_back(normals[f]);
  return out;
}

Vector face_normal(const Soup &soup, std::size_t t) {
  const auto &tri = soup.triangles[t];
  return CGAL::cross_product(soup.points[tri[1]] - soup.points[tri[0]],
                             soup.points[tri[2]] - soup.points[tri[0]]);
}

// the face data of an octahedron subdivided n times per edge, with vertex noise of 0.3
// mean edges drawn from `seed`.
msseg::internal::Face_data noisy_octahedron_faces(int n, unsigned int seed) {
  Soup soup = subdivided_octahedron(n);
  add_noise(soup, 0.3, seed);
  const Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
  return msseg::internal::collect_face_data(mesh, CGAL::parameters::default_values());
}

} // namespace

BOOST_AUTO_TEST_CASE(noisy_plane_filters_to_the_plane_normal) {
  Soup soup = plane(30);
  add_noise(soup, 0.15, 1);
  // Keep z-noise only, so the true normal stays (0, 0, 1).
  Soup flat = plane(30);
  for (std::size_t i = 0; i < soup.points.size(); ++i)
    soup.points[i] = Point(flat.points[i].x(), flat.points[i].y(), soup.points[i].z() * 0.5);
  const Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
  std::size_t modes = 0;
  const std::vector<Vector> n = filtered(mesh, &modes, 0.15, 0.5);
  double worst = 0;
  for (const Vector &v : n)
    worst = std::max(worst, angle_degrees(v, Vector(0, 0, 1)));
  BOOST_TEST_MESSAGE("noisy plane: worst filtered angle " << worst << " deg, modes " << modes);
  BOOST_TEST(worst < 1.0);
  BOOST_TEST(modes == 1u);
}

BOOST_AUTO_TEST_CASE(two_planes_at_ninety_degrees_give_two_modes) {
  // A folded strip: the plane z = 0 for x < 1 and x = 1 for z > 0 (an open mesh).
  Soup soup;
  const int n = 20;
  for (int i = 0; i <= 2 * n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double s = double(i) / n, y = double(j) / n;
      soup.points.emplace_back(s <= 1 ? s : 1., y, s <= 1 ? 0. : s - 1.);
    }
  for (int i = 0; i < 2 * n; ++i)
    for (int j = 0; j < n; ++j) {
      const std::size_t a = i * (n + 1) + j, b = a + n + 1;
      soup.triangles.push_back({a, b, b + 1});
      soup.triangles.push_back({a, b + 1, a + 1});
      soup.true_face.push_back(i < n ? 0 : 1);
      soup.true_face.push_back(i < n ? 0 : 1);
    }
  const Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
  std::size_t modes = 0;
  const std::vector<Vector> n_f = filtered(mesh, &modes, 0.1, 0.3);
  BOOST_TEST(modes == 2u);
  for (std::size_t t = 0; t < n_f.size(); ++t) {
    const Vector truth = face_normal(soup, t);
    BOOST_TEST(angle_degrees(n_f[t], truth) < 1e-6);
  }
  // The mode ids follow the two planes; face 0 is on the first, so its mode is 0.
  Surface_mesh copy = mesh;
  auto normals = get(CGAL::dynamic_face_property_t<Vector>(), copy);
  std::vector<int> mode(num_faces(copy), -1);
  msseg::mean_shift_face_normals(
      copy, normals,
      msseg::parameters::geometric_bandwidth(
          0.1, msseg::parameters::face_mode_map(
                   boost::make_iterator_property_map(mode.begin(), get(CGAL::face_index, copy)))));
  for (std::size_t t = 0; t < mode.size(); ++t)
    BOOST_TEST(mode[t] == soup.true_face[t]);
}

BOOST_AUTO_TEST_CASE(noisy_octahedron_has_eight_dominant_modes) {
  Soup soup = subdivided_octahedron(20);
  const Soup clean = soup;
  add_noise(soup, 0.3, 7);
  const Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
  const std::vector<Vector> n_f = filtered(mesh, nullptr, 0.3, 0.5);
  // Group faces by filtered normal: the eight true normals must carry >= 99% of the area.
  double matched = 0, total = 0;
  for (std::size_t t = 0; t < n_f.size(); ++t) {
    const auto &tri = soup.triangles[t];
    const double area = std::sqrt(
        CGAL::squared_area(soup.points[tri[0]], soup.points[tri[1]], soup.points[tri[2]]));
    total += area;
    if (angle_degrees(n_f[t], face_normal(clean, t)) < 3.0)
      matched += area;
  }
  BOOST_TEST_MESSAGE("noisy octahedron: " << matched / total << " of the area within 3 deg");
  BOOST_TEST(matched / total >= 0.99);
}

BOOST_AUTO_TEST_CASE(density_never_decreases_along_an_iteration) {
  const msseg::internal::Face_data data = noisy_octahedron_faces(10, 3);
  const msseg::internal::Mean_shift_engine engine(data, 0.2 * data.longest_bbox_edge, 0.5, false);
  std::vector<std::uint32_t> near, scratch;
  msseg::internal::Mean_shift_engine::Samples samples;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    msseg::internal::Feature y{data.centroid[i], data.normal[i]};
    double f = engine.density(y, scratch);
    for (int it = 0; it < 20; ++it) {
      engine.neighbours(y.p, near);
      engine.gather(y.p, near, samples);
      if (!engine.step(y, samples))
        break;
      const double g = engine.density(y, scratch);
      // The step sums in float, so it lands within about 1e-7 of a window from the exact step.
      // f can then drop only near a mode, where the step is that small, by about step times
      // error: measured below 1e-12 relative (29 seeds, h_n 0.3 and 0.5); 1e-9 leaves a margin.
      BOOST_TEST(g >= f * (1 - 1e-9));
      f = g;
      ++checked;
    }
  }
  BOOST_TEST(checked > data.size());
}

BOOST_AUTO_TEST_CASE(result_does_not_depend_on_position_or_units) {
  // The step works in float, on centroids relative to the query point in units of h_g: far
  // from the origin, or in tiny or huge units, the result must stay that of the unit mesh.
  Soup soup = subdivided_octahedron(20);
  add_noise(soup, 0.3, 7);
  std::size_t reference_modes = 0;
  const std::vector<Vector> reference =
      filtered(to_mesh<Surface_mesh>(soup), &reference_modes, 0.3, 0.5);
  const struct {
    double scale;
    Vector shift;
  } placements[] = {{1., Vector(1e6, -2e6, 1e6)},
                    {1e-20, Vector(0, 0, 0)},
                    {1e20, Vector(0, 0, 0)},
                    {1e-3, Vector(1e4, 1e4, -1e4)}};
  for (const auto &placement : placements) {
    Soup moved = soup;
    for (Point &p : moved.points)
      p = Point(p.x() * placement.scale, p.y() * placement.scale, p.z() * placement.scale) +
          placement.shift;
    std::size_t modes = 0;
    const std::vector<Vector> n_f = filtered(to_mesh<Surface_mesh>(moved), &modes, 0.3, 0.5);
    double worst = 0;
    for (std::size_t t = 0; t < n_f.size(); ++t)
      worst = std::max(worst, angle_degrees(n_f[t], reference[t]));
    BOOST_TEST_MESSAGE("scale " << placement.scale << ", shift " << placement.shift << ": modes "
                                << modes << " (unit mesh " << reference_modes << "), worst angle "
                                << worst << " deg");
    BOOST_TEST(modes == reference_modes);
    BOOST_TEST(worst < 0.01);
  }
}

BOOST_AUTO_TEST_CASE(surface_mesh_and_polyhedron_agree) {
  Soup soup = subdivided_octahedron(8);
  add_noise(soup, 0.2, 11);
  Surface_mesh sm = to_mesh<Surface_mesh>(soup);
  Polyhedron poly = to_mesh<Polyhedron>(soup);
  Normal_map sm_normals = sm.add_property_map<Surface_mesh::Face_index, Vector>("f:n").first;
  std::map<Polyhedron::Facet_const_handle, Vector> poly_store;
  auto poly_normals = boost::make_assoc_property_map(poly_store);
  const auto np = msseg::parameters::geometric_bandwidth(0.25);
  const std::size_t m1 = msseg::mean_shift_face_normals(sm, sm_normals, np);
  const std::size_t m2 = msseg::mean_shift_face_normals(poly, poly_normals, np);
  BOOST_TEST(m1 == m2);
  std::vector<Vector> a, b;
  for (auto f : faces(sm))
    a.push_back(sm_normals[f]);
  for (auto f : faces(poly))
    b.push_back(poly_store[f]);
  BOOST_REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    BOOST_TEST(a[i] == b[i]);
}

BOOST_AUTO_TEST_CASE(bad_parameters_are_rejected) {
  const Surface_mesh mesh = to_mesh<Surface_mesh>(subdivided_octahedron(2));
  Surface_mesh copy = mesh;
  Normal_map normals = copy.add_property_map<Surface_mesh::Face_index, Vector>("f:n").first;
  auto message_has = [](const char *word) {
    return [word](const std::invalid_argument &e) {
      return std::string(e.what()).find(word) != std::string::npos;
    };
  };
  BOOST_CHECK_EXCEPTION(
      msseg::mean_shift_face_normals(copy, normals, msseg::parameters::geometric_bandwidth(0.)),
      std::invalid_argument, message_has("h_g"));
  BOOST_CHECK_EXCEPTION(
      msseg::mean_shift_face_normals(copy, normals, msseg::parameters::geometric_bandwidth(-1.)),
      std::invalid_argument, message_has("h_g"));
  BOOST_CHECK_EXCEPTION(msseg::mean_shift_face_normals(
                            copy, normals, msseg::parameters::normal_bandwidth(std::nan(""))),
                        std::invalid_argument, message_has("h_n"));
  Surface_mesh empty;
  Normal_map empty_normals = empty.add_property_map<Surface_mesh::Face_index, Vector>("f:n").first;
  BOOST_CHECK_EXCEPTION(msseg::mean_shift_face_normals(empty, empty_normals), std::invalid_argument,
                        message_has("no faces"));
  Surface_mesh quad;
  auto v0 = quad.add_vertex(Point(0, 0, 0)), v1 = quad.add_vertex(Point(1, 0, 0)),
       v2 = quad.add_vertex(Point(1, 1, 0)), v3 = quad.add_vertex(Point(0, 1, 0));
  quad.add_face(v0, v1, v2, v3);
  Normal_map quad_normals = quad.add_property_map<Surface_mesh::Face_index, Vector>("f:n").first;
  BOOST_CHECK_EXCEPTION(msseg::mean_shift_face_normals(quad, quad_normals), std::invalid_argument,
                        message_has("triangle"));
}

BOOST_AUTO_TEST_CASE(a_small_spike_takes_the_normal_of_the_plane_around_it) {
  // A plane of 20 x 20 cells whose middle vertex is raised by one cell: its 6 faces tilt by
  // 45 or 55 degrees, at least 0.77 from the plane's normal, farther than h_n = 0.3, so mean
  // shift alone
  // leaves them modes of their own. Together they cover less than 0.011 of the plane's area
  // 1, so with regions below 0.05 pruned, all six take the plane's normal: one mode is left.
  // (Tiny spatial modes at the plane's corners, whose normal is the plane's already, may be
  // pruned too.)
  Soup soup = plane(20);
  soup.points[10 * 21 + 10] = Point(0.5, 0.5, 0.05);
  const Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
  Surface_mesh copy = mesh;
  Normal_map normals = copy.add_property_map<Surface_mesh::Face_index, Vector>("f:filtered").first;
  msseg::Segmentation_statistics stats;
  namespace mp = msseg::parameters;
  const std::size_t modes = msseg::mean_shift_face_normals(
      copy, normals,
      mp::normal_bandwidth(0.3, mp::minimum_region_area(0.05, mp::statistics(&stats))));
  BOOST_TEST(modes == 1u);
  BOOST_TEST(stats.pruned_faces >= 6u);
  for (auto f : faces(copy))
    BOOST_TEST(angle_degrees(normals[f], Vector(0, 0, 1)) < 1e-6);
}

BOOST_AUTO_TEST_CASE(a_shared_query_gives_every_window_its_own_query) {
  const msseg::internal::Face_data data = noisy_octahedron_faces(12, 5);
  const double h = 0.1 * data.longest_bbox_edge, radius = 1.25 * h, cover = 0.5 * h;
  const msseg::internal::Mean_shift_engine engine(data, h, 0.5, false);
  msseg::internal::Mean_shift_engine::Sample_region region;
  std::vector<std::uint32_t> shared, own;
  CGAL::Random random(17);
  std::size_t answered = 0, refused = 0;
  for (std::size_t i = 0; i < data.size(); i += 7) {
    engine.gather_region(data.centroid[i], cover, radius, region);
    for (int k = 0; k < 8; ++k) {
      // Points up to 1.5 covers away: the region must answer exactly within its cover only.
      const msseg::internal::Vector3 offset(random.get_double(-1, 1), random.get_double(-1, 1),
                                            random.get_double(-1, 1));
      const msseg::internal::Vector3 p =
          data.centroid[i] + offset.normalized() * 1.5 * cover * random.get_double(0, 1);
      engine.neighbours(p, own, radius);
      if (engine.neighbours_in(region, p, radius, shared)) {
        BOOST_TEST(shared == own); // the same samples, in the same order
        ++answered;
      } else {
        BOOST_TEST((p - data.centroid[i]).norm() > cover);
        ++refused;
      }
    }
  }
  BOOST_TEST(answered > 100);
  BOOST_TEST(refused > 100);
}

BOOST_AUTO_TEST_CASE(a_sample_on_the_window_border_is_outside_as_in_cgal) {
  // Centroids on the x axis at exact distances: the one at exactly the radius is left out.
  msseg::internal::Face_data data;
  for (double x : {0., 0.5, 1., 2.}) {
    data.centroid.emplace_back(x, 0., 0.);
    data.normal.emplace_back(0., 0., 1.);
    data.area.push_back(1.);
    data.degenerate.push_back(false);
  }
  const msseg::internal::Mean_shift_engine engine(data, 1., 0.5, false);
  msseg::internal::Mean_shift_engine::Sample_region region;
  engine.gather_region(msseg::internal::Vector3(0.5, 0., 0.), 0.5, 1., region);
  std::vector<std::uint32_t> shared, own;
  BOOST_TEST(engine.neighbours_in(region, msseg::internal::Vector3::Zero(), 1., shared));
  engine.neighbours(msseg::internal::Vector3::Zero(), own, 1.);
  std::sort(shared.begin(), shared.end());
  BOOST_TEST(shared == (std::vector<std::uint32_t>{0, 1}));
  std::sort(own.begin(), own.end());
  BOOST_TEST(own == shared);
}

BOOST_AUTO_TEST_CASE(window_groups_split_the_faces_into_grid_cells) {
  const msseg::internal::Face_data data = noisy_octahedron_faces(8, 2);
  const double side = 0.15 * data.longest_bbox_edge;
  const msseg::internal::Window_groups groups(data, side, CGAL::Parallel_if_available_tag());
  std::vector<int> seen(data.size(), 0);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto &group = groups.group(g);
    for (std::uint32_t f : groups.faces(g)) {
      ++seen[f];
      BOOST_TEST((data.centroid[f] - group.center).norm() <= group.radius);
    }
    // The centre of a bounding box inside one cell is within half the cell's diagonal.
    BOOST_TEST(group.radius <= side * std::sqrt(3.) / 2 * (1 + 1e-12));
  }
  for (std::size_t f = 0; f < data.size(); ++f)
    BOOST_TEST(seen[f] == (data.degenerate[f] ? 0 : 1));
  // Each of the octahedron's 8 faces is several cells wide, so it spans several groups.
  BOOST_TEST(groups.size() > 8u);
}

BOOST_AUTO_TEST_CASE(grid_cells_visit_every_touching_cell_once) {
  // Points on the integer lattice 0..4 cubed plus half-steps, in cells of side 1: the cells
  // touching the centre cell (2, 2, 2) are the 27 of the 3 x 3 x 3 block around it.
  std::vector<msseg::internal::Vector3> point;
  for (int x = 0; x < 5; ++x)
    for (int y = 0; y < 5; ++y)
      for (int z = 0; z < 5; ++z)
        point.emplace_back(x + 0.5, y + 0.5, z + 0.5);
  point.emplace_back(1e12, 0.5, 0.5); // a stray point far away: a cell of its own, same side
  const msseg::internal::Grid_cells cells(
      point.size(), [&](std::size_t i) -> const msseg::internal::Vector3 & { return point[i]; }, 1.,
      [](std::size_t) { return false; }, CGAL::Sequential_tag());
  BOOST_TEST(cells.size() == 126u);
  BOOST_TEST(cells.side() == 1.);
  const auto cell_of = [&](std::uint32_t i) {
    for (std::size_t c = 0; c < cells.size(); ++c)
      for (std::uint32_t j : cells.points(c))
        if (j == i)
          return c;
    return cells.size();
  };
  const std::size_t centre = cell_of(2 * 25 + 2 * 5 + 2), corner = cell_of(0);
  std::vector<std::size_t> around, at_corner;
  cells.for_each_neighbour(centre, [&](std::size_t d) { around.push_back(d); });
  cells.for_each_neighbour(corner, [&](std::size_t d) { at_corner.push_back(d); });
  BOOST_TEST(around.size() == 27u);
  BOOST_TEST(std::is_sorted(around.begin(), around.end()));
  BOOST_TEST((std::adjacent_find(around.begin(), around.end()) == around.end()));
  for (std::size_t d : around) {
    const msseg::internal::Vector3 &p = point[*cells.points(d).begin()];
    BOOST_TEST((p - point[2 * 25 + 2 * 5 + 2]).cwiseAbs().maxCoeff() <= 1. + 1e-12);
  }
  BOOST_TEST(at_corner.size() == 8u); // no cell beyond the grid's first one
  std::size_t beside_stray = 0;
  cells.for_each_neighbour(cell_of(125), [&](std::size_t) { ++beside_stray; });
  BOOST_TEST(beside_stray == 1u);
}

BOOST_AUTO_TEST_CASE(modes_are_the_components_of_every_link) {
  // Against the definition, pair by pair: clumps of converged points, chains that cross
  // cells, normals that split a clump, and points exactly one tolerance apart (not linked).
  CGAL::Random random(7);
  std::vector<msseg::internal::Feature> modes;
  for (int clump = 0; clump < 40; ++clump) {
    const msseg::internal::Vector3 centre(random.get_double(0, 4), random.get_double(0, 4),
                                          random.get_double(0, 1));
    const msseg::internal::Vector3 normal =
        msseg::internal::Vector3(random.get_double(-1, 1), random.get_double(-1, 1), 1)
            .normalized();
    const int size = random.get_int(1, 30);
    for (int k = 0; k < size; ++k) {
      const msseg::internal::Vector3 p =
          centre + 0.3 * msseg::internal::Vector3(random.get_double(-1, 1),
                                                  random.get_double(-1, 1),
                                                  random.get_double(-1, 1));
      const double flip = random.get_double() < 0.2 ? -1 : 1; // a normal far from the clump's
      modes.push_back({p, flip * normal});
    }
  }
  // Two chains along x, steps of 0.09, with opposite normals side by side: every cell they
  // cross holds two sets, and each chain is one mode.
  for (int k = 0; k < 30; ++k)
    for (double side : {1., -1.})
      modes.push_back({msseg::internal::Vector3(5 + 0.09 * k, side > 0 ? 0 : 0.01, 0),
                       msseg::internal::Vector3(0, 0, side)});
  modes.push_back({msseg::internal::Vector3(1e9, 0, 0), msseg::internal::Vector3(0, 0, 1)});
  modes.push_back({msseg::internal::Vector3(8, 0, 0), msseg::internal::Vector3(0, 0, 1)});
  modes.push_back({msseg::internal::Vector3(8.125, 0, 0), msseg::internal::Vector3(0, 0, 1)});
  std::vector<bool> degenerate(modes.size(), false);
  degenerate[3] = true;
  const double h_g = 0.25, h_n = 0.6, tolerance = 0.5; // links below 0.125 and 0.3
  const std::size_t n = modes.size();
  std::vector<std::uint32_t> reference(n, ~std::uint32_t(0));
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < n; ++i) { // flood fill of the link graph, by lowest point
    if (degenerate[i] || reference[i] != ~std::uint32_t(0))
      continue;
    std::vector<std::size_t> stack{i};
    reference[i] = next;
    while (!stack.empty()) {
      const std::size_t a = stack.back();
      stack.pop_back();
      for (std::size_t b = 0; b < n; ++b)
        if (!degenerate[b] && reference[b] == ~std::uint32_t(0) &&
            (modes[a].p - modes[b].p).squaredNorm() < 0.125 * 0.125 &&
            (modes[a].q - modes[b].q).squaredNorm() < 0.3 * 0.3) {
          reference[b] = next;
          stack.push_back(b);
        }
    }
    ++next;
  }
  const std::vector<std::uint32_t> id =
      msseg::internal::cluster_modes<CGAL::Sequential_tag>(modes, degenerate, h_g, h_n, tolerance);
  BOOST_TEST(id == reference, tt::per_element());
  BOOST_TEST(reference[n - 1] != reference[n - 2]);  // exactly 0.125 apart: not linked
  BOOST_TEST(reference[n - 5] == reference[n - 63]); // each chain is one mode
  BOOST_TEST(reference[n - 4] == reference[n - 62]);
  BOOST_TEST(reference[n - 4] != reference[n - 5]);
  // A zero tolerance links nothing.
  const std::vector<std::uint32_t> alone =
      msseg::internal::cluster_modes<CGAL::Sequential_tag>(modes, degenerate, h_g, h_n, 0.);
  BOOST_TEST(*std::max_element(alone.begin() + 4, alone.end()) == n - 2);
#ifdef CGAL_LINKED_WITH_TBB
  std::vector<std::uint32_t> parts;
  tbb::task_arena(8).execute([&] {
    parts =
        msseg::internal::cluster_modes<CGAL::Parallel_tag>(modes, degenerate, h_g, h_n, tolerance);
  });
  BOOST_TEST(parts == reference, tt::per_element());
#endif
}

BOOST_AUTO_TEST_CASE(modes_do_not_depend_on_how_many_parts_link_them) {
  Soup soup = subdivided_octahedron(16);
  add_noise(soup, 0.3, 4);
  const Surface_mesh mesh = to_mesh<Surface_mesh>(soup);
  // Mode clustering splits the points into one part per thread, up to 8.
  std::size_t modes_one = 0, modes_eight = 0;
  std::vector<Vector> one, eight;
#ifdef CGAL_LINKED_WITH_TBB
  tbb::task_arena(1).execute([&] { one = filtered(mesh, &modes_one); });
  tbb::task_arena(8).execute([&] { eight = filtered(mesh, &modes_eight); });
#else
  one = filtered(mesh, &modes_one); // one part without TBB
  eight = filtered(mesh, &modes_eight);
#endif
  BOOST_TEST(modes_one == modes_eight);
  BOOST_TEST(one == eight, boost::test_tools::per_element());
}
