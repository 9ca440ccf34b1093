// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "evaluation_report.h"

#include <msseg/io/add_removed_input_faces.h>
#include <msseg/io/read_face_labels.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unordered_set>

namespace msseg_tool {

std::vector<std::size_t> mesh_face_labels(const Loaded_mesh &loaded,
                                          const std::vector<std::size_t> &file_labels) {
  std::vector<std::size_t> labels;
  labels.reserve(loaded.report.face_to_input_face.size());
  for (std::size_t row : loaded.report.face_to_input_face)
    labels.push_back(file_labels[row]);
  return labels;
}

std::vector<std::size_t> read_mesh_face_labels(const Loaded_mesh &loaded, const std::string &path) {
  return mesh_face_labels(loaded,
                          msseg::io::read_face_labels(path, loaded.input_face_to_face.size()));
}

Scoring_mesh scoring_mesh(const Loaded_mesh &loaded) {
  Scoring_mesh s;
  s.mesh = loaded.mesh;
  s.face_row = msseg::io::add_removed_input_faces(s.mesh, loaded.report);
  s.loaded_face.resize(s.face_row.size());
  const std::size_t kept = num_faces(loaded.mesh);
  for (std::size_t f = 0; f < s.face_row.size(); ++f)
    s.loaded_face[f] = f < kept ? f : loaded.input_face_to_face[s.face_row[f]];
  s.removed_rows = s.face_row.size() - kept;
  return s;
}

std::vector<std::size_t> scoring_labels_of_rows(const Scoring_mesh &scoring,
                                                const std::vector<std::size_t> &row_labels) {
  return msseg::io::labels_of_input_faces(scoring.face_row, row_labels);
}

std::vector<std::size_t> scoring_labels_of_faces(const Scoring_mesh &scoring,
                                                 const std::vector<std::size_t> &face_labels) {
  std::vector<std::size_t> labels;
  labels.reserve(scoring.loaded_face.size());
  for (std::size_t f : scoring.loaded_face)
    labels.push_back(face_labels[f]);
  return labels;
}

std::size_t count_segments(const std::vector<std::size_t> &labels) {
  return std::unordered_set<std::size_t>(labels.begin(), labels.end()).size();
}

msseg::Segmentation_metrics evaluate_labels(const Mesh &mesh,
                                            const std::vector<std::size_t> &labels,
                                            const std::vector<std::size_t> &reference) {
  const auto index = get(CGAL::face_index, mesh);
  return msseg::segmentation_metrics(mesh, boost::make_iterator_property_map(labels.begin(), index),
                                     boost::make_iterator_property_map(reference.begin(), index));
}

msseg::Segmentation_metrics mean_against(const Mesh &mesh, const std::vector<std::size_t> &labels,
                                         const std::vector<std::vector<std::size_t>> &references,
                                         std::vector<msseg::Segmentation_metrics> *per_reference) {
  std::vector<msseg::Segmentation_metrics> all;
  all.reserve(references.size());
  for (const auto &reference : references)
    all.push_back(evaluate_labels(mesh, labels, reference));
  const msseg::Segmentation_metrics mean = msseg::mean_over_references(all);
  if (per_reference)
    *per_reference = std::move(all);
  return mean;
}

const std::vector<std::string> metric_names = {"CD", "HD", "Rm", "Rf", "1-RI", "GCE", "LCE"};
const std::vector<std::string> metric_json_keys = {"cut_discrepancy",
                                                   "hamming_distance",
                                                   "hamming_rm",
                                                   "hamming_rf",
                                                   "one_minus_rand_index",
                                                   "global_consistency_error",
                                                   "local_consistency_error"};

std::vector<std::optional<double>> metric_values(const msseg::Segmentation_metrics &m) {
  return {m.cut_discrepancy, m.hamming.distance, m.hamming.rm,     m.hamming.rf,
          1 - m.rand_index,  m.consistency.gce,  m.consistency.lce};
}

std::string format_cell(std::optional<double> value, int width, int digits) {
  char buffer[64];
  if (value && std::isfinite(*value))
    std::snprintf(buffer, sizeof buffer, "%*.*f", width, digits, *value);
  else
    std::snprintf(buffer, sizeof buffer, "%*s", width, "n/a");
  return buffer;
}

nlohmann::ordered_json json_number(std::optional<double> value) {
  if (!value || !std::isfinite(*value))
    return nullptr;
  return *value;
}

nlohmann::ordered_json metrics_json(const msseg::Segmentation_metrics &m) {
  const auto values = metric_values(m);
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < values.size(); ++i)
    out[metric_json_keys[i]] = json_number(values[i]);
  return out;
}

} // namespace msseg_tool
