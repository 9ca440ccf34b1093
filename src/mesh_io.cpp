// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh_io.h"

#include <msseg/io/read_triangle_mesh_with_repair.h>

namespace msseg_tool {

Loaded_mesh load_mesh(const std::string &path) {
  Loaded_mesh loaded;
  try {
    loaded.report = msseg::io::read_triangle_mesh_with_repair(path, loaded.mesh);
  } catch (const msseg::io::Input_error &e) {
    throw Usage_error(e.what()); // bad input is the user's to fix: exit 2
  }
  loaded.input_face_to_face = loaded.report.input_face_to_face;
  loaded.repairs = loaded.report.actions;
  return loaded;
}

} // namespace msseg_tool
