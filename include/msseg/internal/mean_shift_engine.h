// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_MEAN_SHIFT_ENGINE_H
#define MSSEG_INTERNAL_MEAN_SHIFT_ENGINE_H

#include <msseg/internal/face_data.h>

#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace msseg {
namespace internal {

/// A point of the 6-D feature space: a position and a (not necessarily unit) normal.
struct Feature {
  Vector3 p, q;
};

/// Mean shift over the faces' (centroid, normal) samples with a product of two Epanechnikov
/// kernels, k(x) = max(0, 1 - x):
///   f(p, q) = sum_i k(|p - c_i|^2 / h_g^2) k(|q - n_i|^2 / h_n^2).
/// The k-d tree over the centroids answers the h_g query; the h_n test follows (paper, sec. 2).
class Mean_shift_engine {
public:
  using Kernel = CGAL::Simple_cartesian<double>;
  using Point = Kernel::Point_3;
  using Point_map = CGAL::Pointer_property_map<Point>::type;
  using Traits =
      CGAL::Search_traits_adapter<std::uint32_t, Point_map, CGAL::Search_traits_3<Kernel>>;
  using Splitter = CGAL::Sliding_midpoint<Traits>;
  // The points cache stores the coordinates in the tree, saving the indirection through the
  // property map at every leaf test.
  using Tree = CGAL::Kd_tree<Traits, Splitter, CGAL::Tag_true, CGAL::Tag_true>;
  using Sphere = CGAL::Fuzzy_sphere<Traits>;

  /// `literal`: the plain mean of the samples in the joint window, as the paper reads;
  /// otherwise the alternating gradient step of the product kernel (see `step`).
  Mean_shift_engine(const Face_data &data, double h_g, double h_n, bool literal)
      : data_(data), h_g_(h_g), h_n_(h_n), inv_g_(1. / h_g), inv_g2_(1. / (h_g * h_g)),
        inv_n2_(1. / (h_n * h_n)), literal_(literal) {
    points_.reserve(data.size());
    for (const Vector3 &c : data.centroid)
      points_.emplace_back(c.x(), c.y(), c.z());
    std::vector<std::uint32_t> samples;
    for (std::uint32_t i = 0; i < data.size(); ++i)
      if (!data.degenerate[i])
        samples.push_back(i);
    tree_ = std::make_unique<Tree>(samples.begin(), samples.end(), Splitter(bucket_size),
                                   Traits(CGAL::make_property_map(points_)));
    tree_->build(); // before any concurrent query: the tree builds lazily otherwise
  }

  /// the samples whose centroid lies within `radius` (default h_g) of `p`, into `out`
  /// (cleared first).
  void neighbours(const Vector3 &p, std::vector<std::uint32_t> &out, double radius = -1) const {
    out.clear();
    tree_->search(std::back_inserter(out), Sphere(Point(p.x(), p.y(), p.z()),
                                                  radius > 0 ? radius : h_g_, 0., tree_->traits()));
  }

  /// The samples of one k-d tree query around `center`, kept so that the windows of points
  /// within `cover` of `center` are found by filtering it rather than by querying the tree.
  struct Sample_region {
    Vector3 center = Vector3::Zero();
    double cover = -1; // negative: holds nothing yet
    std::vector<std::uint32_t> index;
    std::vector<Point> point;
  };

  /// fills `region` with every sample that a window of `radius` centred within `cover` of
  /// `center` can hold, in the k-d tree's order.
  void gather_region(const Vector3 &center, double cover, double radius,
                     Sample_region &region) const {
    region.center = center;
    region.cover = cover;
    region.index.clear();
    // The factor absorbs the rounding of the distances that the triangle inequality adds up.
    tree_->search(std::back_inserter(region.index),
                  Sphere(Point(center.x(), center.y(), center.z()), (cover + radius) * (1 + 1e-9),
                         0., tree_->traits()));
    region.point.resize(region.index.size());
    for (std::size_t k = 0; k < region.index.size(); ++k)
      region.point[k] = points_[region.index[k]];
  }

  /// the samples of `region` strictly within `radius` of `p`, into `out` (cleared first);
  /// returns false, leaving `out` alone, when `p` is beyond the region's cover. Any region
  /// covering `p` gives the same samples in the same order: a subsequence of the tree's order
  /// chosen by one distance test, which is CGAL's `Fuzzy_sphere` test written out.
  bool neighbours_in(const Sample_region &region, const Vector3 &p, double radius,
                     std::vector<std::uint32_t> &out) const {
    if (!((p - region.center).norm() <= region.cover))
      return false;
    const double squared_radius = radius * radius;
    const std::size_t m = region.index.size();
    out.resize(m);
    std::size_t kept = 0;
    for (std::size_t k = 0; k < m; ++k) {
      const Point &x = region.point[k];
      const double dx = p.x() - x.x(), dy = p.y() - x.y(), dz = p.z() - x.z();
      double d = dx * dx;
      d += dy * dy;
      d += dz * dz;
      out[kept] = region.index[k];
      kept += d < squared_radius;
    }
    out.resize(kept);
    return true;
  }

  /// The samples of one k-d tree query, gathered for the iterations as float columns
  /// px py pz nx ny nz, then two scratch columns. Centroids are stored as (c - anchor) / h_g,
  /// so float precision and range follow the window, not where the mesh sits or its units.
  struct Samples {
    Vector3 anchor = Vector3::Zero();
    Eigen::Index size = 0;
    // Rows a multiple of 16, so every column starts aligned for any packet size: Eigen's
    // reductions then sum in an order that depends on `size` only, not on the buffer.
    Eigen::Array<float, Eigen::Dynamic, 8> columns;
  };

  /// copies the samples `near` into `samples`, relative to `anchor`.
  void gather(const Vector3 &anchor, const std::vector<std::uint32_t> &near,
              Samples &samples) const {
    const Eigen::Index m = Eigen::Index(near.size()), rows = (m + 15) / 16 * 16;
    if (samples.columns.rows() < rows)
      samples.columns.resize(rows, Eigen::NoChange);
    samples.anchor = anchor;
    samples.size = m;
    for (Eigen::Index k = 0; k < m; ++k) {
      const Vector3 c = (data_.centroid[near[k]] - anchor) * inv_g_;
      const Vector3 &n = data_.normal[near[k]];
      for (int d = 0; d < 3; ++d) {
        samples.columns(k, d) = float(c[d]);
        samples.columns(k, 3 + d) = float(n[d]);
      }
    }
  }

  /// the kernel density estimate (unnormalised) at `y`, in double: the reference for tests.
  double density(const Feature &y, std::vector<std::uint32_t> &buffer) const {
    neighbours(y.p, buffer);
    double f = 0;
    for (std::uint32_t j : buffer) {
      const double a = (y.p - data_.centroid[j]).squaredNorm() * inv_g2_;
      const double b = (y.q - data_.normal[j]).squaredNorm() * inv_n2_;
      f += std::max(0., 1. - a) * std::max(0., 1. - b);
    }
    return f;
  }

  /// one mean-shift iteration from `y`, over `samples`, which must hold every sample within
  /// h_g of `y.p` (others are ignored); returns false when the window holds no sample (then
  /// `y` is left alone). Uses the scratch columns of `samples`.
  ///
  /// Default: the gradient of the product kernel splits into one weighted mean per part:
  /// q moves to the mean of the normals weighted by k_g (the geometric kernel's value), then
  /// p to the mean of the centroids weighted by k_n at the new q. Each half is an ordinary
  /// Epanechnikov mean-shift step on f with the other part held fixed, so f never decreases
  /// (Comaniciu and Meer 2002, Thm. 1, with sample weights); moving both parts at once would
  /// not carry that guarantee.
  ///
  /// The per-sample work is branch-free float array arithmetic, which Eigen vectorises; `y`
  /// and the final divisions stay in double.
  bool step(Feature &y, Samples &samples) const {
    auto c = samples.columns.topRows(samples.size);
    auto kg = c.col(6), w = c.col(7);
    const Eigen::Vector3f p = ((y.p - samples.anchor) * inv_g_).cast<float>();
    // Capped: 1 / h_n^2 beyond the float range would make 0 * inf for an exact normal.
    const float in2 = float(std::min(inv_n2_, double(std::numeric_limits<float>::max())));
    kg = (1.f -
          ((c.col(0) - p.x()).square() + (c.col(1) - p.y()).square() + (c.col(2) - p.z()).square()))
             .max(0.f);
    const auto kn = [&](const Vector3 &q_double) {
      const Eigen::Vector3f q = q_double.cast<float>();
      return (1.f - ((c.col(3) - q.x()).square() + (c.col(4) - q.y()).square() +
                     (c.col(5) - q.z()).square()) *
                        in2)
          .max(0.f);
    };
    // 1 where a kernel value k = max(0, 1 - x) is positive, else 0, without a comparison:
    // Eigen 3.4 does not vectorise select(), but does min and mul. Exact, as a float x < 1
    // has 1 - x >= 2^-24 and 2^-24 * 2^100 > 1.
    const auto inside = [](const auto &k) { return (k * 0x1p100f).min(1.f); };
    // sum_i w_i column_i over the columns first, first + 1, first + 2 (one dot product each:
    // Eigen's matrix-vector product over the columns measured slower).
    const auto weighted_sum = [&](int first) {
      const auto dot = [&](int j) { return double(w.matrix().dot(c.col(j).matrix())); };
      return Vector3(dot(first), dot(first + 1), dot(first + 2));
    };
    if (literal_) {
      w = inside(kg) * inside(kn(y.q));
      const double count = w.sum();
      if (count == 0)
        return false;
      y.p = samples.anchor + weighted_sum(0) * (h_g_ / count);
      y.q = weighted_sum(3) / count;
      return true;
    }
    w = kg * inside(kn(y.q));
    const double wq = w.sum();
    if (!(wq > 0))
      return false;
    y.q = weighted_sum(3) / wq;
    w = inside(kg) * kn(y.q);
    const double wp = w.sum();
    if (wp > 0)
      y.p = samples.anchor + weighted_sum(0) * (h_g_ / wp);
    return true;
  }

  double h_g() const { return h_g_; }
  double h_n() const { return h_n_; }

private:
  const Face_data &data_;
  double h_g_, h_n_, inv_g_, inv_g2_, inv_n2_;
  bool literal_;
  // Points per leaf: larger leaves than CGAL's 10 cost fewer node visits for the wide windows
  // of mean shift (doc/performance.md, "Stage 1: the k-d tree's leaves").
  static constexpr unsigned int bucket_size = 32;
  std::vector<Point> points_;
  std::unique_ptr<Tree> tree_;
};

} // namespace internal
} // namespace msseg

#endif
