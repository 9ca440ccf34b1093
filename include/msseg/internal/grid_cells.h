// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_GRID_CELLS_H
#define MSSEG_INTERNAL_GRID_CELLS_H

#include <msseg/internal/concurrency.h>
#include <msseg/internal/face_data.h>

#include <Eigen/Geometry>
#include <boost/range/iterator_range.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace msseg {
namespace internal {

/// Points sorted by the cell of a cubic grid that holds them: the non-empty cells in the
/// order of their key, and each cell's points by increasing index.
class Grid_cells {
public:
  static constexpr int bits_per_axis = 21;
  static constexpr std::uint64_t cells_per_axis = std::uint64_t(1) << bits_per_axis;

  /// sorts the points `point[i]` for which `skip(i)` is false into cells of side `cell_side`,
  /// enlarged when the points would span more than 2^21 cells along an axis; sorts on several
  /// threads under `CGAL::Parallel_tag`.
  template <class ConcurrencyTag, class Skip>
  Grid_cells(const std::vector<Vector3> &point, double cell_side, Skip skip, ConcurrencyTag) {
    Eigen::AlignedBox3d box;
    for (std::size_t i = 0; i < point.size(); ++i)
      if (!skip(i))
        box.extend(point[i]);
    lo_ = box.isEmpty() ? Vector3::Zero() : box.min();
    side_ = box.isEmpty()
                ? cell_side
                : std::max(cell_side, box.sizes().maxCoeff() / double(cells_per_axis - 1));
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
    keyed.reserve(point.size());
    for (std::uint32_t i = 0; i < point.size(); ++i)
      if (!skip(i))
        keyed.emplace_back(key_of(point[i]), i);
    // The pairs are distinct, so any sort gives this one order.
    internal::sort<ConcurrencyTag>(keyed.begin(), keyed.end());
    points_.reserve(keyed.size());
    for (std::size_t k = 0; k < keyed.size(); ++k) {
      if (k == 0 || keyed[k].first != keyed[k - 1].first) {
        start_.push_back(points_.size());
        key_.push_back(keyed[k].first);
      }
      points_.push_back(keyed[k].second);
    }
    start_.push_back(points_.size());
  }

  /// the number of non-empty cells.
  std::size_t size() const { return key_.size(); }
  /// the side of the cells, at least the one asked for.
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
    const std::uint64_t mask = cells_per_axis - 1;
    const std::uint64_t x = key_[c] >> (2 * bits_per_axis), y = (key_[c] >> bits_per_axis) & mask,
                        z = key_[c] & mask;
    // The cells of one x and y are consecutive keys: one search per column of three.
    const std::uint64_t z_low = z > 0 ? z - 1 : 0, z_high = std::min(z + 1, mask);
    for (std::uint64_t cx = x > 0 ? x - 1 : 0; cx <= std::min(x + 1, mask); ++cx)
      for (std::uint64_t cy = y > 0 ? y - 1 : 0; cy <= std::min(y + 1, mask); ++cy) {
        const std::uint64_t column = (cx << bits_per_axis | cy) << bits_per_axis;
        for (auto found = std::lower_bound(key_.begin(), key_.end(), column | z_low);
             found != key_.end() && *found <= (column | z_high); ++found)
          visit(std::size_t(found - key_.begin()));
      }
  }

private:
  std::uint64_t key_of(const Vector3 &p) const {
    std::uint64_t key = 0;
    for (int d = 0; d < 3; ++d) {
      const double cell = std::floor((p[d] - lo_[d]) / side_);
      key = key << bits_per_axis | std::min(std::uint64_t(cell), cells_per_axis - 1);
    }
    return key;
  }

  Vector3 lo_;
  double side_ = 0;
  std::vector<std::uint64_t> key_; // the non-empty cells' keys, increasing
  std::vector<std::uint32_t> points_;
  std::vector<std::size_t> start_; // cell c holds points_[start_[c], start_[c + 1])
};

} // namespace internal
} // namespace msseg

#endif
