// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// msseg compare MESH [--charts N] [--reference REF.seg ...] [--methods LIST] [--json FILE]
// [--save-labels DIR]: ours, its ablations and CGAL's segmentations on one mesh, timed and
// scored, each method's labels optionally saved as DIR/<method>.seg.
#include "commands.h"
#include "evaluation_report.h"
#include "exit_codes.h"
#include "mesh_io.h"
#include "segmentation_methods.h"

#include <msseg/input_error.h>

#include <boost/program_options.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

namespace msseg_tool {

namespace {

namespace po = boost::program_options;

const char* const compare_usage =
    "usage: msseg compare MESH [--charts N] [--reference REF.seg ...] [--methods LIST] "
    "[--distance D] [--json FILE] [--save-labels DIR]";

/// the most frequent segment count among the references (the PSB's nSeg-ByModel rule), the
/// smallest on ties.
std::size_t mode_segment_count(const std::vector<std::vector<std::size_t>>& references) {
  std::map<std::size_t, std::size_t> frequency;
  for (const auto& r : references)
    ++frequency[count_segments(r)];
  std::size_t best = 0, best_frequency = 0;
  for (const auto& [count, n] : frequency)
    if (n > best_frequency) {
      best = count;
      best_frequency = n;
    }
  return best;
}

} // namespace

int run_compare(const Arguments& args) {
  try {
    std::string mesh_path, json_path, methods_text, labels_dir, distance = "feature";
    std::vector<std::string> reference_paths;
    Method_settings settings;
    std::size_t charts = 0;
    po::options_description visible("options");
    visible.add_options()("help,h", "print this help and exit")(
        "charts", po::value<std::size_t>(&charts)->value_name("N"),
        "segments asked of ours and VSA (default: the most frequent segment count of the "
        "references, else 8)")(
        "reference", po::value<std::vector<std::string>>(&reference_paths)->value_name("REF.seg"),
        "a ground-truth segmentation (repeatable); adds the PSB metrics, averaged over them")(
        "methods", po::value<std::string>(&methods_text)->value_name("LIST"),
        "comma-separated methods to run (default: all)")(
        "sdf-clusters", po::value<std::size_t>(&settings.sdf_clusters)->default_value(5),
        "number of SDF clusters of CGAL's SDF segmentation")(
        "sharp-angle", po::value<double>(&settings.sharp_angle)->default_value(60),
        "dihedral angle in degrees above which sharp_edges_segmentation cuts")(
        "distance", po::value<std::string>(&distance)->default_value(distance)->value_name("D"),
        "chart distance of ours and ours-no-ms: feature (eq. 3), crease (squared normal "
        "difference) or auto (see 'msseg segment --help')")(
        "save-labels", po::value<std::string>(&labels_dir)->value_name("DIR"),
        "write DIR/<method>.seg for every method run: one segment id per line, one line per "
        "face of MESH in its file order (PSB .seg format, as 'msseg segment --labels'); DIR "
        "is created if missing (its parent must exist); files of those names are replaced")(
        "json", po::value<std::string>(&json_path)->value_name("FILE"),
        "also write the results as JSON to FILE ('-' for standard output)");
    po::options_description all;
    all.add(visible).add_options()("mesh", po::value<std::string>(&mesh_path));
    po::positional_options_description positional;
    positional.add("mesh", 1);
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
    if (vm.count("help")) {
      std::cout << compare_usage << "\n\n"
                << "Runs several segmentation methods on MESH (OFF, OBJ, PLY or STL) and prints\n"
                   "one table: seconds per method, number of segments and, with --reference,\n"
                   "the Princeton Segmentation Benchmark metrics averaged over the references\n"
                   "(see 'msseg evaluate --help' and doc/metrics.md). With --save-labels DIR,\n"
                   "each method's segmentation is also written to DIR/<method>.seg, one line\n"
                   "per input face, for 'msseg render' or 'msseg evaluate'. Methods:\n"
                << method_descriptions() << "\n"
                << visible << "\n";
      return exit_ok;
    }
    po::notify(vm);
    if (mesh_path.empty())
      throw Usage_error(std::string("missing MESH (") + compare_usage + ")");
    if (vm.count("charts") && charts == 0)
      throw Usage_error("--charts must be at least 1");
    if (settings.sdf_clusters < 2)
      throw Usage_error("--sdf-clusters must be at least 2");
    if (!(settings.sharp_angle > 0 && settings.sharp_angle < 180))
      throw Usage_error("--sharp-angle must be in (0, 180)");
    settings.distance = parse_chart_distance(distance, false);
    const std::vector<std::string> methods =
        methods_text.empty() ? method_names() : parse_methods(methods_text);
    if (!json_path.empty() && json_path != "-") {
      check_output_path(mesh_path, json_path);
      for (const std::string& r : reference_paths)
        check_output_path(r, json_path);
    }
    namespace fs = std::filesystem;
    const bool save_labels = vm.count("save-labels") > 0;
    std::error_code ec;
    if (save_labels) {
      if (labels_dir.empty())
        throw Usage_error("--save-labels needs a folder");
      if (fs::exists(labels_dir, ec) && !fs::is_directory(labels_dir, ec))
        throw Usage_error("--save-labels: '" + labels_dir + "' exists and is not a folder");
      if (!fs::exists(labels_dir, ec))
        check_output_path(mesh_path, labels_dir); // its parent exists and is writable
    }
    const Loaded_mesh loaded = load_mesh(mesh_path);
    std::vector<std::vector<std::size_t>> references;
    for (const std::string& path : reference_paths)
      references.push_back(read_mesh_face_labels(loaded, path));
    settings.charts = charts ? charts : references.empty() ? 8 : mode_segment_count(references);
    // The inputs are good: make DIR, and check every label file before any method runs.
    std::vector<std::string> label_paths;
    if (save_labels) {
      if (!fs::is_directory(labels_dir, ec) && !fs::create_directory(labels_dir, ec))
        throw Usage_error("--save-labels: cannot create folder '" + labels_dir + "'" +
                          (ec ? " (" + ec.message() + ")" : std::string()));
      for (const std::string& method : methods) {
        const std::string path = (fs::path(labels_dir) / (method + ".seg")).string();
        check_output_path(mesh_path, path);
        for (const std::string& r : reference_paths)
          check_output_path(r, path);
        if (!json_path.empty() && json_path != "-" &&
            fs::weakly_canonical(json_path, ec) == fs::weakly_canonical(path, ec))
          throw Usage_error("--json '" + json_path + "' is also a --save-labels file");
        label_paths.push_back(path);
      }
    }

    std::ostringstream table, json;
    table << "mesh " << mesh_path << ": " << loaded.input_face_to_face.size() << " faces; "
          << settings.charts << " charts asked of ours and vsa";
    if (settings.distance != Chart_distance::feature)
      table << "; ours with --distance " << chart_distance_name(settings.distance);
    if (!references.empty())
      table << "; metrics averaged over " << references.size()
            << (references.size() == 1 ? " reference" : " references");
    table << "\n\nmethod       seconds  segments";
    if (!references.empty())
      for (const std::string& name : metric_names) {
        char cell[16];
        std::snprintf(cell, sizeof cell, "%8s", name.c_str());
        table << cell;
      }
    table << "\n";
    json << "{\n  \"mesh\": " << json_string(mesh_path)
         << ",\n  \"faces\": " << loaded.input_face_to_face.size()
         << ",\n  \"charts\": " << settings.charts
         << ",\n  \"distance\": " << json_string(chart_distance_name(settings.distance))
         << ",\n  \"references\": [";
    for (std::size_t r = 0; r < reference_paths.size(); ++r)
      json << (r ? ", " : "") << json_string(reference_paths[r]);
    json << "],\n  \"methods\": [";

    for (std::size_t m = 0; m < methods.size(); ++m) {
      const Method_result result = run_method(methods[m], loaded.mesh, settings);
      const std::size_t segments = count_segments(result.labels);
      char head[64];
      std::snprintf(head, sizeof head, "%-11s %8.2f  %8zu", methods[m].c_str(), result.seconds,
                    segments);
      table << head;
      json << (m ? "," : "") << "\n    {\"method\": " << json_string(methods[m])
           << ", \"seconds\": " << json_number(result.seconds) << ", \"segments\": " << segments;
      if (!references.empty()) {
        const msseg::Segmentation_metrics mean = mean_against(loaded.mesh, result.labels, references);
        for (const auto& v : metric_values(mean))
          table << format_cell(v, 8, 3);
        json << ", \"metrics\": " << metrics_json(mean);
      }
      table << "\n";
      if (!label_paths.empty()) {
        std::ostringstream seg;
        for (std::size_t label : labels_of_input_faces(loaded, result.labels))
          seg << label << "\n";
        write_text_file(label_paths[m], seg.str());
        json << ", \"labels\": " << json_string(label_paths[m]);
      }
      json << "}";
      std::cerr << "msseg compare: " << methods[m] << " done\n";
    }
    json << "\n  ]\n}\n";
    if (json_path != "-")
      std::cout << table.str();
    if (!json_path.empty())
      write_text_file(json_path, json.str());
    return exit_ok;
  } catch (const po::error& e) {
    std::cerr << "msseg compare: " << e.what() << " (see 'msseg compare --help')\n";
    return exit_usage;
  } catch (const Usage_error& e) {
    std::cerr << "msseg compare: " << e.what() << "\n";
    return exit_usage;
  } catch (const msseg::Input_error& e) {
    std::cerr << "msseg compare: " << e.what() << "\n";
    return exit_usage;
  }
}

} // namespace msseg_tool
