// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_FEATURE_PATCHES_H
#define MSSEG_INTERNAL_FEATURE_PATCHES_H

#include <msseg/internal/Index_sets.h>
#include <msseg/internal/dijkstra_growth.h>
#include <msseg/internal/face_adjacency.h>
#include <msseg/internal/experiment_knobs.h>
#include <msseg/internal/face_data.h>


#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <tuple>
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
inline Patch_depths patch_depths_and_faces(const Face_graph &graph, const Face_data &data,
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

/// the depths of `patch_depths_and_faces()` alone.
inline std::vector<double> patch_depths(const Face_graph &graph, const Face_data &data,
                                        const std::vector<std::uint32_t> &patch,
                                        std::size_t count) {
  return patch_depths_and_faces(graph, data, patch, count).depth;
}

/// for each patch of `patch` (labels in [0, `count`)), whether its boundary is a crease of the
/// input: at least `least_share` of the edges between it and other patches join faces whose
/// *raw* normals differ by at least `threshold` (the mesh border and degenerate faces aside).
inline std::vector<char> crease_bounded_patches(const Face_graph &graph, const Face_data &data,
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

/// renumbers `label` by lowest face (first appearance), through `root` (label -> its class);
/// returns the number of classes.
template <class Root>
std::size_t renumber_by_lowest_face(std::vector<std::uint32_t> &label, std::size_t classes,
                                    Root root) {
  std::vector<std::uint32_t> id(classes, ~std::uint32_t(0));
  std::uint32_t next = 0;
  for (std::uint32_t &l : label) {
    std::uint32_t &r = id[root(l)];
    if (r == ~std::uint32_t(0))
      r = next++;
    l = r;
  }
  return next;
}

/// gives every face whose filtered normal lies outside the normal window of its own raw normal
/// (`|raw - filtered| >= h_n`) the filtered normal of the neighbour that lies closest to its raw
/// normal, where that one is closer: mean shift pulls the faces of a feature narrower than its
/// window into the larger mode beside it, but their raw normals still point the feature's way.
/// Sweeps, each on the normals of the last, until nothing changes or `sweeps` are done; returns
/// the faces changed.
inline std::size_t recover_narrow_features(const Face_graph &graph, const Face_data &data,
                                           std::vector<Vector3> &normal, double h_n,
                                           unsigned sweeps) {
  std::vector<char> changed(data.size(), 0);
  const double h_n2 = h_n * h_n;
  for (unsigned sweep = 0; sweep < sweeps; ++sweep) {
    std::vector<Vector3> next = normal;
    std::size_t moved = 0;
    for (std::uint32_t f = 0; f < data.size(); ++f) {
      if (data.degenerate[f])
        continue;
      double best = (data.normal[f] - normal[f]).squaredNorm();
      if (best < h_n2)
        continue;
      std::uint32_t from = f;
      for (auto e : make_iterator_range(out_edges(f, graph))) {
        const std::uint32_t g = target(e, graph);
        const double d = (data.normal[f] - normal[g]).squaredNorm();
        if (d < best) {
          best = d;
          from = g;
        }
      }
      if (from != f) {
        next[f] = normal[from];
        changed[f] = 1;
        ++moved;
      }
    }
    normal.swap(next);
    if (moved == 0)
      break;
  }
  return std::size_t(std::count(changed.begin(), changed.end(), 1));
}

/// joins adjacent patches whose shared boundary is a smooth convex bend of the input: it has
/// at least `shortest` edges, the median difference of the raw normals across them is below
/// `threshold`, and the filtered normals `normal` turn convexly across it. Mean shift also
/// splits smooth surfaces where its modes cluster (a sphere, a cylinder), where the input
/// does not turn; a smooth concave bend is kept, as people cut shapes there (the minima rule).
/// Relabels `patch` in [0, returned count - 1], numbered by lowest face.
inline std::size_t join_smooth_boundaries(const Face_graph &graph, const Face_data &data,
                                          const std::vector<Vector3> &normal,
                                          std::vector<std::uint32_t> &patch, double threshold,
                                          double shortest, bool convex_only = true,
                                          double filtered_step = HUGE_VAL,
                                          const std::vector<double> &width = {},
                                          bool side_averaged = false) {
  // A face's raw normal, or with `side_averaged` the area-weighted mean of the raw normals of
  // it and its neighbours in its patch: along a short boundary a few noisy faces decide the
  // median, and the mean of a face's side of the boundary averages their noise out.
  std::vector<Vector3> side(side_averaged ? data.size() : 0);
  for (std::uint32_t f = 0; f < side.size(); ++f) {
    Vector3 sum = data.area[f] * data.normal[f];
    for (auto e : make_iterator_range(out_edges(f, graph)))
      if (patch[target(e, graph)] == patch[f])
        sum += data.area[target(e, graph)] * data.normal[target(e, graph)];
    const double length = sum.norm();
    side[f] = length > 0 ? Vector3(sum / length) : data.normal[f];
  }
  const auto raw = [&](std::uint32_t f) -> const Vector3 & {
    return side_averaged ? side[f] : data.normal[f];
  };
  struct Boundary {
    std::vector<double> turn; // raw normal differences across the edges
    std::vector<double> step; // filtered normal differences across the edges
    double bend = 0;          // sum of (c_b - c_a) . (n_b - n_a): positive where convex
  };
  std::map<std::pair<std::uint32_t, std::uint32_t>, Boundary> boundary;
  const double sign = outward_sign(data);
  for (auto e : make_iterator_range(edges(graph))) {
    const std::uint32_t a = source(e, graph), b = target(e, graph);
    if (a < b && patch[a] != patch[b] && !data.degenerate[a] && !data.degenerate[b]) {
      Boundary &between = boundary[std::minmax(patch[a], patch[b])];
      between.turn.push_back((raw(a) - raw(b)).norm());
      between.step.push_back((normal[a] - normal[b]).norm());
      between.bend += sign * (data.centroid[b] - data.centroid[a]).dot(normal[b] - normal[a]);
    }
  }
  const std::size_t classes =
      patch.empty() ? 0 : *std::max_element(patch.begin(), patch.end()) + 1;
  Index_sets index_sets(classes);
  auto sets = index_sets.sets();
  for (auto &[pair, between] : boundary) {
    std::vector<double> &turn = between.turn;
    auto middle = turn.begin() + turn.size() / 2;
    std::nth_element(turn.begin(), middle, turn.end());
    std::vector<double> &step = between.step;
    auto step_middle = step.begin() + step.size() / 2;
    std::nth_element(step.begin(), step_middle, step.end());
    // A boundary as long as the narrower patch is wide spans it (a band of a thin ring).
    const double least =
        width.empty()
            ? shortest
            : std::min(shortest, std::max(1., std::min(width[pair.first], width[pair.second])));
    if (double(turn.size()) >= least && *middle < threshold && *step_middle < filtered_step &&
        (!convex_only || between.bend >= 0))
      sets.union_set(pair.first, pair.second);
  }
  return renumber_by_lowest_face(patch, classes,
                                 [&](std::uint32_t x) { return sets.find_set(x); });
}

/// merges adjacent patches of `patch` (labels in [0, `count`)) until `wanted` remain (or no two
/// adjacent ones are left), the weakest boundary first: the strength of the boundary between
/// two patches is the mean, over its length, of the jump of the filtered normals `normal`
/// across it, times min(1, a / `least_area`) for a the smaller patch's area, so that patches
/// too small to be a face of the part (noise, a strip of faces stage 1 left between two modes)
/// join a neighbour before any two faces of the part do. A merge adds up the boundaries of the
/// two patches. Relabels `patch` in [0, returned count - 1], numbered by lowest face.
inline std::size_t merge_weakest_boundaries(const Face_graph &graph, const Face_data &data,
                                            const std::vector<Vector3> &normal,
                                            std::vector<std::uint32_t> &patch, std::size_t count,
                                            std::size_t wanted, double least_area) {
  struct Boundary {
    double length = 0, jump = 0; // sum of edge lengths, and of jump x length
  };
  std::vector<double> area(count, 0.);
  for (std::size_t f = 0; f < data.size(); ++f)
    area[patch[f]] += data.area[f];
  std::vector<std::map<std::uint32_t, Boundary>> beside(count);
  for (auto e : make_iterator_range(edges(graph))) {
    const std::uint32_t u = source(e, graph), v = target(e, graph);
    const std::uint32_t a = patch[u], b = patch[v];
    if (a == b)
      continue;
    // The shared edge's length, from the centroid distance (a face graph has no edge
    // geometry); only ratios along one boundary matter.
    const double length = (data.centroid[u] - data.centroid[v]).norm();
    Boundary &between = beside[a][b];
    between.length += length;
    between.jump += length * (normal[u] - normal[v]).norm();
  }
  const auto strength = [&](std::uint32_t a, std::uint32_t b, const Boundary &between) {
    const double smaller = std::min(area[a], area[b]);
    const double size = least_area > 0 ? std::min(1., smaller / least_area) : 1.;
    return between.length > 0 ? size * between.jump / between.length : 0.;
  };
  struct Candidate {
    double strength;
    std::uint32_t a, b;
    std::size_t version_a, version_b;
    bool operator>(const Candidate &o) const {
      return std::tie(strength, a, b) > std::tie(o.strength, o.a, o.b);
    }
  };
  std::vector<std::size_t> version(count, 0);
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> queue;
  const auto offer = [&](std::uint32_t a, std::uint32_t b, const Boundary &between) {
    queue.push(Candidate{strength(a, b, between), std::min(a, b), std::max(a, b),
                         version[std::min(a, b)], version[std::max(a, b)]});
  };
  for (std::uint32_t a = 0; a < count; ++a)
    for (const auto &[b, between] : beside[a])
      if (a < b)
        offer(a, b, between);
  std::vector<std::uint32_t> into(count);
  std::iota(into.begin(), into.end(), 0u);
  std::size_t left = count;
  while (left > wanted && !queue.empty()) {
    const Candidate c = queue.top();
    queue.pop();
    if (c.version_a != version[c.a] || c.version_b != version[c.b] || into[c.a] != c.a ||
        into[c.b] != c.b)
      continue;
    // The patch with more neighbours absorbs the other: fewer boundaries move.
    const std::uint32_t keep = beside[c.a].size() >= beside[c.b].size() ? c.a : c.b;
    const std::uint32_t gone = keep == c.a ? c.b : c.a;
    into[gone] = keep;
    area[keep] += area[gone];
    --left;
    for (const auto &[n, between] : beside[gone]) {
      if (n == keep)
        continue;
      Boundary &merged = beside[keep][n];
      merged.length += between.length;
      merged.jump += between.jump;
      auto &other = beside[n];
      other.erase(gone);
      other[keep] = merged;
    }
    beside[keep].erase(gone);
    beside[gone].clear();
    // The absorbing patch grew: only its own boundaries change strength.
    ++version[keep];
    for (const auto &[n, between] : beside[keep])
      offer(keep, n, between);
  }
  const auto root = [&](std::uint32_t x) {
    while (into[x] != x)
      x = into[x];
    return x;
  };
  return renumber_by_lowest_face(patch, count, root);
}

/// the crease patches of the filtered normals `normal`, which stage 2 seeds: faces flood-filled
/// across jumps below h_n, then joined where the input is smooth across their boundary (the
/// median raw normal difference below h_n, over at least `shortest` edges), convex or concave,
/// and the filtered normals step across it by less than `2 h_n`, as between the bands of
/// modes that mean shift cuts a cylinder into; a crease that misassigned faces along it
/// displace by a face or two has smooth raw normals across the displaced part, but the
/// filtered normals step by the whole crease there.
inline Feature_patches find_crease_patches(const Face_graph &graph, const Face_data &data,
                                           const std::vector<Vector3> &normal, double h_n,
                                           double shortest, double crease_share) {
  Feature_patches out;
  const double threshold2 = h_n * h_n;
  out.jumps = label_components(graph, out.patch, [&](std::uint32_t a, std::uint32_t b) {
    return (normal[a] - normal[b]).squaredNorm() < threshold2;
  });
  // Each flood's width in edges: twice its depth.
  std::vector<double> width = patch_depths(graph, data, out.patch, out.jumps);
  for (double &w : width)
    w *= 2 / data.mean_edge_length;
  out.count = join_smooth_boundaries(graph, data, normal, out.patch, h_n, shortest, false,
                                     std::min(knob("MSSEG_EXP_STEP_CAP", 1.0),
                                              knob("MSSEG_EXP_FILTERED_STEP", 2.5) * h_n),
                                     width, knob("MSSEG_EXP_SIDE_AVERAGE", 1) != 0);
  out.area.assign(out.count, 0.);
  for (std::size_t f = 0; f < data.size(); ++f)
    out.area[out.patch[f]] += data.area[f];
  Patch_depths depths = patch_depths_and_faces(graph, data, out.patch, out.count);
  out.depth = std::move(depths.depth);
  out.deepest_face = std::move(depths.deepest_face);
  out.crease_bounded =
      crease_bounded_patches(graph, data, out.patch, out.count, h_n, crease_share);
  return out;
}

/// the feature patches of the filtered normals `normal` (see `Feature_patches`), at stage 1's
/// bandwidths `h_n` (the feature threshold) and `h_g` (absolute: boundaries shorter than it are
/// not joined); `crease_share` of a patch's boundary edges must join raw normals h_n or more
/// apart for it to be crease-bounded.
inline Feature_patches find_feature_patches(const Face_graph &graph, const Face_data &data,
                                            const std::vector<Vector3> &normal, double h_n,
                                            double h_g, double crease_share) {
  Feature_patches out;
  const double threshold2 = h_n * h_n;
  out.jumps = label_components(graph, out.patch, [&](std::uint32_t a, std::uint32_t b) {
    return (normal[a] - normal[b]).squaredNorm() < threshold2;
  });
  // A boundary of fewer edges than h_g spans is below stage 1's resolution (patches touching
  // at a corner), and says nothing about the turning between them.
  out.count = join_smooth_boundaries(graph, data, normal, out.patch, h_n,
                                     h_g / data.mean_edge_length);
  out.area.assign(out.count, 0.);
  for (std::size_t f = 0; f < data.size(); ++f)
    out.area[out.patch[f]] += data.area[f];
  Patch_depths depths = patch_depths_and_faces(graph, data, out.patch, out.count);
  out.depth = std::move(depths.depth);
  out.deepest_face = std::move(depths.deepest_face);
  out.crease_bounded =
      crease_bounded_patches(graph, data, out.patch, out.count, h_n, crease_share);
  return out;
}

} // namespace internal
} // namespace msseg

#endif
