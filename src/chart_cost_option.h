// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// `--chart-cost` (and its earlier name `--distance`): the tool's names for msseg's chart cost
// models, in one table.
#ifndef MSSEG_TOOL_CHART_COST_OPTION_H
#define MSSEG_TOOL_CHART_COST_OPTION_H

#include "exit_codes.h"

#include <msseg/Automatic_chart_cost.h>
#include <msseg/Crease_and_concavity_chart_cost.h>
#include <msseg/Crease_chart_cost.h>
#include <msseg/Feature_sensitive_chart_cost.h>
#include <msseg/Mcgim_chart_cost.h>
#include <msseg/parameters.h>

#include <array>
#include <cstddef>
#include <iterator>
#include <string>

namespace msseg_tool {

/// one value per model of `ChartCost` the tool offers.
enum class Chart_distance { crease_concavity, feature, crease, mcgim, automatic };

/// A row of the table below: a model, its name on the command line and what it charges.
struct Chart_cost_option {
  Chart_distance cost;
  const char *name;
  const char *description;
};

/// Every model the tool offers, in the order the help and the messages list them; the model
/// of each is in `run_with_chart_cost()`.
inline constexpr Chart_cost_option chart_cost_options[] = {
    {Chart_distance::crease_concavity, "crease-concavity",
     "creases beyond the noise, then concave turning; the default"},
    {Chart_distance::feature, "feature", "the paper's eq. 3"},
    {Chart_distance::crease, "crease", "squared normal difference"},
    {Chart_distance::mcgim, "mcgim", "MCGIM's eq. 4"},
    {Chart_distance::automatic, "auto", "crease on CAD-like meshes, else feature"}};

/// every `Chart_distance`, in the table's order.
inline constexpr auto all_chart_distances = [] {
  std::array<Chart_distance, std::size(chart_cost_options)> all{};
  for (std::size_t k = 0; k < all.size(); ++k)
    all[k] = chart_cost_options[k].cost;
  return all;
}();

/// the `--chart-cost` name of `d`.
inline const char *chart_distance_name(Chart_distance d) {
  for (const Chart_cost_option &c : chart_cost_options)
    if (c.cost == d)
      return c.name;
  return "feature";
}

/// the names, "a, b or c" (`with_mcgim` false leaves out `mcgim`, which compare and benchmark
/// run as ours-mcgim); with `described`, each followed by its description in brackets.
inline std::string chart_cost_names(bool with_mcgim, bool described) {
  std::string text;
  const std::size_t n = std::size(chart_cost_options) - (with_mcgim ? 0 : 1);
  std::size_t k = 0;
  for (const Chart_cost_option &c : chart_cost_options) {
    if (!with_mcgim && c.cost == Chart_distance::mcgim)
      continue;
    text += k == 0 ? "" : k + 1 == n ? " or " : ", ";
    text += c.name;
    if (described)
      text += std::string(" (") + c.description + ")";
    ++k;
  }
  return text;
}

/// the model named `name`; throws `Usage_error` naming the choices (`allow_mcgim` false leaves
/// out `mcgim`, which compare and benchmark run as ours-mcgim).
inline Chart_distance parse_chart_distance(const std::string &name, bool allow_mcgim = true) {
  for (const Chart_cost_option &c : chart_cost_options)
    if (name == c.name && (allow_mcgim || c.cost != Chart_distance::mcgim))
      return c.cost;
  throw Usage_error("--chart-cost must be " + chart_cost_names(allow_mcgim, false) + ", not '" +
                    name + "'" + (allow_mcgim ? "" : " (ours-mcgim runs the mcgim cost)"));
}

/// returns `run(np')`, with `np'` = `np` plus `chart_cost` set to the model of `d`.
template <class NamedParameters, class Run>
auto run_with_chart_cost(Chart_distance d, const NamedParameters &np, Run run) {
  namespace mp = msseg::parameters;
  switch (d) {
  case Chart_distance::crease_concavity:
    return run(mp::chart_cost(msseg::Crease_and_concavity_chart_cost(), np));
  case Chart_distance::crease:
    return run(mp::chart_cost(msseg::Crease_chart_cost(), np));
  case Chart_distance::mcgim:
    return run(mp::chart_cost(msseg::Mcgim_chart_cost(), np));
  case Chart_distance::automatic:
    return run(mp::chart_cost(msseg::Automatic_chart_cost(), np));
  default:
    return run(mp::chart_cost(msseg::Feature_sensitive_chart_cost(), np));
  }
}

} // namespace msseg_tool

#endif
