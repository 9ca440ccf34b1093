// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_METRICS_CONSISTENCY_ERROR_H
#define MSSEG_METRICS_CONSISTENCY_ERROR_H

#include <msseg/metrics/internal/contingency_table.h>

#include <CGAL/Named_function_parameters.h>

#include <algorithm>

namespace msseg {

/// \ingroup PkgMSSegMetrics
/// The global and local consistency errors of two segmentations.
struct Consistency_error {
  double gce = 0; ///< global consistency error, in [0, 1)
  double lce = 0; ///< local consistency error, in [0, gce]
};

namespace internal {

inline Consistency_error consistency_error_of(const Contingency_table &t) {
  // A segment of zero area (degenerate faces only) falls back to face counts, not 0 / 0.
  auto error = [](double overlap_area, double segment_area, std::size_t overlap_count,
                  std::size_t segment_count) {
    if (segment_area > 0)
      return (std::max)(0.0, 1 - overlap_area / segment_area);
    return 1 - double(overlap_count) / double(segment_count);
  };
  double sum12 = 0, sum21 = 0, sum_min = 0;
  for (const auto &c : t.cells) {
    const double e12 = error(c.area, t.row_area[c.row], c.count, t.row_count[c.row]);
    const double e21 = error(c.area, t.column_area[c.column], c.count, t.column_count[c.column]);
    sum12 += double(c.count) * e12;
    sum21 += double(c.count) * e21;
    sum_min += double(c.count) * (std::min)(e12, e21);
  }
  const double faces = double(t.number_of_faces);
  return {(std::min)(sum12, sum21) / faces, sum_min / faces};
}

} // namespace internal

/// \ingroup PkgMSSegMetrics
/// computes the global and local consistency errors (GCE, LCE) of two segmentations as the
/// Princeton Segmentation Benchmark reports them (Chen et al. 2009, after Martin et al. 2001).
///
/// For a face f in segment R1 of S1 and R2 of S2, the local refinement error is
/// E(S1, S2, f) = |R1 \ R2| / |R1|, with |.| the area. Then, over the F faces,
/// GCE = min(sum_f E(S1, S2, f), sum_f E(S2, S1, f)) / F and
/// LCE = sum_f min(E(S1, S2, f), E(S2, S1, f)) / F.
/// Areas enter the region ratios, while the sums count every face once, as in the benchmark's
/// published numbers (`doc/metrics.md`, "Global and Local Consistency Error"). Both errors are
/// symmetric, 0 when one segmentation refines the other (so 0 for identical ones), and
/// computed from the contingency table in O(F).
///
/// \tparam FaceGraph a model of `FaceListGraph`, triangles only
/// \tparam SegmentationMap, ReferenceMap models of `ReadablePropertyMap` from faces to a
///         hashable label type
/// \tparam NamedParameters a sequence of named parameters
///
/// \param g the mesh
/// \param segmentation, reference the two labellings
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
/// \returns GCE and LCE
/// \throws std::invalid_argument if `g` has no faces
template <class FaceGraph, class SegmentationMap, class ReferenceMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Consistency_error
consistency_error(const FaceGraph &g, SegmentationMap segmentation, ReferenceMap reference,
                  const NamedParameters &np = CGAL::parameters::default_values()) {
  return internal::consistency_error_of(
      internal::contingency_table(g, segmentation, reference, np));
}

} // namespace msseg

#endif // MSSEG_METRICS_CONSISTENCY_ERROR_H
