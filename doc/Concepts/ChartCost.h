// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Documentation only: this file is read by Doxygen (doc/Doxyfile), never compiled.

/*!
\ingroup PkgMSSegConcepts
\cgalConcept

The cost that Phase 1 of chart growth pays to grow a chart across one edge of the dual graph,
from the face `edge.from_*` into the face `edge.to_*`: the edge weight of its multi-source
Dijkstra, whose distances decide which seed each face joins. `msseg::grow_charts()` adds the
named parameter `chart_distance_epsilon` to every cost, so that no edge is free.

A model's cost depends on the two faces alone. It is computed once per edge and kept, so a
Lloyd iteration regrows only the charts whose seed moved, and the charts do not depend on the
order in which Dijkstra settles faces. A cost that also depends on the chart being grown is a
model of `ChartDependentChartCost` instead.

Optionally, a model has a member function template
`template <class ForEachEdge> void prepare(ForEachEdge for_each_edge)`, called once per mesh
before any cost: `for_each_edge(f)` calls `f(const msseg::Chart_cost_edge&)` on every directed
edge of the dual graph, so that the model can fit itself to the mesh
(`msseg::Automatic_chart_cost` picks its rule there). `msseg::Chart_growing::cost()` returns the
prepared copy.

Requirements: `DefaultConstructible` (the default of the named parameter `chart_cost`) and
`CopyConstructible`.

\cgalHasModel `msseg::Crease_and_concavity_chart_cost` (the default)
\cgalHasModel `msseg::Feature_sensitive_chart_cost` (the paper's eq. 3; the default under
`literal`)
\cgalHasModel `msseg::Crease_chart_cost`
\cgalHasModel `msseg::Automatic_chart_cost`

\sa `ChartDependentChartCost`
*/
class ChartCost {
public:
  /*!
  returns the cost of growing a chart across `edge`.

  The normals of `edge` are unit vectors (the filtered normals in `msseg::segment_mesh()`),
  its centroids those of the two faces.

  The call may run on several threads at once (under `CGAL::Parallel_tag`): it must not change
  state that another call reads.

  \post the result is finite and non-negative (it may be 0)
  */
  double operator()(const msseg::Chart_cost_edge &edge) const;
};
