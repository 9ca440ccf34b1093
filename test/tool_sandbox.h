// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// A scratch folder for the tests that run the msseg tool (MSSEG_TOOL_PATH): files written
// into it, and the tool's exit status and output captured from it.
#ifndef MSSEG_TEST_TOOL_SANDBOX_H
#define MSSEG_TEST_TOOL_SANDBOX_H

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

namespace tool_test {

struct Run {
  int status = -1;
  std::string out, err;
};

class Sandbox {
public:
  /// creates the folder msseg_NAME_PID in the temporary directory.
  explicit Sandbox(const std::string& name)
      : dir(std::filesystem::temp_directory_path() /
            ("msseg_" + name + "_" + std::to_string(getpid()))) {
    std::filesystem::create_directories(dir);
  }
  ~Sandbox() {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
  Sandbox(const Sandbox&) = delete;
  Sandbox& operator=(const Sandbox&) = delete;

  /// writes `text` to the file `name` of the folder; returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name, std::ios::binary) << text;
    return path(name);
  }
  std::string path(const std::string& name) const { return (dir / name).string(); }

  /// runs `msseg SUBCOMMAND ARGUMENTS`, with stdout and stderr captured through the folder.
  Run run(const std::string& subcommand, const std::string& arguments) const {
    const std::string out = path("stdout.txt"), err = path("stderr.txt");
    const std::string command = std::string("'") + MSSEG_TOOL_PATH + "' " + subcommand + " " +
                                arguments + " >'" + out + "' 2>'" + err + "'";
    const int raw = std::system(command.c_str());
    Run result;
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    result.out = read(out);
    result.err = read(err);
    return result;
  }

  static std::string read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  const std::filesystem::path dir;
};

} // namespace tool_test

#endif
