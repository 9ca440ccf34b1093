// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The atlas's seams: the interior edges it cuts (chart boundaries and the cuts that make charts
// disks), kept in the two arrays `CGAL::Seam_mesh` reads, an edge map and a vertex map that is
// true exactly where a seam edge ends (Seam_mesh walks around a seam vertex until it meets a
// seam edge, so a vertex marked without one would never stop).
#ifndef MSSEG_INTERNAL_ATLAS_SEAMS_H
#define MSSEG_INTERNAL_ATLAS_SEAMS_H

#include <cstddef>
#include <vector>

namespace msseg {
namespace internal {

class Atlas_seams {
public:
  template <class Mesh> explicit Atlas_seams(const Mesh &m) {
    edge_.assign(m.number_of_edges(), 0);
    vertex_.assign(m.number_of_vertices(), 0);
    count_.assign(m.number_of_vertices(), 0);
  }

  bool on_edge(std::size_t e) const { return edge_[e] != 0; }
  std::size_t number_of_edges() const { return number_; }

  /// makes `e` (an interior edge from `a` to `b`) a seam or not.
  void set(std::size_t e, std::size_t a, std::size_t b, bool seam) {
    if (bool(edge_[e]) == seam)
      return;
    edge_[e] = seam ? 1 : 0;
    for (std::size_t v : {a, b}) {
      count_[v] = seam ? count_[v] + 1 : count_[v] - 1;
      vertex_[v] = count_[v] > 0 ? 1 : 0;
    }
    number_ = seam ? number_ + 1 : number_ - 1;
  }

  char *edge_data() { return edge_.data(); }
  char *vertex_data() { return vertex_.data(); }

private:
  std::vector<char> edge_, vertex_;
  std::vector<std::size_t> count_;
  std::size_t number_ = 0;
};

} // namespace internal
} // namespace msseg

#endif
