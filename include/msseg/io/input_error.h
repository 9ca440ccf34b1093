// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_IO_INPUT_ERROR_H
#define MSSEG_IO_INPUT_ERROR_H

#include <stdexcept>

namespace msseg::io {

/// thrown for unusable input data (a malformed file, a count that does not match the mesh),
/// by `read_face_labels()` and `read_triangle_mesh_with_repair()`; the message is one line
/// naming the file and, where there is one, the line.
struct Input_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

} // namespace msseg::io

#endif // MSSEG_IO_INPUT_ERROR_H
