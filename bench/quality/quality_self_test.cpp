// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// `bench_quality --self-test`: each measure of quality_scores.h and each step of the part
// generators on hand-built cases whose answers are known exactly (counts of faces and edges of a
// unit grid, patches of a plate built for it, the volume of a faceted cylinder).
#include "quality_cases.h"
#include "quality_families.h"
#include "quality_part_builder.h"
#include "quality_scores.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace quality {

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using namespace parts;

class Checker {
public:
  explicit Checker(std::ostream &out) : out_(out) {}

  void near(const std::string &what, std::optional<double> got, std::optional<double> expected,
            double tolerance = 1e-12) {
    const bool ok = got.has_value() == expected.has_value() &&
                    (!got || std::abs(*got - *expected) <= tolerance);
    report(ok, what, text(got), text(expected));
  }

  void equal(const std::string &what, std::size_t got, std::size_t expected) {
    report(got == expected, what, std::to_string(got), std::to_string(expected));
  }

  void that(const std::string &what, bool ok, const std::string &detail = "") {
    report(ok, what, ok ? "yes" : "no" + (detail.empty() ? "" : " (" + detail + ")"), "yes");
  }

  int failures() const { return failures_; }

private:
  static std::string text(std::optional<double> x) {
    if (!x)
      return "undefined";
    std::ostringstream s;
    s.precision(12);
    s << *x;
    return s.str();
  }

  void report(bool ok, const std::string &what, const std::string &got,
              const std::string &expected) {
    failures_ += !ok;
    out_ << (ok ? "ok     " : "FAILED ") << what << ": " << got;
    if (!ok)
      out_ << ", expected " << expected;
    out_ << "\n";
  }

  std::ostream &out_;
  int failures_ = 0;
};

// A grid of nx by ny unit squares in the plane z = 0, square (i, j) cut along its diagonal
// into faces 2 (j nx + i) and 2 (j nx + i) + 1.
constexpr std::size_t nx = 20, ny = 10;

Mesh grid() {
  Triangle_soup soup;
  for (std::size_t j = 0; j <= ny; ++j)
    for (std::size_t i = 0; i <= nx; ++i)
      soup.points.emplace_back(double(i), double(j), 0.);
  auto at = [](std::size_t i, std::size_t j) { return j * (nx + 1) + i; };
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      soup.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      soup.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return mesh_of(soup);
}

// Labels per face: `label(i, j)` for the two faces of square (i, j).
template <class Label> std::vector<std::size_t> grid_labels(const Label &label) {
  std::vector<std::size_t> labels;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i)
      labels.insert(labels.end(), 2, label(i, j));
  return labels;
}

void check_measures(Checker &check) {
  const Mesh mesh = grid();
  check.equal("grid: faces", num_faces(mesh), 2 * nx * ny);
  // The reference: square (3, 4) alone (2 of 400 faces: small), the rest one patch. Its four
  // sides are the reference boundary; its corners (3..4, 4..5) the vertices on it.
  const auto reference = grid_labels([](std::size_t i, std::size_t j) { return i == 3 && j == 4; });

  const Fine_feature_scores same = fine_feature_scores(mesh, reference, reference);
  check.near("prediction = reference: matched area", same.matched, 1.);
  check.equal("prediction = reference: small patches", same.recall.candidates, 1);
  check.near("prediction = reference: small-feature recall", same.recall.value(), 1.);
  check.near("prediction = reference: crossed creases", same.crossed.value(), 0.);
  check.equal("prediction = reference: reference boundary edges", same.crossed.candidates, 4);
  check.near("prediction = reference: boundary precision", same.precision.value(), 1.);
  check.equal("prediction = reference: charts under 20 faces", same.tiny_charts, 1);
  check.that("prediction = reference: the reference has a patch under 20 faces",
             same.reference_has_tiny_patch);

  const Fine_feature_scores one =
      fine_feature_scores(mesh, reference, grid_labels([](std::size_t, std::size_t) { return 0; }));
  check.near("one chart: matched area 398/400", one.matched, 398. / 400.);
  check.near("one chart: small-feature recall (IoU 2/400)", one.recall.value(), 0.);
  check.near("one chart: crossed creases, all 4", one.crossed.value(), 1.);
  check.near("one chart: boundary precision, no chart boundary", one.precision.value(),
             std::nullopt);
  check.equal("one chart: charts under 20 faces", one.tiny_charts, 0);
  std::vector<std::size_t> sizes(20, 0);
  sizes.insert(sizes.end(), 19, 1);
  check.equal("charts of 20 and 19 faces: one under 20", labels_under(sizes, 20), 1);

  // Squares (3, 4) and (4, 4): IoU 2/4, just enough; the side between them is crossed; of the
  // 6 sides of the 2 x 1 chart, the one at x = 5 has no end on the square.
  const Fine_feature_scores two = fine_feature_scores(
      mesh, reference,
      grid_labels([](std::size_t i, std::size_t j) { return (i == 3 || i == 4) && j == 4; }));
  check.near("a chart of 2 squares: small-feature recall (IoU 1/2)", two.recall.value(), 1.);
  check.near("a chart of 2 squares: crossed creases 1/4", two.crossed.value(), 0.25);
  check.near("a chart of 2 squares: boundary precision 5/6", two.precision.value(), 5. / 6.);
  check.near("a chart of 2 squares: matched area (198 + 1) / 200", two.matched, 199. / 200.);

  const Fine_feature_scores three = fine_feature_scores(
      mesh, reference,
      grid_labels([](std::size_t i, std::size_t j) { return i >= 3 && i <= 5 && j == 4; }));
  check.near("a chart of 3 squares: small-feature recall (IoU 1/3)", three.recall.value(), 0.);

  // The reference plus a cut along x = 15: 10 more boundary edges, none near the square.
  const Fine_feature_scores cut = fine_feature_scores(
      mesh, reference, grid_labels([](std::size_t i, std::size_t j) -> std::size_t {
        return i == 3 && j == 4 ? 1 : i >= 15 ? 2 : 0;
      }));
  check.near("reference and a far cut: boundary precision 4/14", cut.precision.value(), 4. / 14.);
  check.near("reference and a far cut: crossed creases", cut.crossed.value(), 0.);
  check.near("reference and a far cut: matched area (149 + 1) / 200", cut.matched, 150. / 200.);
  check.equal("reference and a far cut: charts", cut.charts, 3);

  // Tiny patches: left half 0, right half 2; square (3, 4) inside the left half, square (10, 4)
  // on the right with one side on the left half and three on the right, square (9, 4) the
  // other way round. Each joins the half it shares the longer boundary with.
  const auto halves = grid_labels([](std::size_t i, std::size_t j) -> std::size_t {
    if (j == 4 && (i == 3 || i == 9 || i == 10))
      return 10 + i;
    return i < 10 ? 0 : 2;
  });
  const auto merged = merge_tiny_patches(mesh, halves, 3, 0);
  const auto expected = grid_labels([](std::size_t i, std::size_t) { return i < 10 ? 0 : 1; });
  check.that("tiny patches join the neighbour of the longest boundary", merged == expected);
  check.that("a patch of 2 faces stays when the least is 2 faces",
             merge_tiny_patches(mesh, reference, 2, 0) == reference);
  check.that("a patch of 1/200 of the area joins when the least share is 1/100",
             merge_tiny_patches(mesh, reference, 0, 0.01) ==
                 grid_labels([](std::size_t, std::size_t) { return 0; }));
}

// A plate 40 x 30 x 5 with one hole, its corners cut: rounds are tangent to the sides (one
// wall patch), chamfers meet them at 45 degrees (every wall its own patch).
Labeled_mesh plate(Corner::Kind kind) {
  Builder b(Tessellation::fine, 0);
  std::vector<Corner> corners;
  for (const auto &[x, y] : {std::pair{0., 0.}, {40., 0.}, {40., 30.}, {0., 30.}})
    corners.push_back({Point_2(x, y), kind, 5});
  const Path outline = cut_corners(corners, true);
  const Path hole = circle(Point_2(20, 15), 4);
  b.horizontal_face(b.new_face(), {b.loop_points(outline), b.loop_points(hole)}, 0, false);
  b.horizontal_face(b.new_face(), {b.loop_points(outline), b.loop_points(hole)}, 5, true);
  for (const Piece &piece : outline)
    b.wall(b.new_face(), b.points_of(piece), 0, 5, true);
  b.wall(b.new_face(), b.points_of(hole.front()), 0, 5, false);
  return labeled_mesh_of(b.take());
}

// The densified faces whose centroid lies nearest to a triangle of the fine tessellation
// with another label, unless the two construction faces are tangent there (a centroid near a
// tangent boundary may lie nearer to the other side's facets).
std::size_t faces_off_their_face(const Labeled_mesh &fine, const Labeled_mesh &dense) {
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<msseg_tool::Kernel, Primitive>>;
  const Tree tree(faces(fine.mesh).first, faces(fine.mesh).second, fine.mesh);
  const std::vector<std::size_t> joined = tangent_patches(fine, 25);
  std::map<std::size_t, std::size_t> group; // construction face -> its tangent group
  for (auto f : faces(fine.mesh))
    group[fine.label[std::size_t(f)]] = joined[std::size_t(f)];
  std::size_t off = 0;
  for (auto f : faces(dense.mesh)) {
    const auto h = halfedge(f, dense.mesh);
    const Point centroid = CGAL::centroid(
        dense.mesh.point(source(h, dense.mesh)), dense.mesh.point(target(h, dense.mesh)),
        dense.mesh.point(target(next(h, dense.mesh), dense.mesh)));
    const auto nearest = tree.closest_point_and_primitive(centroid).second;
    off += group[fine.label[std::size_t(nearest)]] != group[dense.label[std::size_t(f)]];
  }
  return off;
}

void check_parts(Checker &check, const Options &options) {
  for (const auto kind : {Corner::round, Corner::chamfer}) {
    const std::string name = kind == Corner::round ? "rounded" : "chamfered";
    const Labeled_mesh p = plate(kind);
    const double area = 40 * 30 - (4 - CGAL_PI) * (kind == Corner::round ? 25 : 0) -
                        (kind == Corner::chamfer ? 4 * 12.5 : 0);
    check.equal("a " + name + " plate: construction faces",
                *std::max_element(p.label.begin(), p.label.end()) + 1, 11);
    const auto patches = tangent_patches(p, 25);
    check.equal("a " + name + " plate: reference patches",
                *std::max_element(patches.begin(), patches.end()) + 1,
                kind == Corner::round ? 4 : 11);
    // The outline's rounds are divided a degree per step, the hole likewise: the volume is
    // that of the faceted shape, within its chord error.
    check.near("a " + name + " plate: volume (polygonal arcs, to 0.1 %)",
               PMP::volume(p.mesh) / (5 * (area - CGAL_PI * 16)), 1., 1e-3);
  }

  // A cylinder r = 10, h = 20 in n = 40 steps: a prism over the regular 40-gon.
  {
    Builder b(Tessellation::cad_export, 0.1);
    b.revolve(cut_corners({{Point_2(0, 0)}, {Point_2(10, 0)}, {Point_2(10, 20)}, {Point_2(0, 20)}},
                          false),
              40);
    const Labeled_mesh cylinder = labeled_mesh_of(b.take());
    check.equal("a revolved cylinder: construction faces (2 disks, 1 side)",
                *std::max_element(cylinder.label.begin(), cylinder.label.end()) + 1, 3);
    check.near("a revolved cylinder: volume of the 40-gon prism", PMP::volume(cylinder.mesh),
               20 * 20 * 100 * std::sin(2 * CGAL_PI / 40), 1e-9);
    check.equal("a revolved cylinder: side triangles, two per step",
                std::size_t(std::count(cylinder.label.begin(), cylinder.label.end(), 1)), 80);
  }
  {
    Builder b(Tessellation::cad_export, 0.05);
    check.equal("CAD export: a circle of radius 1 at least 16 segments",
                b.divisions(1, 2 * CGAL_PI), 16);
    check.equal("CAD export: a circle of radius 1000 at most 48 segments",
                b.divisions(1000, 2 * CGAL_PI), 48);
    // pi / acos(1 - 0.05 / 10) = 31.4: 32 segments.
    check.equal("CAD export: radius 10, tolerance 0.05", b.divisions(10, 2 * CGAL_PI), 32);
    check.equal("fine: a quarter circle in degrees",
                Builder(Tessellation::fine, 0).divisions(3, CGAL_PI / 2), 90);
  }

  // Every generated part, in both tessellations: closed (labeled_mesh_of checks), outward
  // (positive volume), free of self-intersections, the same construction faces, each with
  // triangles; its densified form keeps every face.
  const std::size_t parts = options.quick ? 2 : options.parts;
  for (const std::string kind : {"turned", "prismatic"})
    for (std::size_t i = 0; i < parts; ++i) {
      const std::string name = kind + " " + std::to_string(i);
      try {
        const Generated_part fine = kind == "turned"
                                        ? turned_part(unsigned(i), Tessellation::fine)
                                        : prismatic_part(unsigned(i), Tessellation::fine);
        const Generated_part cad = kind == "turned"
                                       ? turned_part(unsigned(i), Tessellation::cad_export)
                                       : prismatic_part(unsigned(i), Tessellation::cad_export);
        const Labeled_mesh f = labeled_mesh_of(fine.soup), c = labeled_mesh_of(cad.soup);
        const std::set<std::size_t> f_faces(f.label.begin(), f.label.end()),
            c_faces(c.label.begin(), c.label.end());
        const bool sound = PMP::volume(f.mesh) > 0 && PMP::volume(c.mesh) > 0 &&
                           !PMP::does_self_intersect(f.mesh) && !PMP::does_self_intersect(c.mesh);
        const bool same_faces = fine.soup.faces == cad.soup.faces &&
                                f_faces.size() == fine.soup.faces &&
                                c_faces.size() == cad.soup.faces;
        check.that(name + " (" + fine.description + "): closed, outward, no self-intersection, " +
                       std::to_string(fine.soup.faces) + " faces in both tessellations",
                   sound && same_faces);
        // Creases turn by 30 degrees or more, tangent joins and facets of smooth faces (16
        // segments a circle at least) by 22.5 degrees or less: the 25-degree crease patches of
        // a clean CAD export are its reference, exactly.
        check.near(name + " CAD export: its crease patches are its reference (matched area)",
                   matched_area(c.mesh, tangent_patches(c, 25), crease_patches(c.mesh, 25)), 1.);
        if (i == 0) {
          const Labeled_mesh dense = densify(f, fine.densified_faces);
          const std::set<std::size_t> d_faces(dense.label.begin(), dense.label.end());
          const double ratio = double(num_faces(dense.mesh)) / double(fine.densified_faces);
          check.that(name + " densified: every face kept, " +
                         std::to_string(num_faces(dense.mesh)) + " faces for " +
                         std::to_string(fine.densified_faces) + " asked",
                     d_faces.size() == fine.soup.faces && ratio > 0.7 && ratio < 1.4 &&
                         !PMP::does_self_intersect(dense.mesh));
          check.equal(name + " densified: faces off their construction face",
                      faces_off_their_face(f, dense), 0);
        }
      } catch (const std::exception &e) {
        check.that(name + " builds", false, e.what());
      }
    }
}

} // namespace

int run_self_test(std::ostream &out, const Options &options) {
  Checker check(out);
  check_measures(check);
  check_parts(check, options);
  out << (check.failures() == 0
              ? "self-test: all checks passed\n"
              : "self-test: " + std::to_string(check.failures()) + " checks FAILED\n");
  return check.failures();
}

} // namespace quality
