// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Scoring helpers shared by the segmentation tests.
#ifndef MSSEG_TEST_SEGMENTATION_CHECKS_H
#define MSSEG_TEST_SEGMENTATION_CHECKS_H

#include "shapes.h"

#include <msseg/segment_mesh.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <set>

#include <algorithm>
#include <map>
#include <vector>

namespace checks {

using shapes::Surface_mesh;

/// runs `segment_mesh` on a Surface_mesh and returns one chart id per face, in face order.
template <class NamedParameters>
std::vector<std::size_t> segment(const Surface_mesh &mesh, std::size_t n, const NamedParameters &np,
                                 std::size_t *count = nullptr) {
  std::vector<std::size_t> chart(num_faces(mesh));
  auto map = boost::make_iterator_property_map(chart.begin(), get(CGAL::face_index, mesh));
  const std::size_t c = msseg::segment_mesh(mesh, n, map, np);
  if (count)
    *count = c;
  return chart;
}

/// the share of the area matched when charts and true faces are paired one-to-one, greedily
/// by largest overlap.
inline double matched_area(const Surface_mesh &mesh, const std::vector<std::size_t> &chart,
                           const std::vector<int> &truth) {
  std::map<std::pair<std::size_t, int>, double> overlap;
  double total = 0;
  for (auto f : faces(mesh)) {
    const double a = CGAL::Polygon_mesh_processing::face_area(f, mesh);
    overlap[{chart[f], truth[f]}] += a;
    total += a;
  }
  std::vector<std::pair<double, std::pair<std::size_t, int>>> pairs;
  for (const auto &o : overlap)
    pairs.push_back({o.second, o.first});
  std::sort(pairs.rbegin(), pairs.rend());
  std::set<std::size_t> used_chart;
  std::set<int> used_truth;
  double matched = 0;
  for (const auto &p : pairs)
    if (!used_chart.count(p.second.first) && !used_truth.count(p.second.second)) {
      used_chart.insert(p.second.first);
      used_truth.insert(p.second.second);
      matched += p.first;
    }
  return matched / total;
}

/// for each true face, the largest intersection over union, by area, of its faces with the
/// faces of one chart: 1 when a chart is exactly that face.
inline std::vector<double> best_overlap_per_true_face(const Surface_mesh &mesh,
                                                      const std::vector<std::size_t> &chart,
                                                      const std::vector<int> &truth) {
  std::map<std::pair<std::size_t, int>, double> overlap;
  std::map<std::size_t, double> chart_area;
  std::map<int, double> truth_area;
  for (auto f : faces(mesh)) {
    const double a = CGAL::Polygon_mesh_processing::face_area(f, mesh);
    overlap[{chart[f], truth[f]}] += a;
    chart_area[chart[f]] += a;
    truth_area[truth[f]] += a;
  }
  std::vector<double> best(truth_area.empty() ? 0 : truth_area.rbegin()->first + 1, 0.);
  for (const auto &[pair, shared] : overlap) {
    const double iou = shared / (chart_area[pair.first] + truth_area[pair.second] - shared);
    best[pair.second] = std::max(best[pair.second], iou);
  }
  return best;
}

/// the number of faces of the smallest chart.
inline std::size_t smallest_chart(const std::vector<std::size_t> &chart) {
  std::map<std::size_t, std::size_t> size;
  for (std::size_t c : chart)
    ++size[c];
  std::size_t smallest = chart.size();
  for (const auto &[c, n] : size)
    smallest = std::min(smallest, n);
  return smallest;
}

/// true when every chart id in [0, count) is used and each chart is edge-connected.
inline bool charts_are_contiguous_and_connected(const Surface_mesh &mesh,
                                                const std::vector<std::size_t> &chart,
                                                std::size_t count) {
  std::vector<std::size_t> parts(count, 0);
  std::vector<bool> seen(chart.size(), false);
  for (auto f0 : faces(mesh)) {
    if (seen[f0])
      continue;
    if (chart[f0] >= count)
      return false;
    ++parts[chart[f0]];
    std::vector<Surface_mesh::Face_index> stack{f0};
    seen[f0] = true;
    while (!stack.empty()) {
      auto f = stack.back();
      stack.pop_back();
      for (auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh)) {
        auto g = face(opposite(h, mesh), mesh);
        if (g != Surface_mesh::null_face() && !seen[g] && chart[g] == chart[f]) {
          seen[g] = true;
          stack.push_back(g);
        }
      }
    }
  }
  return std::all_of(parts.begin(), parts.end(), [](std::size_t p) { return p == 1; });
}

} // namespace checks

#endif
