// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_METRICS_RAND_INDEX_H
#define MSSEG_METRICS_RAND_INDEX_H

#include <msseg/metrics/internal/contingency_table.h>

#include <CGAL/Named_function_parameters.h>

namespace msseg {

namespace internal {

inline double rand_index_of(const Contingency_table &t) {
  auto pairs = [](std::size_t n) { return 0.5 * double(n) * (double(n) - 1); };
  if (t.number_of_faces < 2)
    return 1;
  double disagreements = 0;
  for (std::size_t n : t.row_count)
    disagreements += pairs(n);
  for (std::size_t n : t.column_count)
    disagreements += pairs(n);
  for (const auto &c : t.cells)
    disagreements -= 2 * pairs(c.count);
  return 1 - disagreements / pairs(t.number_of_faces);
}

} // namespace internal

/// \ingroup PkgMSSegMetrics
/// computes the Rand index of two segmentations as the Princeton Segmentation Benchmark does
/// (Chen et al. 2009, after Rand 1971): the share of the F(F-1)/2 unordered pairs of distinct
/// faces on which the two agree (both in one segment, or both in different segments).
///
/// Faces count, not area, and `msseg evaluate` reports `1 - rand_index(...)`, as the benchmark
/// does; where this differs from the benchmark's code: `doc/metrics.md`, "Rand index".
/// Computed from the contingency table n_ij in O(F):
/// 1 - RI = (sum_i C(a_i, 2) + sum_j C(b_j, 2) - 2 sum_ij C(n_ij, 2)) / C(F, 2).
///
/// \tparam FaceGraph a model of `FaceListGraph`
/// \tparam SegmentationMap, ReferenceMap models of `ReadablePropertyMap` from faces to a
///         hashable label type
/// \tparam NamedParameters a sequence of named parameters
///
/// \param g the mesh
/// \param segmentation, reference the two labellings (the index is symmetric)
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `Point_3`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel for face areas, computed but without effect on the value
///     (`CGAL::parameters`)} \cgalParamType{a model of `Kernel`} \cgalParamDefault{the kernel of
///     the point type}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns RI in [0, 1]; 1 for identical segmentations, and for a mesh of one face
/// \throws std::invalid_argument if `g` has no faces
template <class FaceGraph, class SegmentationMap, class ReferenceMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
double rand_index(const FaceGraph &g, SegmentationMap segmentation, ReferenceMap reference,
                  const NamedParameters &np = CGAL::parameters::default_values()) {
  return internal::rand_index_of(internal::contingency_table(g, segmentation, reference, np));
}

} // namespace msseg

#endif // MSSEG_METRICS_RAND_INDEX_H
