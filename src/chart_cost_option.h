// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// `--chart-cost` (and its earlier name `--distance`): the library's names of its chart cost
// models (msseg/chart_cost_by_name.h) as the tool's option.
#ifndef MSSEG_TOOL_CHART_COST_OPTION_H
#define MSSEG_TOOL_CHART_COST_OPTION_H

#include "exit_codes.h"

#include <msseg/chart_cost_by_name.h>
#include <msseg/parameters.h>

#include <cstddef>
#include <iterator>
#include <string>

namespace msseg_tool {

/// the names, "a, b or c" (`with_mcgim` false leaves out `mcgim`, which compare and benchmark
/// run as ours-mcgim); with `described`, each followed by its description in brackets.
inline std::string chart_cost_names(bool with_mcgim, bool described) {
  std::string text;
  const std::size_t n = std::size(msseg::chart_cost_names) - (with_mcgim ? 0 : 1);
  std::size_t k = 0;
  for (const msseg::Chart_cost_name &c : msseg::chart_cost_names) {
    if (!with_mcgim && std::string(c.name) == "mcgim")
      continue;
    text += k == 0 ? "" : k + 1 == n ? " or " : ", ";
    text += c.name;
    if (described)
      text += std::string(" (") + c.description + ")";
    ++k;
  }
  return text;
}

/// `name`, once checked to be a name of `msseg::chart_cost_names`; throws `Usage_error` naming
/// the choices (`allow_mcgim` false leaves out `mcgim`, which compare and benchmark run as
/// ours-mcgim).
inline std::string parse_chart_cost(const std::string &name, bool allow_mcgim = true) {
  for (const msseg::Chart_cost_name &c : msseg::chart_cost_names)
    if (name == c.name && (allow_mcgim || name != "mcgim"))
      return name;
  throw Usage_error("--chart-cost must be " + chart_cost_names(allow_mcgim, false) + ", not '" +
                    name + "'" + (allow_mcgim ? "" : " (ours-mcgim runs the mcgim cost)"));
}

/// returns `run(np')`, with `np'` = `np` plus `chart_cost` set to the model named `name` (a
/// name `parse_chart_cost()` accepted).
template <class NamedParameters, class Run>
auto run_with_chart_cost(const std::string &name, const NamedParameters &np, Run run) {
  return msseg::with_chart_cost_named(
      name, [&](const auto &cost) { return run(msseg::parameters::chart_cost(cost, np)); });
}

} // namespace msseg_tool

#endif
