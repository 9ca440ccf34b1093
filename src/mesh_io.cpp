// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh_io.h"

#include <msseg/io/read_triangle_mesh_with_repair.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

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

void check_output_path(const std::string &input, const std::string &output) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(output, ec) && fs::equivalent(input, output, ec))
    throw Usage_error("output '" + output + "' is the input file; refusing to overwrite it");
  if (fs::is_directory(output, ec))
    throw Usage_error("cannot write '" + output + "': it is a directory");
  fs::path parent = fs::path(output).parent_path();
  if (parent.empty())
    parent = ".";
  if (!fs::is_directory(parent, ec))
    throw Usage_error("cannot write '" + output + "': folder '" + parent.string() +
                      "' does not exist");
  // Probe writability without touching an existing file: open for append only if it exists,
  // otherwise create and remove a file of the same name.
  const bool existed = fs::exists(output, ec);
  {
    errno = 0;
    std::ofstream probe(output, std::ios::app);
    if (!probe) {
      const int error = errno;
      const std::string reason = error == 0 || error == EACCES || error == EPERM
                                     ? std::string("permission denied")
                                     : std::string(std::strerror(error));
      throw Usage_error("cannot write '" + output + "': " + reason);
    }
  }
  if (!existed)
    fs::remove(output, ec);
}

} // namespace msseg_tool
