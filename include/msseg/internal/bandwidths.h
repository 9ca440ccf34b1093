// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 1's bandwidths h_g and h_n from the named parameters, or their defaults: read by
// stage 1 and by what interprets its output at the same scales (the feature patches).
#ifndef MSSEG_INTERNAL_BANDWIDTHS_H
#define MSSEG_INTERNAL_BANDWIDTHS_H

#include <msseg/Mean_shift_defaults.h>
#include <msseg/internal/dual_graph.h>
#include <msseg/internal/face_data.h>
#include <msseg/internal/median.h>
#include <msseg/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace msseg {

namespace internal {

/// h_g in model units from the named parameters (relative to the longest bbox edge).
template <class NamedParameters>
double absolute_geometric_bandwidth(const Face_data &data, const NamedParameters &np) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const double relative =
      choose_parameter(get_parameter(np, internal_np::geometric_bandwidth), -1.0);
  if (CGAL::parameters::is_default_parameter<NamedParameters,
                                             internal_np::geometric_bandwidth_t>::value)
    return Mean_shift_defaults::geometric_bandwidth_in_mean_edges * data.mean_edge_length;
  if (!(relative > 0) || !std::isfinite(relative))
    throw std::invalid_argument("geometric bandwidth h_g must be a positive finite number, got " +
                                std::to_string(relative));
  return relative * data.longest_bbox_edge;
}

/// the default h_n: the paper's 0.3, widened on noisy meshes. The median normal difference
/// across edges ignores creases (a minority of edges) and measures the noise.
inline double default_normal_bandwidth(const Dual_graph &graph, const Face_data &data) {
  std::vector<double> differences;
  differences.reserve(num_edges(graph));
  for (auto e : make_iterator_range(edges(graph))) {
    const std::uint32_t a = source(e, graph), b = target(e, graph);
    if (a < b && !data.degenerate[a] && !data.degenerate[b])
      differences.push_back((data.normal[a] - data.normal[b]).norm());
  }
  if (differences.empty())
    return Mean_shift_defaults::normal_bandwidth;
  // Capped: on coarse meshes most edges are creases and the median measures them, not noise.
  return std::min(Mean_shift_defaults::maximum_default_normal_bandwidth,
                  std::max(Mean_shift_defaults::normal_bandwidth,
                           Mean_shift_defaults::normal_noise_factor * upper_median(differences)));
}

/// h_n from the named parameters, or its default; throws unless positive and finite.
template <class NamedParameters>
double normal_bandwidth(const Dual_graph &graph, const Face_data &data, const NamedParameters &np) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const double h_n = choose_parameter(get_parameter(np, internal_np::normal_bandwidth),
                                      default_normal_bandwidth(graph, data));
  if (!(h_n > 0) || !std::isfinite(h_n))
    throw std::invalid_argument("normal bandwidth h_n must be a positive finite number, got " +
                                std::to_string(h_n));
  return h_n;
}

} // namespace internal

} // namespace msseg

#endif
