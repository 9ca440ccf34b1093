// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_INDEX_SETS_H
#define MSSEG_INTERNAL_INDEX_SETS_H

#include <boost/pending/disjoint_sets.hpp>
#include <boost/property_map/property_map.hpp>

#include <cstdint>
#include <numeric>
#include <vector>

namespace msseg {
namespace internal {

/// Boost's disjoint sets over the indices 0..n-1, each its own set at first: the one
/// union-find of the package.
class Index_sets {
public:
  explicit Index_sets(std::size_t n) : rank_(n, 0), parent_(n) {
    std::iota(parent_.begin(), parent_.end(), std::uint32_t(0));
  }
  auto sets() {
    const boost::identity_property_map identity;
    return boost::disjoint_sets(boost::make_iterator_property_map(rank_.begin(), identity),
                                boost::make_iterator_property_map(parent_.begin(), identity));
  }

private:
  std::vector<unsigned char> rank_; // union by rank keeps ranks below 32
  std::vector<std::uint32_t> parent_;
};

} // namespace internal
} // namespace msseg

#endif
