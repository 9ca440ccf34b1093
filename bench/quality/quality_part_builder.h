// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// What the part generators build with: planar paths whose pieces (segments and arcs) are the
// construction faces, and a builder that revolves or extrudes them into labelled triangles.
#ifndef MSSEG_BENCH_QUALITY_PART_BUILDER_H
#define MSSEG_BENCH_QUALITY_PART_BUILDER_H

#include "quality_parts.h"

#include <array>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <vector>

namespace quality {
namespace parts {

using Point_2 = msseg_tool::Kernel::Point_2;
using Vector_2 = msseg_tool::Kernel::Vector_2;

/// A piece of a planar path: a segment from `start` to `end`, or an arc of the circle of
/// `center` and `radius` from `start` (at `start_angle`) turning by `sweep` radians
/// (counter-clockwise if positive) to `end`. Consecutive pieces share their end points exactly.
struct Piece {
  Point_2 start, end;
  bool is_arc = false;
  Point_2 center;
  double radius = 0, start_angle = 0, sweep = 0;
};

using Path = std::vector<Piece>;

/// A corner of a polyline and how it is cut: a chamfer of `size` along both sides, or a round
/// of radius `size` tangent to both sides.
struct Corner {
  enum Kind { sharp, chamfer, round };
  Point_2 point;
  Kind kind = sharp;
  double size = 0;
};

/// thrown by `cut_corners` when the cuts at both ends of a side leave less than `shortest_side`.
struct Cuts_do_not_fit : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// the shortest side a cut may leave.
constexpr double shortest_side = 0.4;

/// the path along `corners`, each chamfer or round replacing its corner. A closed path joins the
/// last corner to the first; an open one starts and ends at sharp end points.
Path cut_corners(const std::vector<Corner> &corners, bool closed);

/// the full circle of `center` and `radius` as one piece, starting at angle 0.
Path circle(const Point_2 &center, double radius);

/// `corners` with every cut scaled by `factor` (cuts under 0.3 become sharp).
std::vector<Corner> scaled_cuts(std::vector<Corner> corners, double factor);

/// Builds a labelled triangle soup, one construction face at a time.
class Builder {
public:
  Builder(Tessellation tessellation, double chord_tolerance);

  /// a new construction face; its triangles are added with its number.
  std::size_t new_face() { return soup_.faces++; }

  /// the segments an arc of `radius` turning by `sweep` is divided into: a degree each when
  /// fine, else from the chord tolerance (16 to 48 per full circle).
  std::size_t divisions(double radius, double sweep) const;

  /// the points along `piece`, its end points exact.
  std::vector<Point_2> points_of(const Piece &piece) const;
  /// the points along a closed path, the first not repeated at the end.
  std::vector<Point_2> loop_points(const Path &path) const;

  /// the index of point `p`, shared by every face that names the same coordinates.
  std::size_t vertex(const Point &p);

  /// adds triangle (a, b, c) to `face`, turned so that its normal points along `outward`.
  void triangle(std::size_t a, std::size_t b, std::size_t c, std::size_t face,
                const Vector &outward);

  /// a planar face at height `z` bounded by `loops` (the outer one and its holes, in any order
  /// and orientation), triangulated by CGAL's constrained Delaunay triangulation with no
  /// interior point, its normal up or down.
  void horizontal_face(std::size_t face, const std::vector<std::vector<Point_2>> &loops, double z,
                       bool up);

  /// the vertical wall over the points `line` from height `z0` to `z1`, one face; its normal is
  /// the right-hand normal of the line's direction, or the left-hand one if not `outward_right`.
  void wall(std::size_t face, const std::vector<Point_2> &line, double z0, double z1,
            bool outward_right);

  /// revolves the profile `path` (x = radius, y = height; counter-clockwise around the solid's
  /// half-section, so that the material lies on its left) about the z axis in `around` steps;
  /// every piece is one face (pieces on the axis are skipped).
  void revolve(const Path &path, std::size_t around);

  Labeled_soup take() { return std::move(soup_); }

private:
  Point circle_point(const Point_2 &profile, std::size_t k, std::size_t around) const;

  Tessellation tessellation_;
  double chord_tolerance_;
  Labeled_soup soup_;
  std::map<std::array<double, 3>, std::size_t> index_;
  mutable std::map<std::size_t, std::vector<std::pair<double, double>>> unit_circle_;
};

} // namespace parts
} // namespace quality

#endif
