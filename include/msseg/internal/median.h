// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_MEDIAN_H
#define MSSEG_INTERNAL_MEDIAN_H

#include <algorithm>
#include <cstddef>
#include <vector>

namespace msseg {
namespace internal {

/// the upper median of `values` (the element of rank size / 2), reordering them.
/// \pre `values` is not empty
inline double upper_median(std::vector<double> &values) {
  const auto middle = values.begin() + std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

} // namespace internal
} // namespace msseg

#endif
