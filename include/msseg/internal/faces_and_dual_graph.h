// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_INTERNAL_FACES_AND_DUAL_GRAPH_H
#define MSSEG_INTERNAL_FACES_AND_DUAL_GRAPH_H

#include <msseg/internal/dual_graph.h>
#include <msseg/internal/face_data.h>

namespace msseg {
namespace internal {

/// What every stage reads of the mesh, the per-face geometry and the dual graph: built once
/// per `segment_mesh()` call and handed from stage to stage.
struct Faces_and_dual_graph {
  Face_data data;
  Dual_graph graph;
};

/// collects both; the face data first, as it checks that `g` is a triangle mesh.
template <class FaceGraph, class NamedParameters>
Faces_and_dual_graph collect_faces_and_dual_graph(const FaceGraph &g, const NamedParameters &np) {
  // A braced list is evaluated left to right.
  return Faces_and_dual_graph{collect_face_data(g, np), build_dual_graph(g, np)};
}

} // namespace internal
} // namespace msseg

#endif
