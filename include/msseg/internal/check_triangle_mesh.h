// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_CHECK_TRIANGLE_MESH_H
#define MSSEG_INTERNAL_CHECK_TRIANGLE_MESH_H

#include <CGAL/boost/graph/helpers.h>

#include <stdexcept>
#include <string>

namespace msseg {
namespace internal {

/// throws `std::invalid_argument` naming the problem, after `caller: ` when `caller` is given,
/// unless `g` is a non-empty triangle mesh.
template <class FaceGraph>
void check_triangle_mesh(const FaceGraph &g, const char *caller = nullptr) {
  const std::string prefix = caller ? std::string(caller) + ": " : std::string();
  if (faces(g).empty())
    throw std::invalid_argument(prefix + "the mesh has no faces");
  for (auto f : faces(g))
    if (degree(f, g) != 3)
      throw std::invalid_argument(prefix + "the mesh has a face with " +
                                  std::to_string(degree(f, g)) +
                                  " vertices; only triangle meshes are supported (non-triangle "
                                  "faces must be triangulated first)");
}

} // namespace internal
} // namespace msseg

#endif
