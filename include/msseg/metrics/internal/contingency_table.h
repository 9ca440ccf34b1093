// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The overlap of two face labellings, shared by the region-based benchmark metrics.
#ifndef MSSEG_METRICS_INTERNAL_CONTINGENCY_TABLE_H
#define MSSEG_METRICS_INTERNAL_CONTINGENCY_TABLE_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace msseg {
namespace internal {

/// Segments of S1 (rows) against segments of S2 (columns), by face count and by area.
/// Only non-empty cells are stored, so building it is O(F) whatever the label counts.
struct Contingency_table {
  struct Cell {
    std::size_t row, column;
    std::size_t count = 0;
    double area = 0;
  };
  std::vector<std::size_t> row_count, column_count; // faces per segment
  std::vector<double> row_area, column_area;        // area per segment
  std::vector<Cell> cells;
  std::size_t number_of_faces = 0;
  double total_area = 0;
};

/// indexes labels by order of first appearance, so any label values work (PSB ones are 0..n-1).
template <class Label> struct Label_indexer {
  std::unordered_map<Label, std::size_t> index;
  std::size_t operator()(const Label &label) {
    return index.emplace(label, index.size()).first->second;
  }
};

template <class FaceGraph, class SegmentationMap, class ReferenceMap, class NamedParameters>
Contingency_table contingency_table(const FaceGraph &g, SegmentationMap segmentation,
                                    ReferenceMap reference, const NamedParameters &np) {
  using Label1 = typename boost::property_traits<SegmentationMap>::value_type;
  using Label2 = typename boost::property_traits<ReferenceMap>::value_type;
  Label_indexer<Label1> rows;
  Label_indexer<Label2> columns;
  std::unordered_map<std::uint64_t, std::size_t> cell_at; // row << 32 | column
  Contingency_table t;
  for (auto f : faces(g)) {
    const std::size_t i = rows(get(segmentation, f)), j = columns(get(reference, f));
    const double a = CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, g, np));
    if (i == t.row_count.size()) {
      t.row_count.push_back(0);
      t.row_area.push_back(0);
    }
    if (j == t.column_count.size()) {
      t.column_count.push_back(0);
      t.column_area.push_back(0);
    }
    const std::uint64_t key = (std::uint64_t(i) << 32) | std::uint64_t(j);
    auto it = cell_at.emplace(key, t.cells.size()).first;
    if (it->second == t.cells.size())
      t.cells.push_back({i, j});
    Contingency_table::Cell &c = t.cells[it->second];
    ++c.count;
    c.area += a;
    ++t.row_count[i];
    ++t.column_count[j];
    t.row_area[i] += a;
    t.column_area[j] += a;
    ++t.number_of_faces;
    t.total_area += a;
  }
  if (t.number_of_faces == 0)
    throw std::invalid_argument("segmentation metrics need a mesh with at least one face");
  return t;
}

} // namespace internal
} // namespace msseg

#endif // MSSEG_METRICS_INTERNAL_CONTINGENCY_TABLE_H
