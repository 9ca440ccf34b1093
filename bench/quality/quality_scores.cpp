// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "quality_scores.h"

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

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
