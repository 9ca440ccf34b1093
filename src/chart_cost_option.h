// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// `--distance`: the tool's names for msseg's chart cost models.
#ifndef MSSEG_TOOL_CHART_COST_OPTION_H
#define MSSEG_TOOL_CHART_COST_OPTION_H

#include "exit_codes.h"

#include <msseg/Automatic_chart_cost.h>
#include <msseg/Crease_and_concavity_chart_cost.h>
#include <msseg/Crease_chart_cost.h>
#include <msseg/Feature_sensitive_chart_cost.h>
#include <msseg/Mcgim_chart_cost.h>
#include <msseg/parameters.h>

#include <string>

namespace msseg_tool {

/// one value per model of `ChartCost` the tool offers.
enum class Chart_distance { crease_concavity, feature, crease, mcgim, automatic };

/// the `--distance` name of `d`.
inline const char *chart_distance_name(Chart_distance d) {
  switch (d) {
  case Chart_distance::crease_concavity:
    return "crease-concavity";
  case Chart_distance::crease:
    return "crease";
  case Chart_distance::mcgim:
    return "mcgim";
  case Chart_distance::automatic:
    return "auto";
  default:
    return "feature";
  }
}

/// every `Chart_distance`, in the order the messages list them.
inline constexpr Chart_distance all_chart_distances[] = {
    Chart_distance::crease_concavity, Chart_distance::feature, Chart_distance::crease,
    Chart_distance::mcgim, Chart_distance::automatic};

/// `crease-concavity` (the default), `feature`, `crease`, `mcgim` or `auto`; throws
/// `Usage_error` naming the choices (`allow_mcgim` false leaves out `mcgim`, which compare and
/// benchmark run as ours-mcgim).
inline Chart_distance parse_chart_distance(const std::string &name, bool allow_mcgim = true) {
  for (Chart_distance d : all_chart_distances)
    if (name == chart_distance_name(d) && (allow_mcgim || d != Chart_distance::mcgim))
      return d;
  if (allow_mcgim)
    throw Usage_error("--distance must be crease-concavity, feature, crease, mcgim or auto, not '" +
                      name + "'");
  throw Usage_error("--distance must be crease-concavity, feature, crease or auto, not '" + name +
                    "' (ours-mcgim runs the mcgim distance)");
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
