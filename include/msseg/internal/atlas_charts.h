// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The charts while the atlas is built: a chart per face and the faces of each chart, kept in
// step with the seams (every edge between two charts is a seam).
#ifndef MSSEG_INTERNAL_ATLAS_CHARTS_H
#define MSSEG_INTERNAL_ATLAS_CHARTS_H

#include <msseg/internal/atlas_seams.h>
#include <msseg/internal/renumber_by_lowest_face.h>

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <cstddef>
#include <map>
#include <vector>

namespace msseg {
namespace internal {

struct Atlas_charts {
  std::vector<std::size_t> chart;              // per face
  std::vector<std::vector<std::size_t>> faces; // per chart, increasing face indices
  std::size_t size() const { return faces.size(); }
};

/// the charts of `labels` (one per face, any values), each edge-connected part of a label its
/// own chart, numbered by lowest face index; seams on every edge between two charts. Returns the
/// charts and counts in `parts_split` the labels that fell into more than one part.
template <class Mesh, class Label>
Atlas_charts connected_charts(const Mesh &m, const std::vector<Label> &labels, Atlas_seams &seams,
                              std::size_t &parts_split) {
  const std::size_t nf = m.number_of_faces();
  std::vector<std::size_t> rank(nf), parent(nf);
  boost::disjoint_sets<std::size_t *, std::size_t *> parts(rank.data(), parent.data());
  for (std::size_t f = 0; f < nf; ++f)
    parts.make_set(f);
  for (std::size_t h = 0; h < m.number_of_halfedges(); ++h) {
    const std::size_t f = m.face[h], g = m.face_across(h);
    if (f != Mesh::none && g != Mesh::none && f < g && labels[f] == labels[g])
      parts.union_set(f, g);
  }
  Atlas_charts charts;
  charts.chart.resize(nf);
  std::vector<std::size_t> number(nf, Mesh::none);
  std::map<Label, std::size_t> parts_of_label;
  for (std::size_t f = 0; f < nf; ++f) {
    const std::size_t root = parts.find_set(f);
    if (number[root] == Mesh::none) {
      number[root] = charts.faces.size();
      charts.faces.emplace_back();
      ++parts_of_label[labels[f]];
    }
    charts.chart[f] = number[root];
    charts.faces[number[root]].push_back(f);
  }
  parts_split = 0;
  for (const auto &entry : parts_of_label)
    if (entry.second > 1)
      ++parts_split;
  for (std::size_t e = 0; e < m.number_of_edges(); ++e) {
    const std::size_t h = m.edge_halfedge[e];
    const std::size_t f = m.face[h], g = m.face_across(h);
    if (f != Mesh::none && g != Mesh::none && charts.chart[f] != charts.chart[g])
      seams.set(e, m.source(h), m.target[h], true);
  }
  return charts;
}

/// removes the seams inside chart `c` (the cuts that made it a disk), keeping its boundary.
template <class Mesh>
void clear_cuts(const Mesh &m, Atlas_seams &seams, const Atlas_charts &charts, std::size_t c) {
  for (std::size_t f : charts.faces[c]) {
    const std::size_t h0 = m.face_halfedge[f];
    for (std::size_t h : {h0, m.next[h0], m.prev(h0)}) {
      const std::size_t g = m.face_across(h);
      if (g != Mesh::none && charts.chart[g] == c)
        seams.set(m.edge[h], m.source(h), m.target[h], false);
    }
  }
}

/// renumbers the charts by lowest face index (the order `connected_charts` gives).
inline void renumber_by_lowest_face(Atlas_charts &charts) {
  const Lowest_face_numbering n = number_by_lowest_face(
      charts.chart.size(), charts.size(), [&](std::size_t f) { return charts.chart[f]; });
  for (std::size_t &c : charts.chart)
    c = n.number[c];
  std::vector<std::vector<std::size_t>> faces(charts.size());
  for (std::size_t c = 0; c < faces.size(); ++c)
    faces[n.number[c]] = std::move(charts.faces[c]);
  charts.faces = std::move(faces);
}

} // namespace internal
} // namespace msseg

#endif
