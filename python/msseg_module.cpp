// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The extension msseg._msseg, which the package msseg re-exports (python/msseg/__init__.py):
// the library's segmentation, smoothing, loading and scoring over NumPy arrays. Bad input
// raises ValueError with the library's one-line message.
#include "bindings.h"

#include <msseg/io/input_error.h>

#include <pybind11/pybind11.h>

#include <stdexcept>

PYBIND11_MODULE(_msseg, m) {
  m.doc() = "Feature-sensitive mesh segmentation with mean shift (Yamauchi et al. 2005) over "
            "NumPy arrays; see doc/manual.md, section Python.";
  // Input_error is a runtime_error (RuntimeError by default), but it means bad input;
  // std::invalid_argument is already ValueError.
  pybind11::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error)
        std::rethrow_exception(error);
    } catch (const msseg::io::Input_error &e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  msseg_python::bind_segmentation(m);
  msseg_python::bind_evaluation(m);
  msseg_python::bind_atlas(m);
  m.attr("__version__") = MSSEG_VERSION;
}
