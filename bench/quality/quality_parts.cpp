// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "quality_part_builder.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/pending/disjoint_sets.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <list>
#include <map>
#include <numeric>
#include <optional>
#include <set>

namespace quality {

namespace PMP = CGAL::Polygon_mesh_processing;

namespace parts {

namespace {

Vector_2 unit(const Vector_2 &v) {
  return v / std::sqrt(v.squared_length());
}

double cross(const Vector_2 &a, const Vector_2 &b) {
  return a.x() * b.y() - a.y() * b.x();
}

Piece segment(const Point_2 &a, const Point_2 &b) {
  Piece piece;
  piece.start = a;
  piece.end = b;
  return piece;
}

// Where the sides meet a corner once it is cut, and the piece that replaces it.
struct Cut {
  Point_2 in, out; // the end of the incoming side, the start of the outgoing one
  double in_trim = 0, out_trim = 0;
  bool has_piece = false;
  Piece piece;
};

Cut cut_of(const Point_2 &before, const Corner &corner, const Point_2 &after) {
  Cut cut;
  cut.in = cut.out = corner.point;
  if (corner.kind == Corner::sharp)
    return cut;
  const Vector_2 d_in = unit(corner.point - before), d_out = unit(after - corner.point);
  const double turn = std::acos(std::clamp(d_in * d_out, -1., 1.));
  const double trim =
      corner.kind == Corner::chamfer ? corner.size : corner.size * std::tan(turn / 2);
  cut.in_trim = cut.out_trim = trim;
  cut.in = corner.point - trim * d_in;
  cut.out = corner.point + trim * d_out;
  cut.has_piece = true;
  cut.piece = segment(cut.in, cut.out);
  if (corner.kind == Corner::round) {
    const bool left = cross(d_in, d_out) > 0;
    const Vector_2 to_center = left ? Vector_2(-d_in.y(), d_in.x()) : Vector_2(d_in.y(), -d_in.x());
    cut.piece.is_arc = true;
    cut.piece.radius = corner.size;
    cut.piece.center = cut.in + corner.size * to_center;
    cut.piece.start_angle =
        std::atan2(cut.in.y() - cut.piece.center.y(), cut.in.x() - cut.piece.center.x());
    cut.piece.sweep = left ? turn : -turn;
  }
  return cut;
}

// The constrained Delaunay triangulation of a planar face: vertices carry the builder's
// indices, faces their nesting depth inside the constraints (odd = inside the face).
using Kernel_2 = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vertex_base = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Kernel_2>;
using Face_info_base = CGAL::Triangulation_face_base_with_info_2<int, Kernel_2>;
using Face_base = CGAL::Constrained_triangulation_face_base_2<Kernel_2, Face_info_base>;
using Tds = CGAL::Triangulation_data_structure_2<Vertex_base, Face_base>;
using Cdt =
    CGAL::Constrained_Delaunay_triangulation_2<Kernel_2, Tds, CGAL::No_constraint_intersection_tag>;

// Nesting depth by flood fill from the infinite face, one more across each constraint (the
// domain marking of CGAL's "polygonal domain" example).
void mark_nesting(Cdt &cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
    f->info() = -1;
  std::list<Cdt::Edge> border;
  auto fill = [&](Cdt::Face_handle start, int depth) {
    std::list<Cdt::Face_handle> queue{start};
    while (!queue.empty()) {
      const Cdt::Face_handle f = queue.front();
      queue.pop_front();
      if (f->info() != -1)
        continue;
      f->info() = depth;
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle n = f->neighbor(i);
        if (n->info() != -1)
          continue;
        if (cdt.is_constrained(Cdt::Edge(f, i)))
          border.emplace_back(f, i);
        else
          queue.push_back(n);
      }
    }
  };
  fill(cdt.infinite_face(), 0);
  while (!border.empty()) {
    const Cdt::Edge e = border.front();
    border.pop_front();
    const Cdt::Face_handle n = e.first->neighbor(e.second);
    if (n->info() == -1)
      fill(n, e.first->info() + 1);
  }
}

} // namespace

Path cut_corners(const std::vector<Corner> &corners, bool closed) {
  const std::size_t m = corners.size();
  if (m < 2 || (closed && m < 3))
    throw std::logic_error("cut_corners: too few corners");
  std::vector<Cut> cuts(m);
  for (std::size_t i = 0; i < m; ++i) {
    const bool end_point = !closed && (i == 0 || i + 1 == m);
    if (end_point) {
      cuts[i].in = cuts[i].out = corners[i].point;
      continue;
    }
    cuts[i] = cut_of(corners[(i + m - 1) % m].point, corners[i], corners[(i + 1) % m].point);
  }
  Path path;
  const std::size_t sides = closed ? m : m - 1;
  for (std::size_t i = 0; i < sides; ++i) {
    if (cuts[i].has_piece)
      path.push_back(cuts[i].piece);
    const std::size_t j = (i + 1) % m;
    const double length = std::sqrt((corners[j].point - corners[i].point).squared_length());
    if (length - cuts[i].out_trim - cuts[j].in_trim < shortest_side)
      throw Cuts_do_not_fit("cut_corners: the cuts leave a side too short");
    path.push_back(segment(cuts[i].out, cuts[j].in));
  }
  return path;
}

Path circle(const Point_2 &center, double radius) {
  Piece piece;
  piece.is_arc = true;
  piece.center = center;
  piece.radius = radius;
  piece.start_angle = 0;
  piece.sweep = 2 * CGAL_PI;
  piece.start = piece.end = Point_2(center.x() + radius, center.y());
  return {piece};
}

std::vector<Corner> scaled_cuts(std::vector<Corner> corners, double factor) {
  for (Corner &c : corners) {
    c.size *= factor;
    if (c.size < 0.3)
      c.kind = Corner::sharp;
  }
  return corners;
}

Builder::Builder(Tessellation tessellation, double chord_tolerance)
    : tessellation_(tessellation), chord_tolerance_(chord_tolerance) {}

std::size_t Builder::divisions(double radius, double sweep) const {
  const double turn = std::abs(sweep);
  if (tessellation_ == Tessellation::fine)
    return std::max<std::size_t>(1, std::size_t(std::ceil(turn / (CGAL_PI / 180) - 1e-9)));
  // A chord of angle a lies radius (1 - cos(a / 2)) from its arc.
  double per_circle = 48;
  if (chord_tolerance_ < radius)
    per_circle = std::ceil(CGAL_PI / std::acos(1 - chord_tolerance_ / radius) - 1e-9);
  per_circle = std::clamp(per_circle, 16., 48.);
  return std::max<std::size_t>(1, std::size_t(std::ceil(per_circle * turn / (2 * CGAL_PI) - 1e-9)));
}

std::vector<Point_2> Builder::points_of(const Piece &piece) const {
  if (!piece.is_arc)
    return {piece.start, piece.end};
  const std::size_t m = divisions(piece.radius, piece.sweep);
  std::vector<Point_2> points{piece.start};
  for (std::size_t j = 1; j < m; ++j) {
    const double a = piece.start_angle + piece.sweep * double(j) / double(m);
    points.emplace_back(piece.center.x() + piece.radius * std::cos(a),
                        piece.center.y() + piece.radius * std::sin(a));
  }
  points.push_back(piece.end);
  return points;
}

std::vector<Point_2> Builder::loop_points(const Path &path) const {
  std::vector<Point_2> loop;
  for (const Piece &piece : path) {
    const std::vector<Point_2> points = points_of(piece);
    loop.insert(loop.end(), points.begin() + (loop.empty() ? 0 : 1), points.end());
  }
  if (loop.size() > 1 && loop.front() == loop.back())
    loop.pop_back();
  return loop;
}

std::size_t Builder::vertex(const Point &p) {
  // + 0. turns -0. into 0., so that both name one vertex.
  const std::array<double, 3> key = {p.x() + 0., p.y() + 0., p.z() + 0.};
  const auto inserted = index_.emplace(key, soup_.soup.points.size());
  if (inserted.second)
    soup_.soup.points.push_back(p);
  return inserted.first->second;
}

void Builder::triangle(std::size_t a, std::size_t b, std::size_t c, std::size_t face,
                       const Vector &outward) {
  if (a == b || b == c || a == c)
    throw std::logic_error("Builder::triangle: a degenerate triangle");
  const auto &p = soup_.soup.points;
  const Vector normal = CGAL::cross_product(p[b] - p[a], p[c] - p[a]);
  if (normal * outward < 0)
    std::swap(b, c);
  soup_.soup.triangles.push_back({a, b, c});
  soup_.face.push_back(face);
}

void Builder::horizontal_face(std::size_t face, const std::vector<std::vector<Point_2>> &loops,
                              double z, bool up) {
  Cdt cdt;
  for (const auto &loop : loops) {
    std::vector<Cdt::Vertex_handle> handles;
    for (const Point_2 &p : loop) {
      const Cdt::Vertex_handle h = cdt.insert(Kernel_2::Point_2(p.x(), p.y()));
      h->info() = vertex(Point(p.x(), p.y(), z));
      handles.push_back(h);
    }
    for (std::size_t i = 0; i < handles.size(); ++i)
      cdt.insert_constraint(handles[i], handles[(i + 1) % handles.size()]);
  }
  mark_nesting(cdt);
  const Vector normal(0, 0, up ? 1 : -1);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info() % 2 == 1)
      triangle(f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info(), face, normal);
}

void Builder::wall(std::size_t face, const std::vector<Point_2> &line, double z0, double z1,
                   bool outward_right) {
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Point_2 &p = line[i], &q = line[i + 1];
    const Vector right(q.y() - p.y(), p.x() - q.x(), 0);
    const Vector outward = outward_right ? right : -right;
    const std::size_t a = vertex(Point(p.x(), p.y(), z0)), b = vertex(Point(q.x(), q.y(), z0)),
                      c = vertex(Point(q.x(), q.y(), z1)), d = vertex(Point(p.x(), p.y(), z1));
    triangle(a, b, c, face, outward);
    triangle(a, c, d, face, outward);
  }
}

Point Builder::circle_point(const Point_2 &profile, std::size_t k, std::size_t around) const {
  auto &table = unit_circle_[around];
  if (table.empty())
    for (std::size_t j = 0; j < around; ++j) {
      const double a = 2 * CGAL_PI * double(j) / double(around);
      table.emplace_back(std::cos(a), std::sin(a));
    }
  const auto &[c, s] = table[k % around];
  return Point(profile.x() * c, profile.x() * s, profile.y());
}

void Builder::revolve(const Path &path, std::size_t around) {
  for (const Piece &piece : path) {
    const std::vector<Point_2> points = points_of(piece);
    if (std::all_of(points.begin(), points.end(), [](const Point_2 &p) { return p.x() == 0; }))
      continue; // on the axis
    const std::size_t face = new_face();
    if (!piece.is_arc && piece.start.y() == piece.end.y()) {
      // A disk or a ring: its one or two circles bound a planar face.
      std::vector<std::vector<Point_2>> loops;
      for (double r :
           {std::max(piece.start.x(), piece.end.x()), std::min(piece.start.x(), piece.end.x())}) {
        if (r == 0)
          continue;
        std::vector<Point_2> loop;
        for (std::size_t k = 0; k < around; ++k) {
          const Point p = circle_point(Point_2(r, piece.start.y()), k, around);
          loop.emplace_back(p.x(), p.y());
        }
        loops.push_back(loop);
      }
      // Material on the left: going towards the axis, the face looks up.
      horizontal_face(face, loops, piece.start.y(), piece.end.x() < piece.start.x());
      continue;
    }
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const Point_2 &a = points[i], &b = points[i + 1];
      const double n_r = b.y() - a.y(), n_z = a.x() - b.x(); // the profile's outward normal
      for (std::size_t k = 0; k < around; ++k) {
        const double middle = 2 * CGAL_PI * (double(k) + 0.5) / double(around);
        const Vector outward(n_r * std::cos(middle), n_r * std::sin(middle), n_z);
        const std::size_t a0 = vertex(circle_point(a, k, around)),
                          a1 = vertex(circle_point(a, k + 1, around)),
                          b0 = vertex(circle_point(b, k, around)),
                          b1 = vertex(circle_point(b, k + 1, around));
        if (a.x() == 0) {
          triangle(a0, b0, b1, face, outward);
        } else if (b.x() == 0) {
          triangle(a0, a1, b0, face, outward);
        } else {
          triangle(a0, a1, b1, face, outward);
          triangle(a0, b1, b0, face, outward);
        }
      }
    }
  }
}

} // namespace parts

Labeled_mesh labeled_mesh_of(const Labeled_soup &soup) {
  Labeled_mesh out;
  out.mesh = mesh_of(soup.soup);
  if (num_faces(out.mesh) != soup.soup.triangles.size() || !CGAL::is_closed(out.mesh))
    throw std::logic_error("labeled_mesh_of: the part is not a closed manifold surface");
  out.label = soup.face;
  return out;
}

Labeled_mesh densify(const Labeled_mesh &part, std::size_t target_faces) {
  Labeled_mesh out;
  out.mesh = part.mesh;
  Mesh &mesh = out.mesh;
  auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
  for (auto f : faces(mesh))
    patch[f] = part.label[std::size_t(f)];
  auto constrained = mesh.add_property_map<Mesh::Edge_index, bool>("e:constrained", false).first;
  std::vector<int> constrained_edges_at(num_vertices(mesh), 0);
  for (auto e : edges(mesh)) {
    const auto h = halfedge(e, mesh);
    if (patch[face(h, mesh)] != patch[face(opposite(h, mesh), mesh)]) {
      constrained[e] = true;
      ++constrained_edges_at[std::size_t(source(h, mesh))];
      ++constrained_edges_at[std::size_t(target(h, mesh))];
    }
  }
  // Where three patches meet (or a boundary ends), the vertex is a corner and stays.
  auto corner = mesh.add_property_map<Mesh::Vertex_index, bool>("v:corner", false).first;
  for (auto v : vertices(mesh))
    corner[v] =
        constrained_edges_at[std::size_t(v)] != 0 && constrained_edges_at[std::size_t(v)] != 2;
  // An equilateral triangle of edge L has area sqrt(3)/4 L^2. The remesher's edges fall
  // between 4/5 and 4/3 of the length asked, mostly on the short side: on the 48 generated
  // parts it made 1.13 to 1.47 times (1.23 on average) the faces the area gives, so it is asked
  // for that many fewer.
  const double surplus = 1.23;
  const double length =
      std::sqrt(4 * PMP::area(mesh) * surplus / (std::sqrt(3.) * double(target_faces)));
  PMP::isotropic_remeshing(faces(mesh), length, mesh,
                           CGAL::parameters::number_of_iterations(3)
                               .face_patch_map(patch)
                               .edge_is_constrained_map(constrained)
                               .vertex_is_constrained_map(corner));
  mesh.collect_garbage();
  out.label.resize(num_faces(mesh));
  for (auto f : faces(mesh))
    out.label[std::size_t(f)] = patch[f];
  mesh.remove_property_map(patch);
  mesh.remove_property_map(constrained);
  mesh.remove_property_map(corner);
  return out;
}

std::vector<std::size_t> compact_labels(const std::vector<std::size_t> &labels) {
  std::map<std::size_t, std::size_t> renumbered;
  std::vector<std::size_t> out;
  out.reserve(labels.size());
  for (std::size_t l : labels)
    out.push_back(renumbered.emplace(l, renumbered.size()).first->second);
  return out;
}

std::vector<std::size_t> tangent_patches(const Labeled_mesh &part, double angle_degrees) {
  const Mesh &mesh = part.mesh;
  const std::size_t faces_count =
      part.label.empty() ? 0 : *std::max_element(part.label.begin(), part.label.end()) + 1;
  // Each shared boundary's length and its turn times length, summed over its edges.
  std::map<std::pair<std::size_t, std::size_t>, std::pair<double, double>> boundary;
  for (auto e : edges(mesh)) {
    const auto h = halfedge(e, mesh);
    const auto f = face(h, mesh), g = face(opposite(h, mesh), mesh);
    const std::size_t a = part.label[std::size_t(f)], b = part.label[std::size_t(g)];
    if (a == b)
      continue;
    const double cosine =
        std::clamp(PMP::compute_face_normal(f, mesh) * PMP::compute_face_normal(g, mesh), -1., 1.);
    const double length = PMP::edge_length(e, mesh);
    auto &[total, turned] = boundary[std::minmax(a, b)];
    total += length;
    turned += length * std::acos(cosine) * 180 / CGAL_PI;
  }
  std::vector<std::size_t> rank(faces_count), parent(faces_count);
  const auto rank_map =
      boost::make_iterator_property_map(rank.begin(), boost::identity_property_map());
  const auto parent_map =
      boost::make_iterator_property_map(parent.begin(), boost::identity_property_map());
  boost::disjoint_sets<decltype(rank_map), decltype(parent_map)> sets(rank_map, parent_map);
  for (std::size_t i = 0; i < faces_count; ++i)
    sets.make_set(i);
  for (const auto &[pair, sums] : boundary)
    if (sums.second < angle_degrees * sums.first)
      sets.union_set(pair.first, pair.second);
  std::vector<std::size_t> root;
  root.reserve(part.label.size());
  for (std::size_t l : part.label)
    root.push_back(sets.find_set(l));
  return compact_labels(root);
}

std::vector<std::size_t> merge_tiny_patches(const Mesh &mesh, std::vector<std::size_t> labels,
                                            std::size_t least_faces, double least_share) {
  std::vector<double> face_area(num_faces(mesh));
  double total = 0;
  for (auto f : faces(mesh))
    total += face_area[std::size_t(f)] = PMP::face_area(f, mesh);
  std::set<std::size_t> isolated; // tiny patches with no neighbour
  for (;;) {
    std::map<std::size_t, std::pair<double, std::size_t>> size; // area, faces
    for (auto f : faces(mesh)) {
      auto &s = size[labels[std::size_t(f)]];
      s.first += face_area[std::size_t(f)];
      ++s.second;
    }
    if (size.size() < 2)
      break;
    // The smallest tiny patch by area (then label).
    std::optional<std::size_t> tiny;
    for (const auto &[label, s] : size)
      if ((s.second < least_faces || s.first < least_share * total) && !isolated.count(label) &&
          (!tiny || s.first < size[*tiny].first))
        tiny = label;
    if (!tiny)
      break;
    std::map<std::size_t, double> shared;
    for (auto e : edges(mesh)) {
      const auto h = halfedge(e, mesh);
      if (CGAL::is_border(e, mesh))
        continue;
      const std::size_t a = labels[std::size_t(face(h, mesh))],
                        b = labels[std::size_t(face(opposite(h, mesh), mesh))];
      if (a != b && (a == *tiny || b == *tiny))
        shared[a == *tiny ? b : a] += PMP::edge_length(e, mesh);
    }
    if (shared.empty()) {
      isolated.insert(*tiny);
      continue;
    }
    const std::size_t into =
        std::max_element(shared.begin(), shared.end(), [](const auto &x, const auto &y) {
          return x.second < y.second;
        })->first;
    for (std::size_t &l : labels)
      if (l == *tiny)
        l = into;
  }
  return compact_labels(labels);
}

} // namespace quality
