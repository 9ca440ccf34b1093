// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The UV vertices of an atlas (OBJ's `vt`): the corners of one mesh vertex with the same UV,
// bit for bit, are one UV vertex. `parameterize_charts()` gives corners that no seam separates
// the same UV, and corners that a seam separates different ones, so these are the vertices of
// the cut mesh.
#ifndef MSSEG_INTERNAL_ATLAS_UV_VERTICES_H
#define MSSEG_INTERNAL_ATLAS_UV_VERTICES_H

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace msseg {
namespace internal {

struct Uv_vertices {
  std::vector<std::array<double, 2>> uv;          // one per UV vertex
  std::vector<std::array<std::size_t, 3>> corner; // per face: the UV vertex of each corner
};

/// numbers the UV vertices of a triangle mesh given, per face, its three vertex indices and
/// the UV of each corner; numbers follow the first corner that uses them, in face order.
inline Uv_vertices
number_uv_vertices(const std::vector<std::array<std::size_t, 3>> &face_vertices,
                   const std::vector<std::array<std::array<double, 2>, 3>> &corner_uv,
                   std::size_t number_of_vertices) {
  Uv_vertices result;
  result.corner.resize(face_vertices.size());
  // per mesh vertex: the (uv, number) pairs seen so far; a vertex has a few at most
  std::vector<std::vector<std::pair<std::array<double, 2>, std::size_t>>> seen(number_of_vertices);
  for (std::size_t f = 0; f < face_vertices.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      auto &known = seen[face_vertices[f][k]];
      const std::array<double, 2> &uv = corner_uv[f][k];
      std::size_t number = result.uv.size();
      for (const auto &entry : known)
        if (entry.first == uv) {
          number = entry.second;
          break;
        }
      if (number == result.uv.size()) {
        known.emplace_back(uv, number);
        result.uv.push_back(uv);
      }
      result.corner[f][k] = number;
    }
  return result;
}

} // namespace internal
} // namespace msseg

#endif
