// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Documentation only: this file is read by Doxygen (doc/Doxyfile), never compiled.

/*!
\ingroup PkgMSSegConcepts
\cgalConcept

A Phase 1 edge cost that also depends on the chart being grown, as MCGIM's eq. 4 depends on
the mean normal of the chart's faces so far. Each chart carries a `Chart_state`, which starts
as `empty_chart()` and takes in every face that Dijkstra settles in the chart; the cost of an
edge is read from the state of the chart growing across it when the edge is relaxed.

The charts then depend on the order in which faces are settled, (distance, chart, face index),
so they grow on one thread, and every Lloyd iteration regrows them all. A model of `ChartCost`
has neither cost.

`msseg::grow_charts()` tells the two concepts apart by the nested type `Chart_state`
(`msseg::is_chart_dependent_cost`). The optional `prepare()` of `ChartCost` applies here too.

Requirements: `DefaultConstructible` and `CopyConstructible`.

\cgalHasModel `msseg::Mcgim_chart_cost`

\sa `ChartCost`
*/
class ChartDependentChartCost {
public:
  /// what the cost keeps of a chart's faces; `CopyConstructible`.
  typedef unspecified_type Chart_state;

  /// returns the state of a chart that has no face yet.
  Chart_state empty_chart() const;

  /// adds a face of unit normal `normal`, just settled in the chart, to the chart's `state`.
  void add_face(Chart_state &state, const Eigen::Vector3d &normal) const;

  /*!
  returns the cost of growing the chart of `state` across `edge`.

  \post the result is finite and non-negative (it may be 0)
  */
  double operator()(const Chart_state &state, const msseg::Chart_cost_edge &edge) const;
};
