// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_AUTOMATIC_CHART_COST_H
#define MSSEG_AUTOMATIC_CHART_COST_H

#include <msseg/Crease_chart_cost.h>
#include <msseg/Feature_sensitive_chart_cost.h>

#include <CGAL/number_type_config.h>

#include <cmath>

namespace msseg {

/// \ingroup PkgMSSegChartCosts
/// acts as `Crease_chart_cost` on meshes that turn mostly at creases (CAD parts) and as
/// `Feature_sensitive_chart_cost` otherwise (natural shapes).
///
/// Among the directed edges whose normals differ by more than 10 degrees, it counts those
/// above 40 degrees; more than half of them makes it pick the crease rule (`doc/manual.md`).
///
/// \cgalModels{ChartCost}
class Automatic_chart_cost {
public:
  /// picks the rule from the normals of every edge (the optional `prepare()` of `ChartCost`).
  template <class ForEachEdge> void prepare(ForEachEdge for_each_edge) {
    const double gentle = std::cos(10. * CGAL_PI / 180.), sharp = std::cos(40. * CGAL_PI / 180.);
    double turning = 0, sharp_turning = 0;
    for_each_edge([&](const Chart_cost_edge &e) {
      const double c = e.from_normal.dot(e.to_normal);
      if (c < gentle) {
        turning += 1;
        if (c < sharp)
          sharp_turning += 1;
      }
    });
    crease_ = turning > 0 && sharp_turning / turning > 0.5;
  }
  /// the cost of the rule picked.
  double operator()(const Chart_cost_edge &e) const {
    return crease_ ? Crease_chart_cost()(e) : Feature_sensitive_chart_cost()(e);
  }
  /// whether `prepare()` picked the crease rule.
  bool uses_crease_cost() const { return crease_; }

private:
  bool crease_ = false;
};

} // namespace msseg

#endif
