// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// A chart in texels, as the packer reads it: the texels its triangles cover (every texel whose
// interior a triangle's interior meets), then, for a quarter turn and a gutter, the covered
// texels grown by the gutter as spans per row.
#ifndef MSSEG_INTERNAL_ATLAS_CHART_RASTER_H
#define MSSEG_INTERNAL_ATLAS_CHART_RASTER_H

#include <msseg/internal/atlas_triangle_distortion.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace msseg {
namespace internal {

/// A chart turned and grown by the gutter: per row, its spans of texels [first, last).
struct Chart_shape {
  int width = 0, height = 0;
  std::vector<std::vector<std::pair<int, int>>> rows;
};

/// The texels of a chart whose UVs lie in [0, width] x [0, height] (texel units).
class Chart_raster {
public:
  void clear(int w, int h) {
    width_ = std::max(w, 1);
    height_ = std::max(h, 1);
    cells_.assign(std::size_t(width_) * std::size_t(height_), 0);
  }
  int width() const { return width_; }
  int height() const { return height_; }

  /// marks the texels whose interiors the triangle `t` meets (the separating axis test in the
  /// plane: a texel is left out when an axis or the line of an edge leaves it on the outer
  /// side); a triangle of no area marks the texels of its box. Two charts whose texels differ
  /// then have UV interiors that do not meet.
  void add_triangle(std::array<Point2, 3> t) {
    const double area = twice_signed_uv_area(t[0], t[1], t[2]);
    if (area < 0)
      std::swap(t[1], t[2]);
    int first[2], last[2];
    for (int c = 0; c < 2; ++c) {
      const double lo = std::min({t[0][c], t[1][c], t[2][c]});
      const double hi = std::max({t[0][c], t[1][c], t[2][c]});
      first[c] = std::max(0, int(std::floor(lo)));
      last[c] =
          std::min((c == 0 ? width_ : height_) - 1, std::max(first[c], int(std::ceil(hi)) - 1));
    }
    for (int j = first[1]; j <= last[1]; ++j)
      for (int i = first[0]; i <= last[0]; ++i) {
        bool separated = false;
        if (area != 0)
          for (int e = 0; e < 3 && !separated; ++e) {
            const Point2 &a = t[e], &b = t[(e + 1) % 3];
            const double nx = b[1] - a[1], ny = a[0] - b[0]; // outward for counterclockwise
            const double x = nx >= 0 ? i : i + 1, y = ny >= 0 ? j : j + 1;
            separated = nx * (x - a[0]) + ny * (y - a[1]) >= 0;
          }
        if (!separated)
          cells_[std::size_t(j) * width_ + i] = 1;
      }
  }

  /// the chart turned by `quarter` quarter turns counterclockwise, its texels grown by
  /// `gutter` texels along +u and +v (each texel becomes a square of gutter + 1 texels): two
  /// charts whose grown texels do not meet keep at least `gutter` free texels between them.
  Chart_shape shape(int quarter, int gutter) const {
    const bool sideways = quarter % 2 == 1;
    const int w = sideways ? height_ : width_, h = sideways ? width_ : height_;
    const int gw = w + gutter, gh = h + gutter;
    // Grown along u, then along v.
    std::vector<unsigned char> along_u(std::size_t(gw) * std::size_t(h), 0);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
        if (turned_cell(i, j, quarter))
          for (int d = 0; d <= gutter; ++d)
            along_u[std::size_t(j) * gw + i + d] = 1;
    Chart_shape s;
    s.width = gw;
    s.height = gh;
    s.rows.resize(std::size_t(gh));
    std::vector<unsigned char> row(static_cast<std::size_t>(gw));
    for (int j = 0; j < gh; ++j) {
      std::fill(row.begin(), row.end(), 0);
      for (int d = 0; d <= gutter; ++d)
        if (j - d >= 0 && j - d < h)
          for (int i = 0; i < gw; ++i)
            row[i] |= along_u[std::size_t(j - d) * gw + i];
      for (int i = 0; i < gw;) {
        if (!row[i]) {
          ++i;
          continue;
        }
        const int first = i;
        while (i < gw && row[i])
          ++i;
        s.rows[j].emplace_back(first, i);
      }
    }
    return s;
  }

  /// where the point `uv` (texel units, in the chart's frame) goes when the chart is turned by
  /// `quarter`, as in `shape()`.
  Point2 turn(const Point2 &uv, int quarter) const {
    switch (quarter) {
    case 0:
      return uv;
    case 1:
      return {{height_ - uv[1], uv[0]}};
    case 2:
      return {{width_ - uv[0], height_ - uv[1]}};
    default:
      return {{uv[1], width_ - uv[0]}};
    }
  }

private:
  // The texel (i, j) of the chart turned by `quarter`: the inverse of `turn` on texels.
  bool turned_cell(int i, int j, int quarter) const {
    int a = i, b = j;
    switch (quarter) {
    case 1: // (a, b) -> (height - 1 - b, a)
      a = j;
      b = height_ - 1 - i;
      break;
    case 2: // (a, b) -> (width - 1 - a, height - 1 - b)
      a = width_ - 1 - i;
      b = height_ - 1 - j;
      break;
    case 3: // (a, b) -> (b, width - 1 - a)
      a = width_ - 1 - j;
      b = i;
      break;
    default:
      break;
    }
    return cells_[std::size_t(b) * width_ + a] != 0;
  }

  int width_ = 0, height_ = 0;
  std::vector<unsigned char> cells_;
};

} // namespace internal
} // namespace msseg

#endif
