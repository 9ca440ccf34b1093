// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_RADIX_HEAP_H
#define MSSEG_INTERNAL_RADIX_HEAP_H

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

namespace msseg {
namespace internal {

/// A monotone priority queue (Ahuja, Mehlhorn, Orlin and Tarjan's radix heap) of `Entry`
/// items keyed by a non-negative double `key_of(entry)`: every key pushed must be at least the
/// last key popped, which Dijkstra's algorithm with non-negative edge costs guarantees.
///
/// Non-negative doubles order as their bit patterns do, so the keys are bucketed by the
/// highest bit in which they differ from the last key popped. Each entry moves down at most
/// 64 buckets in all, which makes `pop()` cheaper than a binary heap's log n sifts, with no
/// comparison-heavy sifting. Entries of equal key come out in no particular order.
template <class Entry, class KeyOf> class Radix_heap {
public:
  explicit Radix_heap(KeyOf key_of = KeyOf()) : key_of_(std::move(key_of)) {}

  bool empty() const { return size_ == 0; }

  void push(const Entry &entry) {
    buckets_[bucket_of(bits_of(entry))].push_back(entry);
    ++size_;
  }

  /// removes and returns an entry of the smallest key.
  Entry pop() {
    if (buckets_[0].empty())
      refill_first_bucket();
    Entry top = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return top;
  }

private:
  std::uint64_t bits_of(const Entry &entry) const {
    const double key = key_of_(entry) + 0.; // -0 becomes +0
    std::uint64_t bits;
    std::memcpy(&bits, &key, sizeof bits);
    return bits;
  }

  // 0 for the last key popped, else 1 + the highest bit in which `bits` differs from it.
  std::size_t bucket_of(std::uint64_t bits) const {
    std::uint64_t differ = bits ^ last_;
#if defined(__GNUC__)
    return differ == 0 ? 0 : std::size_t(64 - __builtin_clzll(differ));
#else
    std::size_t bucket = 0;
    for (; differ != 0; differ >>= 1)
      ++bucket;
    return bucket;
#endif
  }

  // The smallest key lies in the first non-empty bucket; its entries are spread below it
  // relative to that key, and the ones of that key land in bucket 0.
  void refill_first_bucket() {
    std::size_t i = 1;
    while (buckets_[i].empty())
      ++i;
    std::vector<Entry> &from = buckets_[i];
    std::uint64_t smallest = std::numeric_limits<std::uint64_t>::max();
    for (const Entry &entry : from)
      smallest = std::min(smallest, bits_of(entry));
    last_ = smallest;
    for (const Entry &entry : from)
      buckets_[bucket_of(bits_of(entry))].push_back(entry);
    from.clear();
  }

  KeyOf key_of_;
  std::array<std::vector<Entry>, 65> buckets_;
  std::uint64_t last_ = 0;
  std::size_t size_ = 0;
};

} // namespace internal
} // namespace msseg

#endif
