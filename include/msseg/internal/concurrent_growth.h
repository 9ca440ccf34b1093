// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_CONCURRENT_GROWTH_H
#define MSSEG_INTERNAL_CONCURRENT_GROWTH_H

#include <msseg/internal/chart_label.h>
#include <msseg/internal/concurrency.h>
#include <msseg/internal/dijkstra_growth.h>
#include <msseg/internal/dual_graph.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <memory>
#include <numeric>
#include <thread>
#include <utility>
#include <vector>

namespace msseg {
namespace internal {

/// A `Chart_label` that several threads read and lower at once, in portable atomics: the
/// distance's bits, the chart, and a lock that a thread holds while it writes them.
///
/// A label is lowered under its lock, so no lower label is lost. A reader takes no lock: it
/// reads the distance, then (acquire, against the writer's release of the distance after the
/// chart) the chart. Labels only decrease, so the pair it gets is never below the label stored
/// when it reads the chart (a label being written counts from its chart on): a distance at
/// least that label's, and its chart. (The cmpxchg16b this replaced is in doc/performance.md.)
class Shared_chart_label {
public:
  Shared_chart_label() = default;
  Shared_chart_label(const Shared_chart_label &) = delete;
  Shared_chart_label &operator=(const Shared_chart_label &) = delete;

  /// sets the label; only while no other thread uses it.
  void reset(const Chart_label &label) {
    distance_.store(bits_of(label.distance), std::memory_order_relaxed);
    chart_.store(label.chart, std::memory_order_relaxed);
  }
  Chart_label load() const {
    const double distance = distance_of_bits(distance_.load(std::memory_order_acquire));
    return Chart_label{distance, chart_.load(std::memory_order_relaxed)};
  }
  /// replaces the label with `candidate` if that is `less`; returns whether it did.
  template <class Less> bool lower(const Chart_label &candidate, Less less) {
    for (;;) {
      if (!less(candidate, load()))
        return false; // never below a label stored, so it can only rise above it
      bool unlocked = false;
      if (!locked_.compare_exchange_weak(unlocked, true, std::memory_order_acquire)) {
        std::this_thread::yield(); // another thread writes this label: rare, and short
        continue;
      }
      const Chart_label stored{distance_of_bits(distance_.load(std::memory_order_relaxed)),
                               chart_.load(std::memory_order_relaxed)};
      const bool lowered = less(candidate, stored);
      if (lowered) {
        chart_.store(candidate.chart, std::memory_order_relaxed);
        distance_.store(bits_of(candidate.distance), std::memory_order_release);
      }
      locked_.store(false, std::memory_order_release);
      return lowered;
    }
  }

private:
  static std::uint64_t bits_of(double d) {
    std::uint64_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    return bits;
  }
  static double distance_of_bits(std::uint64_t bits) {
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }

  std::atomic<std::uint64_t> distance_{0};
  std::atomic<std::uint32_t> chart_{0};
  std::atomic<bool> locked_{false};
};

/// How `dijkstra_growth()` reads and lowers chart labels that other threads lower at once:
/// through a copy of them as `Shared_chart_label`s, the slot of `labels[f]` being `shared[f]`.
///
/// Threads that each grow some of the charts into the shared labels give each face the
/// smallest (distance, chart) over all their sources, whatever their speeds: no label
/// written is below that of a real path through the same chart (a label read is never below
/// the stored one), a label is only ever lowered, and the thread that lowered a face's label
/// relaxes its edges with it. So the labels are those of one Dijkstra from all sources, to
/// the bit; a thread that gets ahead of the others only does work that they undo.
class Shared_chart_labels {
public:
  Shared_chart_labels(const std::vector<Chart_label> &labels, Shared_chart_label *shared)
      : base_(labels.data()), shared_(shared) {}
  Chart_label load(const Chart_label &slot) const { return shared_[&slot - base_].load(); }
  template <class Less>
  bool lower(const Chart_label &slot, const Chart_label &candidate, Less less) const {
    return shared_[&slot - base_].lower(candidate, less);
  }

private:
  const Chart_label *base_;
  Shared_chart_label *shared_;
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
void grow_with_weights(const Dual_graph &graph, const std::vector<std::uint32_t> &sources,
                       std::vector<Chart_label> &labels, const std::vector<double> &weight,
                       Store store = Store()) {
  dijkstra_growth<Settling_order::by_value>(
      graph, sources, labels, Chart_label_less(),
      [&weight](const Chart_label &l, std::uint32_t, std::uint32_t, std::size_t e) {
        return Chart_label{l.distance + weight[e], l.chart};
      },
      [](std::uint32_t, std::uint32_t) { return true; }, [](std::uint32_t) {}, store);
}

/// `grow_with_weights()` for every part of `parts`, each on its own thread under
/// `CGAL::Parallel_tag`, into the same `labels` (through `Shared_chart_labels`).
template <class ConcurrencyTag>
void grow_parts_concurrently(const Dual_graph &graph,
                             const std::vector<std::vector<std::uint32_t>> &parts,
                             std::vector<Chart_label> &labels, const std::vector<double> &weight) {
  constexpr std::size_t block = 16384;
  const std::unique_ptr<Shared_chart_label[]> shared(new Shared_chart_label[labels.size()]);
  for_each_block<ConcurrencyTag>(labels.size(), block, [&](std::size_t first, std::size_t last) {
    for (std::size_t f = first; f < last; ++f)
      shared[f].reset(labels[f]);
  });
  const Shared_chart_labels store(labels, shared.get());
  for_each_index<ConcurrencyTag>(parts.size(), [&](std::size_t p) {
    grow_with_weights(graph, parts[p], labels, weight, store);
  });
  for_each_block<ConcurrencyTag>(labels.size(), block, [&](std::size_t first, std::size_t last) {
    for (std::size_t f = first; f < last; ++f)
      labels[f] = shared[f].load();
  });
}

} // namespace internal
} // namespace msseg

#endif
