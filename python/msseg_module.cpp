// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The Python module msseg: the library's segmentation, smoothing, loading and scoring over
// NumPy arrays. Bad input raises ValueError with the library's or the tool's one-line message.
#include "bindings.h"

#include "exit_codes.h"

#include <msseg/io/input_error.h>

#include <pybind11/pybind11.h>

#include <stdexcept>

PYBIND11_MODULE(msseg, m) {
  m.doc() = "Feature-sensitive mesh segmentation with mean shift (Yamauchi et al. 2005) over "
            "NumPy arrays; see doc/manual.md, section Python.";
  // Input_error and Usage_error are runtime_errors (RuntimeError by default), but they mean
  // bad input; std::invalid_argument is already ValueError.
  pybind11::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error)
        std::rethrow_exception(error);
    } catch (const msseg::io::Input_error &e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const msseg_tool::Usage_error &e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  msseg_python::bind_segmentation(m);
  msseg_python::bind_evaluation(m);
  msseg_python::bind_atlas(m);
  m.attr("__version__") = MSSEG_VERSION;
}
