// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Colours for charts, such that adjacent charts get clearly different colours.
#ifndef MSSEG_TOOL_CHART_COLORS_H
#define MSSEG_TOOL_CHART_COLORS_H

#include "mesh_io.h"

#include <CGAL/IO/Color.h>

#include <algorithm>
#include <cstddef>
#include <set>
#include <vector>

namespace msseg_tool {

/// returns one colour per chart. Charts are coloured greedily in id order from a palette of
/// well-separated colours, each chart avoiding the colours of its already-coloured neighbours;
/// `face_chart` is indexed by face index.
inline std::vector<CGAL::IO::Color> chart_colors(const Mesh &mesh,
                                                 const std::vector<std::size_t> &face_chart,
                                                 std::size_t number_of_charts) {
  // Kelly's colours of maximum contrast, without the ones that shade to near black.
  static const unsigned char palette[][3] = {
      {255, 179, 0},  {128, 62, 117},  {255, 104, 0}, {166, 189, 215}, {193, 0, 32},
      {206, 162, 98}, {129, 112, 102}, {0, 125, 52},  {246, 118, 142}, {0, 83, 138},
      {255, 122, 92}, {83, 55, 122},   {255, 142, 0}, {179, 40, 81},   {244, 200, 0},
      {127, 24, 13},  {147, 170, 0},   {241, 58, 19}};
  const std::size_t palette_size = sizeof(palette) / sizeof(palette[0]);

  std::vector<std::set<std::size_t>> neighbours(number_of_charts);
  for (auto h : halfedges(mesh)) {
    if (is_border_edge(h, mesh))
      continue;
    const std::size_t a = face_chart[face(h, mesh)], b = face_chart[face(opposite(h, mesh), mesh)];
    if (a != b)
      neighbours[a].insert(b);
  }
  std::vector<std::size_t> slot(number_of_charts, palette_size);
  std::vector<CGAL::IO::Color> colors(number_of_charts);
  for (std::size_t c = 0; c < number_of_charts; ++c) {
    std::vector<bool> taken(palette_size, false);
    for (std::size_t n : neighbours[c])
      if (slot[n] < palette_size)
        taken[slot[n]] = true;
    // Cycle the start so that non-adjacent charts still spread over the palette.
    std::size_t s = c % palette_size;
    for (std::size_t k = 0; k < palette_size && taken[s]; ++k)
      s = (s + 1) % palette_size;
    slot[c] = s;
    colors[c] = CGAL::IO::Color(palette[s][0], palette[s][1], palette[s][2]);
  }
  return colors;
}

} // namespace msseg_tool

#endif
