// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// How one triangle's UV map distorts it: the singular values of the Jacobian of the map from
// UV to the surface (Sander, Snyder, Gortler, Hoppe, "Texture mapping progressive meshes",
// SIGGRAPH 2001, section 3), and the change of its corner angles.
#ifndef MSSEG_INTERNAL_ATLAS_TRIANGLE_DISTORTION_H
#define MSSEG_INTERNAL_ATLAS_TRIANGLE_DISTORTION_H

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace msseg {
namespace internal {

using Point3 = std::array<double, 3>;
using Point2 = std::array<double, 2>;

/// twice the signed area of the UV triangle (positive when counterclockwise).
inline double twice_signed_uv_area(const Point2 &a, const Point2 &b, const Point2 &c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
}

/// Sander et al.'s stretch of one triangle: the largest and smallest singular values Gamma and
/// gamma of the map from UV to 3-D, and the L2 stretch sqrt((Gamma^2 + gamma^2) / 2).
struct Triangle_stretch {
  double largest = 0, smallest = 0, l2 = 0;
};

/// the stretch of the triangle q[0..2] mapped from uv[0..2]; infinite when its UV area is zero.
inline Triangle_stretch triangle_stretch(const std::array<Point3, 3> &q,
                                         const std::array<Point2, 3> &uv) {
  const double two_a = twice_signed_uv_area(uv[0], uv[1], uv[2]);
  Triangle_stretch s;
  if (!(std::abs(two_a) > 0) || !std::isfinite(two_a)) {
    s.largest = s.smallest = s.l2 = std::numeric_limits<double>::infinity();
    return s;
  }
  // S_s and S_t: the partial derivatives of the surface point along s and t.
  Point3 ss, st;
  for (int i = 0; i < 3; ++i) {
    ss[i] = (q[0][i] * (uv[1][1] - uv[2][1]) + q[1][i] * (uv[2][1] - uv[0][1]) +
             q[2][i] * (uv[0][1] - uv[1][1])) /
            two_a;
    st[i] = (q[0][i] * (uv[2][0] - uv[1][0]) + q[1][i] * (uv[0][0] - uv[2][0]) +
             q[2][i] * (uv[1][0] - uv[0][0])) /
            two_a;
  }
  const double a = ss[0] * ss[0] + ss[1] * ss[1] + ss[2] * ss[2];
  const double b = ss[0] * st[0] + ss[1] * st[1] + ss[2] * st[2];
  const double c = st[0] * st[0] + st[1] * st[1] + st[2] * st[2];
  const double root = std::sqrt((a - c) * (a - c) + 4 * b * b);
  s.largest = std::sqrt(0.5 * (a + c + root));
  s.smallest = std::sqrt(std::max(0.0, 0.5 * (a + c - root)));
  s.l2 = std::sqrt(0.5 * (a + c));
  return s;
}

/// the area of the 3-D triangle.
inline double triangle_area(const std::array<Point3, 3> &q) {
  const Point3 u{{q[1][0] - q[0][0], q[1][1] - q[0][1], q[1][2] - q[0][2]}};
  const Point3 v{{q[2][0] - q[0][0], q[2][1] - q[0][1], q[2][2] - q[0][2]}};
  const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2],
               z = u[0] * v[1] - u[1] * v[0];
  return 0.5 * std::sqrt(x * x + y * y + z * z);
}

/// the mean over the three corners of |UV angle - 3-D angle|, in radians.
inline double mean_angle_change(const std::array<Point3, 3> &q, const std::array<Point2, 3> &uv) {
  double sum = 0;
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    Point3 a{{q[i][0] - q[k][0], q[i][1] - q[k][1], q[i][2] - q[k][2]}};
    Point3 b{{q[j][0] - q[k][0], q[j][1] - q[k][1], q[j][2] - q[k][2]}};
    const double cross3 =
        std::sqrt(std::pow(a[1] * b[2] - a[2] * b[1], 2) + std::pow(a[2] * b[0] - a[0] * b[2], 2) +
                  std::pow(a[0] * b[1] - a[1] * b[0], 2));
    const double angle3 = std::atan2(cross3, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
    const Point2 c{{uv[i][0] - uv[k][0], uv[i][1] - uv[k][1]}};
    const Point2 d{{uv[j][0] - uv[k][0], uv[j][1] - uv[k][1]}};
    const double angle2 =
        std::atan2(std::abs(c[0] * d[1] - c[1] * d[0]), c[0] * d[0] + c[1] * d[1]);
    sum += std::abs(angle2 - angle3);
  }
  return sum / 3;
}

} // namespace internal
} // namespace msseg

#endif
