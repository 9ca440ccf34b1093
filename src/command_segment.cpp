// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "chart_colors.h"
#include "chart_cost_option.h"
#include "commands.h"
#include "mesh_io.h"
#include "mesh_writers.h"
#include "output_files.h"
#include "peak_memory.h"
#include "render_png.h"
#include "thread_limit.h"
#include "tool_options.h"

#include <msseg/Chart_growing_defaults.h>
#include <msseg/segment_mesh.h>

#include <CGAL/Real_timer.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <type_traits>

namespace msseg_tool {
namespace {

namespace po = boost::program_options;

/// Everything `msseg segment` reads from its command line.
struct Segment_options : Segmentation_options {
  std::string labels, png;
};

/// parses and checks `args`; returns false on --help.
bool parse_segment_options(const Arguments &args, Segment_options &o) {
  Command_line line(
      "usage: msseg segment INPUT -o OUTPUT [options]",
      "Cuts a triangle mesh into charts: mean-shift filtering of the face normals, then\n"
      "iterated region growing (Yamauchi et al. 2005). OUTPUT is .ply (face colours and an int\n"
      "property 'chart'; binary unless --ascii) or .off (face colours).");
  add_segmentation_options(line, o, ".ply or .off");
  po::options_description more_output;
  more_output.add_options()("labels", po::value(&o.labels),
                            "write one chart id per input face (PSB .seg format)")(
      "png", po::value(&o.png), "also render the charts to this PNG image");
  line.visible.add(more_output);
  if (!parse_segmentation_options(line, args, o, "segment", "OUTPUT", {".ply", ".off"}))
    return false;
  check_png_path("--png", o.png);
  return true;
}

/// adds the outputs of `o` to `outputs`, which refuses clashes before any work.
void add_outputs(const Segment_options &o, Output_files &outputs) {
  outputs.add("-o", o.output.path);
  for (const auto &[option, path] :
       {std::pair{"--labels", &o.labels}, std::pair{"--stats", &o.run.stats_path},
        std::pair{"--png", &o.png}})
    if (!path->empty())
      outputs.add(option, *path);
}

/// the file of the mesh with a colour and the chart id per face, in the format of `path`.
std::string segmentation_bytes(const std::string &path, const Mesh &mesh, bool ascii,
                               const std::vector<std::size_t> &chart, std::size_t count) {
  const std::vector<CGAL::IO::Color> palette = chart_colors(mesh, chart, count);
  std::vector<CGAL::IO::Color> colors(mesh.num_faces());
  for (auto f : faces(mesh))
    colors[f] = palette[chart[f]];
  return mesh_bytes(extension_of(path), mesh, ascii, Face_attributes{&colors, &chart});
}

struct Timings {
  double read = 0, write = 0;
};

/// `value` as JSON: a stop reason by its name, the chart count estimate as an object.
template <class T> nlohmann::ordered_json statistic_json(const T &value) {
  if constexpr (std::is_same_v<T, msseg::Stop_reason>) {
    return msseg::to_string(value);
  } else if constexpr (std::is_same_v<T, msseg::Chart_count_estimate>) {
    nlohmann::ordered_json js;
    msseg::for_each_field(value, [&](const char *name, const auto &field, msseg::Statistic_kind) {
      js[name] = statistic_json(field);
    });
    return js;
  } else {
    return value;
  }
}

nlohmann::ordered_json statistics_json(const Segment_options &o, const Loaded_mesh &loaded,
                                       const msseg::Segmentation_statistics &s, const Timings &t) {
  nlohmann::ordered_json js;
  js["input"] = o.input;
  js["input_faces"] = loaded.input_face_to_face.size();
  js["faces"] = num_faces(loaded.mesh);
  // The library's list, the bandwidths under "parameters", the times under "seconds".
  nlohmann::ordered_json bandwidths, seconds;
  seconds["read"] = t.read;
  msseg::for_each_field(s, [&](const std::string &name, const auto &value,
                               msseg::Statistic_kind kind) {
    if (kind == msseg::Statistic_kind::parameter)
      bandwidths[name] = statistic_json(value);
    else if (kind == msseg::Statistic_kind::seconds)
      seconds[name.substr(0, name.size() - std::string("_seconds").size())] = statistic_json(value);
    else if (name != "chart_count" || o.growth.automatic_charts)
      js[name] = statistic_json(value);
  });
  seconds["write"] = t.write;
  js["repairs"] = loaded.repairs;
  js["seconds"] = seconds;
  js["peak_resident_megabytes"] = peak_resident_megabytes();
  nlohmann::ordered_json &parameters = js["parameters"];
  if (o.growth.automatic_charts)
    parameters["charts"] = "auto";
  else
    parameters["charts"] = o.growth.charts;
  parameters.update(bandwidths);
  parameters["distance"] = o.growth.chart_cost;
  parameters["mean_shift"] = o.growth.use_mean_shift;
  parameters["literal"] = o.growth.literal;
  parameters["seeding"] = o.growth.seeding;
  parameters["seed"] = o.growth.seed;
  parameters["threads"] = o.run.threads;
  parameters["max_iterations"] = o.growth.max_iterations;
  parameters["settled_share"] = o.growth.settled_share;
  if (o.growth.automatic_charts) {
    parameters["max_charts"] = o.growth.max_charts;
    parameters["patch_share"] = o.growth.patch_share;
  }
  return js;
}

/// why the run made other than the charts asked for (or counted, with `--charts auto`), or "":
/// the library lowers N_c to the number of faces, raises it to the number of connected
/// components, stops short when no face is left that may take a seed, and merges the charts
/// too small to be a face of a noisy part into their neighbours.
std::string chart_count_note(const Segment_options &o, const Loaded_mesh &loaded, std::size_t count,
                             const msseg::Segmentation_statistics &stats) {
  const std::size_t asked =
      o.growth.automatic_charts ? stats.chart_count.number_of_charts : o.growth.charts;
  if (count == asked)
    return "";
  const std::string head = std::to_string(count) + " charts, not the " + std::to_string(asked) +
                           (o.growth.automatic_charts ? " counted: " : " asked: ");
  if (count > asked)
    return head + "the mesh has " + std::to_string(count) +
           " connected components, and each gets a chart of its own";
  if (count == num_faces(loaded.mesh))
    return head + "the mesh has only " + std::to_string(count) + " faces, one chart each";
  std::string why;
  const bool one = stats.removed_noise_charts == 1;
  if (stats.removed_noise_charts > 0)
    why = std::to_string(stats.removed_noise_charts) + (one ? " chart" : " charts") +
          " too small to be a face of this noisy mesh (under " +
          std::to_string(int(msseg::Chart_growing_defaults::least_region_faces)) +
          " faces and less area than a disc of radius h_g) " +
          (one ? "was merged into its" : "were merged into their") + " neighbours";
  if (count + stats.removed_noise_charts < asked)
    why += std::string(why.empty() ? "" : "; ") + "no face was left that may take a seed (" +
           std::to_string(stats.removed_seeds) +
           " seeds whose charts could not grow were removed, and their faces may not take one)";
  return head + why;
}

int segment_command(const Arguments &args) {
  Segment_options o;
  if (!parse_segment_options(args, o))
    return exit_ok;
  Output_files outputs({o.input});
  add_outputs(o, outputs);
  const bool quiet = o.output.quiet;
  const Thread_limit limit(o.run.threads);
  Timings timings;
  CGAL::Real_timer io_timer;
  io_timer.start();
  Progress progress(quiet);
  Loaded_mesh loaded = load_input(o, "segment", progress);
  timings.read = io_timer.time();

  msseg::Segmentation_statistics stats;
  std::vector<std::size_t> chart(num_faces(loaded.mesh));
  const std::size_t count = segment_with_options(o, loaded.mesh, chart, stats, progress);

  const std::string note = chart_count_note(o, loaded, count, stats);
  if (!note.empty() && !quiet)
    std::cerr << "msseg segment: note: " << note << "\n";

  // Every output is written to its temporary file first; none replaces a file before all are.
  io_timer.reset();
  outputs.write(o.output.path,
                segmentation_bytes(o.output.path, loaded.mesh, o.output.ascii, chart, count));
  if (!o.labels.empty())
    outputs.write(o.labels, labels_text(labels_of_input_faces(loaded, chart)));
  if (!o.png.empty())
    outputs.write(o.png,
                  png_bytes(render_segmentation(loaded.mesh, chart, count, Render_options())));
  timings.write = io_timer.time();
  if (!o.run.stats_path.empty()) {
    nlohmann::ordered_json js = statistics_json(o, loaded, stats, timings);
    if (!note.empty())
      js["note"] = note;
    outputs.write(o.run.stats_path, js.dump(2) + "\n");
  }
  outputs.commit();
  if (!quiet)
    std::cout << "msseg segment: " << num_faces(loaded.mesh) << " faces, " << stats.modes
              << " modes, " << count << " charts, " << stats.iterations << " iterations ("
              << msseg::to_string(stats.stop_reason) << "); mean shift " << std::fixed
              << std::setprecision(2) << stats.mean_shift_seconds << " s, growth "
              << stats.growth_seconds << " s; wrote " << o.output.path << "\n";
  return exit_ok;
}

} // namespace

int run_segment(const Arguments &args) {
  return run_reporting_errors("segment", [&] { return segment_command(args); });
}

} // namespace msseg_tool
