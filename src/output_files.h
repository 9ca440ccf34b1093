// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The files one run of the tool writes, committed together (issue 28). Every output path is
// checked before any work: against the inputs and against the other outputs, however it is
// spelled (`./`, `..`, symlinks, hard links), and for a folder that exists and can be written.
// Each output is then written to a temporary file in the folder of its target, flushed to the
// disk and checked, and only once every output of the run is written are they all renamed
// over their targets. A failure before that leaves every existing file as it was, and no
// temporary file behind; every write error names the system's reason (`strerror`).
//
//   Output_files outputs({input});
//   outputs.add("-o", mesh_path);           // before any work: throws Usage_error
//   outputs.add("--labels", labels_path);
//   ... the run ...
//   outputs.write(mesh_path, mesh_bytes);   // throws Write_error (full disk, ...)
//   outputs.write(labels_path, labels_bytes);
//   outputs.commit();                       // renames both; until then nothing is replaced
#ifndef MSSEG_TOOL_OUTPUT_FILES_H
#define MSSEG_TOOL_OUTPUT_FILES_H

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace msseg_tool {

/// thrown when writing an output fails (a full disk, a file size limit, an I/O error); the
/// message is "cannot write 'p': <the system's reason>" and the tool exits with status 1.
struct Write_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The outputs of one run, written together; see the top of this file.
class Output_files {
public:
  /// `inputs` are the files the run reads: no output may be one of them.
  explicit Output_files(std::vector<std::string> inputs = {});
  Output_files(const Output_files &) = delete;
  Output_files &operator=(const Output_files &) = delete;
  /// removes the temporary files of outputs not committed (a failed run).
  ~Output_files();

  /// adds the output `path` of the option `option` (such as "-o" or "--labels"; it names the
  /// output in messages). Throws `Usage_error`, before any work, when `path` is empty, is an
  /// input or the same file as an output added before, is a directory, cannot be replaced
  /// (no write permission), or lies in a folder that is missing or cannot be written. With
  /// `create_folder`, a missing folder is made when the output is written (its parent must
  /// exist), and removed again if the run fails. "-" is standard output, written at `commit()`.
  void add(const std::string &option, const std::string &path, bool create_folder = false);

  /// writes `bytes` as the output `path` (added before) to a temporary file beside its target,
  /// flushed to the disk and checked. Throws `Write_error` with the system's reason.
  void write(const std::string &path, std::string_view bytes);

  /// renames every written output over its target, in the order added, and writes the standard
  /// output one. Throws `std::logic_error` when an output added was not written, and
  /// `Write_error` when a rename fails (the outputs renamed before it stay).
  void commit();

private:
  struct Output;
  struct Identity;
  std::vector<Identity> inputs_;
  std::vector<Output> outputs_;
  unsigned new_file_mode_;
};

} // namespace msseg_tool

#endif
