// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Packing flattened charts into the unit square (the core of `pack_charts()`):
// 1. each chart is scaled to its surface area, so that all charts share one texel density;
// 2. it is turned so that the minimum-area rectangle around it (CGAL's `min_rectangle_2` on its
//    convex hull) is axis-aligned, its long side along u;
// 3. the charts, rasterized at a texel density, are packed by their outlines
//    (`Outline_packer`, four quarter turns each), at the largest density (binary search) at
//    which all of them fit.
// Every chart then lies at least `gutter` texels from the others and from the atlas's sides.
#ifndef MSSEG_INTERNAL_ATLAS_PACK_H
#define MSSEG_INTERNAL_ATLAS_PACK_H

#include <msseg/internal/atlas_chart_raster.h>
#include <msseg/internal/atlas_charts.h>
#include <msseg/internal/atlas_outline_packer.h>
#include <msseg/internal/atlas_triangle_distortion.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/min_quadrilateral_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace msseg {
namespace internal {

struct Packing_result {
  double texels_per_unit = 0; // texels per model unit of length
  double efficiency = 0;      // chart area over the atlas's area
};

template <class Mesh>
Packing_result pack_atlas(const Mesh &m, const Atlas_charts &charts, std::vector<Point2> &corner_uv,
                          int resolution, int gutter) {
  if (resolution <= 0 || gutter < 0 || 2 * gutter >= resolution)
    throw std::invalid_argument("the atlas needs a positive resolution above twice the gutter");
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const std::size_t n = charts.size();
  std::vector<double> width(n), height(n);
  double surface_area = 0;
  for (std::size_t c = 0; c < n; ++c) {
    std::vector<std::size_t> corners;
    double a3 = 0, a2 = 0;
    for (std::size_t f : charts.faces[c]) {
      const std::size_t h0 = m.face_halfedge[f];
      const std::array<std::size_t, 3> hs{{h0, m.next[h0], m.prev(h0)}};
      const std::array<Point3, 3> q{
          {m.point[m.target[hs[0]]], m.point[m.target[hs[1]]], m.point[m.target[hs[2]]]}};
      a3 += triangle_area(q);
      a2 += twice_signed_uv_area(corner_uv[hs[0]], corner_uv[hs[1]], corner_uv[hs[2]]) / 2;
      corners.insert(corners.end(), hs.begin(), hs.end());
    }
    surface_area += a3;
    const double scale = a2 > 0 && a3 > 0 ? std::sqrt(a3 / a2) : 1.0;
    std::vector<K::Point_2> points, hull;
    points.reserve(corners.size());
    for (std::size_t h : corners)
      points.emplace_back(corner_uv[h][0] * scale, corner_uv[h][1] * scale);
    CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
    double dx = 1, dy = 0; // the direction turned onto +u
    if (hull.size() >= 3) {
      std::vector<K::Point_2> box;
      CGAL::min_rectangle_2(hull.begin(), hull.end(), std::back_inserter(box));
      if (box.size() == 4) {
        const double ex = box[1].x() - box[0].x(), ey = box[1].y() - box[0].y();
        const double fx = box[2].x() - box[1].x(), fy = box[2].y() - box[1].y();
        const bool first_longer = ex * ex + ey * ey >= fx * fx + fy * fy;
        const double ux = first_longer ? ex : fx, uy = first_longer ? ey : fy;
        const double len = std::sqrt(ux * ux + uy * uy);
        if (len > 0) {
          dx = ux / len;
          dy = uy / len;
        }
      }
    }
    double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
    for (std::size_t h : corners) {
      const double u = corner_uv[h][0] * scale, v = corner_uv[h][1] * scale;
      corner_uv[h] = {{dx * u + dy * v, -dy * u + dx * v}};
      for (int i = 0; i < 2; ++i) {
        lo[i] = std::min(lo[i], corner_uv[h][i]);
        hi[i] = std::max(hi[i], corner_uv[h][i]);
      }
    }
    for (std::size_t h : corners)
      corner_uv[h] = {{corner_uv[h][0] - lo[0], corner_uv[h][1] - lo[1]}};
    width[c] = hi[0] - lo[0];
    height[c] = hi[1] - lo[1];
  }
  // The largest density at which everything fits, found as a packing efficiency to 0.005:
  // none above the density that would fill the square, nor above one at which a chart's longer
  // side leaves it.
  const int room = resolution - 2 * gutter;
  double longest = 0;
  for (std::size_t c = 0; c < n; ++c)
    longest = std::max({longest, width[c], height[c]});
  double full = surface_area > 0 ? double(room) / std::sqrt(surface_area) : HUGE_VAL;
  if (longest > 0)
    full = std::min(full, double(room) / longest);
  if (!std::isfinite(full))
    full = 1;
  // The larger charts first.
  std::vector<std::size_t> order(n);
  for (std::size_t c = 0; c < n; ++c)
    order[c] = c;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return width[a] * height[a] > width[b] * height[b];
  });
  Outline_packer packer(resolution, gutter);
  std::vector<Chart_raster> rasters(n);
  std::vector<Outline_packer::Placement> placed;
  auto fits = [&](double s) {
    for (std::size_t c = 0; c < n; ++c) {
      Chart_raster &r = rasters[c];
      r.clear(int(std::ceil(width[c] * s)), int(std::ceil(height[c] * s)));
      for (std::size_t f : charts.faces[c]) {
        const std::size_t h0 = m.face_halfedge[f];
        std::array<Point2, 3> t;
        int k = 0;
        for (std::size_t h : {h0, m.next[h0], m.prev(h0)})
          t[k++] = {{corner_uv[h][0] * s, corner_uv[h][1] * s}};
        r.add_triangle(t);
      }
    }
    return packer.pack(rasters, order, placed);
  };
  // The search runs on e, the share of the square the charts would fill (the density is
  // full sqrt(e)): probes at 0.6, then 0.8 or 0.35 (and 0.15), then halving.
  auto density = [&](double e) { return full * std::sqrt(e); };
  double low = 0, high = 1;
  for (double e : {0.6, 0.8, 0.35, 0.15})
    if (e > low && e < high)
      (fits(density(e)) ? low : high) = e;
  while (high - low > 0.005) {
    const double e = 0.5 * (low + high);
    (fits(density(e)) ? low : high) = e;
  }
  if (high == 1 && fits(density(1)))
    low = 1;
  for (double e = high / 2; low == 0 && e > 1e-12; e /= 2) // many charts, each a few texels
    if (fits(density(e)))
      low = e;
  low = density(low);
  if (!(low > 0) || !fits(low))
    throw std::invalid_argument(std::to_string(n) + " charts do not fit an atlas of " +
                                std::to_string(resolution) + " texels with a gutter of " +
                                std::to_string(gutter) + "; raise the resolution");
  Packing_result result;
  result.texels_per_unit = low;
  for (std::size_t c = 0; c < n; ++c)
    for (std::size_t f : charts.faces[c]) {
      const std::size_t h0 = m.face_halfedge[f];
      for (std::size_t k : {h0, m.next[h0], m.prev(h0)}) {
        const Point2 p =
            rasters[c].turn({{corner_uv[k][0] * low, corner_uv[k][1] * low}}, placed[c].quarter);
        corner_uv[k] = {{(p[0] + placed[c].x) / resolution, (p[1] + placed[c].y) / resolution}};
      }
    }
  result.efficiency = surface_area * low * low / (double(resolution) * resolution);
  return result;
}

} // namespace internal
} // namespace msseg

#endif
