// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// A scratch folder for the tests that run the msseg tool (MSSEG_TOOL_PATH): input files
// written into it (OFF text with exact coordinates), outputs into a second folder beside it,
// the tool's exit status and output captured, and the JSON files it writes parsed.
#ifndef MSSEG_TEST_TOOL_SANDBOX_H
#define MSSEG_TEST_TOOL_SANDBOX_H

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <system_error>

namespace tool_test {

struct Run {
  int status = -1;        ///< exit status; -1 when killed or not exited normally
  bool timed_out = false; ///< killed by timeout(1)
  std::string out, err;
};

class Sandbox {
public:
  /// creates the folders msseg_NAME_PID (inputs) and msseg_NAME_PID_out (outputs) in the
  /// temporary directory.
  explicit Sandbox(const std::string &name)
      : dir(std::filesystem::temp_directory_path() /
            ("msseg_" + name + "_" + std::to_string(getpid()))),
        scratch(dir.string() + "_out") {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
    std::filesystem::remove_all(scratch, ignored);
    std::filesystem::create_directories(dir);
    std::filesystem::create_directories(scratch);
  }
  ~Sandbox() {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
    std::filesystem::remove_all(scratch, ignored);
  }
  Sandbox(const Sandbox &) = delete;
  Sandbox &operator=(const Sandbox &) = delete;

  /// writes `bytes` to the file `name` of the input folder; returns its path.
  std::string write(const std::string &name, const std::string &bytes) const {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return path(name);
  }
  /// the path of `name` in the input folder.
  std::string path(const std::string &name) const { return (dir / name).string(); }
  /// the path of `name` in the output folder.
  std::string out(const std::string &name) const { return (scratch / name).string(); }

  /// every regular file of the input folder with its bytes.
  std::map<std::string, std::string> snapshot() const {
    std::map<std::string, std::string> files;
    for (const auto &entry : std::filesystem::recursive_directory_iterator(dir))
      if (entry.is_regular_file())
        files[entry.path().string()] = read(entry.path().string());
    return files;
  }

  /// runs `msseg SUBCOMMAND ARGUMENTS` under timeout(1), killed after `seconds`, with stdin
  /// empty, stdout and stderr captured through the output folder, and `environment`
  /// (`NAME=VALUE ...`) added to the environment.
  Run run(const std::string &subcommand, const std::string &arguments, int seconds = 600,
          const std::string &environment = "") const {
    const std::string out_file = out("stdout.txt"), err_file = out("stderr.txt");
    const std::string command = "env " + environment + " timeout -k 5 " + std::to_string(seconds) +
                                " '" + MSSEG_TOOL_PATH + "' " + subcommand + " " + arguments +
                                " >'" + out_file + "' 2>'" + err_file + "' </dev/null";
    const int raw = std::system(command.c_str());
    Run result;
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    result.timed_out = result.status == 124 || result.status == 137;
    result.out = read(out_file);
    result.err = read(err_file);
    return result;
  }

  /// the bytes of the file `path` ("" when it cannot be read).
  static std::string read(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  /// the JSON file `path`, parsed; throws `nlohmann::json::parse_error` when it is not JSON.
  static nlohmann::json read_json(const std::string &path) {
    return nlohmann::json::parse(read(path));
  }

  const std::filesystem::path dir, scratch;
};

/// the shortest text that reads back as `x`, bit for bit.
inline std::string shortest_text(double x) {
  char text[32];
  const auto r = std::to_chars(text, text + sizeof text, x);
  return std::string(text, r.ptr);
}

/// an OFF file of `points` (each with x(), y(), z()) and `faces` (lists of vertex indices),
/// every coordinate written exactly.
template <class Points, class Faces>
std::string off_text(const Points &points, const Faces &faces) {
  std::string off =
      "OFF\n" + std::to_string(points.size()) + " " + std::to_string(faces.size()) + " 0\n";
  for (const auto &p : points)
    off += shortest_text(p.x()) + " " + shortest_text(p.y()) + " " + shortest_text(p.z()) + "\n";
  for (const auto &face : faces) {
    off += std::to_string(face.size());
    for (const auto v : face)
      off += " " + std::to_string(v);
    off += "\n";
  }
  return off;
}

} // namespace tool_test

#endif
