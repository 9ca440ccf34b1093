// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "tool_options.h"

#include "segmentation_methods.h"

#include <msseg/io/input_error.h>
#include <msseg/io/read_face_labels.h>
#include <msseg/segment_mesh.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <unistd.h>

namespace msseg_tool {

namespace po = boost::program_options;

bool Command_line::parse(const Arguments &args) {
  po::options_description all;
  all.add(visible).add(hidden);
  try {
    po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
    if (vm.count("help")) {
      std::cout << usage << "\n\n" << description << "\n\n" << visible << "\n";
      return false;
    }
    po::notify(vm);
  } catch (const po::error &e) {
    throw Option_error(e.what());
  }
  return true;
}

int run_reporting_errors(const std::string &name, const std::function<int()> &body) {
  const std::string prefix = "msseg " + name + ": error: ";
  try {
    return body();
  } catch (const Option_error &e) {
    std::cerr << prefix << e.what() << " (see 'msseg " << name << " --help')\n";
  } catch (const Usage_error &e) {
    std::cerr << prefix << e.what() << "\n";
  } catch (const msseg::io::Input_error &e) {
    std::cerr << prefix << e.what() << "\n";
  } catch (const std::exception &e) {
    std::cerr << prefix << e.what() << "\n";
    return exit_failure;
  }
  return exit_usage;
}

namespace {

std::string to_text(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

} // namespace

po::options_description bandwidth_options(Bandwidths &b, const std::string &hn_default) {
  po::options_description options;
  // clang-format off
  options.add_options()
      ("hg", po::value<double>()->value_name("H")->notifier([&b](double h) { b.hg = h; }),
       "geometric bandwidth h_g, relative to the longest edge of the bounding box (the paper's "
       "convention); a larger h_g removes larger features (default: 3 x the mean edge length)")
      ("hn", po::value<double>()->value_name("H")->notifier([&b](double h) { b.hn = h; }),
       ("normal bandwidth h_n, on unit normals: a larger h_n averages normals over wider "
        "angles, so it smooths more and keeps only sharper creases (h_n = 2 sin(a/2) for an "
        "angle a: 0.3 is about 17 degrees); default: " + hn_default).c_str());
  // clang-format on
  return options;
}

void check_bandwidths(const Bandwidths &b) {
  if (b.hg && !(*b.hg > 0 && std::isfinite(*b.hg)))
    throw Usage_error("--hg must be a positive number, got " + to_text(*b.hg));
  if (b.hn && !(*b.hn > 0 && std::isfinite(*b.hn)))
    throw Usage_error("--hn must be a positive number, got " + to_text(*b.hn));
}

po::options_description growth_options(Growth_settings &g) {
  g.max_iterations = msseg::Chart_growing_defaults::maximum_growth_iterations;
  g.settled_share = msseg::Chart_growing_defaults::settled_area_share;
  g.max_charts = msseg::Chart_count_defaults::maximum_number_of_charts;
  g.patch_share = msseg::Chart_count_defaults::minimum_patch_share;
  po::options_description options;
  // clang-format off
  options.add_options()
      ("charts,n", po::value(&g.charts_text)->default_value(g.charts_text)->value_name("N|auto"),
       "number of charts N_c (>= 1), or auto: as many as the filtered normals have "
       "feature-bounded patches (doc/manual.md)")
      ("max-charts", po::value(&g.max_charts)->default_value(g.max_charts),
       "with --charts auto: the most charts it may choose")
      ("patch-share", po::value(&g.patch_share)->default_value(g.patch_share, to_text(g.patch_share)),
       "with --charts auto: the smallest patch that counts as a chart, a share in (0, 1] of "
       "the mean chart area of --max-charts charts; smaller gives more, finer charts")
      ("no-mean-shift", "grow charts on the raw face normals")
      ("literal", "follow the paper to the letter: plain mean, no pruning, no seed repair, the "
       "paper's seeding")
      ("seeding", po::value(&g.seeding)->default_value(g.seeding),
       "features (every seed at once, in stage 1's regions merged to N_c) or paper (one random "
       "seed, then the farthest faces; the default under --literal)")
      ("seed", po::value(&g.seed)->default_value(g.seed),
       "random seed for the first chart seed (with --seeding paper)")
      ("max-iterations", po::value(&g.max_iterations)->default_value(g.max_iterations),
       "limit on Lloyd iterations once all seeds are placed")
      ("settled-share", po::value(&g.settled_share)->default_value(g.settled_share),
       "stop the Lloyd iterations once one moves less than this share of the area to another "
       "chart (0: until the seeds stop moving or repeat; 0 under --literal)");
  // clang-format on
  add_chart_cost_options(options, g.chart_cost_text, "the edge cost of chart growth",
                         "; feature is the default under --literal");
  return options;
}

namespace {

/// reads --charts: a positive count, or "auto" (the count is then --max-charts).
void parse_chart_count(Growth_settings &g, const po::variables_map &vm) {
  const std::string &text = g.charts_text;
  g.automatic_charts = text == "auto";
  const bool bounded = !vm["max-charts"].defaulted() || !vm["patch-share"].defaulted();
  if (bounded && !g.automatic_charts)
    throw Usage_error("--max-charts and --patch-share need --charts auto");
  if (g.max_charts == 0)
    throw Usage_error("--max-charts must be at least 1");
  if (!(g.patch_share > 0 && g.patch_share <= 1))
    throw Usage_error("--patch-share must be in (0, 1], got " + to_text(g.patch_share));
  if (g.automatic_charts) {
    g.charts = g.max_charts;
    return;
  }
  const char *end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, g.charts);
  if (error == std::errc::result_out_of_range)
    throw Usage_error("--charts is too large: '" + text + "'");
  if (error != std::errc() || stop != end)
    throw Usage_error("--charts must be a positive integer or 'auto', not '" + text + "'");
  if (g.charts == 0)
    throw Usage_error("--charts must be at least 1");
}

} // namespace

void finish_growth_settings(Growth_settings &g, const po::variables_map &vm) {
  g.literal = vm.count("literal") > 0;
  g.use_mean_shift = vm.count("no-mean-shift") == 0;
  parse_chart_count(g, vm);
  if (g.literal && vm["seeding"].defaulted())
    g.seeding = "paper";
  if (g.literal && vm["settled-share"].defaulted())
    g.settled_share = 0;
  if (!(g.settled_share >= 0 && g.settled_share <= 1))
    throw Usage_error("--settled-share must be a number in [0, 1]");
  if (g.seeding != "features" && g.seeding != "paper")
    throw Usage_error("--seeding must be features or paper, not '" + g.seeding + "'");
  g.feature_seeding = g.seeding == "features";
  // the paper to the letter, its eq. 3 included
  const std::string fallback = g.literal ? "feature" : parse_chart_cost(g.chart_cost_text.name);
  g.chart_cost = chart_cost_given(g.chart_cost_text, vm, fallback, true);
}

void add_chart_cost_options(po::options_description &options, Chart_cost_text &text,
                            const std::string &help, const std::string &note) {
  options.add_options()("chart-cost",
                        po::value(&text.name)->default_value(text.name)->value_name("COST"),
                        (help + ": " + chart_cost_names(true, true) + note).c_str())(
      "distance", po::value(&text.alias)->value_name("COST"),
      "the same as --chart-cost (its earlier name)");
}

std::string chart_cost_given(const Chart_cost_text &text, const po::variables_map &vm,
                             const std::string &fallback, bool allow_mcgim) {
  const bool named = !vm["chart-cost"].defaulted();
  if (vm.count("distance") > 0) {
    if (named)
      throw Usage_error("--distance is --chart-cost's earlier name: give one of them");
    return parse_chart_cost(text.alias, allow_mcgim);
  }
  return named ? parse_chart_cost(text.name, allow_mcgim) : fallback;
}

po::options_description method_options(Method_settings &s, Chart_cost_text &chart_cost) {
  po::options_description options;
  options.add_options()("sdf-clusters", po::value<std::size_t>(&s.sdf_clusters)->default_value(5),
                        "number of SDF clusters of CGAL's SDF segmentation");
  add_chart_cost_options(options, chart_cost, "the edge cost of ours and ours-no-ms",
                         " (ours-mcgim runs mcgim)");
  return options;
}

void finish_method_settings(Method_settings &s, const Chart_cost_text &chart_cost,
                            const po::variables_map &vm) {
  if (s.sdf_clusters < 2)
    throw Usage_error("--sdf-clusters must be at least 2");
  s.distance = chart_cost_given(chart_cost, vm, parse_chart_cost(chart_cost.name, false), false);
}

po::options_description mesh_output_options(Mesh_output &o, const std::string &formats) {
  po::options_description options;
  // clang-format off
  options.add_options()
      ("output,o", po::value(&o.path)->value_name("OUTPUT"),
       ("the output mesh, " + formats + " by extension; required, never the input").c_str())
      ("ascii", "write PLY as text rather than binary little-endian (coordinates exact either way)")
      ("quiet,q", "print nothing but errors: no progress, no summary");
  // clang-format on
  return options;
}

void finish_mesh_output(Mesh_output &o, const po::variables_map &vm) {
  o.ascii = vm.count("ascii") > 0;
  o.quiet = vm.count("quiet") > 0;
}

/// more threads than this is a typing error; TBB would try to allocate them (and hang or
/// throw std::bad_alloc for 2^31 and more).
constexpr unsigned int max_threads = 4096;

po::options_description run_options(Run_settings &r) {
  po::options_description options;
  options.add_options()("threads", po::value(&r.threads)->default_value(r.threads),
                        "threads (0: all cores)")("stats", po::value(&r.stats_path),
                                                  "write run statistics as JSON");
  return options;
}

void check_run_settings(const Run_settings &r) {
  if (r.threads > max_threads)
    throw Usage_error("--threads must be at most " + std::to_string(max_threads) +
                      " (0: all cores)");
}

void reject_negative_values(const Arguments &args,
                            const std::vector<std::pair<std::string, std::string>> &names) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string &a = args[i];
    for (const auto &[name, short_name] : names) {
      std::string value;
      if ((a == name || (!short_name.empty() && a == short_name)) && i + 1 < args.size())
        value = args[i + 1];
      else if (a.rfind(name + "=", 0) == 0)
        value = a.substr(name.size() + 1);
      else if (!short_name.empty() && a.size() > short_name.size() && a.rfind(short_name, 0) == 0)
        value = a.substr(short_name.size());
      const std::size_t first = value.find_first_not_of(" \t");
      if (first != std::string::npos && value[first] == '-')
        throw Usage_error(name + " must be a non-negative integer, not '" + value + "'");
    }
  }
}

void add_segmentation_options(Command_line &line, Segmentation_options &o,
                              const std::string &formats) {
  line.visible.add_options()("help,h", "print this help and exit");
  line.visible.add(mesh_output_options(o.output, formats))
      .add(growth_options(o.growth))
      .add(bandwidth_options(o.bandwidths, "0.3, or 1.5 x the median normal difference across "
                                           "edges where larger, at most 0.8"))
      .add(run_options(o.run));
  line.hidden.add_options()("input", po::value(&o.input));
  line.positional.add("input", 1);
}

bool parse_segmentation_options(Command_line &line, const Arguments &args, Segmentation_options &o,
                                const std::string &command, const std::string &output_name,
                                const std::vector<std::string> &extensions) {
  reject_negative_values(args, {{"--charts", "-n"},
                                {"--seed", ""},
                                {"--threads", ""},
                                {"--max-iterations", ""},
                                {"--max-charts", ""}});
  if (!line.parse(args))
    return false;
  finish_mesh_output(o.output, line.vm);
  const std::string see = " (see 'msseg " + command + " --help')";
  if (o.input.empty())
    throw Usage_error("missing INPUT mesh" + see);
  if (o.output.path.empty())
    throw Usage_error("missing -o " + output_name + see);
  const std::string ext = extension_of(o.output.path);
  if (std::find(extensions.begin(), extensions.end(), ext) == extensions.end()) {
    std::string choices;
    for (std::size_t k = 0; k < extensions.size(); ++k)
      choices += (k == 0 ? "" : " or ") + extensions[k];
    throw Usage_error("OUTPUT must end in " + choices + ", not '" + o.output.path + "'");
  }
  finish_growth_settings(o.growth, line.vm);
  check_run_settings(o.run);
  check_bandwidths(o.bandwidths);
  return true;
}

void check_png_path(const std::string &option, const std::string &path) {
  if (!path.empty() && extension_of(path) != ".png")
    throw Usage_error(option + " must end in .png (it writes PNG only), not '" + path + "'");
}

std::string extension_of(const std::string &path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string labels_text(const std::vector<std::size_t> &labels) {
  std::ostringstream out;
  msseg::io::write_face_labels(out, labels);
  return out.str();
}

Progress::Progress(bool quiet) : quiet_(quiet), terminal_(isatty(STDERR_FILENO) != 0) {}

void Progress::line(const std::string &message) {
  if (!quiet_)
    std::cerr << "msseg: " << message << "\n";
}

void Progress::fraction(double done) {
  if (quiet_)
    return;
  const int steps = terminal_ ? 40 : 4; // plain lines only at each quarter
  const int step = std::max(0, std::min(steps, int(done * steps)));
  if (step == last_step_)
    return;
  last_step_ = step;
  if (terminal_)
    std::cerr << "\r[" << std::string(step, '#') << std::string(steps - step, '.') << "] "
              << int(100 * done) << "%" << std::flush;
  else
    std::cerr << "msseg: chart growth " << int(100 * done) << "%\n";
}

void Progress::done() {
  if (!quiet_ && terminal_ && last_step_ >= 0)
    std::cerr << "\n";
}

Loaded_mesh load_input(const Segmentation_options &o, const std::string &command,
                       Progress &progress) {
  progress.line("reading " + o.input);
  Loaded_mesh loaded = load_mesh(o.input);
  for (const std::string &r : loaded.repairs)
    if (!o.output.quiet)
      std::cerr << "msseg " << command << ": repaired: " << r << "\n";
  return loaded;
}

std::size_t segment_with_options(const Segmentation_options &o, const Mesh &mesh,
                                 std::vector<std::size_t> &chart,
                                 msseg::Segmentation_statistics &stats, Progress &progress) {
  progress.line("segmenting " + std::to_string(num_faces(mesh)) + " faces into " +
                (o.growth.automatic_charts ? "at most " : "") + std::to_string(o.growth.charts) +
                " charts");
  auto chart_map = boost::make_iterator_property_map(chart.begin(), get(CGAL::face_index, mesh));
  std::function<bool(double)> callback = [&](double p) {
    progress.fraction(p);
    return true;
  };
  namespace mp = msseg::parameters;
  const Growth_settings &g = o.growth;
  auto np = mp::automatic_number_of_charts(
      g.automatic_charts,
      mp::minimum_patch_share(
          g.patch_share,
          mp::literal(g.literal,
                      mp::feature_seeding(
                          g.feature_seeding,
                          mp::use_mean_shift(
                              g.use_mean_shift,
                              mp::maximum_growth_iterations(
                                  g.max_iterations,
                                  mp::settled_area_share(
                                      g.settled_share,
                                      mp::statistics(&stats, CGAL::parameters::random_seed(g.seed)
                                                                 .callback(callback)))))))));
  try { // only the bandwidths given are passed, so that the library's defaults apply otherwise
    const std::size_t count = with_bandwidths(o.bandwidths, np, [&](const auto &params) {
      return run_with_chart_cost(g.chart_cost, params, [&](const auto &all) {
        return msseg::segment_mesh(mesh, g.charts, chart_map, all);
      });
    });
    progress.done();
    return count;
  } catch (const std::invalid_argument &e) { // a mesh the segmentation refuses, e.g. all slivers
    throw Usage_error("'" + o.input + "': " + e.what());
  }
}

} // namespace msseg_tool
