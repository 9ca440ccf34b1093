// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_CONCURRENT_GROWTH_H
#define MSSEG_INTERNAL_CONCURRENT_GROWTH_H

#include <msseg/internal/chart_label.h>
#include <msseg/internal/dijkstra_growth.h>
#include <msseg/internal/face_adjacency.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <utility>
#include <vector>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <cpuid.h>
#define MSSEG_HAS_CONCURRENT_GROWTH 1
#else
#define MSSEG_HAS_CONCURRENT_GROWTH 0
#endif

namespace msseg {
namespace internal {

#if MSSEG_HAS_CONCURRENT_GROWTH

/// whether this processor has the 16-byte compare-and-swap that `lower_label()` uses, and
/// `labels` the 16-byte alignment it needs.
inline bool can_grow_concurrently(const std::vector<Chart_label> &labels) {
  static const bool has_cmpxchg16b = [] {
    unsigned a = 0, b = 0, c = 0, d = 0;
    return __get_cpuid(1, &a, &b, &c, &d) && (c & bit_CMPXCHG16B) != 0;
  }();
  return has_cmpxchg16b && reinterpret_cast<std::uintptr_t>(labels.data()) % 16 == 0;
}

/// a label as another thread may be lowering it, read as two atomic 8-byte words: the
/// distance, then (acquire keeps the order) the chart. Labels only decrease, so a pair torn
/// between two writes is never below the label stored when the chart is read: not lowering
/// a label because of it is right, and `lower_label()` against it fails and returns the
/// stored label.
inline Chart_label load_label(const Chart_label &slot) {
  using Word = std::uint64_t __attribute__((may_alias));
  static_assert(sizeof(Chart_label) == 2 * sizeof(Word), "a label is two words");
  const Word *words = reinterpret_cast<const Word *>(&slot);
  const Word distance = __atomic_load_n(words, __ATOMIC_ACQUIRE);
  const Word halves[2] = {distance, __atomic_load_n(words + 1, __ATOMIC_RELAXED)};
  Chart_label label;
  std::memcpy(static_cast<void *>(&label), halves, sizeof label);
  return label;
}

/// replaces `slot` with `candidate` if it still holds `seen` (all 16 bytes); otherwise
/// returns false with `seen` set to what it holds. One `lock cmpxchg16b`, written out since
/// compilers call libatomic for it otherwise.
inline bool lower_label(Chart_label &slot, Chart_label &seen, const Chart_label &candidate) {
  static_assert(sizeof(Chart_label) == 16, "a label is two words");
  std::uint64_t expected[2], desired[2];
  std::memcpy(expected, static_cast<const void *>(&seen), sizeof expected);
  desired[1] = expected[1]; // the padding after the chart stays as stored
  std::memcpy(desired, static_cast<const void *>(&candidate),
              sizeof candidate.distance + sizeof candidate.chart);
  bool swapped;
  __asm__ __volatile__("lock cmpxchg16b %1"
                       : "=@ccz"(swapped), "+m"(slot), "+a"(expected[0]), "+d"(expected[1])
                       : "b"(desired[0]), "c"(desired[1])
                       : "memory");
  if (!swapped)
    std::memcpy(static_cast<void *>(&seen), expected, sizeof seen);
  return swapped;
}

#else

inline bool can_grow_concurrently(const std::vector<Chart_label> &) {
  return false;
}

#endif

/// How `dijkstra_growth()` reads and lowers chart labels that other threads lower at once.
///
/// Threads that each grow some of the charts into one label array then give each face the
/// smallest (distance, chart) over all their sources, whatever their speeds: no label
/// written is below that of a real path through the same chart (a torn read is never below
/// the stored label), a label is only ever lowered (by compare-and-swap), and the thread that
/// lowered a face's label relaxes its edges with it. So the labels are those of one Dijkstra
/// from all sources, to the bit; a thread that gets ahead of the others only does work that
/// they undo.
struct Shared_chart_labels {
#if MSSEG_HAS_CONCURRENT_GROWTH
  Chart_label load(const Chart_label &slot) const {
    return load_label(slot);
  }
  template <class Less>
  bool lower(Chart_label &slot, const Chart_label &candidate, Less less) const {
    Chart_label seen = load_label(slot);
    while (less(candidate, seen))
      if (lower_label(slot, seen, candidate))
        return true;
    return false;
  }
#endif
};

/// `sources` in at most `parts` non-empty parts, each chart's sources (by their chart in
/// `labels`) in one part. The charts are ordered along the longest side of the sources'
/// bounding box by the mean centroid of their sources, and cut into runs of about equal work,
/// a chart's work being its sources plus `cleared_of[chart]` (the faces it grows back into):
/// parts then grow mostly apart, and little of one thread's work is undone by another.
inline std::vector<std::vector<std::uint32_t>>
split_sources_by_chart(const std::vector<std::uint32_t> &sources,
                       const std::vector<Chart_label> &labels,
                       const std::vector<Eigen::Vector3d> &centroid,
                       const std::vector<std::size_t> &cleared_of, std::size_t parts) {
  parts = std::max<std::size_t>(1, parts);
  std::vector<std::uint32_t> charts;
  for (std::uint32_t s : sources)
    charts.push_back(labels[s].chart);
  std::sort(charts.begin(), charts.end());
  charts.erase(std::unique(charts.begin(), charts.end()), charts.end());
  const std::size_t chart_count = charts.empty() ? 0 : std::size_t(charts.back()) + 1;
  std::vector<double> work(chart_count, 0.);
  std::vector<Eigen::Vector3d> sum(chart_count, Eigen::Vector3d::Zero());
  std::vector<std::size_t> count(chart_count, 0);
  Eigen::AlignedBox3d box;
  for (std::uint32_t s : sources) {
    const std::uint32_t k = labels[s].chart;
    work[k] += 1;
    sum[k] += centroid[s];
    ++count[k];
    box.extend(centroid[s]);
  }
  for (std::uint32_t k : charts)
    work[k] += k < cleared_of.size() ? double(cleared_of[k]) : 0.;
  Eigen::Index axis = 0;
  if (!sources.empty())
    box.sizes().maxCoeff(&axis);
  std::vector<double> position(chart_count, 0.);
  for (std::uint32_t k : charts)
    position[k] = sum[k][axis] / double(count[k]);
  std::sort(charts.begin(), charts.end(), [&](std::uint32_t a, std::uint32_t b) {
    return position[a] < position[b] || (position[a] == position[b] && a < b);
  });
  const double total = std::accumulate(work.begin(), work.end(), 0.);
  std::vector<std::uint32_t> part_of(chart_count, 0);
  double before = 0;
  for (std::uint32_t k : charts) {
    const double middle = (before + 0.5 * work[k]) / total * double(parts);
    part_of[k] = std::uint32_t(std::min(parts - 1, std::size_t(middle)));
    before += work[k];
  }
  std::vector<std::vector<std::uint32_t>> part(parts);
  for (std::uint32_t s : sources)
    part[part_of[labels[s].chart]].push_back(s);
  part.erase(std::remove_if(part.begin(), part.end(),
                            [](const std::vector<std::uint32_t> &p) { return p.empty(); }),
             part.end());
  return part;
}

/// Phase 1 for a static cost, `weight` holding the cost plus epsilon of every edge: grows the
/// charts of `labels` from `sources`, reading and lowering labels through `store`.
template <class Store = Exclusive_values>
void grow_with_weights(const Face_graph &graph, const std::vector<std::uint32_t> &sources,
                       std::vector<Chart_label> &labels, const std::vector<double> &weight,
                       Store store = Store()) {
  dijkstra_growth<Settling_order::by_value>(
      graph, sources, labels, Chart_label_less(),
      [&weight](const Chart_label &l, std::uint32_t, std::uint32_t, std::size_t e) {
        return Chart_label{l.distance + weight[e], l.chart};
      },
      [](std::uint32_t, std::uint32_t) { return true; }, [](std::uint32_t) {}, store);
}

/// `grow_with_weights()` for every part of `parts` on its own thread, into the same `labels`
/// (`Shared_chart_labels`). Only where `can_grow_concurrently(labels)`.
inline void grow_parts_concurrently(const Face_graph &graph,
                                    const std::vector<std::vector<std::uint32_t>> &parts,
                                    std::vector<Chart_label> &labels,
                                    const std::vector<double> &weight) {
#if MSSEG_HAS_CONCURRENT_GROWTH
  tbb::parallel_for(std::size_t(0), parts.size(), [&](std::size_t p) {
    grow_with_weights(graph, parts[p], labels, weight, Shared_chart_labels());
  });
#else
  (void)graph, (void)parts, (void)labels, (void)weight;
#endif
}

} // namespace internal
} // namespace msseg

#endif
