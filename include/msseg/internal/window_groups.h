// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_WINDOW_GROUPS_H
#define MSSEG_INTERNAL_WINDOW_GROUPS_H

#include <msseg/internal/face_data.h>
#include <msseg/internal/grid_cells.h>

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
    return cells_.points(g);
  }

  /// groups the faces of `data` by cells of side `cell_side`, sorting on several threads
  /// under `CGAL::Parallel_tag`.
  template <class ConcurrencyTag>
  Window_groups(const Face_data &data, double cell_side, ConcurrencyTag tag)
      : cells_(
            data.size(), [&](std::size_t i) -> const Vector3 & { return data.centroid[i]; },
            cell_side, [&](std::size_t i) { return bool(data.degenerate[i]); }, tag) {
    groups_.resize(cells_.size());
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
  Grid_cells cells_;
  std::vector<Group> groups_; // one per cell
};

} // namespace internal
} // namespace msseg

#endif
