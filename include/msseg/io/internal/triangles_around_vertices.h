// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The triangles around each vertex of a triangle soup, in flat arrays, and the two questions
// the soup repair asks of them cheaply before the expensive CGAL steps: which triangles repeat
// an earlier one, and whether the soup is already an oriented manifold (then
// `orient_polygon_soup()` would change nothing, and is skipped).
#ifndef MSSEG_IO_INTERNAL_TRIANGLES_AROUND_VERTICES_H
#define MSSEG_IO_INTERNAL_TRIANGLES_AROUND_VERTICES_H

#include <algorithm>
#include <array>
#include <cstddef>
#include <tuple>
#include <utility>
#include <vector>

namespace msseg::io {
namespace internal {

/// the triangles around each vertex: those of vertex v are
/// `triangle[first[v] .. first[v + 1])`, ascending, with `corner` the position of v in each.
struct Triangles_around_vertices {
  std::vector<std::size_t> first, triangle;
  std::vector<unsigned char> corner;

  /// files each triangle under each of its corners (`every_corner`), or under its lowest
  /// vertex alone.
  template <class Triangles>
  Triangles_around_vertices(std::size_t number_of_vertices, const Triangles &triangles,
                            bool every_corner) {
    first.assign(number_of_vertices + 2, 0);
    for (const auto &t : triangles)
      for (std::size_t c = 0; c < (every_corner ? 3 : 1); ++c)
        ++first[(every_corner ? t[c] : *std::min_element(t.begin(), t.end())) + 2];
    for (std::size_t v = 2; v < first.size(); ++v)
      first[v] += first[v - 1];
    triangle.resize(first.back());
    corner.resize(first.back());
    for (std::size_t i = 0; i < triangles.size(); ++i)
      for (unsigned char c = 0; c < (every_corner ? 3 : 1); ++c) {
        const auto &t = triangles[i];
        const unsigned char k =
            every_corner
                ? c
                : static_cast<unsigned char>(std::min_element(t.begin(), t.end()) - t.begin());
        const std::size_t slot = first[t[k] + 1]++;
        triangle[slot] = i;
        corner[slot] = k;
      }
    first.pop_back();
  }
  std::size_t begin(std::size_t v) const { return first[v]; }
  std::size_t end(std::size_t v) const { return first[v + 1]; }
};

/// for each triangle of `triangles` (distinct vertices each), the first triangle with the same
/// three vertices (either orientation): itself unless it repeats an earlier one.
template <class Triangles>
std::vector<std::size_t> first_triangles_with_same_vertices(std::size_t number_of_vertices,
                                                            const Triangles &triangles) {
  const Triangles_around_vertices lowest(number_of_vertices, triangles, false);
  std::vector<std::size_t> twin(triangles.size());
  std::vector<std::tuple<std::size_t, std::size_t, std::size_t>> others; // the two others, t
  for (std::size_t v = 0; v < number_of_vertices; ++v) {
    others.clear();
    for (std::size_t s = lowest.begin(v); s < lowest.end(v); ++s) {
      const auto &t = triangles[lowest.triangle[s]];
      const std::size_t a = t[(lowest.corner[s] + 1) % 3], b = t[(lowest.corner[s] + 2) % 3];
      others.emplace_back(std::min(a, b), std::max(a, b), lowest.triangle[s]);
    }
    std::sort(others.begin(), others.end());
    for (std::size_t i = 0; i < others.size(); ++i)
      twin[std::get<2>(others[i])] = i > 0 &&
                                             std::get<0>(others[i]) == std::get<0>(others[i - 1]) &&
                                             std::get<1>(others[i]) == std::get<1>(others[i - 1])
                                         ? twin[std::get<2>(others[i - 1])]
                                         : std::get<2>(others[i]);
  }
  return twin;
}

/// whether the fan of triangles around one vertex, given as (previous, next) vertex pairs, is
/// one fan with no directed edge twice: then CGAL's walk around the vertex meets them all.
inline bool is_single_fan(std::vector<std::pair<std::size_t, std::size_t>> &by_previous,
                          std::vector<std::pair<std::size_t, std::size_t>> &by_next) {
  std::sort(by_previous.begin(), by_previous.end());
  std::sort(by_next.begin(), by_next.end());
  const std::size_t k = by_previous.size();
  for (std::size_t i = 1; i < k; ++i)
    if (by_previous[i].first == by_previous[i - 1].first ||
        by_next[i].first == by_next[i - 1].first)
      return false; // a directed edge met twice: orientation or manifoldness to repair
  // walk forward (the triangle whose previous vertex is our next), then backward
  auto find = [](const std::vector<std::pair<std::size_t, std::size_t>> &sorted, std::size_t key) {
    auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(key, std::size_t(0)));
    return it != sorted.end() && it->first == key ? it : sorted.end();
  };
  const std::pair<std::size_t, std::size_t> start = by_previous.front();
  std::size_t met = 1;
  for (auto it = find(by_previous, start.second); it != by_previous.end() && met <= k;
       it = find(by_previous, it->second)) {
    if (*it == start)
      return met == k; // a closed fan
    ++met;
  }
  for (auto it = find(by_next, start.first); it != by_next.end() && met <= k;
       it = find(by_next, it->second))
    ++met;
  return met == k;
}

/// whether `triangles` (distinct vertices each, every vertex used) is already an oriented
/// manifold: no directed edge twice (so no edge in 3 or more triangles and no two neighbours
/// oriented apart) and one fan around each vertex. Then `orient_polygon_soup()` reverses,
/// cuts and splits nothing.
template <class Triangles>
bool is_oriented_manifold_triangle_soup(std::size_t number_of_vertices,
                                        const Triangles &triangles) {
  const Triangles_around_vertices around(number_of_vertices, triangles, true);
  std::vector<std::pair<std::size_t, std::size_t>> by_previous, by_next;
  for (std::size_t v = 0; v < number_of_vertices; ++v) {
    by_previous.clear();
    by_next.clear();
    for (std::size_t s = around.begin(v); s < around.end(v); ++s) {
      const auto &t = triangles[around.triangle[s]];
      const std::size_t previous = t[(around.corner[s] + 2) % 3],
                        next = t[(around.corner[s] + 1) % 3];
      by_previous.emplace_back(previous, next);
      by_next.emplace_back(next, previous);
    }
    if (!by_previous.empty() && !is_single_fan(by_previous, by_next))
      return false;
  }
  return true;
}

} // namespace internal
} // namespace msseg::io

#endif // MSSEG_IO_INTERNAL_TRIANGLES_AROUND_VERTICES_H
