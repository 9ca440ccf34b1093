// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// msseg benchmark PSB_DIR: the Princeton Segmentation Benchmark protocol on a folder laid out
// like the benchmark's data/ folder, per category and overall, for several methods.
#include "commands.h"
#include "evaluation_report.h"
#include "exit_codes.h"
#include "mesh_io.h"
#include "segmentation_methods.h"

#include <msseg/input_error.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

namespace msseg_tool {

namespace {

namespace po = boost::program_options;
namespace fs = std::filesystem;

const char* const benchmark_usage =
    "usage: msseg benchmark PSB_DIR [--methods LIST] [--models IDS] [--distance D] [--json FILE]";

// The benchmark's categories, 20 model ids each from id 1 (Spring, 261-280, has no files).
const char* const category_names[] = {"Human",   "Cup",    "Glasses",   "Airplane", "Ant",
                                      "Chair",   "Octopus", "Table",    "Teddy",    "Hand",
                                      "Plier",   "Fish",   "Bird",      "Spring",   "Armadillo",
                                      "Bust",    "Mech",   "Bearing",   "Vase",     "Fourleg"};

std::string category_of(int id) {
  const int c = (id - 1) / 20;
  return c >= 0 && c < 20 ? category_names[c] : "Other";
}

std::vector<std::size_t> read_segment_counts(const fs::path& path) {
  std::ifstream in(path);
  if (!in)
    throw Usage_error("cannot read '" + path.string() + "' (PSB_DIR must hold nSeg-ByModel.txt)");
  std::vector<std::size_t> counts;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    long value = 0;
    if (!(words >> value) || value < 0)
      throw msseg::Input_error("'" + path.string() + "' line " + std::to_string(number) +
                               ": expected a non-negative segment count");
    counts.push_back(std::size_t(value));
  }
  return counts;
}

std::set<int> parse_ids(const std::string& text) {
  std::set<int> ids;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const std::size_t dash = item.find('-');
    try {
      const int first = std::stoi(item.substr(0, dash));
      const int last = dash == std::string::npos ? first : std::stoi(item.substr(dash + 1));
      for (int id = first; id <= last; ++id)
        ids.insert(id);
    } catch (const std::exception&) {
      throw Usage_error("--models: '" + item + "' is not an id or a range like 1-4");
    }
  }
  return ids;
}

/// sums of metrics to average later; CD over the models where it is defined.
struct Accumulator {
  std::size_t models = 0, cd_models = 0;
  double seconds = 0, segments = 0, cd = 0;
  std::vector<double> sums = std::vector<double>(7, 0.);
  void add(const Method_result& r, std::size_t segment_count, const msseg::Segmentation_metrics& m) {
    ++models;
    seconds += r.seconds;
    segments += double(segment_count);
    const auto values = metric_values(m);
    if (values[0]) {
      cd += *values[0];
      ++cd_models;
    }
    for (std::size_t i = 1; i < values.size(); ++i)
      sums[i] += *values[i];
  }
  std::vector<std::optional<double>> means() const {
    std::vector<std::optional<double>> v(7);
    if (cd_models)
      v[0] = cd / double(cd_models);
    for (std::size_t i = 1; i < 7; ++i)
      v[i] = sums[i] / double(models);
    return v;
  }
};

std::string table_row(const std::string& name, const Accumulator& a) {
  char head[96];
  std::snprintf(head, sizeof head, "%-10s %6zu %9.2f %8.1f", name.c_str(), a.models,
                a.seconds / double(a.models), a.segments / double(a.models));
  std::string row = head;
  for (const auto& v : a.means())
    row += format_cell(v, 8, 3);
  return row + "\n";
}

std::string table_header(const std::string& first) {
  char head[96];
  std::snprintf(head, sizeof head, "%-10s %6s %9s %8s", first.c_str(), "models", "seconds",
                "segments");
  std::string row = head;
  for (const std::string& name : metric_names) {
    char cell[16];
    std::snprintf(cell, sizeof cell, "%8s", name.c_str());
    row += cell;
  }
  return row + "\n";
}

std::string accumulator_json(const Accumulator& a) {
  std::ostringstream out;
  out << "{\"models\": " << a.models << ", \"seconds\": " << json_number(a.seconds / double(a.models))
      << ", \"segments\": " << json_number(a.segments / double(a.models));
  const auto means = a.means();
  for (std::size_t i = 0; i < means.size(); ++i)
    out << ", " << json_string(metric_json_keys[i]) << ": " << json_number(means[i]);
  return out.str() + "}";
}

} // namespace

int run_benchmark(const Arguments& args) {
  try {
    std::string psb_dir, json_path, methods_text = "ours,vsa,sdf", models_text,
        distance = "feature";
    Method_settings settings;
    po::options_description visible("options");
    visible.add_options()("help,h", "print this help and exit")(
        "methods", po::value<std::string>(&methods_text)->default_value(methods_text),
        "comma-separated methods (see 'msseg compare --help')")(
        "models", po::value<std::string>(&models_text)->value_name("IDS"),
        "only these model ids, e.g. 1-4,21 (default: every off/<id>.off)")(
        "sdf-clusters", po::value<std::size_t>(&settings.sdf_clusters)->default_value(5),
        "number of SDF clusters of CGAL's SDF segmentation")(
        "distance", po::value<std::string>(&distance)->default_value(distance)->value_name("D"),
        "chart distance of ours and ours-no-ms: feature, crease or auto (see 'msseg segment "
        "--help')")(
        "json", po::value<std::string>(&json_path)->value_name("FILE"),
        "also write per-model, per-category and overall results as JSON to FILE");
    po::options_description all;
    all.add(visible).add_options()("psb", po::value<std::string>(&psb_dir));
    po::positional_options_description positional;
    positional.add("psb", 1);
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
    if (vm.count("help")) {
      std::cout << benchmark_usage << "\n\n"
                << "Runs the Princeton Segmentation Benchmark protocol on PSB_DIR, laid out as\n"
                   "the benchmark's data/ folder: off/<id>.off, seg/Benchmark/<id>/<id>_<k>.seg\n"
                   "and nSeg-ByModel.txt (line id = segments asked of methods that take a count).\n"
                   "Each method's segmentation is scored against every human segmentation of its\n"
                   "model and averaged (see doc/metrics.md); tables give the means per category\n"
                   "and over all models, then one summary line per method. Progress goes to\n"
                   "stderr.\n\n"
                << visible << "\n";
      return exit_ok;
    }
    po::notify(vm);
    if (psb_dir.empty())
      throw Usage_error(std::string("missing PSB_DIR (") + benchmark_usage + ")");
    const std::vector<std::string> methods = parse_methods(methods_text);
    settings.distance = parse_chart_distance(distance, false);
    if (settings.sdf_clusters < 2)
      throw Usage_error("--sdf-clusters must be at least 2");
    const fs::path root(psb_dir);
    if (!fs::is_directory(root / "off") || !fs::is_directory(root / "seg" / "Benchmark"))
      throw Usage_error("'" + psb_dir + "' is not a PSB folder (no off/ and seg/Benchmark/)");
    const std::vector<std::size_t> segment_counts = read_segment_counts(root / "nSeg-ByModel.txt");
    const std::set<int> wanted = models_text.empty() ? std::set<int>() : parse_ids(models_text);
    if (!json_path.empty() && json_path != "-")
      check_output_path(psb_dir, json_path);

    std::set<int> ids;
    for (const auto& entry : fs::directory_iterator(root / "off")) {
      const std::string stem = entry.path().stem().string();
      if (entry.path().extension() != ".off" || stem.empty() ||
          stem.find_first_not_of("0123456789") != std::string::npos)
        continue;
      const int id = std::stoi(stem);
      if (wanted.empty() || wanted.count(id))
        ids.insert(id);
    }
    if (ids.empty())
      throw Usage_error("no models to run in '" + psb_dir + "'");

    // accumulators[method][category], with "all" for the overall means
    std::map<std::string, std::map<std::string, Accumulator>> accumulators;
    std::vector<std::string> categories;
    std::ostringstream per_model_json;
    std::size_t done = 0;
    for (int id : ids) {
      const std::string name = std::to_string(id);
      if (std::size_t(id) > segment_counts.size() || segment_counts[id - 1] == 0)
        throw msseg::Input_error("nSeg-ByModel.txt has no segment count for model " + name);
      const Loaded_mesh loaded = load_mesh((root / "off" / (name + ".off")).string());
      std::vector<std::vector<std::size_t>> references;
      for (int k = 0;; ++k) {
        const fs::path seg = root / "seg" / "Benchmark" / name / (name + "_" + std::to_string(k) + ".seg");
        if (!fs::exists(seg))
          break;
        references.push_back(read_mesh_face_labels(loaded, seg.string()));
      }
      ++done;
      if (references.empty()) {
        std::cerr << "msseg benchmark: model " << id << " has no human segmentation, skipped\n";
        continue;
      }
      const std::string category = category_of(id);
      if (std::find(categories.begin(), categories.end(), category) == categories.end())
        categories.push_back(category);
      settings.charts = segment_counts[id - 1];
      for (const std::string& method : methods) {
        const Method_result result = run_method(method, loaded.mesh, settings);
        const std::size_t segments = count_segments(result.labels);
        const msseg::Segmentation_metrics mean = mean_against(loaded.mesh, result.labels, references);
        accumulators[method][category].add(result, segments, mean);
        accumulators[method]["all"].add(result, segments, mean);
        per_model_json << (per_model_json.tellp() > 0 ? ",\n    " : "\n    ") << "{\"model\": " << id
                       << ", \"category\": " << json_string(category)
                       << ", \"method\": " << json_string(method)
                       << ", \"charts\": " << settings.charts << ", \"segments\": " << segments
                       << ", \"seconds\": " << json_number(result.seconds)
                       << ", \"metrics\": " << metrics_json(mean) << "}";
      }
      std::cerr << "msseg benchmark: " << done << "/" << ids.size() << " model " << id << " ("
                << category << ", " << loaded.input_face_to_face.size() << " faces, "
                << references.size() << " references)\n";
    }
    if (categories.empty())
      throw Usage_error("no model in '" + psb_dir + "' has human segmentations");

    std::ostringstream out;
    const bool uses_distance =
        std::find(methods.begin(), methods.end(), "ours") != methods.end() ||
        std::find(methods.begin(), methods.end(), "ours-no-ms") != methods.end();
    if (uses_distance)
      out << "ours and ours-no-ms with --distance " << chart_distance_name(settings.distance)
          << "\n\n";
    for (const std::string& method : methods) {
      out << "method " << method << " (means per model; CD over models where defined)\n"
          << table_header("category");
      for (const std::string& category : categories)
        out << table_row(category, accumulators[method][category]);
      out << table_row("all", accumulators[method]["all"]) << "\n";
    }
    out << "overall\n" << table_header("method");
    for (const std::string& method : methods)
      out << table_row(method, accumulators[method]["all"]);
    if (json_path != "-")
      std::cout << out.str();

    if (!json_path.empty()) {
      std::ostringstream json;
      json << "{\n  \"psb\": " << json_string(psb_dir)
           << ",\n  \"distance\": " << json_string(chart_distance_name(settings.distance))
           << ",\n  \"per_model\": ["
           << per_model_json.str() << "\n  ],\n  \"per_category\": {";
      for (std::size_t m = 0; m < methods.size(); ++m) {
        json << (m ? "," : "") << "\n    " << json_string(methods[m]) << ": {";
        for (std::size_t c = 0; c < categories.size(); ++c)
          json << (c ? ", " : "") << "\n      " << json_string(categories[c]) << ": "
               << accumulator_json(accumulators[methods[m]][categories[c]]);
        json << "}";
      }
      json << "\n  },\n  \"overall\": {";
      for (std::size_t m = 0; m < methods.size(); ++m)
        json << (m ? "," : "") << "\n    " << json_string(methods[m]) << ": "
             << accumulator_json(accumulators[methods[m]]["all"]);
      json << "\n  }\n}\n";
      write_text_file(json_path, json.str());
    }
    return exit_ok;
  } catch (const po::error& e) {
    std::cerr << "msseg benchmark: " << e.what() << " (see 'msseg benchmark --help')\n";
    return exit_usage;
  } catch (const Usage_error& e) {
    std::cerr << "msseg benchmark: " << e.what() << "\n";
    return exit_usage;
  } catch (const msseg::Input_error& e) {
    std::cerr << "msseg benchmark: " << e.what() << "\n";
    return exit_usage;
  }
}

} // namespace msseg_tool
