// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_CHART_COST_BY_NAME_H
#define MSSEG_CHART_COST_BY_NAME_H

#include <msseg/Automatic_chart_cost.h>
#include <msseg/Crease_and_concavity_chart_cost.h>
#include <msseg/Crease_chart_cost.h>
#include <msseg/Feature_sensitive_chart_cost.h>
#include <msseg/Mcgim_chart_cost.h>

#include <cstddef>
#include <iterator>
#include <stdexcept>
#include <string>
#include <tuple>

namespace msseg {

/// \ingroup PkgMSSegChartCosts
/// A chart cost model's name, as `msseg segment --chart-cost` and Python's `chart_cost` take
/// it, and what it charges.
struct Chart_cost_name {
  const char *name;        ///< the name
  const char *description; ///< what the model charges, in a few words
};

/// \ingroup PkgMSSegChartCosts
/// The package's models of `ChartCost` and `ChartDependentChartCost`, each default
/// constructed by `with_chart_cost_named()`, in the order of `chart_cost_names`.
using Named_chart_costs = std::tuple<Crease_and_concavity_chart_cost, Feature_sensitive_chart_cost,
                                     Crease_chart_cost, Mcgim_chart_cost, Automatic_chart_cost>;

/// \ingroup PkgMSSegChartCosts
/// The names of the models of `Named_chart_costs`, in its order, which is also the order in
/// which messages list them.
inline constexpr Chart_cost_name chart_cost_names[] = {
    {"crease-concavity", "creases beyond the noise, then concave turning; the default"},
    {"feature", "the paper's eq. 3"},
    {"crease", "squared normal difference"},
    {"mcgim", "MCGIM's eq. 4"},
    {"auto", "crease on CAD-like meshes, else feature"}};

static_assert(std::size(chart_cost_names) == std::tuple_size_v<Named_chart_costs>,
              "one name per model");

/// \ingroup PkgMSSegChartCosts
/// returns the names of `chart_cost_names` as a list, "a, b, c or d".
inline std::string chart_cost_choices() {
  std::string text;
  const std::size_t n = std::size(chart_cost_names);
  for (std::size_t k = 0; k < n; ++k)
    text += std::string(k == 0 ? "" : k + 1 == n ? " or " : ", ") + chart_cost_names[k].name;
  return text;
}

namespace internal {

/// `visit` on the model at `index` of `Named_chart_costs`, a model at `k` or after it.
template <std::size_t k = 0, class Visit>
decltype(auto) with_chart_cost_at(std::size_t index, Visit &visit) {
  using Cost = std::tuple_element_t<k, Named_chart_costs>;
  if constexpr (k + 1 == std::tuple_size_v<Named_chart_costs>)
    return visit(Cost());
  else
    return index == k ? visit(Cost()) : with_chart_cost_at<k + 1>(index, visit);
}

} // namespace internal

/// \ingroup PkgMSSegChartCosts
/// calls `visit(cost)` with `cost` the default-constructed model of `Named_chart_costs` whose
/// name in `chart_cost_names` is `name`, and returns what it returns.
///
/// \tparam Visit a callable taking any of the models, and returning the same type for each
/// \param name a name of `chart_cost_names`
/// \param visit what to call with the model
/// \returns `visit(cost)`
/// \throws std::invalid_argument naming the choices, if `name` is none of them
template <class Visit> decltype(auto) with_chart_cost_named(const std::string &name, Visit visit) {
  for (std::size_t k = 0; k < std::size(chart_cost_names); ++k)
    if (name == chart_cost_names[k].name)
      return internal::with_chart_cost_at(k, visit);
  throw std::invalid_argument("the chart cost must be " + chart_cost_choices() + ", not '" + name +
                              "'");
}

} // namespace msseg

#endif
