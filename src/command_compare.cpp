// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// msseg compare MESH [--charts N] [--reference REF.seg ...] [--methods LIST] [--json FILE]
// [--save-labels DIR]: ours, its ablations and CGAL's segmentations on one mesh, timed and
// scored, each method's labels optionally saved as DIR/<method>.seg.
#include "commands.h"
#include "evaluation_report.h"
#include "exit_codes.h"
#include "mesh_io.h"
#include "output_files.h"
#include "segmentation_methods.h"
#include "tool_options.h"

#include <msseg/io/read_face_labels.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

namespace msseg_tool {

namespace {

namespace po = boost::program_options;
namespace fs = std::filesystem;

const char *const compare_usage =
    "usage: msseg compare MESH [--charts N] [--reference REF.seg ...] [--methods LIST] "
    "[--chart-cost COST] [--json FILE] [--save-labels DIR]";

/// the most frequent segment count among the references (the PSB's nSeg-ByModel rule), the
/// smallest on ties.
std::size_t mode_segment_count(const std::vector<std::vector<std::size_t>> &references) {
  std::map<std::size_t, std::size_t> frequency;
  for (const auto &r : references)
    ++frequency[count_segments(r)];
  std::size_t best = 0, best_frequency = 0;
  for (const auto &[count, n] : frequency)
    if (n > best_frequency) {
      best = count;
      best_frequency = n;
    }
  return best;
}

/// Everything `msseg compare` reads from its command line.
struct Compare_options {
  std::string mesh_path, json_path, labels_dir;
  std::vector<std::string> reference_paths, methods;
  bool save_labels = false;
  Method_settings settings;
  std::size_t charts = 0; ///< 0: from the references
};

/// parses and checks `args`; returns false on --help.
bool parse_compare_options(const Arguments &args, Compare_options &o) {
  Command_line line(compare_usage,
                    "Runs several segmentation methods on MESH (OFF, OBJ, PLY or STL) and prints\n"
                    "one table: seconds per method, number of segments and, with --reference,\n"
                    "the Princeton Segmentation Benchmark metrics averaged over the references\n"
                    "(see 'msseg evaluate --help' and doc/metrics.md). With --save-labels DIR,\n"
                    "each method's segmentation is also written to DIR/<method>.seg, one line\n"
                    "per input face, for 'msseg render' or 'msseg evaluate'. Methods:\n" +
                        method_descriptions());
  std::string methods_text;
  Chart_cost_text chart_cost;
  line.visible.add_options()("help,h", "print this help and exit")(
      "charts", po::value<std::size_t>(&o.charts)->value_name("N"),
      "segments asked of ours and VSA (default: the most frequent segment count of the "
      "references, else 8)")(
      "reference", po::value<std::vector<std::string>>(&o.reference_paths)->value_name("REF.seg"),
      "a ground-truth segmentation (repeatable); adds the PSB metrics, averaged over them")(
      "methods", po::value<std::string>(&methods_text)->value_name("LIST"),
      "comma-separated methods to run (default: all)");
  line.visible.add(method_options(o.settings, chart_cost));
  line.visible.add_options()("sharp-angle",
                             po::value<double>(&o.settings.sharp_angle)->default_value(60),
                             "dihedral angle in degrees above which sharp_edges_segmentation cuts")(
      "save-labels", po::value<std::string>(&o.labels_dir)->value_name("DIR"),
      "write DIR/<method>.seg for every method run: one segment id per line, one line per "
      "face of MESH in its file order (PSB .seg format, as 'msseg segment --labels'); DIR "
      "is created if missing (its parent must exist); files of those names are replaced")(
      "json", po::value<std::string>(&o.json_path)->value_name("FILE"),
      "also write the results as JSON to FILE ('-' for standard output)");
  line.hidden.add_options()("mesh", po::value<std::string>(&o.mesh_path));
  line.positional.add("mesh", 1);
  if (!line.parse(args))
    return false;
  if (o.mesh_path.empty())
    throw Usage_error(std::string("missing MESH (") + compare_usage + ")");
  if (line.vm.count("charts") && o.charts == 0)
    throw Usage_error("--charts must be at least 1");
  finish_method_settings(o.settings, chart_cost, line.vm);
  if (!(o.settings.sharp_angle > 0 && o.settings.sharp_angle < 180))
    throw Usage_error("--sharp-angle must be in (0, 180)");
  o.methods = methods_text.empty() ? method_names() : parse_methods(methods_text);
  o.save_labels = line.vm.count("save-labels") > 0;
  std::error_code ec;
  if (o.save_labels) {
    if (o.labels_dir.empty())
      throw Usage_error("--save-labels needs a folder");
    if (fs::exists(o.labels_dir, ec) && !fs::is_directory(o.labels_dir, ec))
      throw Usage_error("--save-labels: '" + o.labels_dir + "' exists and is not a folder");
  }
  return true;
}

/// adds --json and, with --save-labels, the label file of every method to `outputs` (the
/// folder is made when they are written); returns the label files.
std::vector<std::string> add_outputs(const Compare_options &o, Output_files &outputs) {
  std::vector<std::string> label_paths;
  for (std::size_t m = 0; o.save_labels && m < o.methods.size(); ++m) {
    label_paths.push_back((fs::path(o.labels_dir) / (o.methods[m] + ".seg")).string());
    outputs.add("--save-labels", label_paths.back(), true);
  }
  if (!o.json_path.empty())
    outputs.add("--json", o.json_path);
  return label_paths;
}

std::string table_head(const Compare_options &o, const Loaded_mesh &loaded,
                       std::size_t references) {
  std::ostringstream table;
  table << "mesh " << o.mesh_path << ": " << loaded.input_face_to_face.size() << " faces; "
        << o.settings.charts << " charts asked of ours and vsa";
  if (o.settings.distance != "crease-concavity")
    table << "; ours with --chart-cost " << o.settings.distance;
  if (references > 0)
    table << "; metrics averaged over " << references
          << (references == 1 ? " reference" : " references");
  table << "\n\nmethod       seconds  segments";
  if (references > 0)
    for (const std::string &name : metric_names) {
      char cell[16];
      std::snprintf(cell, sizeof cell, "%8s", name.c_str());
      table << cell;
    }
  table << "\n";
  return table.str();
}

int compare(const Arguments &args) {
  Compare_options o;
  if (!parse_compare_options(args, o))
    return exit_ok;
  std::vector<std::string> inputs = o.reference_paths;
  inputs.push_back(o.mesh_path);
  Output_files outputs(inputs);
  const std::vector<std::string> label_paths = add_outputs(o, outputs);
  const Loaded_mesh loaded = load_mesh(o.mesh_path);
  // Rows that loading removed (duplicate and degenerate faces) are scored as faces of their own.
  const Scoring_mesh scoring = scoring_mesh(loaded);
  std::vector<std::vector<std::size_t>> references, file_references;
  for (const std::string &path : o.reference_paths) {
    file_references.push_back(msseg::io::read_face_labels(path, loaded.input_face_to_face.size()));
    references.push_back(scoring_labels_of_rows(scoring, file_references.back()));
  }
  o.settings.charts = o.charts             ? o.charts
                      : references.empty() ? 8
                                           : mode_segment_count(file_references);

  std::string table = table_head(o, loaded, references.size());
  nlohmann::ordered_json json;
  json["mesh"] = o.mesh_path;
  json["faces"] = loaded.input_face_to_face.size();
  json["charts"] = o.settings.charts;
  json["distance"] = o.settings.distance;
  json["references"] = o.reference_paths;
  json["methods"] = nlohmann::ordered_json::array();
  for (std::size_t m = 0; m < o.methods.size(); ++m) {
    const Method_result result = run_method(o.methods[m], loaded.mesh, o.settings);
    const std::size_t segments = count_segments(result.labels);
    char head[64];
    std::snprintf(head, sizeof head, "%-11s %8.2f  %8zu", o.methods[m].c_str(), result.seconds,
                  segments);
    table += head;
    nlohmann::ordered_json entry = {
        {"method", o.methods[m]}, {"seconds", json_number(result.seconds)}, {"segments", segments}};
    if (!references.empty()) {
      const msseg::Segmentation_metrics mean =
          mean_against(scoring.mesh, scoring_labels_of_faces(scoring, result.labels), references);
      for (const auto &v : metric_values(mean))
        table += format_cell(v, 8, 3);
      entry["metrics"] = metrics_json(mean);
    }
    table += "\n";
    if (!label_paths.empty()) {
      outputs.write(label_paths[m], labels_text(labels_of_input_faces(loaded, result.labels)));
      entry["labels"] = label_paths[m];
    }
    json["methods"].push_back(entry);
    std::cerr << "msseg compare: " << o.methods[m] << " done\n";
  }
  if (o.json_path != "-")
    std::cout << table;
  if (!o.json_path.empty())
    outputs.write(o.json_path, json.dump(2) + "\n");
  outputs.commit();
  return exit_ok;
}

} // namespace

int run_compare(const Arguments &args) {
  return run_reporting_errors("compare", [&] { return compare(args); });
}

} // namespace msseg_tool
