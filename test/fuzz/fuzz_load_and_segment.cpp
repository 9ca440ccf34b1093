// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target: bytes -> read_triangle_mesh_with_repair (PLY when they start with "ply",
// OBJ when they start with an OBJ keyword, OFF otherwise) -> invariants of the result ->
// segment_mesh on small meshes. Any crash,
// sanitizer report, hang, or exception other than msseg::io::Input_error (bad input) and
// std::invalid_argument (segment_mesh's refusal) is a finding. scripts/ci_hardening.sh
// builds and runs it.
#include <msseg/io/read_triangle_mesh_with_repair.h>
#if __has_include(<msseg/segment_mesh.h>)
#include <msseg/segment_mesh.h>
#define MSSEG_FUZZ_SEGMENT 1
#endif

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

void require(bool condition, const char *what) {
  if (!condition) {
    std::fprintf(stderr, "fuzz_load_and_segment: invariant violated: %s\n", what);
    std::abort();
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char *>(data), size);
  const std::size_t bom = bytes.compare(0, 3, "\xef\xbb\xbf") == 0 ? 3 : 0;
  const char first = bytes.size() > bom ? bytes[bom] : '\0';
  const std::string format = bytes.compare(0, 3, "ply") == 0                                ? "ply"
                             : first == 'v' || first == 'f' || first == '#' || first == 'o' ? "obj"
                                                                                            : "off";
  std::istringstream in(bytes, std::ios::in | std::ios::binary);
  Mesh mesh;
  msseg::io::Mesh_repair_report report;
  try {
    report = msseg::io::read_triangle_mesh_with_repair(in, format, mesh);
  } catch (const msseg::io::Input_error &e) {
    const std::string message = e.what();
    require(!message.empty() && message.find('\n') == std::string::npos, "one-line message");
    return 0;
  }
  require(report.input_face_to_face.size() == report.input_faces, "one entry per input face");
  for (std::size_t f : report.input_face_to_face)
    require(f < num_faces(mesh), "entries are faces of the mesh");
  require(report.face_to_input_face.size() == num_faces(mesh), "one origin per mesh face");
  for (std::size_t k : report.face_to_input_face)
    require(k < report.input_faces, "origins are faces of the file");
  require(std::is_sorted(report.dropped_input_faces.begin(), report.dropped_input_faces.end()),
          "dropped faces ascending");
  for (std::size_t k : report.dropped_input_faces)
    require(k < report.input_faces, "dropped faces are faces of the file");
  require(num_faces(mesh) > 0, "a mesh has faces");
  require(CGAL::is_valid_polygon_mesh(mesh), "valid halfedge mesh");
  require(CGAL::is_triangle_mesh(mesh), "triangle mesh");
  for (Mesh::Vertex_index v : mesh.vertices())
    require(!mesh.is_isolated(v), "no isolated vertices");

#ifdef MSSEG_FUZZ_SEGMENT
  // regressions/segment_all_degenerate_faces.ply: every face is a sliver by
  // collect_face_data's relative test, which once built a Kd_tree from no samples; segment_mesh
  // now refuses such a mesh with std::invalid_argument, accepted below.
  if (num_faces(mesh) <= 2000) { // keeps every execution short
    auto charts = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:chart", 0).first;
    const std::size_t wanted = 1 + size % 4;
    try {
      const std::size_t n = msseg::segment_mesh(mesh, wanted, charts);
      require(n >= 1, "at least one chart");
      for (Mesh::Face_index f : mesh.faces())
        require(charts[f] < n, "chart ids in [0, n-1]");
      // every id used by exactly one edge-connected chart
      std::vector<std::size_t> parts(n, 0);
      std::vector<bool> seen(num_faces(mesh), false);
      for (Mesh::Face_index f0 : mesh.faces()) {
        if (seen[f0])
          continue;
        ++parts[charts[f0]];
        std::vector<Mesh::Face_index> stack{f0};
        seen[f0] = true;
        while (!stack.empty()) {
          const Mesh::Face_index f = stack.back();
          stack.pop_back();
          for (auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh)) {
            const Mesh::Face_index g = face(opposite(h, mesh), mesh);
            if (g != Mesh::null_face() && !seen[g] && charts[g] == charts[f]) {
              seen[g] = true;
              stack.push_back(g);
            }
          }
        }
      }
      for (std::size_t p : parts)
        require(p == 1, "chart ids contiguous and every chart edge-connected");
    } catch (const std::invalid_argument &) {
    }
  }
#endif
  return 0;
}
