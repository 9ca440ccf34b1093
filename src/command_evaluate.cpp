// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// msseg evaluate MESH PRED.seg REF.seg [REF.seg ...] [--json FILE]: the Princeton
// Segmentation Benchmark's metrics of one segmentation against human references.
#include "commands.h"
#include "evaluation_report.h"
#include "exit_codes.h"
#include "mesh_io.h"
#include "output_files.h"
#include "tool_options.h"

#include <msseg/io/read_face_labels.h>

#include <algorithm>
#include <iostream>
#include <sstream>

namespace msseg_tool {

namespace {

namespace po = boost::program_options;

const char *const usage_line =
    "usage: msseg evaluate MESH SEGMENTATION.seg REFERENCE.seg [REFERENCE.seg ...] [--json FILE]";

/// the table: mean, min and max of each metric over the references.
std::string metrics_table(const std::vector<msseg::Segmentation_metrics> &per_reference,
                          const msseg::Segmentation_metrics &mean) {
  std::ostringstream table;
  table << "metric      mean       min       max\n";
  const auto mean_values = metric_values(mean);
  std::size_t cd_defined = 0;
  for (const auto &m : per_reference)
    cd_defined += m.cut_discrepancy.has_value();
  for (std::size_t i = 0; i < metric_names.size(); ++i) {
    std::optional<double> low, high;
    for (const auto &m : per_reference) {
      const std::optional<double> v = metric_values(m)[i];
      if (!v)
        continue;
      low = low ? std::min(*low, *v) : *v;
      high = high ? std::max(*high, *v) : *v;
    }
    std::string name = metric_names[i];
    name.resize(6, ' ');
    table << name << format_cell(mean_values[i], 10) << format_cell(low, 10)
          << format_cell(high, 10) << "\n";
  }
  if (cd_defined < per_reference.size())
    table << "\nCD is defined for " << cd_defined << " of " << per_reference.size()
          << " references (undefined where either segmentation has a single segment).\n";
  return table.str();
}

int evaluate(const Arguments &args) {
  Command_line line(
      usage_line,
      "Scores SEGMENTATION.seg on MESH (OFF, OBJ, PLY or STL) against one or more\n"
      "REFERENCE.seg files with the four metrics of the Princeton Segmentation Benchmark\n"
      "(Chen, Golovinskiy, Funkhouser, SIGGRAPH 2009), and prints their mean, minimum\n"
      "and maximum over the references. A .seg file has one integer label per line,\n"
      "one line per face of MESH in file order. All values are distances, 0 for a\n"
      "perfect match:\n"
      "  CD     Cut Discrepancy: mean distance along mesh edges between the vertices of\n"
      "         the two sets of cuts, over the mean radius of the mesh (n/a when either\n"
      "         segmentation has a single segment; averaged where defined)\n"
      "  HD     Hamming distance (Rm + Rf) / 2, by area; Rm = missing rate (area of the\n"
      "         reference segments outside their best-matching segment), Rf = false alarm\n"
      "         rate (the same with the roles swapped)\n"
      "  1-RI   one minus the Rand index over pairs of faces\n"
      "  GCE    global consistency error\n"
      "  LCE    local consistency error\n"
      "See doc/metrics.md for the exact definitions.");
  std::string json_path;
  std::vector<std::string> inputs;
  line.visible.add_options()("help,h", "print this help and exit")(
      "json", po::value<std::string>(&json_path)->value_name("FILE"),
      "also write every value, per reference and averaged, as JSON to FILE ('-' for standard "
      "output)");
  line.hidden.add_options()("input", po::value<std::vector<std::string>>(&inputs));
  line.positional.add("input", -1);
  if (!line.parse(args))
    return exit_ok;
  if (inputs.size() < 3)
    throw Usage_error(std::string(inputs.empty()       ? "missing MESH"
                                  : inputs.size() == 1 ? "missing SEGMENTATION.seg"
                                                       : "missing REFERENCE.seg") +
                      " (" + usage_line + ")");
  const std::string &mesh_path = inputs[0];
  const std::string &segmentation_path = inputs[1];
  const std::vector<std::string> reference_paths(inputs.begin() + 2, inputs.end());
  Output_files outputs(inputs);
  if (!json_path.empty())
    outputs.add("--json", json_path);

  const Loaded_mesh loaded = load_mesh(mesh_path);
  const std::size_t rows = loaded.input_face_to_face.size();
  // Rows that loading removed (duplicate and degenerate faces) are scored as faces of their own.
  const Scoring_mesh scoring = scoring_mesh(loaded);
  const std::vector<std::size_t> file_labels = msseg::io::read_face_labels(segmentation_path, rows);
  const std::vector<std::size_t> labels = scoring_labels_of_rows(scoring, file_labels);
  std::vector<std::vector<std::size_t>> references;
  std::vector<std::size_t> reference_segments;
  for (const std::string &path : reference_paths) {
    const std::vector<std::size_t> r = msseg::io::read_face_labels(path, rows);
    reference_segments.push_back(count_segments(r));
    references.push_back(scoring_labels_of_rows(scoring, r));
  }
  std::vector<msseg::Segmentation_metrics> per_reference;
  const msseg::Segmentation_metrics mean =
      mean_against(scoring.mesh, labels, references, &per_reference);

  if (json_path != "-")
    std::cout << "mesh " << mesh_path << ": " << rows << " faces"
              << (scoring.removed_rows > 0
                      ? " (" + std::to_string(scoring.removed_rows) +
                            " that loading removed, as duplicate or degenerate, each scored as a "
                            "face of its own)"
                      : std::string())
              << "\nsegmentation " << segmentation_path << ": " << count_segments(file_labels)
              << " segments, against " << references.size()
              << (references.size() == 1 ? " reference\n\n" : " references\n\n")
              << metrics_table(per_reference, mean);
  if (!json_path.empty()) {
    nlohmann::ordered_json json;
    json["mesh"] = mesh_path;
    json["faces"] = rows;
    json["faces_removed_by_loading"] = scoring.removed_rows;
    json["segmentation"] = segmentation_path;
    json["segments"] = count_segments(file_labels);
    json["mean"] = metrics_json(mean);
    json["references"] = nlohmann::ordered_json::array();
    for (std::size_t r = 0; r < references.size(); ++r)
      json["references"].push_back({{"path", reference_paths[r]},
                                    {"segments", reference_segments[r]},
                                    {"metrics", metrics_json(per_reference[r])}});
    outputs.write(json_path, json.dump(2) + "\n");
  }
  outputs.commit();
  return exit_ok;
}

} // namespace

int run_evaluate(const Arguments &args) {
  return run_reporting_errors("evaluate", [&] { return evaluate(args); });
}

} // namespace msseg_tool
