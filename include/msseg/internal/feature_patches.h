// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_FEATURE_PATCHES_H
#define MSSEG_INTERNAL_FEATURE_PATCHES_H

#include <msseg/internal/Index_sets.h>
#include <msseg/internal/dijkstra_growth.h>
#include <msseg/internal/dual_graph.h>
#include <msseg/internal/face_data.h>
#include <msseg/internal/median.h>
#include <msseg/internal/renumber_by_lowest_face.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace msseg {
namespace internal {

/// The feature-bounded patches of a filtered normal field: faces flood-filled across the edges
/// whose normals differ by less than h_n, then joined where the input bends smoothly and
/// convexly between two patches (`join_smooth_boundaries()`). Each patch has its area, its
/// depth (the largest distance from a face centroid to the patch boundary, along centroid
/// paths inside the patch) and its deepest face, and whether creases of the input bound it.
struct Feature_patches {
  std::vector<std::uint32_t> patch; ///< per face, in [0, count), numbered by lowest face
  std::size_t jumps = 0;            ///< the patches before smooth boundaries were joined
  std::size_t count = 0;
  std::vector<double> area, depth;
  std::vector<std::uint32_t> deepest_face; ///< the lowest-indexed face of the largest depth
  std::vector<char> crease_bounded;
};

/// The depths of the patches of `patch` (labels in [0, `count`)) and the face of each that
/// reaches it.
struct Patch_depths {
  std::vector<double> depth;
  std::vector<std::uint32_t> deepest_face;
};

/// the depth of every patch of `patch` (labels in [0, `count`)): the largest distance, inside
/// the patch, from a face centroid to the patch's boundary, along paths through face centroids.
/// A face beside another patch starts at half the distance to that neighbour's centroid, where
/// their shared edge lies; a patch with no boundary has infinite depth, reached at its lowest
/// face.
inline Patch_depths patch_depths_and_faces(const Dual_graph &graph, const Face_data &data,
                                           const std::vector<std::uint32_t> &patch,
                                           std::size_t count) {
  std::vector<double> distance(data.size(), std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> boundary;
  for (std::uint32_t f = 0; f < data.size(); ++f) {
    for (auto e : make_iterator_range(out_edges(f, graph))) {
      const std::uint32_t g = target(e, graph);
      if (patch[g] != patch[f])
        distance[f] = std::min(distance[f], 0.5 * (data.centroid[f] - data.centroid[g]).norm());
    }
    if (distance[f] < std::numeric_limits<double>::infinity())
      boundary.push_back(f);
  }
  // A static cost: the depths are the shortest over all paths, whatever the settling order.
  dijkstra_growth<Settling_order::by_value>(
      graph, boundary, distance, std::less<double>(),
      [&](double d, std::uint32_t u, std::uint32_t v, std::size_t) {
        return d + (data.centroid[u] - data.centroid[v]).norm();
      },
      [&](std::uint32_t u, std::uint32_t v) { return patch[u] == patch[v]; }, [](std::uint32_t) {});
  Patch_depths out{std::vector<double>(count, -1.), std::vector<std::uint32_t>(count, 0)};
  for (std::uint32_t f = 0; f < data.size(); ++f)
    if (distance[f] > out.depth[patch[f]]) {
      out.depth[patch[f]] = distance[f];
      out.deepest_face[patch[f]] = f;
    }
  for (double &d : out.depth)
    d = std::max(d, 0.);
  return out;
}

/// for each patch of `patch` (labels in [0, `count`)), whether its boundary is a crease of the
/// input: at least `least_share` of the edges between it and other patches join faces whose
/// *raw* normals differ by at least `threshold` (the mesh border and degenerate faces aside).
inline std::vector<char> crease_bounded_patches(const Dual_graph &graph, const Face_data &data,
                                                const std::vector<std::uint32_t> &patch,
                                                std::size_t count, double threshold,
                                                double least_share) {
  std::vector<std::size_t> boundary(count, 0), crease(count, 0);
  const double threshold2 = threshold * threshold;
  for (std::uint32_t f = 0; f < data.size(); ++f) {
    if (data.degenerate[f])
      continue;
    for (auto e : make_iterator_range(out_edges(f, graph))) {
      const std::uint32_t g = target(e, graph);
      if (patch[g] == patch[f] || data.degenerate[g])
        continue;
      ++boundary[patch[f]];
      crease[patch[f]] += (data.normal[f] - data.normal[g]).squaredNorm() >= threshold2;
    }
  }
  std::vector<char> bounded(count, 0);
  for (std::size_t k = 0; k < count; ++k)
    bounded[k] = boundary[k] > 0 && double(crease[k]) >= least_share * double(boundary[k]);
  return bounded;
}

/// +1 if the raw normals of `data` point away from its area centroid on the whole (outwards,
/// on a closed mesh), -1 otherwise: which sign of turning is convex.
inline double outward_sign(const Face_data &data) {
  Vector3 centre = Vector3::Zero();
  double total = 0;
  for (std::size_t f = 0; f < data.size(); ++f) {
    centre += data.area[f] * data.centroid[f];
    total += data.area[f];
  }
  centre /= total > 0 ? total : 1.;
  double flux = 0;
  for (std::size_t f = 0; f < data.size(); ++f)
    flux += data.area[f] * (data.centroid[f] - centre).dot(data.normal[f]);
  return flux >= 0 ? 1. : -1.;
}

/// joins adjacent patches whose shared boundary is a smooth convex bend of the input: it has
/// at least `shortest` edges, the median difference of the raw normals across them is below
/// `threshold`, and the filtered normals `normal` turn convexly across it. Mean shift also
/// splits smooth surfaces where its modes cluster (a sphere, a cylinder), where the input
/// does not turn; a smooth concave bend is kept, as people cut shapes there (the minima rule).
/// Relabels `patch` in [0, returned count - 1], numbered by lowest face.
inline std::size_t join_smooth_boundaries(const Dual_graph &graph, const Face_data &data,
                                          const std::vector<Vector3> &normal,
                                          std::vector<std::uint32_t> &patch, double threshold,
                                          double shortest) {
  struct Boundary {
    std::vector<double> turn; // raw normal differences across the edges
    double bend = 0;          // sum of (c_b - c_a) . (n_b - n_a): positive where convex
  };
  std::map<std::pair<std::uint32_t, std::uint32_t>, Boundary> boundary;
  const double sign = outward_sign(data);
  for (auto e : make_iterator_range(edges(graph))) {
    const std::uint32_t a = source(e, graph), b = target(e, graph);
    if (a < b && patch[a] != patch[b] && !data.degenerate[a] && !data.degenerate[b]) {
      Boundary &between = boundary[std::minmax(patch[a], patch[b])];
      between.turn.push_back((data.normal[a] - data.normal[b]).norm());
      between.bend += sign * (data.centroid[b] - data.centroid[a]).dot(normal[b] - normal[a]);
    }
  }
  const std::size_t classes = patch.empty() ? 0 : *std::max_element(patch.begin(), patch.end()) + 1;
  Index_sets index_sets(classes);
  auto sets = index_sets.sets();
  for (auto &[pair, between] : boundary) {
    std::vector<double> &turn = between.turn;
    if (double(turn.size()) >= shortest && upper_median(turn) < threshold && between.bend >= 0)
      sets.union_set(pair.first, pair.second);
  }
  return renumber_by_lowest_face(patch, classes, [&](std::uint32_t x) { return sets.find_set(x); });
}

/// the feature patches of the filtered normals `normal` (see `Feature_patches`), at stage 1's
/// bandwidths `h_n` (the feature threshold) and `h_g` (absolute: boundaries shorter than it are
/// not joined); `crease_share` of a patch's boundary edges must join raw normals h_n or more
/// apart for it to be crease-bounded.
inline Feature_patches find_feature_patches(const Dual_graph &graph, const Face_data &data,
                                            const std::vector<Vector3> &normal, double h_n,
                                            double h_g, double crease_share) {
  Feature_patches out;
  const double threshold2 = h_n * h_n;
  out.jumps = label_components(graph, out.patch, [&](std::uint32_t a, std::uint32_t b) {
    return (normal[a] - normal[b]).squaredNorm() < threshold2;
  });
  // A boundary of fewer edges than h_g spans is below stage 1's resolution (patches touching
  // at a corner), and says nothing about the turning between them.
  out.count =
      join_smooth_boundaries(graph, data, normal, out.patch, h_n, h_g / data.mean_edge_length);
  out.area.assign(out.count, 0.);
  for (std::size_t f = 0; f < data.size(); ++f)
    out.area[out.patch[f]] += data.area[f];
  Patch_depths depths = patch_depths_and_faces(graph, data, out.patch, out.count);
  out.depth = std::move(depths.depth);
  out.deepest_face = std::move(depths.deepest_face);
  out.crease_bounded = crease_bounded_patches(graph, data, out.patch, out.count, h_n, crease_share);
  return out;
}

} // namespace internal
} // namespace msseg

#endif
