// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Every mesh of the shared data folder loads, with exactly the repairs its quirks call for
// (see ../shared/data/README.md).
#define BOOST_TEST_MODULE shared_load_real_meshes
#include "shared_data_main.h"

#include <msseg/io/read_triangle_mesh_with_repair.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

struct Expected {
  std::size_t faces; // in the file
  std::size_t vertices;
};

// the counts of the README's table
const std::map<std::string, Expected> meshes = {
    {"fandisk.obj", {12946, 6475}},    {"fandisk_noisy0.1.off", {12946, 6475}},
    {"block.off", {4272, 2132}},       {"casting.off", {10224, 5096}},
    {"crank.off", {100028, 49986}},    {"rocker-arm.off", {20088, 10044}},
    {"mannequin.off", {23402, 11703}}, {"cow.obj", {5804, 2903}},
    {"camel.off", {19536, 9770}},      {"camelhead.off", {22704, 11381}},
    {"elephant.obj", {12064, 6034}},   {"decimated-knight.off", {1000, 502}},
    {"bunny.off", {6966, 3485}},       {"stanford-bunny.obj", {69451, 35947}},
    {"igea.off", {268686, 134345}}};

struct Loaded {
  Mesh mesh;
  std::vector<std::size_t> map;
  msseg::io::Mesh_repair_report report;
};

Loaded load(const std::string &name) {
  Loaded l;
  l.report = msseg::io::read_triangle_mesh_with_repair(
      msseg_test::shared_data_dir() + "meshes/" + name, l.mesh);
  l.map = l.report.input_face_to_face;
  BOOST_TEST_MESSAGE(name << ": " << l.report.summary());
  BOOST_CHECK_EQUAL(l.report.input_faces, meshes.at(name).faces);
  BOOST_CHECK_EQUAL(l.report.input_vertices, meshes.at(name).vertices);
  BOOST_CHECK_EQUAL(l.map.size(), meshes.at(name).faces);
  BOOST_CHECK(CGAL::is_valid_polygon_mesh(l.mesh));
  for (std::size_t f : l.map)
    BOOST_REQUIRE_LT(f, num_faces(l.mesh));
  return l;
}

bool identity(const std::vector<std::size_t> &map) {
  for (std::size_t i = 0; i < map.size(); ++i)
    if (map[i] != i)
      return false;
  return true;
}

} // namespace

BOOST_AUTO_TEST_CASE(shared_load_real_meshes_every_file_is_listed) {
  std::set<std::string> files;
  for (const auto &entry :
       std::filesystem::directory_iterator(msseg_test::shared_data_dir() + "meshes"))
    files.insert(entry.path().filename().string());
  std::set<std::string> listed;
  for (const auto &m : meshes)
    listed.insert(m.first);
  BOOST_CHECK(files == listed);
}

BOOST_AUTO_TEST_CASE(shared_load_real_meshes_clean_meshes_load_as_they_are) {
  for (const auto &m : meshes) {
    if (m.first == "crank.off" || m.first == "cow.obj" || m.first == "stanford-bunny.obj")
      continue;
    BOOST_TEST_CONTEXT(m.first) {
      Loaded l = load(m.first);
      BOOST_CHECK(l.report.empty());
      BOOST_CHECK_EQUAL(num_faces(l.mesh), m.second.faces);
      BOOST_CHECK_EQUAL(num_vertices(l.mesh), m.second.vertices);
      BOOST_CHECK(identity(l.map));
      BOOST_CHECK_EQUAL(CGAL::is_closed(l.mesh), m.first != "camelhead.off");
    }
  }
}

BOOST_AUTO_TEST_CASE(shared_load_real_meshes_crank_duplicates) {
  Loaded l = load("crank.off");
  // 12 triangles repeated with the same orientation; after removing them, 24 edges still
  // carry 3 faces (each duplicated triangle is a fin), which orient_polygon_soup cuts apart.
  BOOST_CHECK_EQUAL(l.report.removed_duplicate_faces, 12u);
  BOOST_CHECK_EQUAL(l.report.non_manifold_edges, 24u);
  BOOST_CHECK_EQUAL(l.report.reversed_faces, 0u);
  BOOST_CHECK_EQUAL(l.report.merged_duplicate_vertices, 0u);
  BOOST_CHECK_EQUAL(l.report.dropped_degenerate_faces, 0u);
  BOOST_CHECK_EQUAL(l.report.removed_isolated_vertices, 0u);
  BOOST_CHECK_EQUAL(num_faces(l.mesh), 100016u);
  BOOST_CHECK_EQUAL(num_vertices(l.mesh), 49986u + l.report.added_vertex_copies);
  // each removed face maps to its twin, every other face to itself shifted past the removed
  std::size_t twins = 0;
  for (std::size_t i = 0, next = 0; i < l.map.size(); ++i) {
    if (l.map[i] == next)
      ++next;
    else {
      ++twins;
      BOOST_CHECK_LT(l.map[i], next);
    }
  }
  BOOST_CHECK_EQUAL(twins, 12u);
}

BOOST_AUTO_TEST_CASE(shared_load_real_meshes_cow_pinched_vertex) {
  Loaded l = load("cow.obj");
  BOOST_CHECK(l.report.actions ==
              std::vector<std::string>({"split 1 non-manifold vertex, adding 1 vertex copy"}));
  BOOST_CHECK_EQUAL(num_vertices(l.mesh), 2904u);
  BOOST_CHECK_EQUAL(num_faces(l.mesh), 5804u);
  BOOST_CHECK(identity(l.map));
  BOOST_CHECK(CGAL::is_closed(l.mesh));
}

BOOST_AUTO_TEST_CASE(shared_load_real_meshes_stanford_bunny_unreferenced_vertices) {
  Loaded l = load("stanford-bunny.obj");
  BOOST_CHECK(l.report.actions ==
              std::vector<std::string>({"removed 1113 vertices used by no face"}));
  BOOST_CHECK_EQUAL(num_vertices(l.mesh), 35947u - 1113u);
  BOOST_CHECK(identity(l.map));
  BOOST_CHECK(!CGAL::is_closed(l.mesh));
}

BOOST_AUTO_TEST_CASE(shared_load_real_meshes_polyhedron) {
  CGAL::Polyhedron_3<Kernel> polyhedron;
  const msseg::io::Mesh_repair_report report = msseg::io::read_triangle_mesh_with_repair(
      msseg_test::shared_data_dir() + "meshes/crank.off", polyhedron);
  BOOST_CHECK_EQUAL(num_faces(polyhedron), 100016u);
  BOOST_CHECK_EQUAL(report.removed_duplicate_faces, 12u);
}
