// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_GRID_CELLS_H
#define MSSEG_INTERNAL_GRID_CELLS_H

#include <msseg/internal/concurrency.h>
#include <msseg/internal/face_data.h>

#include <Eigen/Geometry>
#include <boost/range/iterator_range.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace msseg {
namespace internal {

/// Points sorted by the cell of a cubic grid that holds them: the non-empty cells in the
/// order of their integer coordinates (x, then y, then z), and each cell's points by
/// increasing index. Cells have the side asked for however far apart the points lie: a stray
/// point far from the rest adds a cell, and does not widen every other.
class Grid_cells {
public:
  using Cell = std::array<std::int64_t, 3>;

  /// sorts the points `point_of(i)`, i in [0, n), for which `skip(i)` is false into cells of
  /// side `cell_side`; sorts on several threads under `CGAL::Parallel_tag`.
  template <class ConcurrencyTag, class PointOf, class Skip>
  Grid_cells(std::size_t n, PointOf point_of, double cell_side, Skip skip, ConcurrencyTag)
      : side_(cell_side) {
    Eigen::AlignedBox3d box;
    for (std::size_t i = 0; i < n; ++i)
      if (!skip(i))
        box.extend(point_of(i));
    lo_ = box.isEmpty() ? Vector3::Zero() : box.min();
    std::vector<std::pair<Cell, std::uint32_t>> keyed;
    keyed.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i)
      if (!skip(i))
        keyed.emplace_back(cell_of(point_of(i)), i);
    // The pairs are distinct, so any sort gives this one order.
    internal::sort<ConcurrencyTag>(keyed.begin(), keyed.end());
    points_.reserve(keyed.size());
    for (std::size_t k = 0; k < keyed.size(); ++k) {
      if (k == 0 || keyed[k].first != keyed[k - 1].first) {
        start_.push_back(points_.size());
        cell_.push_back(keyed[k].first);
      }
      points_.push_back(keyed[k].second);
    }
    start_.push_back(points_.size());
  }

  /// the number of non-empty cells.
  std::size_t size() const { return cell_.size(); }
  /// the side of the cells.
  double side() const { return side_; }
  /// the points of cell `c`, by increasing index.
  boost::iterator_range<const std::uint32_t *> points(std::size_t c) const {
    return {points_.data() + start_[c], points_.data() + start_[c + 1]};
  }
  /// every point in cell order: cell `c` holds `sorted_points()[first(c)]` up to, not
  /// including, `sorted_points()[first(c + 1)]`.
  const std::vector<std::uint32_t> &sorted_points() const { return points_; }
  std::size_t first(std::size_t c) const { return start_[c]; }

  /// calls `visit(d)` for every non-empty cell `d` that touches cell `c` (itself included),
  /// by a face, an edge or a corner, in increasing order.
  template <class Visit> void for_each_neighbour(std::size_t c, Visit visit) const {
    const Cell &at = cell_[c];
    // The cells of one x and y are consecutive in the order: one search per column of three.
    for (std::int64_t x = std::max<std::int64_t>(at[0] - 1, 0); x <= at[0] + 1; ++x)
      for (std::int64_t y = std::max<std::int64_t>(at[1] - 1, 0); y <= at[1] + 1; ++y) {
        const Cell low{x, y, std::max<std::int64_t>(at[2] - 1, 0)}, high{x, y, at[2] + 1};
        for (auto found = std::lower_bound(cell_.begin(), cell_.end(), low);
             found != cell_.end() && *found <= high; ++found)
          visit(std::size_t(found - cell_.begin()));
      }
  }

private:
  // Coordinates are clamped to 2^62, beyond which no double-precision mesh has cells to tell
  // apart; a non-finite quotient (a zero side) lands there too.
  Cell cell_of(const Vector3 &p) const {
    constexpr double last = 4611686018427387904.; // 2^62
    Cell cell;
    for (int d = 0; d < 3; ++d) {
      const double at = std::floor((p[d] - lo_[d]) / side_);
      cell[d] = at >= 0 && at < last ? std::int64_t(at) : std::int64_t(last);
    }
    return cell;
  }

  double side_;
  Vector3 lo_;
  std::vector<Cell> cell_; // the non-empty cells, increasing
  std::vector<std::uint32_t> points_;
  std::vector<std::size_t> start_; // cell c holds points_[start_[c], start_[c + 1])
};

} // namespace internal
} // namespace msseg

#endif
