// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// msseg smooth INPUT -o OUTPUT [--hg H] [--hn H] [--iterations K] [--quiet]: feature-sensitive
// smoothing, mean-shift filtered face normals then vertices fitted to them (Figure 3 of the
// paper).
#include "commands.h"
#include "exit_codes.h"
#include "mesh_io.h"
#include "mesh_writers.h"
#include "output_files.h"
#include "tool_options.h"

#include <msseg/segmentation_statistics.h>
#include <msseg/smooth_mesh_with_mean_shift.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace msseg_tool {

namespace {

namespace po = boost::program_options;

const char *const usage_line =
    "usage: msseg smooth INPUT -o OUTPUT [--hg H] [--hn H] [--iterations K] [--ascii] [--quiet]";

double mean_edge_length(const Mesh &mesh) {
  double total = 0;
  for (auto e : mesh.edges())
    total += std::sqrt(
        CGAL::squared_distance(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1))));
  return mesh.number_of_edges() > 0 ? total / double(mesh.number_of_edges()) : 0;
}

/// Everything `msseg smooth` reads from its command line.
struct Smooth_options {
  std::string input;
  Bandwidths bandwidths;
  Mesh_output output;
  int iterations = int(msseg::Smoothing_defaults::number_of_fitting_iterations);
};

/// parses and checks `args`; returns false on --help.
bool parse_smooth_options(const Arguments &args, Smooth_options &o) {
  Command_line line(
      usage_line,
      "Smooths INPUT while keeping, and sharpening, its creases: every face normal is\n"
      "replaced by its mean-shift mode in the joint space of face centroids and\n"
      "normals (Yamauchi et al., SMI 2005, Figure 3), then the vertices are moved to\n"
      "fit the filtered normals with the update of Ohtake, Belyaev and Seidel:\n"
      "  x_i += sum_T A_T n_T (n_T . (c_T - x_i)) / sum_T A_T   over the faces T at x_i\n"
      "The connectivity is unchanged. See doc/smoothing.md.");
  line.visible.add_options()("help,h", "print this help and exit");
  line.visible.add(mesh_output_options(o.output, "OFF, OBJ, PLY or STL"))
      .add(bandwidth_options(o.bandwidths,
                             "adaptive, as msseg segment's; more rounds while it is above 0.3 "
                             "(see doc/smoothing.md)"));
  po::options_description fitting;
  fitting.add_options()(
      "iterations", po::value<int>(&o.iterations)->default_value(o.iterations)->value_name("K"),
      "vertex-fitting iterations after the normals are filtered; more iterations follow the "
      "filtered normals more closely, 0 leaves the mesh unchanged");
  line.visible.add(fitting);
  std::vector<std::string> inputs;
  line.hidden.add_options()("input", po::value(&inputs));
  line.positional.add("input", -1);
  if (!line.parse(args))
    return false;
  finish_mesh_output(o.output, line.vm);
  if (inputs.empty())
    throw Usage_error(std::string("missing INPUT (") + usage_line + ")");
  if (inputs.size() > 1)
    throw Usage_error("one INPUT only, got '" + inputs[0] + "' and '" + inputs[1] + "' (" +
                      usage_line + ")");
  o.input = inputs[0];
  if (o.output.path.empty())
    throw Usage_error(std::string("missing -o OUTPUT (") + usage_line + ")");
  check_bandwidths(o.bandwidths);
  if (o.iterations < 0)
    throw Usage_error("--iterations must be 0 or more, got " + std::to_string(o.iterations));
  if (!is_writable_mesh_extension(extension_of(o.output.path)))
    throw Usage_error("cannot write '" + o.output.path +
                      "': the extension must be .off, .obj, .ply or .stl");
  return true;
}

void print_summary(const Smooth_options &o, const Mesh &mesh, const std::vector<Point> &before,
                   const msseg::Segmentation_statistics &stats, std::size_t modes) {
  double total = 0, largest = 0;
  for (auto v : mesh.vertices()) {
    const double d = std::sqrt(CGAL::squared_distance(before[std::size_t(v)], mesh.point(v)));
    total += d;
    largest = std::max(largest, d);
  }
  const double edge = mean_edge_length(mesh);
  std::cout << "smoothed '" << o.input << "' (" << mesh.number_of_vertices() << " vertices, "
            << mesh.number_of_faces() << " faces) with h_g = " << stats.geometric_bandwidth << " ("
            << stats.geometric_bandwidth_absolute
            << " in model units), h_n = " << stats.normal_bandwidth << ", " << o.iterations
            << " fitting iterations: " << modes << " normal modes; "
            << "vertices moved by " << total / double(mesh.number_of_vertices()) / edge
            << " mean edge lengths on average, " << largest / edge << " at most; wrote '"
            << o.output.path << "'\n";
}

int smooth(const Arguments &args) {
  Smooth_options o;
  if (!parse_smooth_options(args, o))
    return exit_ok;
  Output_files outputs({o.input});
  outputs.add("-o", o.output.path);
  Loaded_mesh loaded = load_mesh(o.input);
  Mesh &mesh = loaded.mesh;
  if (!o.output.quiet)
    for (const std::string &repair : loaded.repairs)
      std::cerr << "msseg smooth: note: " << repair << "\n";
  const std::vector<Point> before(mesh.points().begin(), mesh.points().end());

  msseg::Segmentation_statistics stats;
  namespace mp = msseg::parameters;
  const auto np = mp::statistics(&stats, mp::number_of_fitting_iterations(unsigned(o.iterations)));
  std::size_t modes = 0;
  try { // h_g only when given, so that the library's default (relative to the mean edge) applies
    modes = with_bandwidths(o.bandwidths, np, [&](const auto &params) {
      return msseg::smooth_mesh_with_mean_shift(mesh, params);
    });
  } catch (const std::invalid_argument &e) { // e.g. non-finite coordinates
    throw Usage_error(e.what());
  }
  outputs.write(o.output.path, mesh_bytes(extension_of(o.output.path), mesh, o.output.ascii));
  outputs.commit();
  if (!o.output.quiet)
    print_summary(o, mesh, before, stats, modes);
  return exit_ok;
}

} // namespace

int run_smooth(const Arguments &args) {
  return run_reporting_errors("smooth", [&] { return smooth(args); });
}

} // namespace msseg_tool
