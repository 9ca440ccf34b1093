// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_CHART_LABEL_H
#define MSSEG_INTERNAL_CHART_LABEL_H

#include <cstdint>
#include <limits>

namespace msseg {
namespace internal {

/// no chart, or no face.
constexpr std::uint32_t no_index = ~std::uint32_t(0);

/// a face's Phase 1 distance to its chart's seed, and the chart.
struct Chart_label {
  double distance;
  std::uint32_t chart;
};

constexpr Chart_label unreached_label{std::numeric_limits<double>::infinity(), no_index};

/// Equal distances go to the lower chart index: the charts then do not depend on the order
/// in which faces are settled, so partial and full growth agree.
struct Chart_label_less {
  bool operator()(const Chart_label &a, const Chart_label &b) const {
    return a.distance < b.distance || (a.distance == b.distance && a.chart < b.chart);
  }
};

} // namespace internal
} // namespace msseg

#endif
