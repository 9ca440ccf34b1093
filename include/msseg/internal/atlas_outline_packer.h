// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Packing charts by their texels rather than their boxes: the atlas is a grid of texels, and
// each chart, in a given order, goes to the lowest free place (then the leftmost) where its
// texels, grown by the gutter, meet no texel taken before, over four quarter turns; the turn
// whose top is lowest wins. A chart can so settle into a hollow of another, or under its
// overhang. Each row of the atlas keeps, per texel, the run of free texels from it to the
// right, so that a row span of a chart is tested in one look-up and a failed test skips to
// past the texel that blocked it.
#ifndef MSSEG_INTERNAL_ATLAS_OUTLINE_PACKER_H
#define MSSEG_INTERNAL_ATLAS_OUTLINE_PACKER_H

#include <msseg/internal/atlas_chart_raster.h>

#include <algorithm>
#include <climits>
#include <cstddef>
#include <vector>

namespace msseg {
namespace internal {

class Outline_packer {
public:
  /// Where a chart goes: its raster turned by `quarter` quarter turns, its texel (0, 0) at
  /// texel (x, y) of the atlas.
  struct Placement {
    int x = 0, y = 0, quarter = 0;
  };

  /// an atlas of `resolution` x `resolution` texels, `gutter` texels kept free between charts
  /// and along the sides.
  Outline_packer(int resolution, int gutter) : resolution_(resolution), gutter_(gutter) {}

  /// places `rasters` in `order`; returns false when one does not fit.
  bool pack(const std::vector<Chart_raster> &rasters, const std::vector<std::size_t> &order,
            std::vector<Placement> &placed) {
    const std::size_t side = std::size_t(resolution_);
    free_run_.assign(side * side, 0);
    for (int y = 0; y < resolution_; ++y)
      for (int x = 0; x < resolution_; ++x)
        free_run_[y * side + x] = resolution_ - x;
    longest_run_.assign(side, resolution_);
    placed.assign(rasters.size(), Placement());
    for (std::size_t c : order) {
      int best_top = INT_MAX;
      Placement best;
      Chart_shape chosen;
      for (int quarter = 0; quarter < 4; ++quarter) {
        const Chart_shape s = rasters[c].shape(quarter, gutter_);
        int x = 0, y = 0;
        if (lowest_place(s, best_top, x, y) && y + s.height < best_top) {
          best_top = y + s.height;
          best = {x, y, quarter};
          chosen = s;
        }
      }
      if (best_top == INT_MAX)
        return false;
      take(chosen, best.x, best.y);
      placed[c] = best;
    }
    return true;
  }

private:
  /// the lowest, then leftmost, free place of `s` whose top is below `top_bound`.
  bool lowest_place(const Chart_shape &s, int top_bound, int &place_x, int &place_y) const {
    std::vector<int> widest(std::size_t(s.height), 0);
    for (int j = 0; j < s.height; ++j)
      for (const auto &[first, last] : s.rows[j])
        widest[j] = std::max(widest[j], last - first);
    // Rows are tested bottom, top, then halving the gaps: a blocked place is found sooner than
    // row by row.
    std::vector<int> probe;
    probe.reserve(std::size_t(s.height));
    std::vector<char> queued(std::size_t(s.height), 0);
    for (int step = s.height; step >= 1; step /= 2)
      for (int j = 0; j < s.height; j += step)
        if (!queued[j]) {
          queued[j] = 1;
          probe.push_back(j);
        }
    if (!queued[s.height - 1])
      probe.insert(probe.begin() + 1, s.height - 1);
    int hint = 0;
    for (int y = gutter_; y + s.height <= std::min(resolution_, top_bound - 1); ++y) {
      bool room = true; // each row has a free run as long as the chart's widest span there
      for (int j = 0; j < s.height && room; ++j)
        room = longest_run_[y + j] >= widest[j];
      if (!room)
        continue;
      int x = gutter_;
      while (x + s.width <= resolution_) {
        // The row that blocked the last place tried is tried first: it often blocks the next.
        int jump = blocked_by(s, hint, x, y);
        for (std::size_t k = 0; k < probe.size() && jump == 0; ++k)
          if ((jump = blocked_by(s, probe[k], x, y)) != 0)
            hint = probe[k];
        if (jump == 0) {
          place_x = x;
          place_y = y;
          return true;
        }
        x += jump;
      }
    }
    return false;
  }

  /// 0 when row `j` of `s` at (x, y) is free, else how far right the next place may be.
  int blocked_by(const Chart_shape &s, int j, int x, int y) const {
    const int *row = &free_run_[std::size_t(y + j) * std::size_t(resolution_) + x];
    for (const auto &[first, last] : s.rows[j])
      if (row[first] < last - first)
        return row[first] + 1;
    return 0;
  }

  /// marks the texels of `s` at (x, y) taken and updates the free runs of their rows.
  void take(const Chart_shape &s, int x, int y) {
    const std::size_t side = std::size_t(resolution_);
    for (int j = 0; j < s.height; ++j) {
      if (s.rows[j].empty())
        continue;
      int *row = &free_run_[(y + j) * side];
      for (const auto &[first, last] : s.rows[j])
        for (int i = x + first; i < x + last; ++i)
          row[i] = 0;
      int longest = 0;
      for (int i = resolution_ - 1, run = 0; i >= 0; --i) {
        run = row[i] == 0 ? 0 : run + 1;
        row[i] = run;
        longest = std::max(longest, run);
      }
      longest_run_[y + j] = longest;
    }
  }

  int resolution_, gutter_;
  std::vector<int> free_run_;    // per texel, row by row: free texels from it to the right
  std::vector<int> longest_run_; // per row, its longest free run
};

} // namespace internal
} // namespace msseg

#endif
