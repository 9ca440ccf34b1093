// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The subcommands of the msseg tool. Each lives in its own command_<name>.cpp and returns
// the process exit status: 0 on success, 2 for usage or input errors, 1 for anything else.
#ifndef MSSEG_TOOL_COMMANDS_H
#define MSSEG_TOOL_COMMANDS_H

#include <string>
#include <vector>

namespace msseg_tool {

using Arguments = std::vector<std::string>; // the arguments after the subcommand's name

int run_segment(const Arguments &args);
int run_smooth(const Arguments &args);
int run_evaluate(const Arguments &args);
int run_render(const Arguments &args);
int run_compare(const Arguments &args);
int run_benchmark(const Arguments &args);
int run_atlas(const Arguments &args);

} // namespace msseg_tool

#endif
