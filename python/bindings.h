// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The module's functions, defined in one file per topic and added to the module by
// msseg_module.cpp.
#ifndef MSSEG_PYTHON_BINDINGS_H
#define MSSEG_PYTHON_BINDINGS_H

#include <pybind11/pybind11.h>

namespace msseg_python {

/// segment_mesh, mean_shift_face_normals and smooth_mesh.
void bind_segmentation(pybind11::module_ &m);

/// read_mesh and evaluate.
void bind_evaluation(pybind11::module_ &m);

/// atlas and atlas_metrics.
void bind_atlas(pybind11::module_ &m);

} // namespace msseg_python

#endif
