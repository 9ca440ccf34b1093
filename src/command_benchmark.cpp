// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// msseg benchmark PSB_DIR: the Princeton Segmentation Benchmark protocol on a folder laid out
// like the benchmark's data/ folder, per category and overall, for several methods.
#include "commands.h"
#include "evaluation_report.h"
#include "exit_codes.h"
#include "mesh_io.h"
#include "output_files.h"
#include "segmentation_methods.h"
#include "tool_options.h"

#include <msseg/io/input_error.h>
#include <msseg/io/read_face_labels.h>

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

const char *const benchmark_usage = "usage: msseg benchmark PSB_DIR [--methods LIST] [--models "
                                    "IDS] [--chart-cost COST] [--json FILE]";

// The benchmark's categories, 20 model ids each from id 1 (Spring, 261-280, has no files).
const char *const category_names[] = {"Human", "Cup",     "Glasses", "Airplane", "Ant",
                                      "Chair", "Octopus", "Table",   "Teddy",    "Hand",
                                      "Plier", "Fish",    "Bird",    "Spring",   "Armadillo",
                                      "Bust",  "Mech",    "Bearing", "Vase",     "Fourleg"};

std::string category_of(int id) {
  const int c = (id - 1) / 20;
  return c >= 0 && c < 20 ? category_names[c] : "Other";
}

std::vector<std::size_t> read_segment_counts(const fs::path &path) {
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
      throw msseg::io::Input_error("'" + path.string() + "' line " + std::to_string(number) +
                                   ": expected a non-negative segment count");
    counts.push_back(std::size_t(value));
  }
  return counts;
}

std::set<int> parse_ids(const std::string &text) {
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
    } catch (const std::exception &) {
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
  void add(const Method_result &r, std::size_t segment_count,
           const msseg::Segmentation_metrics &m) {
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

std::string table_row(const std::string &name, const Accumulator &a) {
  char head[96];
  std::snprintf(head, sizeof head, "%-10s %6zu %9.2f %8.1f", name.c_str(), a.models,
                a.seconds / double(a.models), a.segments / double(a.models));
  std::string row = head;
  for (const auto &v : a.means())
    row += format_cell(v, 8, 3);
  return row + "\n";
}

std::string table_header(const std::string &first) {
  char head[96];
  std::snprintf(head, sizeof head, "%-10s %6s %9s %8s", first.c_str(), "models", "seconds",
                "segments");
  std::string row = head;
  for (const std::string &name : metric_names) {
    char cell[16];
    std::snprintf(cell, sizeof cell, "%8s", name.c_str());
    row += cell;
  }
  return row + "\n";
}

nlohmann::ordered_json accumulator_json(const Accumulator &a) {
  nlohmann::ordered_json out = {{"models", a.models},
                                {"seconds", json_number(a.seconds / double(a.models))},
                                {"segments", json_number(a.segments / double(a.models))}};
  const auto means = a.means();
  for (std::size_t i = 0; i < means.size(); ++i)
    out[metric_json_keys[i]] = json_number(means[i]);
  return out;
}

/// Everything `msseg benchmark` reads from its command line.
struct Benchmark_options {
  std::string psb_dir, json_path;
  std::vector<std::string> methods;
  std::set<int> wanted; ///< empty: every model
  Method_settings settings;
};

/// parses and checks `args`; returns false on --help.
bool parse_benchmark_options(const Arguments &args, Benchmark_options &o) {
  Command_line line(
      benchmark_usage,
      "Runs the Princeton Segmentation Benchmark protocol on PSB_DIR, laid out as\n"
      "the benchmark's data/ folder: off/<id>.off, seg/Benchmark/<id>/<id>_<k>.seg\n"
      "and nSeg-ByModel.txt (line id = segments asked of methods that take a count).\n"
      "Each method's segmentation is scored against every human segmentation of its\n"
      "model and averaged (see doc/metrics.md); tables give the means per category\n"
      "and over all models, then one summary line per method. Progress goes to\n"
      "stderr.");
  std::string methods_text = "ours,vsa,sdf", models_text;
  Chart_cost_text chart_cost;
  line.visible.add_options()("help,h", "print this help and exit")(
      "methods", po::value<std::string>(&methods_text)->default_value(methods_text),
      "comma-separated methods (see 'msseg compare --help')")(
      "models", po::value<std::string>(&models_text)->value_name("IDS"),
      "only these model ids, e.g. 1-4,21 (default: every off/<id>.off)");
  line.visible.add(method_options(o.settings, chart_cost));
  line.visible.add_options()(
      "json", po::value<std::string>(&o.json_path)->value_name("FILE"),
      "also write per-model, per-category and overall results as JSON to FILE");
  line.hidden.add_options()("psb", po::value<std::string>(&o.psb_dir));
  line.positional.add("psb", 1);
  if (!line.parse(args))
    return false;
  if (o.psb_dir.empty())
    throw Usage_error(std::string("missing PSB_DIR (") + benchmark_usage + ")");
  o.methods = parse_methods(methods_text);
  finish_method_settings(o.settings, chart_cost, line.vm);
  const fs::path root(o.psb_dir);
  if (!fs::is_directory(root / "off") || !fs::is_directory(root / "seg" / "Benchmark"))
    throw Usage_error("'" + o.psb_dir + "' is not a PSB folder (no off/ and seg/Benchmark/)");
  o.wanted = models_text.empty() ? std::set<int>() : parse_ids(models_text);
  return true;
}

/// the ids of the models to run: every off/<id>.off that `o` asks for.
std::set<int> model_ids(const Benchmark_options &o) {
  std::set<int> ids;
  for (const auto &entry : fs::directory_iterator(fs::path(o.psb_dir) / "off")) {
    const std::string stem = entry.path().stem().string();
    if (entry.path().extension() != ".off" || stem.empty() ||
        stem.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const int id = std::stoi(stem);
    if (o.wanted.empty() || o.wanted.count(id))
      ids.insert(id);
  }
  if (ids.empty())
    throw Usage_error("no models to run in '" + o.psb_dir + "'");
  return ids;
}

/// the mesh of the model `id`.
std::string model_path(const Benchmark_options &o, int id) {
  return (fs::path(o.psb_dir) / "off" / (std::to_string(id) + ".off")).string();
}

/// the human segmentations of the model `id`: <id>_0.seg, <id>_1.seg, ... while they exist.
std::vector<std::string> reference_paths(const Benchmark_options &o, int id) {
  const std::string name = std::to_string(id);
  std::vector<std::string> paths;
  for (int k = 0;; ++k) {
    const fs::path seg = fs::path(o.psb_dir) / "seg" / "Benchmark" / name /
                         (name + "_" + std::to_string(k) + ".seg");
    if (!fs::exists(seg))
      return paths;
    paths.push_back(seg.string());
  }
}

/// What the run gathers: accumulators[method][category], with "all" for the overall means.
struct Benchmark_results {
  std::map<std::string, std::map<std::string, Accumulator>> accumulators;
  std::vector<std::string> categories;
  nlohmann::ordered_json per_model = nlohmann::ordered_json::array();
};

/// runs every method on the model `id` and scores it, `counter` ("3/20") telling progress;
/// false when it has no references.
bool run_model(int id, const std::string &counter, const Benchmark_options &o,
               const std::vector<std::size_t> &segment_counts, Benchmark_results &results) {
  const std::string name = std::to_string(id);
  if (std::size_t(id) > segment_counts.size() || segment_counts[id - 1] == 0)
    throw msseg::io::Input_error("nSeg-ByModel.txt has no segment count for model " + name);
  const Loaded_mesh loaded = load_mesh(model_path(o, id));
  // Rows that loading removed (duplicate and degenerate faces) are scored as faces of their own.
  const Scoring_mesh scoring = scoring_mesh(loaded);
  std::vector<std::vector<std::size_t>> references;
  for (const std::string &seg : reference_paths(o, id))
    references.push_back(scoring_labels_of_rows(
        scoring, msseg::io::read_face_labels(seg, loaded.input_face_to_face.size())));
  if (references.empty())
    return false;
  const std::string category = category_of(id);
  if (std::find(results.categories.begin(), results.categories.end(), category) ==
      results.categories.end())
    results.categories.push_back(category);
  Method_settings settings = o.settings;
  settings.charts = segment_counts[id - 1];
  for (const std::string &method : o.methods) {
    const Method_result result = run_method(method, loaded.mesh, settings);
    const std::size_t segments = count_segments(result.labels);
    const msseg::Segmentation_metrics mean =
        mean_against(scoring.mesh, scoring_labels_of_faces(scoring, result.labels), references);
    results.accumulators[method][category].add(result, segments, mean);
    results.accumulators[method]["all"].add(result, segments, mean);
    results.per_model.push_back({{"model", id},
                                 {"category", category},
                                 {"method", method},
                                 {"charts", settings.charts},
                                 {"segments", segments},
                                 {"seconds", json_number(result.seconds)},
                                 {"metrics", metrics_json(mean)}});
  }
  std::cerr << "msseg benchmark: " << counter << " model " << id << " (" << category << ", "
            << loaded.input_face_to_face.size() << " faces, " << references.size()
            << " references)\n";
  return true;
}

std::string results_table(const Benchmark_options &o, Benchmark_results &results) {
  std::ostringstream out;
  const auto runs = [&](const char *method) {
    return std::find(o.methods.begin(), o.methods.end(), method) != o.methods.end();
  };
  if (runs("ours") || runs("ours-no-ms"))
    out << "ours and ours-no-ms with --chart-cost " << o.settings.distance << "\n\n";
  for (const std::string &method : o.methods) {
    out << "method " << method << " (means per model; CD over models where defined)\n"
        << table_header("category");
    for (const std::string &category : results.categories)
      out << table_row(category, results.accumulators[method][category]);
    out << table_row("all", results.accumulators[method]["all"]) << "\n";
  }
  out << "overall\n" << table_header("method");
  for (const std::string &method : o.methods)
    out << table_row(method, results.accumulators[method]["all"]);
  return out.str();
}

nlohmann::ordered_json results_json(const Benchmark_options &o, Benchmark_results &results) {
  nlohmann::ordered_json json;
  json["psb"] = o.psb_dir;
  json["distance"] = o.settings.distance;
  json["per_model"] = results.per_model;
  json["per_category"] = nlohmann::ordered_json::object();
  for (const std::string &method : o.methods) {
    nlohmann::ordered_json &per_category = json["per_category"][method];
    per_category = nlohmann::ordered_json::object();
    for (const std::string &category : results.categories)
      per_category[category] = accumulator_json(results.accumulators[method][category]);
  }
  json["overall"] = nlohmann::ordered_json::object();
  for (const std::string &method : o.methods)
    json["overall"][method] = accumulator_json(results.accumulators[method]["all"]);
  return json;
}

int benchmark(const Arguments &args) {
  Benchmark_options o;
  if (!parse_benchmark_options(args, o))
    return exit_ok;
  const std::vector<std::size_t> segment_counts =
      read_segment_counts(fs::path(o.psb_dir) / "nSeg-ByModel.txt");
  const std::set<int> ids = model_ids(o);
  std::vector<std::string> inputs = {o.psb_dir,
                                     (fs::path(o.psb_dir) / "nSeg-ByModel.txt").string()};
  for (int id : ids) {
    inputs.push_back(model_path(o, id));
    for (const std::string &seg : reference_paths(o, id))
      inputs.push_back(seg);
  }
  Output_files outputs(inputs);
  if (!o.json_path.empty())
    outputs.add("--json", o.json_path);
  Benchmark_results results;
  std::size_t done = 0;
  for (int id : ids) {
    ++done;
    const std::string counter = std::to_string(done) + "/" + std::to_string(ids.size());
    if (!run_model(id, counter, o, segment_counts, results))
      std::cerr << "msseg benchmark: model " << id << " has no human segmentation, skipped\n";
  }
  if (results.categories.empty())
    throw Usage_error("no model in '" + o.psb_dir + "' has human segmentations");
  if (o.json_path != "-")
    std::cout << results_table(o, results);
  if (!o.json_path.empty())
    outputs.write(o.json_path, results_json(o, results).dump(2) + "\n");
  outputs.commit();
  return exit_ok;
}

} // namespace

int run_benchmark(const Arguments &args) {
  return run_reporting_errors("benchmark", [&] { return benchmark(args); });
}

} // namespace msseg_tool
