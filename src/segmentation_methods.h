// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The segmentation methods that compare and benchmark run side by side: ours and two
// ablations, CGAL's VSA, SDF and sharp-edge segmentations.
#ifndef MSSEG_TOOL_SEGMENTATION_METHODS_H
#define MSSEG_TOOL_SEGMENTATION_METHODS_H

#include "chart_cost_option.h"
#include "mesh_io.h"

#include <msseg/parameters.h>

#include <cstddef>
#include <string>
#include <vector>

namespace msseg_tool {

struct Method_settings {
  std::size_t charts = 8;       ///< segments asked of ours and VSA
  std::size_t sdf_clusters = 5; ///< clusters of CGAL's SDF segmentation
  double sharp_angle = 60;      ///< dihedral angle threshold in degrees of sharp_edges_segmentation
  /// chart distance of ours and ours-no-ms (ours-mcgim always uses MCGIM's).
  std::string distance = "crease-concavity";
};

struct Method_result {
  std::vector<std::size_t> labels; ///< per mesh face
  double seconds = 0;
};

/// the method names, in table order: ours, ours-no-ms, ours-mcgim, vsa, sdf, sharp.
const std::vector<std::string> &method_names();
/// one line per method for --help.
std::string method_descriptions();
/// splits a comma-separated list and checks every name; throws `Usage_error`.
std::vector<std::string> parse_methods(const std::string &list);

/// runs the method `name` on `mesh` (copied where the method needs a mutable mesh).
Method_result run_method(const std::string &name, const Mesh &mesh,
                         const Method_settings &settings);

} // namespace msseg_tool

#endif
