// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_SHIFT_FACES_TO_MODES_H
#define MSSEG_INTERNAL_SHIFT_FACES_TO_MODES_H

#include <msseg/internal/concurrency.h>
#include <msseg/internal/face_data.h>
#include <msseg/internal/mean_shift_engine.h>
#include <msseg/internal/window_groups.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace msseg {
namespace internal {

/// where mean shift took each face's (centroid, normal) sample, and what it cost.
struct Shifted_faces {
  std::vector<Feature> modes;           ///< the converged point of each face's sample
  std::vector<unsigned int> iterations; ///< mean-shift steps per face
  std::vector<std::size_t> visited;     ///< samples in the window, summed over the steps
  double mean_iterations() const {
    double total = 0;
    for (unsigned int it : iterations)
      total += it;
    return total / double(iterations.size());
  }
  double mean_neighbours() const {
    double total_it = 0, total_visited = 0;
    for (std::size_t i = 0; i < iterations.size(); ++i) {
      total_it += iterations[i];
      total_visited += double(visited[i]);
    }
    return total_it > 0 ? total_visited / total_it : 0;
  }
};

/// runs mean shift from every face's sample until its step is below `tolerance` of both
/// bandwidths or after `max_iterations` steps; degenerate faces stay where they are.
template <class ConcurrencyTag>
Shifted_faces shift_faces_to_modes(const Face_data &data, double h_g, double h_n, bool literal,
                                   unsigned int max_iterations, double tolerance) {
  const std::size_t n = data.size();
  Shifted_faces out;
  out.modes.resize(n);
  out.iterations.assign(n, 0);
  out.visited.assign(n, 0);
  std::vector<Feature> &modes = out.modes;
  std::vector<unsigned int> &iterations = out.iterations;
  std::vector<std::size_t> &visited = out.visited;
  // The fastest slack measured; the optimum is flat (doc/performance.md, "What each change
  // bought").
  constexpr double cache_slack = 0.25;
  const double reach = (1. + cache_slack) * h_g;
  // Nearby faces share k-d tree queries: the faces of a grid cell of side h_g share one that
  // also covers their points' first moves, and a face whose point leaves it queries for
  // itself, covering its next h_g of travel. Cell side and covers as measured fastest
  // (doc/performance.md).
  const Window_groups groups(data, h_g, ConcurrencyTag());
  const double group_cover = 0.5 * h_g, face_cover = h_g;
  const Mean_shift_engine engine(data, h_g, h_n, literal);
  Per_thread<ConcurrencyTag, std::vector<std::uint32_t>> buffers;
  Per_thread<ConcurrencyTag, Mean_shift_engine::Samples> sample_buffers;
  Per_thread<ConcurrencyTag, Mean_shift_engine::Sample_region> group_regions, face_regions;
  // Each face's window does not depend on its group (see `neighbours_in`), so neither does the
  // result on the grouping or the thread count.
  for_each_block<ConcurrencyTag>(groups.size(), 16, [&](std::size_t first, std::size_t last) {
    std::vector<std::uint32_t> &near = buffers.local();
    Mean_shift_engine::Samples &samples = sample_buffers.local();
    Mean_shift_engine::Sample_region &group_region = group_regions.local();
    Mean_shift_engine::Sample_region &face_region = face_regions.local();
    for (std::size_t g = first; g != last; ++g) {
      const Window_groups::Group &group = groups.group(g);
      engine.gather_region(group.center, group.radius + group_cover, reach, group_region);
      face_region.cover = -1;
      // One k-d tree query serves while the point stays within the slack of where it was
      // asked: every sample within h_g of it is then within the wider window.
      const auto gather_at = [&](const Vector3 &anchor) {
        if (!engine.neighbours_in(group_region, anchor, reach, near) &&
            !engine.neighbours_in(face_region, anchor, reach, near)) {
          engine.gather_region(anchor, face_cover, reach, face_region);
          engine.neighbours_in(face_region, anchor, reach, near);
        }
        engine.gather(anchor, near, samples);
      };
      for (const std::uint32_t i : groups.faces(g)) {
        Feature y{data.centroid[i], data.normal[i]};
        Vector3 anchor = y.p;
        gather_at(anchor);
        unsigned int it = 0;
        while (it < max_iterations) {
          if ((y.p - anchor).norm() > cache_slack * h_g) {
            anchor = y.p;
            gather_at(anchor);
          }
          visited[i] += std::size_t(samples.size);
          const Feature before = y;
          ++it;
          if (!engine.step(y, samples))
            break;
          if ((y.p - before.p).norm() < tolerance * h_g &&
              (y.q - before.q).norm() < tolerance * h_n)
            break;
        }
        iterations[i] = it;
        modes[i] = y;
      }
    }
  });
  for (std::size_t i = 0; i < n; ++i)
    if (data.degenerate[i])
      modes[i] = Feature{data.centroid[i], data.normal[i]};
  return out;
}

} // namespace internal
} // namespace msseg

#endif
