// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "chart_colors.h"
#include "chart_cost_option.h"
#include "commands.h"
#include "mesh_io.h"
#include "render_png.h"
#include "tool_options.h"

#include <msseg/segment_mesh.h>

#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/Real_timer.h>

#include <boost/program_options.hpp>

#include <tbb/global_control.h>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <unistd.h>

namespace msseg_tool {
namespace {

namespace po = boost::program_options;

void write_output(const std::string& path, Mesh& mesh, const std::vector<std::size_t>& chart,
                  std::size_t count) {
  const std::vector<CGAL::IO::Color> palette = chart_colors(mesh, chart, count);
  auto color = mesh.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
  auto chart_id = mesh.add_property_map<Mesh::Face_index, int>("f:chart").first;
  for (auto f : faces(mesh)) {
    color[f] = palette[chart[f]];
    chart_id[f] = int(chart[f]);
  }
  const std::string ext = extension_of(path);
  std::ofstream out(path, std::ios::binary);
  if (!out)
    throw Usage_error("cannot write '" + path + "'");
  bool ok = false;
  if (ext == ".ply") {
    ok = CGAL::IO::write_PLY(out, mesh, CGAL::parameters::use_binary_mode(false));
  } else if (ext == ".off") {
    ok = CGAL::IO::write_OFF(out, mesh, CGAL::parameters::face_color_map(color));
  }
  if (!ok || !out)
    throw std::runtime_error("writing '" + path + "' failed");
}

/// boost::program_options reads "-3" into an unsigned option as 2^64 - 3 (lexical_cast wraps),
/// so `--charts -3` would ask for 2^64 - 3 charts and `--threads -1` for 2^32 - 1 threads.
/// Negative values of the unsigned options are refused here, before parsing.
void reject_negative_values(const Arguments& args) {
  struct Unsigned_option {
    std::string name, short_name;
  };
  const Unsigned_option unsigned_options[] = {
      {"--charts", "-n"}, {"--seed", ""}, {"--threads", ""}, {"--max-iterations", ""}};
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    for (const Unsigned_option& o : unsigned_options) {
      std::string value;
      if ((a == o.name || (!o.short_name.empty() && a == o.short_name)) && i + 1 < args.size())
        value = args[i + 1];
      else if (a.rfind(o.name + "=", 0) == 0)
        value = a.substr(o.name.size() + 1);
      else if (!o.short_name.empty() && a.size() > o.short_name.size() && a.rfind(o.short_name, 0) == 0)
        value = a.substr(o.short_name.size());
      const std::size_t first = value.find_first_not_of(" \t");
      if (first != std::string::npos && value[first] == '-')
        throw Usage_error(o.name + " must be a non-negative integer, not '" + value + "'");
    }
  }
}

/// more threads than this is a typing error; TBB would try to allocate them (and hang or
/// throw std::bad_alloc for 2^31 and more).
constexpr unsigned int max_threads = 4096;

} // namespace

int run_segment(const Arguments& args) {
  po::options_description options(
      "usage: msseg segment INPUT -o OUTPUT [options]\n\n"
      "Cuts a triangle mesh into charts: mean-shift filtering of the face normals, then\n"
      "iterated region growing (Yamauchi et al. 2005). OUTPUT is .ply (face colours and an int\n"
      "property 'chart') or .off (face colours).\n\noptions");
  std::string input, output, labels, stats_path, png, distance = "feature";
  std::size_t charts = 20, max_iterations = msseg::Chart_growing_defaults::maximum_growth_iterations;
  double hg = -1, hn = -1;
  unsigned int seed = 0, threads = 0;
  options.add_options()("help,h", "print this help and exit")
      ("output,o", po::value(&output), "output mesh, .ply or .off (required)")
      ("charts,n", po::value(&charts)->default_value(charts), "number of charts N_c (>= 1)")
      ("hg", po::value(&hg), "geometric bandwidth h_g, relative to the longest bounding-box edge "
                             "(default: 3 x the mean edge length)")
      ("hn", po::value(&hn), "normal bandwidth h_n on unit normals (default: 0.3, or 1.5 x "
                             "the median normal difference across edges where larger, at most 0.8)")
      ("distance", po::value(&distance)->default_value(distance),
       "chart distance: feature (eq. 3), crease (squared normal difference), mcgim (eq. 4) "
       "or auto (crease on CAD-like meshes)")
      ("no-mean-shift", "grow charts on the raw face normals")
      ("literal", "follow the paper to the letter: plain mean, no pruning, no seed repair")
      ("seed", po::value(&seed)->default_value(seed), "random seed for the first chart seed")
      ("threads", po::value(&threads)->default_value(threads), "threads (0: all cores)")
      ("max-iterations", po::value(&max_iterations)->default_value(max_iterations),
       "limit on Lloyd iterations once all seeds are placed")
      ("labels", po::value(&labels), "write one chart id per input face (PSB .seg format)")
      ("stats", po::value(&stats_path), "write run statistics as JSON")
      ("png", po::value(&png), "also render the charts to this PNG image")
      ("quiet,q", "no progress on stderr");
  po::options_description hidden;
  hidden.add_options()("input", po::value(&input));
  po::positional_options_description positional;
  positional.add("input", 1);
  po::variables_map vm;
  reject_negative_values(args);
  if (!parse_options(args, options, hidden, positional, vm))
    return exit_ok;
  if (input.empty())
    throw Usage_error("missing INPUT mesh (see 'msseg segment --help')");
  if (output.empty())
    throw Usage_error("missing -o OUTPUT (see 'msseg segment --help')");
  const std::string ext = extension_of(output);
  if (ext != ".ply" && ext != ".off")
    throw Usage_error("OUTPUT must end in .ply or .off, not '" + output + "'");
  if (charts == 0)
    throw Usage_error("--charts must be at least 1");
  if (threads > max_threads)
    throw Usage_error("--threads must be at most " + std::to_string(max_threads) + " (0: all cores)");
  if (vm.count("hg") && !(hg > 0 && std::isfinite(hg)))
    throw Usage_error("--hg must be a positive number");
  if (vm.count("hn") && !(hn > 0 && std::isfinite(hn)))
    throw Usage_error("--hn must be a positive number");
  for (const std::string* path : {&output, &labels, &stats_path, &png})
    if (!path->empty())
      check_output_path(input, *path);
  const bool quiet = vm.count("quiet") > 0;
  const Chart_distance chart_distance = parse_chart_distance(distance);
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);

  CGAL::Real_timer io_timer;
  io_timer.start();
  Progress progress(quiet);
  progress.line("reading " + input);
  Loaded_mesh loaded = load_mesh(input);
  for (const std::string& r : loaded.repairs)
    if (!quiet)
      std::cerr << "msseg segment: repaired: " << r << "\n";
  const double read_seconds = io_timer.time();

  msseg::Segmentation_statistics stats;
  std::vector<std::size_t> chart(num_faces(loaded.mesh));
  auto chart_map = boost::make_iterator_property_map(chart.begin(), get(CGAL::face_index, loaded.mesh));
  progress.line("segmenting " + std::to_string(num_faces(loaded.mesh)) + " faces into " +
                std::to_string(charts) + " charts");
  std::function<bool(double)> callback = [&](double p) {
    progress.fraction(p);
    return true;
  };
  auto np = msseg::parameters::literal(vm.count("literal") > 0,
            msseg::parameters::use_mean_shift(vm.count("no-mean-shift") == 0,
            msseg::parameters::maximum_growth_iterations(max_iterations,
            msseg::parameters::statistics(&stats,
            CGAL::parameters::random_seed(seed).callback(callback)))));
  // Only bandwidths the user gave are passed, so the library's defaults apply otherwise.
  auto run = [&](const auto& params) {
    return run_with_chart_cost(chart_distance, params, [&](const auto& with_cost) {
      return msseg::segment_mesh(loaded.mesh, charts, chart_map, with_cost);
    });
  };
  std::size_t count = 0;
  try {
    namespace mp = msseg::parameters;
    if (vm.count("hg") && vm.count("hn"))
      count = run(mp::geometric_bandwidth(hg, mp::normal_bandwidth(hn, np)));
    else if (vm.count("hg"))
      count = run(mp::geometric_bandwidth(hg, np));
    else if (vm.count("hn"))
      count = run(mp::normal_bandwidth(hn, np));
    else
      count = run(np);
  } catch (const std::invalid_argument& e) { // a mesh the segmentation refuses, e.g. all slivers
    throw Usage_error("'" + input + "': " + e.what());
  }
  progress.done();

  io_timer.reset();
  write_output(output, loaded.mesh, chart, count);
  if (!labels.empty())
    write_labels(labels, labels_of_input_faces(loaded, chart));
  if (!png.empty())
    render_segmentation_png(loaded.mesh, chart, count, png, Render_options());
  const double write_seconds = io_timer.time();

  if (!stats_path.empty()) {
    std::ofstream js(stats_path);
    js << std::setprecision(10) << "{\n"
       << "  \"input\": \"" << json_escape(input) << "\",\n"
       << "  \"input_faces\": " << loaded.input_face_to_face.size() << ",\n"
       << "  \"faces\": " << num_faces(loaded.mesh) << ",\n"
       << "  \"charts\": " << count << ",\n"
       << "  \"modes\": " << stats.modes << ",\n"
       << "  \"iterations\": " << stats.iterations << ",\n"
       << "  \"stop_reason\": \"" << msseg::to_string(stats.stop_reason) << "\",\n"
       << "  \"removed_seeds\": " << stats.removed_seeds << ",\n"
       << "  \"pruned_faces\": " << stats.pruned_faces << ",\n"
       << "  \"degenerate_faces\": " << stats.degenerate_faces << ",\n"
       << "  \"mean_shift_iterations_per_face\": " << stats.mean_shift_iterations << ",\n"
       << "  \"neighbours_per_face\": " << stats.neighbours_per_face << ",\n"
       << "  \"repairs\": [";
    for (std::size_t i = 0; i < loaded.repairs.size(); ++i)
      js << (i ? ", " : "") << "\"" << json_escape(loaded.repairs[i]) << "\"";
    js << "],\n"
       << "  \"seconds\": {\"read\": " << read_seconds << ", \"mean_shift\": "
       << stats.mean_shift_seconds << ", \"growth\": " << stats.growth_seconds
       << ", \"write\": " << write_seconds << "},\n"
       << "  \"parameters\": {\"charts\": " << charts << ", \"hg\": " << stats.geometric_bandwidth
       << ", \"hg_absolute\": " << stats.geometric_bandwidth_absolute << ", \"hn\": " << stats.normal_bandwidth
       << ", \"distance\": \"" << chart_distance_name(chart_distance) << "\", \"mean_shift\": "
       << (vm.count("no-mean-shift") ? "false" : "true") << ", \"literal\": "
       << (vm.count("literal") ? "true" : "false") << ", \"seed\": " << seed
       << ", \"threads\": " << threads << ", \"max_iterations\": " << max_iterations << "}\n}\n";
    if (!js)
      throw std::runtime_error("writing '" + stats_path + "' failed");
  }
  if (!quiet)
    std::cout << "msseg segment: " << num_faces(loaded.mesh) << " faces, " << stats.modes
              << " modes, " << count << " charts, " << stats.iterations << " iterations ("
              << msseg::to_string(stats.stop_reason) << "); mean shift "
              << std::fixed << std::setprecision(2) << stats.mean_shift_seconds << " s, growth "
              << stats.growth_seconds << " s; wrote " << output << "\n";
  return exit_ok;
}

} // namespace msseg_tool
