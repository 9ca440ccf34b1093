// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Shared by evaluate, compare and benchmark: labels read in file face order and mapped to the
// loaded mesh, the four benchmark metrics on them, and their text and JSON forms.
#ifndef MSSEG_TOOL_EVALUATION_REPORT_H
#define MSSEG_TOOL_EVALUATION_REPORT_H

#include "mesh_io.h"

#include <msseg/metrics/segmentation_metrics.h>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace msseg_tool {

/// the label of every mesh face, from labels in the input file's face order: each mesh face
/// takes the label of the face of the file it comes from (a polygon's triangles all take the
/// polygon's). Faces of the file that loading removed are not read: see `Scoring_mesh`.
std::vector<std::size_t> mesh_face_labels(const Loaded_mesh &loaded,
                                          const std::vector<std::size_t> &file_labels);

/// reads the `.seg` file `path` (input file order) and maps it to mesh faces; throws
/// `msseg::io::Input_error` for a malformed file or a line count other than the input's faces.
std::vector<std::size_t> read_mesh_face_labels(const Loaded_mesh &loaded, const std::string &path);

/// The faces the metrics count, so that every row of a label file is scored with its own
/// label (issue 28): the loaded mesh's faces, each carrying the row of the file it comes from,
/// then an isolated triangle for each row that loading removed: a copy of its twin for a
/// duplicate face, a zero-area triangle at the face it maps to for a dropped degenerate one.
struct Scoring_mesh {
  Mesh mesh;
  std::vector<std::size_t> face_row;    ///< for each face, the row whose label it carries
  std::vector<std::size_t> loaded_face; ///< for each face, the loaded mesh's face it stands for
  std::size_t removed_rows = 0;         ///< the faces added for rows loading removed
};
Scoring_mesh scoring_mesh(const Loaded_mesh &loaded);

/// the label of every face of `scoring` from labels per row of the input file.
std::vector<std::size_t> scoring_labels_of_rows(const Scoring_mesh &scoring,
                                                const std::vector<std::size_t> &row_labels);
/// the label of every face of `scoring` from labels per face of the loaded mesh (a segmenter's).
std::vector<std::size_t> scoring_labels_of_faces(const Scoring_mesh &scoring,
                                                 const std::vector<std::size_t> &face_labels);

/// the number of distinct labels.
std::size_t count_segments(const std::vector<std::size_t> &labels);

/// all four metrics of `labels` against `reference`, both given per mesh face.
msseg::Segmentation_metrics evaluate_labels(const Mesh &mesh,
                                            const std::vector<std::size_t> &labels,
                                            const std::vector<std::size_t> &reference);

/// the metrics of `labels` against each of `references`, then their mean over references.
msseg::Segmentation_metrics
mean_against(const Mesh &mesh, const std::vector<std::size_t> &labels,
             const std::vector<std::vector<std::size_t>> &references,
             std::vector<msseg::Segmentation_metrics> *per_reference = nullptr);

/// The column names of the metrics, in the order `metric_values` gives them.
extern const std::vector<std::string> metric_names;     // CD, HD, Rm, Rf, 1-RI, GCE, LCE
extern const std::vector<std::string> metric_json_keys; // cut_discrepancy, ...

/// CD, HD, Rm, Rf, 1 - RI, GCE, LCE; CD is empty when undefined.
std::vector<std::optional<double>> metric_values(const msseg::Segmentation_metrics &m);

/// `value` with `digits` decimals, or "n/a", right-aligned in `width`.
std::string format_cell(std::optional<double> value, int width, int digits = 4);

/// `value` as JSON: the number, or null when empty or not finite.
nlohmann::ordered_json json_number(std::optional<double> value);
/// `{"cut_discrepancy": ..., "hamming_distance": ..., ...}`
nlohmann::ordered_json metrics_json(const msseg::Segmentation_metrics &m);

} // namespace msseg_tool

#endif
