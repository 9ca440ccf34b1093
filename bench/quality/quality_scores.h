// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The quality benchmark's scores: matched area between two labelings of one mesh, the fine
// feature measures of issue 27 (small-feature recall, crossed creases, boundary precision,
// tiny charts), and the mean angle between face normals and their true normals.
#ifndef MSSEG_BENCH_QUALITY_SCORES_H
#define MSSEG_BENCH_QUALITY_SCORES_H

#include "quality_shapes.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace quality {

/// pairs reference and predicted charts one to one, greedily by decreasing shared area, and
/// returns the share of the surface in matched pairs: 1 for the same partition, whatever the
/// label values. Both labelings are per face of `mesh`.
double matched_area(const Mesh &mesh, const std::vector<std::size_t> &reference,
                    const std::vector<std::size_t> &predicted);

/// the number of distinct labels whose faces cover at least `share` of the area.
std::size_t count_labels_covering(const Mesh &mesh, const std::vector<std::size_t> &labels,
                                  double share);

/// A count of hits among candidates; the share is undefined when there are none.
struct Share {
  std::size_t hits = 0, candidates = 0;
  std::optional<double> value() const {
    return candidates ? std::optional<double>(double(hits) / double(candidates)) : std::nullopt;
  }
};

/// the faces under which a reference patch is small: under 2 % of the mesh's faces.
constexpr double small_patch_share = 0.02;
/// the IoU, by area, at which a chart recalls a small patch.
constexpr double recall_iou = 0.5;
/// the faces under which a chart is tiny.
constexpr std::size_t tiny_chart_faces = 20;

/// small-feature recall: among the reference patches with fewer than `small_patch_share` of the
/// faces (candidates), those that some predicted chart covers with an intersection over union,
/// by area, of at least `recall_iou` (hits).
Share small_feature_recall(const Mesh &mesh, const std::vector<std::size_t> &reference,
                           const std::vector<std::size_t> &predicted);

/// crossed creases: among the reference boundary edges (interior edges whose two faces have
/// different reference labels; candidates), those whose two faces have the same predicted label
/// (hits). Lower is better.
Share crossed_creases(const Mesh &mesh, const std::vector<std::size_t> &reference,
                      const std::vector<std::size_t> &predicted);

/// boundary precision: among the predicted boundary edges (interior edges whose two faces have
/// different predicted labels; candidates), those within one vertex of a reference boundary: an
/// end point on a reference boundary edge (hits).
Share boundary_precision(const Mesh &mesh, const std::vector<std::size_t> &reference,
                         const std::vector<std::size_t> &predicted);

/// the number of distinct labels with fewer than `faces` faces.
std::size_t labels_under(const std::vector<std::size_t> &labels, std::size_t faces);

/// All the measures of issue 27 for one segmentation.
struct Fine_feature_scores {
  double matched = 0; ///< matched_area()
  Share recall, crossed, precision;
  std::size_t charts = 0;                ///< distinct predicted labels
  std::size_t tiny_charts = 0;           ///< predicted labels under `tiny_chart_faces` faces
  bool reference_has_tiny_patch = false; ///< a reference label under `tiny_chart_faces` faces
};

/// every measure of `predicted` against `reference`, both per face of `mesh`.
Fine_feature_scores fine_feature_scores(const Mesh &mesh, const std::vector<std::size_t> &reference,
                                        const std::vector<std::size_t> &predicted);

/// the mean over faces of the angle, in degrees, between a face's normal and `true_normal`.
double mean_normal_error_degrees(const Mesh &mesh, const std::vector<Vector> &true_normal);

} // namespace quality

#endif
