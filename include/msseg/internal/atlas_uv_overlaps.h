// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Overlaps in UV space: pairs of triangles whose interiors meet. Two triangles that only touch
// (along a shared edge, at a shared corner, or across a gutter of zero width) do not overlap.
// Candidates come from CGAL's box intersection; each pair is decided with exact orientation
// tests: two triangles have disjoint interiors exactly when the line through some edge of one
// leaves the other on its closed outer side (the separating axis theorem in the plane).
#ifndef MSSEG_INTERNAL_ATLAS_UV_OVERLAPS_H
#define MSSEG_INTERNAL_ATLAS_UV_OVERLAPS_H

#include <msseg/internal/atlas_triangle_distortion.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>
#include <vector>

namespace msseg {
namespace internal {

struct Uv_triangle {
  std::array<Point2, 3> uv;
  std::size_t chart = 0;
};

/// whether the interiors of `a` and `b`, both of positive area, meet.
inline bool uv_interiors_overlap(const std::array<Point2, 3> &a, const std::array<Point2, 3> &b) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  auto separated_by_an_edge_of = [](const std::array<Point2, 3> &t,
                                    const std::array<Point2, 3> &other) {
    std::array<K::Point_2, 3> p{{{t[0][0], t[0][1]}, {t[1][0], t[1][1]}, {t[2][0], t[2][1]}}};
    if (CGAL::orientation(p[0], p[1], p[2]) == CGAL::NEGATIVE)
      std::swap(p[1], p[2]);
    for (int i = 0; i < 3; ++i) {
      const K::Point_2 &s = p[i], &e = p[(i + 1) % 3];
      bool all_outside = true;
      for (const Point2 &q : other)
        if (CGAL::orientation(s, e, K::Point_2(q[0], q[1])) == CGAL::POSITIVE) {
          all_outside = false;
          break;
        }
      if (all_outside)
        return true;
    }
    return false;
  };
  return !separated_by_an_edge_of(a, b) && !separated_by_an_edge_of(b, a);
}

/// calls `report(i, j)` (i < j) for every pair of triangles of `triangles` whose interiors
/// overlap; triangles of zero area are left out (they are counted as flips elsewhere).
inline void for_each_uv_overlap(const std::vector<Uv_triangle> &triangles,
                                const std::function<void(std::size_t, std::size_t)> &report) {
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
  std::vector<Box> boxes;
  boxes.reserve(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const auto &t = triangles[i].uv;
    if (twice_signed_uv_area(t[0], t[1], t[2]) == 0)
      continue;
    double lo[2], hi[2];
    for (int c = 0; c < 2; ++c) {
      lo[c] = std::min({t[0][c], t[1][c], t[2][c]});
      hi[c] = std::max({t[0][c], t[1][c], t[2][c]});
    }
    boxes.emplace_back(Box(lo, hi, i));
  }
  // Closed boxes (the default): touching triangles become candidates, and the exact test then
  // drops them.
  CGAL::box_self_intersection_d<CGAL::Sequential_tag>(
      boxes.begin(), boxes.end(), [&](const Box &a, const Box &b) {
        const std::size_t i = std::min(a.info(), b.info()), j = std::max(a.info(), b.info());
        if (uv_interiors_overlap(triangles[i].uv, triangles[j].uv))
          report(i, j);
      });
}

} // namespace internal
} // namespace msseg

#endif
