// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// On CGAL's fandisk (Debian package libcgal-demo), charts must follow the sharp creases.
#define BOOST_TEST_MODULE segment_fandisk
#include <boost/test/unit_test.hpp>

#include "segmentation_checks.h"

#include <msseg/Automatic_chart_cost.h>
#include <msseg/Feature_sensitive_chart_cost.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <fstream>

using shapes::Surface_mesh;
namespace mp = msseg::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

double dihedral_degrees(const Surface_mesh &mesh, Surface_mesh::Halfedge_index h) {
  const auto a = PMP::compute_face_normal(face(h, mesh), mesh);
  const auto b = PMP::compute_face_normal(face(opposite(h, mesh), mesh), mesh);
  return std::acos(std::max(-1., std::min(1., a * b))) * 180. / CGAL_PI;
}

/// the crease patches of `mesh`: a flood fill across the edges whose dihedral angle is below
/// `degrees`; `patch_area` receives each patch's area.
std::vector<int> crease_patches(const Surface_mesh &mesh, double degrees,
                                std::vector<double> &patch_area) {
  std::vector<int> patch(num_faces(mesh), -1);
  int patches = 0;
  patch_area.clear();
  for (auto f0 : faces(mesh)) {
    if (patch[f0] >= 0)
      continue;
    std::vector<Surface_mesh::Face_index> stack{f0};
    patch[f0] = patches;
    patch_area.push_back(0);
    while (!stack.empty()) {
      auto f = stack.back();
      stack.pop_back();
      patch_area.back() += PMP::face_area(f, mesh);
      for (auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh)) {
        auto g = face(opposite(h, mesh), mesh);
        if (g != Surface_mesh::null_face() && patch[g] < 0 && dihedral_degrees(mesh, h) < degrees) {
          patch[g] = patches;
          stack.push_back(g);
        }
      }
    }
    ++patches;
  }
  return patch;
}

} // namespace

BOOST_AUTO_TEST_CASE(fandisk_charts_follow_its_creases) {
  Surface_mesh mesh;
  const std::string path = MSSEG_CGAL_DATA_DIR "/meshes/fandisk.off";
  BOOST_REQUIRE_MESSAGE(CGAL::IO::read_polygon_mesh(path, mesh), "cannot read " << path);

  // Reference patches: flood fill across edges whose dihedral angle is below 30 degrees.
  std::vector<double> patch_area;
  const std::vector<int> patch = crease_patches(mesh, 30., patch_area);
  const double total = PMP::area(mesh);
  std::size_t big = 0;
  for (double a : patch_area)
    big += a > 0.005 * total;

  // The automatic choice must pick the crease cost on this CAD part.
  {
    Surface_mesh copy = mesh;
    auto normals = copy.add_property_map<Surface_mesh::Face_index, shapes::Vector>("f:n").first;
    msseg::mean_shift_face_normals(copy, normals);
    msseg::Chart_growing<Surface_mesh, msseg::Automatic_chart_cost> growing(
        copy, normals, mp::chart_cost(msseg::Automatic_chart_cost()));
    BOOST_TEST(growing.cost().uses_crease_cost());
  }
  // Share of the chart boundary (by length) on crease edges, and matched area.
  const auto score = [&](const std::vector<std::size_t> &chart, const char *cost) {
    double boundary = 0, on_crease = 0;
    for (auto e : edges(mesh)) {
      auto h = halfedge(e, mesh);
      if (is_border_edge(h, mesh) || chart[face(h, mesh)] == chart[face(opposite(h, mesh), mesh)])
        continue;
      const double len = PMP::edge_length(h, mesh);
      boundary += len;
      if (dihedral_degrees(mesh, h) >= 30.)
        on_crease += len;
    }
    const double matched = checks::matched_area(mesh, chart, patch);
    BOOST_TEST_MESSAGE("fandisk, " << big << " crease patches, " << cost << ": boundary on creases "
                                   << on_crease / boundary << ", matched area " << matched);
    return std::make_pair(on_crease / boundary, matched);
  };
  // The default: inside a patch the filtered normals turn by little, which costs almost
  // nothing, while every crease (at least 30 degrees, a jump of 0.52) pays at least
  // (0.52 - 0.1)^2. With one chart per patch asked for, the charts are the patches.
  std::size_t count = 0;
  const auto chart = checks::segment(mesh, big, CGAL::parameters::default_values(), &count);
  BOOST_TEST(count == big);
  BOOST_TEST(checks::charts_are_contiguous_and_connected(mesh, chart, count));
  const auto [on_crease, matched] = score(chart, "default");
  BOOST_TEST(on_crease == 1., boost::test_tools::tolerance(1e-12));
  BOOST_TEST(matched == 1., boost::test_tools::tolerance(1e-12));
  // With the paper's seeding, eq. 3 adds up the turning of the curved faces and cuts them:
  // the reason for the default cost. (Feature seeding starts every chart in its patch, which
  // spares eq. 3 most of it: 0.92.)
  const auto eq3 = checks::segment(
      mesh, big, mp::chart_cost(msseg::Feature_sensitive_chart_cost(), mp::feature_seeding(false)));
  BOOST_TEST(score(eq3, "eq. 3").second < 0.9);
}

BOOST_AUTO_TEST_CASE(cad_meshes_as_they_ship_give_every_crease_patch_its_chart) {
  // CGAL's CAD meshes are clean CAD tessellations: long slivers, holes whose walls are a few
  // triangles. Asked for one chart per crease patch (25-degree flood fill), the charts must be
  // the patches, small ones included: on a clean mesh every crease bounds a face of the part.
  // Stage 1 prunes the smallest patches into their surroundings; feature seeding gives their
  // faces their raw normals back (`recover_narrow_features`), or they get no chart.
  for (const char *name : {"anchor", "joint", "part"}) {
    Surface_mesh mesh;
    const std::string path = std::string(MSSEG_CGAL_DATA_DIR "/meshes/") + name + ".off";
    BOOST_REQUIRE_MESSAGE(CGAL::IO::read_polygon_mesh(path, mesh), "cannot read " << path);
    std::vector<double> patch_area;
    const std::vector<int> patch = crease_patches(mesh, 25., patch_area);
    std::size_t count = 0;
    const auto chart =
        checks::segment(mesh, patch_area.size(), CGAL::parameters::default_values(), &count);
    BOOST_TEST(count == patch_area.size(), name);
    const double matched = checks::matched_area(mesh, chart, patch);
    BOOST_TEST(std::abs(matched - 1.) <= 1e-12,
               name << ": matched " << matched << " over " << patch_area.size() << " patches");
  }
}
