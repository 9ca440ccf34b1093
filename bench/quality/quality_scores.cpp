// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "quality_scores.h"

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace quality {

namespace PMP = CGAL::Polygon_mesh_processing;

double matched_area(const Mesh &mesh, const std::vector<std::size_t> &reference,
                    const std::vector<std::size_t> &predicted) {
  std::map<std::pair<std::size_t, std::size_t>, double> shared;
  double total = 0;
  for (auto f : faces(mesh)) {
    const double area = PMP::face_area(f, mesh);
    shared[{reference[std::size_t(f)], predicted[std::size_t(f)]}] += area;
    total += area;
  }
  // Largest shared area first; ties broken by the labels so that the order is fixed.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (const auto &entry : shared)
    pairs.emplace_back(entry.second, entry.first.first, entry.first.second);
  std::sort(pairs.begin(), pairs.end(), [](const auto &a, const auto &b) {
    if (std::get<0>(a) != std::get<0>(b))
      return std::get<0>(a) > std::get<0>(b);
    return std::make_pair(std::get<1>(a), std::get<2>(a)) <
           std::make_pair(std::get<1>(b), std::get<2>(b));
  });
  std::set<std::size_t> used_reference, used_predicted;
  double matched = 0;
  for (const auto &[area, r, p] : pairs)
    if (!used_reference.count(r) && !used_predicted.count(p)) {
      used_reference.insert(r);
      used_predicted.insert(p);
      matched += area;
    }
  return total > 0 ? matched / total : 0;
}

std::size_t count_labels_covering(const Mesh &mesh, const std::vector<std::size_t> &labels,
                                  double share) {
  std::map<std::size_t, double> area;
  double total = 0;
  for (auto f : faces(mesh)) {
    const double a = PMP::face_area(f, mesh);
    area[labels[std::size_t(f)]] += a;
    total += a;
  }
  return std::size_t(std::count_if(
      area.begin(), area.end(), [&](const auto &entry) { return entry.second >= share * total; }));
}

namespace {

// Each interior edge's two faces.
template <class Visit> void for_each_interior_edge(const Mesh &mesh, const Visit &visit) {
  for (auto e : edges(mesh)) {
    if (CGAL::is_border(e, mesh))
      continue;
    const auto h = halfedge(e, mesh);
    visit(h, std::size_t(face(h, mesh)), std::size_t(face(opposite(h, mesh), mesh)));
  }
}

} // namespace

Share small_feature_recall(const Mesh &mesh, const std::vector<std::size_t> &reference,
                           const std::vector<std::size_t> &predicted) {
  std::map<std::size_t, std::size_t> faces_of;
  for (std::size_t r : reference)
    ++faces_of[r];
  std::map<std::size_t, double> reference_area, predicted_area;
  std::map<std::pair<std::size_t, std::size_t>, double> shared;
  for (auto f : faces(mesh)) {
    const double area = PMP::face_area(f, mesh);
    const std::size_t r = reference[std::size_t(f)], p = predicted[std::size_t(f)];
    reference_area[r] += area;
    predicted_area[p] += area;
    shared[{r, p}] += area;
  }
  std::map<std::size_t, double> best_iou;
  for (const auto &[pair, intersection] : shared) {
    const auto [r, p] = pair;
    const double iou = intersection / (reference_area[r] + predicted_area[p] - intersection);
    best_iou[r] = std::max(best_iou[r], iou);
  }
  Share share;
  for (const auto &[r, count] : faces_of)
    if (double(count) < small_patch_share * double(reference.size())) {
      ++share.candidates;
      share.hits += best_iou[r] >= recall_iou;
    }
  return share;
}

Share crossed_creases(const Mesh &mesh, const std::vector<std::size_t> &reference,
                      const std::vector<std::size_t> &predicted) {
  Share share;
  for_each_interior_edge(mesh, [&](auto, std::size_t f, std::size_t g) {
    if (reference[f] != reference[g]) {
      ++share.candidates;
      share.hits += predicted[f] == predicted[g];
    }
  });
  return share;
}

Share boundary_precision(const Mesh &mesh, const std::vector<std::size_t> &reference,
                         const std::vector<std::size_t> &predicted) {
  std::vector<bool> on_reference_boundary(num_vertices(mesh), false);
  for_each_interior_edge(mesh, [&](auto h, std::size_t f, std::size_t g) {
    if (reference[f] != reference[g])
      on_reference_boundary[std::size_t(source(h, mesh))] =
          on_reference_boundary[std::size_t(target(h, mesh))] = true;
  });
  Share share;
  for_each_interior_edge(mesh, [&](auto h, std::size_t f, std::size_t g) {
    if (predicted[f] != predicted[g]) {
      ++share.candidates;
      share.hits += on_reference_boundary[std::size_t(source(h, mesh))] ||
                    on_reference_boundary[std::size_t(target(h, mesh))];
    }
  });
  return share;
}

std::size_t labels_under(const std::vector<std::size_t> &labels, std::size_t faces) {
  std::map<std::size_t, std::size_t> count;
  for (std::size_t l : labels)
    ++count[l];
  return std::size_t(std::count_if(count.begin(), count.end(),
                                   [&](const auto &entry) { return entry.second < faces; }));
}

Fine_feature_scores fine_feature_scores(const Mesh &mesh, const std::vector<std::size_t> &reference,
                                        const std::vector<std::size_t> &predicted) {
  Fine_feature_scores s;
  s.matched = matched_area(mesh, reference, predicted);
  s.recall = small_feature_recall(mesh, reference, predicted);
  s.crossed = crossed_creases(mesh, reference, predicted);
  s.precision = boundary_precision(mesh, reference, predicted);
  s.charts = std::set<std::size_t>(predicted.begin(), predicted.end()).size();
  s.tiny_charts = labels_under(predicted, tiny_chart_faces);
  s.reference_has_tiny_patch = labels_under(reference, tiny_chart_faces) > 0;
  return s;
}

double mean_normal_error_degrees(const Mesh &mesh, const std::vector<Vector> &true_normal) {
  double sum = 0;
  for (auto f : faces(mesh)) {
    const Vector n = PMP::compute_face_normal(f, mesh);
    const double cosine = std::clamp(n * true_normal[std::size_t(f)], -1., 1.);
    sum += std::acos(cosine);
  }
  return sum / double(num_faces(mesh)) * 180. / CGAL_PI;
}

} // namespace quality
