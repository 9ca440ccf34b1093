// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "output_files.h"

#include "exit_codes.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace msseg_tool {

namespace fs = std::filesystem;

/// where the bytes of a path land: the file a chain of symlinks (dangling or not) ends at,
/// absolute and without `.` or `..`, and the device and inode of an existing file (which also
/// tells hard links apart from other files).
struct Output_files::Identity {
  std::string text; ///< the path as given, for messages
  fs::path target;
  bool exists = false;
  dev_t device = 0;
  ino_t inode = 0;

  explicit Identity(const std::string &path) : text(path) {
    std::error_code ec;
    fs::path p(path);
    for (int hops = 0; hops < 40 && fs::is_symlink(p, ec); ++hops) {
      const fs::path next = fs::read_symlink(p, ec);
      if (ec)
        break;
      p = next.is_absolute() ? next : p.parent_path() / next;
    }
    target = fs::weakly_canonical(fs::absolute(p, ec), ec);
    if (target.empty())
      target = p;
    struct stat st;
    exists = ::stat(target.c_str(), &st) == 0;
    if (exists) {
      device = st.st_dev;
      inode = st.st_ino;
    }
  }
  bool same_file(const Identity &other) const {
    return (exists && other.exists && device == other.device && inode == other.inode) ||
           target == other.target;
  }
};

struct Output_files::Output {
  Output(std::string option_given, Identity identity_given)
      : option(std::move(option_given)), identity(std::move(identity_given)) {}
  std::string option;
  Identity identity;
  bool standard_output = false;
  bool create_folder = false, created_folder = false;
  bool written = false, committed = false;
  std::string temporary; ///< the temporary file, once written
  std::string standard_output_bytes;
};

namespace {

std::string reason(int error) {
  return error == EACCES || error == EPERM ? std::string("permission denied")
                                           : std::string(std::strerror(error));
}

[[noreturn]] void refuse(const std::string &path, const std::string &why) {
  throw Usage_error("cannot write '" + path + "': " + why);
}

/// a new, empty temporary file beside `target`, open for writing; returns its descriptor and
/// sets `name`, or returns -1 with `errno` set.
int make_temporary(const fs::path &target, std::string &name) {
  name = (target.parent_path() / ("." + target.filename().string() + ".msseg-XXXXXX")).string();
  return ::mkstemp(name.data());
}

/// writes all of `bytes` to `fd`, then flushes it to the disk; returns 0 or an errno value.
int write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR)
        continue;
      return errno;
    }
    bytes.remove_prefix(std::size_t(n));
  }
  return ::fsync(fd) == 0 || errno == EINVAL ? 0 : errno; // EINVAL: a file that cannot sync
}

} // namespace

Output_files::Output_files(std::vector<std::string> inputs) {
  for (const std::string &input : inputs)
    inputs_.emplace_back(input);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  new_file_mode_ = 0666 & ~unsigned(mask);
}

Output_files::~Output_files() {
  for (const Output &o : outputs_)
    if (!o.temporary.empty() && !o.committed)
      ::unlink(o.temporary.c_str());
  for (const Output &o : outputs_)
    if (o.created_folder && !o.committed)
      ::rmdir(o.identity.target.parent_path().c_str()); // only if left empty
}

void Output_files::add(const std::string &option, const std::string &path, bool create_folder) {
  if (path.empty())
    throw Usage_error(option + " needs a file name");
  if (path == "-") {
    for (const Output &o : outputs_)
      if (o.standard_output)
        throw Usage_error(option + " and " + o.option +
                          " both write to standard output ('-'); give one of them a file");
    Output o(option, Identity(path));
    o.standard_output = true;
    outputs_.push_back(std::move(o));
    return;
  }
  Identity id(path);
  for (const Identity &input : inputs_)
    if (id.same_file(input))
      throw Usage_error(option + " '" + path + "' is the input file" +
                        (input.text == path ? std::string() : " '" + input.text + "'") +
                        "; refusing to overwrite it");
  for (const Output &o : outputs_)
    if (!o.standard_output && id.same_file(o.identity))
      throw Usage_error(option + " '" + path + "' and " + o.option + " '" + o.identity.text +
                        "' are the same file; give each output its own path");
  std::error_code ec;
  if (fs::is_directory(id.target, ec))
    refuse(path, "it is a directory");
  const fs::path folder = id.target.parent_path();
  const bool folder_exists = fs::is_directory(folder, ec);
  if (!folder_exists && !(create_folder && fs::is_directory(folder.parent_path(), ec)))
    refuse(path, "folder '" + fs::path(path).parent_path().string() + "' does not exist");
  if (id.exists && ::access(id.target.c_str(), W_OK) != 0)
    refuse(path, reason(errno));
  // Probe the folder (its parent for a folder still to make) as the write will use it.
  const fs::path probe_in = folder_exists ? id.target : folder;
  std::string probe;
  const int fd = make_temporary(probe_in, probe);
  if (fd < 0)
    refuse(path, reason(errno));
  ::close(fd);
  ::unlink(probe.c_str());
  Output o(option, std::move(id));
  o.create_folder = create_folder && !folder_exists;
  outputs_.push_back(std::move(o));
}

void Output_files::write(const std::string &path, std::string_view bytes) {
  Output *output = nullptr;
  for (Output &o : outputs_)
    if (o.identity.text == path)
      output = &o;
  if (!output)
    throw std::logic_error("msseg: output '" + path + "' written but never added");
  Output &o = *output;
  if (o.standard_output) {
    o.standard_output_bytes.assign(bytes);
    o.written = true;
    return;
  }
  if (o.create_folder && !o.created_folder) {
    const fs::path folder = o.identity.target.parent_path();
    if (::mkdir(folder.c_str(), 0777) == 0)
      o.created_folder = true;
    else if (errno != EEXIST)
      throw Write_error("cannot create folder '" + folder.string() + "': " + std::strerror(errno));
  }
  if (!o.temporary.empty()) // written twice: the last bytes win
    ::unlink(o.temporary.c_str());
  const int fd = make_temporary(o.identity.target, o.temporary);
  if (fd < 0) {
    const int error = errno;
    o.temporary.clear();
    throw Write_error("cannot write '" + path + "': " + std::strerror(error));
  }
  // mkstemp makes the file 0600: give it the mode of the file it replaces, or a new file's.
  struct stat st;
  const mode_t mode =
      ::stat(o.identity.target.c_str(), &st) == 0 ? st.st_mode & 07777 : mode_t(new_file_mode_);
  int error = ::fchmod(fd, mode) == 0 ? 0 : errno;
  if (error == 0)
    error = write_all(fd, bytes);
  if (::close(fd) != 0 && error == 0)
    error = errno;
  if (error != 0) {
    ::unlink(o.temporary.c_str());
    o.temporary.clear();
    throw Write_error("cannot write '" + path + "': " + std::strerror(error));
  }
  o.written = true;
}

void Output_files::commit() {
  for (const Output &o : outputs_)
    if (!o.written)
      throw std::logic_error("msseg: output '" + o.identity.text + "' was never written");
  for (Output &o : outputs_) {
    if (o.standard_output) {
      std::cout << o.standard_output_bytes << std::flush;
      if (!std::cout)
        throw Write_error(std::string("cannot write the standard output: ") +
                          std::strerror(errno ? errno : EIO));
      o.committed = true;
      continue;
    }
    if (::rename(o.temporary.c_str(), o.identity.target.c_str()) != 0)
      throw Write_error("cannot write '" + o.identity.text + "': " + std::strerror(errno));
    o.committed = true;
    // The rename itself reaches the disk with the folder's entry.
    const int folder = ::open(o.identity.target.parent_path().c_str(), O_RDONLY | O_DIRECTORY);
    if (folder >= 0) {
      ::fsync(folder);
      ::close(folder);
    }
  }
}

} // namespace msseg_tool
