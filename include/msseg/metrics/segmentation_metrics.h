// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_METRICS_SEGMENTATION_METRICS_H
#define MSSEG_METRICS_SEGMENTATION_METRICS_H

#include <msseg/metrics/consistency_error.h>
#include <msseg/metrics/cut_discrepancy.h>
#include <msseg/metrics/hamming_distance.h>
#include <msseg/metrics/internal/contingency_table.h>
#include <msseg/metrics/rand_index.h>

#include <CGAL/Named_function_parameters.h>

#include <optional>
#include <vector>

namespace msseg {

/// \ingroup PkgMSSegMetrics
/// The four metrics of the Princeton Segmentation Benchmark for one segmentation and one
/// reference, or their means over several references. Lower is better for all but
/// `rand_index`, which the benchmark reports as `1 - rand_index`.
struct Segmentation_metrics {
  std::optional<double> cut_discrepancy; ///< see `msseg::cut_discrepancy()`; none if undefined
  Hamming_distance hamming;              ///< see `msseg::hamming_distance()`
  double rand_index = 1;                 ///< RI, see `msseg::rand_index()`
  Consistency_error consistency;         ///< see `msseg::consistency_error()`
};

/// \ingroup PkgMSSegMetrics
/// computes all four benchmark metrics of `segmentation` against `reference`, building their
/// shared contingency table once.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph`, triangles only
/// \tparam SegmentationMap, ReferenceMap models of `ReadablePropertyMap` from faces to a
///         hashable label type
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
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a vertex index in [0, `num_vertices(g)`) (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `std::size_t`}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel for face areas and edge lengths (`CGAL::parameters`)}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the point type}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the four metrics
/// \throws std::invalid_argument if `g` has no faces
template <class TriangleMesh, class SegmentationMap, class ReferenceMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Segmentation_metrics
segmentation_metrics(const TriangleMesh &g, SegmentationMap segmentation, ReferenceMap reference,
                     const NamedParameters &np = CGAL::parameters::default_values()) {
  const internal::Contingency_table t = internal::contingency_table(g, segmentation, reference, np);
  Segmentation_metrics m;
  m.cut_discrepancy = cut_discrepancy(g, segmentation, reference, np);
  m.hamming = internal::hamming_distance_of(t);
  m.rand_index = internal::rand_index_of(t);
  m.consistency = internal::consistency_error_of(t);
  return m;
}

/// \ingroup PkgMSSegMetrics
/// averages metrics over references as the benchmark does: a plain mean of each value, the
/// Cut Discrepancy over the references where it is defined.
///
/// \param per_reference the metrics against each reference
/// \pre `per_reference` is not empty
inline Segmentation_metrics
mean_over_references(const std::vector<Segmentation_metrics> &per_reference) {
  Segmentation_metrics mean;
  mean.rand_index = 0;
  double cd_sum = 0;
  std::size_t cd_count = 0;
  for (const Segmentation_metrics &m : per_reference) {
    if (m.cut_discrepancy) {
      cd_sum += *m.cut_discrepancy;
      ++cd_count;
    }
    mean.hamming.rm += m.hamming.rm;
    mean.hamming.rf += m.hamming.rf;
    mean.hamming.distance += m.hamming.distance;
    mean.rand_index += m.rand_index;
    mean.consistency.gce += m.consistency.gce;
    mean.consistency.lce += m.consistency.lce;
  }
  const double n = double(per_reference.size());
  if (cd_count > 0)
    mean.cut_discrepancy = cd_sum / double(cd_count);
  mean.hamming.rm /= n;
  mean.hamming.rf /= n;
  mean.hamming.distance /= n;
  mean.rand_index /= n;
  mean.consistency.gce /= n;
  mean.consistency.lce /= n;
  return mean;
}

} // namespace msseg

#endif // MSSEG_METRICS_SEGMENTATION_METRICS_H
