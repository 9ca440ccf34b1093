// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_WINDOW_GROUPS_H
#define MSSEG_INTERNAL_WINDOW_GROUPS_H

#include <msseg/internal/concurrency.h>
#include <msseg/internal/face_data.h>

#include <Eigen/Geometry>
#include <boost/range/iterator_range.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace msseg {
namespace internal {

/// The non-degenerate faces, grouped by the cell of a cubic grid that holds their centroid,
/// so that the faces of a group can share one k-d tree query.
class Window_groups {
public:
  /// the smallest ball around a group's centroids found from their bounding box.
  struct Group {
    Vector3 center;
    double radius;
  };

  std::size_t size() const { return groups_.size(); }
  const Group &group(std::size_t g) const { return groups_[g]; }
  /// the faces of group `g`, by increasing index.
  boost::iterator_range<const std::uint32_t *> faces(std::size_t g) const {
    return {faces_.data() + start_[g], faces_.data() + start_[g + 1]};
  }

  /// groups the faces of `data` by cells of side `cell_side` (enlarged when the mesh would
  /// need more than 2^21 cells along an axis), sorting on several threads under
  /// `CGAL::Parallel_tag`.
  template <class ConcurrencyTag>
  Window_groups(const Face_data &data, double cell_side, ConcurrencyTag) {
    Eigen::AlignedBox3d box;
    for (std::size_t i = 0; i < data.size(); ++i)
      if (!data.degenerate[i])
        box.extend(data.centroid[i]);
    const Vector3 lo = box.min();
    constexpr std::uint64_t cells_per_axis = std::uint64_t(1) << 21;
    const double side = std::max(cell_side, box.sizes().maxCoeff() / double(cells_per_axis - 1));
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
    keyed.reserve(data.size());
    for (std::uint32_t i = 0; i < data.size(); ++i) {
      if (data.degenerate[i])
        continue;
      std::uint64_t key = 0;
      for (int d = 0; d < 3; ++d) {
        const double cell = std::floor((data.centroid[i][d] - lo[d]) / side);
        key = key << 21 | std::min(std::uint64_t(cell), cells_per_axis - 1);
      }
      keyed.emplace_back(key, i);
    }
    // The pairs are distinct, so any sort gives this one order.
    internal::sort<ConcurrencyTag>(keyed.begin(), keyed.end());
    faces_.reserve(keyed.size());
    for (std::size_t k = 0; k < keyed.size(); ++k) {
      if (k == 0 || keyed[k].first != keyed[k - 1].first)
        start_.push_back(faces_.size());
      faces_.push_back(keyed[k].second);
    }
    start_.push_back(faces_.size());
    groups_.resize(start_.size() - 1);
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      Eigen::AlignedBox3d group_box;
      for (std::uint32_t i : faces(g))
        group_box.extend(data.centroid[i]);
      Group &group = groups_[g];
      group.center = group_box.center();
      group.radius = 0;
      for (std::uint32_t i : faces(g))
        group.radius = std::max(group.radius, (data.centroid[i] - group.center).norm());
    }
  }

private:
  std::vector<std::uint32_t> faces_;
  std::vector<std::size_t> start_; // group g is faces_[start_[g], start_[g + 1])
  std::vector<Group> groups_;
};

} // namespace internal
} // namespace msseg

#endif
