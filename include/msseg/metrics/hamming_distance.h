// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_METRICS_HAMMING_DISTANCE_H
#define MSSEG_METRICS_HAMMING_DISTANCE_H

#include <msseg/metrics/internal/contingency_table.h>

#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <vector>

namespace msseg {

/// \ingroup PkgMSSegMetrics
/// The Hamming distance of a segmentation to a reference, with its two directional parts.
struct Hamming_distance {
  double rm = 0;       ///< missing rate: share of the area the segmentation fails to match
  double rf = 0;       ///< false alarm rate: share of the area the reference fails to match
  double distance = 0; ///< (rm + rf) / 2
};

namespace internal {

inline Hamming_distance hamming_distance_of(const Contingency_table &t) {
  // Largest overlap of each segment with the other labelling's segments.
  std::vector<double> best_of_row(t.row_area.size(), 0), best_of_column(t.column_area.size(), 0);
  for (const auto &c : t.cells) {
    best_of_row[c.row] = (std::max)(best_of_row[c.row], c.area);
    best_of_column[c.column] = (std::max)(best_of_column[c.column], c.area);
  }
  double matched_columns = 0, matched_rows = 0;
  for (double a : best_of_column)
    matched_columns += a;
  for (double a : best_of_row)
    matched_rows += a;
  Hamming_distance h;
  if (!(t.total_area > 0))
    return h;
  h.rm = (std::max)(0.0, t.total_area - matched_columns) / t.total_area;
  h.rf = (std::max)(0.0, t.total_area - matched_rows) / t.total_area;
  h.distance = (h.rm + h.rf) / 2;
  return h;
}

} // namespace internal

/// \ingroup PkgMSSegMetrics
/// computes the Hamming distance between the segmentation `segmentation` and the reference
/// `reference` as the Princeton Segmentation Benchmark does (Chen et al. 2009, after Huang
/// and Dom 1995), weighting faces by their area.
///
/// With S1 the segmentation, S2 the reference, A the total area and |.| area,
/// D(S1 => S2) = sum over reference segments R2 of |R2 \ R1*|, where R1* is the segment of S1
/// overlapping R2 most. Then `rm = D(S1 => S2) / A`, `rf = D(S2 => S1) / A` and
/// `distance = (rm + rf) / 2`. All three lie in [0, 1), and are 0 for identical
/// segmentations. Runs in O(F) time.
///
/// \tparam FaceGraph a model of `FaceListGraph`, triangles only
/// \tparam SegmentationMap, ReferenceMap models of `ReadablePropertyMap` from faces to a
///         hashable label type (any values; only equality matters)
/// \tparam NamedParameters a sequence of named parameters
///
/// \param g the mesh
/// \param segmentation the segmentation to score (S1)
/// \param reference the ground truth (S2)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `Point_3`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel for face areas (`CGAL::parameters`)}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the point type}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns Rm, Rf and their mean; all 0 for a surface of zero area
/// \throws std::invalid_argument if `g` has no faces
template <class FaceGraph, class SegmentationMap, class ReferenceMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Hamming_distance hamming_distance(const FaceGraph &g, SegmentationMap segmentation,
                                  ReferenceMap reference,
                                  const NamedParameters &np = CGAL::parameters::default_values()) {
  return internal::hamming_distance_of(internal::contingency_table(g, segmentation, reference, np));
}

} // namespace msseg

#endif // MSSEG_METRICS_HAMMING_DISTANCE_H
