// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "allocator_setup.h"
#include "commands.h"
#include "exit_codes.h"

#include <csignal>
#include <cstring>
#include <exception>
#include <iostream>

namespace {

struct Subcommand {
  const char *name;
  int (*run)(const msseg_tool::Arguments &);
  const char *summary;
};

const Subcommand subcommands[] = {
    {"segment", msseg_tool::run_segment, "cut a mesh into charts (mean shift + region growing)"},
    {"smooth", msseg_tool::run_smooth,
     "smooth a mesh by fitting it to mean-shift filtered normals"},
    {"evaluate", msseg_tool::run_evaluate, "score a segmentation against references (PSB metrics)"},
    {"render", msseg_tool::run_render, "draw a segmentation to a PNG image"},
    {"compare", msseg_tool::run_compare, "run several segmenters on one mesh, side by side"},
    {"benchmark", msseg_tool::run_benchmark, "score segmenters over a Princeton benchmark folder"},
    {"atlas", msseg_tool::run_atlas, "build a texture atlas (UVs) from the charts"},
};

void print_usage(std::ostream &out) {
  out << "usage: msseg SUBCOMMAND [OPTIONS]\n\n"
         "Feature-sensitive mesh segmentation with mean shift (Yamauchi et al., SMI 2005).\n\n"
         "subcommands:\n";
  for (const Subcommand &s : subcommands)
    out << "  " << s.name << std::string(10 - std::strlen(s.name), ' ') << s.summary << "\n";
  out << "\nRun 'msseg SUBCOMMAND --help' for the options of one subcommand.\n";
}

} // namespace

int main(int argc, char **argv) {
  msseg_tool::restart_with_malloc_tunables(argv);
  // Past a file size limit (RLIMIT_FSIZE) a write then fails with EFBIG, which the tool
  // reports, instead of the signal killing it with a partial temporary file left.
  std::signal(SIGXFSZ, SIG_IGN);
  if (argc < 2) {
    print_usage(std::cerr);
    return msseg_tool::exit_usage;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(std::cout);
    return msseg_tool::exit_ok;
  }
  for (const Subcommand &s : subcommands) {
    if (name != s.name)
      continue;
    try {
      return s.run(msseg_tool::Arguments(argv + 2, argv + argc));
    } catch (const msseg_tool::Usage_error &e) {
      std::cerr << "msseg " << name << ": error: " << e.what() << "\n";
      return msseg_tool::exit_usage;
    } catch (const std::exception &e) {
      std::cerr << "msseg " << name << ": error: " << e.what() << "\n";
      return msseg_tool::exit_failure;
    }
  }
  std::cerr << "msseg: unknown subcommand '" << name << "' (see 'msseg --help')\n";
  return msseg_tool::exit_usage;
}
