// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// msseg render MESH [LABELS.seg] -o OUT.png: draws a segmentation (or a plain mesh) to PNG.
#include "commands.h"
#include "evaluation_report.h"
#include "exit_codes.h"
#include "mesh_io.h"
#include "output_files.h"
#include "render_png.h"
#include "tool_options.h"

#include <msseg/io/read_face_labels.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <iostream>
#include <map>
#include <sstream>

namespace msseg_tool {

namespace {

namespace po = boost::program_options;

const char *const usage_line =
    "usage: msseg render MESH [LABELS.seg ...] [MESH [LABELS.seg ...] ...] -o OUT.png [options]";

bool is_seg_path(const std::string &path) {
  if (path.size() < 4)
    return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".seg";
}

/// One picture in the row: a mesh and its labels, or no labels for a single colour.
struct Panel {
  std::size_t mesh = 0; // index into the mesh paths
  std::string labels;
};

std::pair<int, int> parse_size(const std::string &text) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || (in >> rest))
    throw Usage_error("--size '" + text + "' is not WIDTHxHEIGHT, e.g. 800x400");
  if (w < 16 || h < 16 || w > 8192 || h > 8192)
    throw Usage_error("--size " + text + ": width and height must be in [16, 8192]");
  return {w, h};
}

std::array<double, 3> parse_up(const std::string &text) {
  std::array<double, 3> up{};
  char comma1 = 0, comma2 = 0, rest = 0;
  std::istringstream in(text);
  if (!(in >> up[0] >> comma1 >> up[1] >> comma2 >> up[2]) || comma1 != ',' || comma2 != ',' ||
      (in >> rest))
    throw Usage_error("--up '" + text + "' is not three numbers X,Y,Z");
  return up;
}

CGAL::IO::Color parse_color(const std::string &text) {
  int c[3];
  char comma1 = 0, comma2 = 0, rest = 0;
  std::istringstream in(text);
  if (!(in >> c[0] >> comma1 >> c[1] >> comma2 >> c[2]) || comma1 != ',' || comma2 != ',' ||
      (in >> rest) || std::min({c[0], c[1], c[2]}) < 0 || std::max({c[0], c[1], c[2]}) > 255)
    throw Usage_error("--color '" + text + "' is not R,G,B with values in [0, 255]");
  return CGAL::IO::Color((unsigned char)c[0], (unsigned char)c[1], (unsigned char)c[2]);
}

/// the chart of every mesh face from the input file's labels, renumbered to 0..k-1 in label
/// order (each mesh face takes the label of the face of the file it comes from).
std::vector<std::size_t> face_charts(const Loaded_mesh &loaded,
                                     const std::vector<std::size_t> &labels,
                                     std::size_t &number_of_charts) {
  std::map<std::size_t, std::size_t> chart_of_label;
  for (std::size_t l : labels)
    chart_of_label.emplace(l, 0);
  number_of_charts = 0;
  for (auto &entry : chart_of_label)
    entry.second = number_of_charts++;

  std::vector<std::size_t> chart = mesh_face_labels(loaded, labels);
  for (std::size_t &c : chart)
    c = chart_of_label[c];
  return chart;
}

/// the panels of `inputs`: each *.seg file a panel of the mesh before it, a mesh with no *.seg
/// after it a one-colour panel; `mesh_paths` gets the meshes.
std::vector<Panel> parse_panels(const std::vector<std::string> &inputs,
                                std::vector<std::string> &mesh_paths) {
  std::vector<Panel> panels;
  for (const std::string &input : inputs) {
    if (!is_seg_path(input)) {
      mesh_paths.push_back(input);
      panels.push_back({mesh_paths.size() - 1, ""});
    } else if (mesh_paths.empty()) {
      throw Usage_error("labels '" + input + "' come before any MESH");
    } else if (panels.back().mesh == mesh_paths.size() - 1 && panels.back().labels.empty()) {
      panels.back().labels = input;
    } else {
      panels.push_back({mesh_paths.size() - 1, input});
    }
  }
  return panels;
}

/// one image per panel, `width` shared out among them.
std::vector<Rgb_image> render_panels(const std::vector<Panel> &panels,
                                     const std::vector<Loaded_mesh> &meshes,
                                     const std::vector<std::vector<std::size_t>> &panel_labels,
                                     int width, const CGAL::IO::Color &color,
                                     Render_options options) {
  const int n_panels = int(panels.size());
  std::vector<Rgb_image> images;
  for (int i = 0; i < n_panels; ++i) {
    const Panel &panel = panels[std::size_t(i)];
    const Loaded_mesh &loaded = meshes[panel.mesh];
    options.width = width / n_panels + (i + 1 == n_panels ? width % n_panels : 0);
    if (panel.labels.empty()) {
      images.push_back(render_mesh(
          loaded.mesh, std::vector<CGAL::IO::Color>(num_faces(loaded.mesh), color), {}, options));
    } else {
      std::size_t number_of_charts = 0;
      const std::vector<std::size_t> chart =
          face_charts(loaded, panel_labels[std::size_t(i)], number_of_charts);
      images.push_back(render_segmentation(loaded.mesh, chart, number_of_charts, options));
    }
  }
  return images;
}

int render(const Arguments &args) {
  std::vector<std::string> inputs;
  std::string output, views_text, up_text, size_text, color_text;
  Render_options options;
  Command_line line(usage_line,
                    "Draws MESH (OFF, OBJ, PLY or STL) to a PNG, without a display. With\n"
                    "LABELS.seg (one integer label per line, one line per face of MESH in file\n"
                    "order) each chart gets its own colour and dark lines mark chart boundaries;\n"
                    "without it the mesh is drawn in one colour. Faces are flat, Lambert-shaded\n"
                    "by a light near the eye; views are orthographic and share one scale.\n"
                    "Several inputs make panels from left to right: each *.seg file is a panel of\n"
                    "the mesh before it, and a mesh with no *.seg after it is a one-colour panel.");
  // clang-format off
  line.visible.add_options()
      ("help,h", "print this help and exit")
      ("output,o", po::value(&output)->value_name("OUT.png"),
       "the PNG to write (required; never one of the inputs)")
      ("views", po::value(&views_text)->value_name("LIST")->default_value("iso,iso-back"),
       "view directions, side by side from left to right within each panel: names front (+z), "
       "back (-z), left (-x), right (+x), top (+y), bottom (-y), iso (1,1,1), iso-back "
       "(-1,1,-1), or eye directions as three numbers, e.g. front,1,0.5,0")
      ("up", po::value(&up_text)->value_name("X,Y,Z")->default_value("0,1,0"),
       "the world direction drawn upwards (e.g. 0,0,1 for z-up meshes); views along it draw "
       "the axis across it upwards instead")
      ("size", po::value(&size_text)->value_name("WxH")->default_value("800x400"),
       "size of the whole image in pixels; panels and their views share the width equally")
      ("line-width", po::value(&options.line_width)->value_name("PX")->default_value(1.0),
       "width of the boundary and silhouette lines in pixels")
      ("no-boundaries", "do not draw lines between charts")
      ("no-silhouette", "do not draw the contour and border lines")
      ("color", po::value(&color_text)->value_name("R,G,B")->default_value("200,200,200"),
       "the single colour used when no LABELS.seg is given");
  // clang-format on
  line.hidden.add_options()("input", po::value(&inputs));
  line.positional.add("input", -1);
  if (!line.parse(args))
    return exit_ok;
  std::vector<std::string> mesh_paths;
  const std::vector<Panel> panels = parse_panels(inputs, mesh_paths);
  if (mesh_paths.empty())
    throw Usage_error("missing MESH (" + std::string(usage_line) + ")");
  if (output.empty())
    throw Usage_error("missing -o OUT.png");
  if (extension_of(output) != ".png")
    throw Usage_error("-o must end in .png (msseg render writes PNG only), not '" + output + "'");
  options.views = parse_views(views_text, parse_up(up_text));
  const auto [width, height] = parse_size(size_text);
  const int n_panels = int(panels.size());
  if (width < 16 * n_panels * int(options.views.size()))
    throw Usage_error("--size " + size_text + " is too narrow for " + std::to_string(n_panels) +
                      " x " + std::to_string(options.views.size()) + " views (16 pixels each)");
  if (!(options.line_width > 0 && options.line_width <= 16))
    throw Usage_error("--line-width must be in (0, 16]");
  options.height = height;
  options.chart_boundaries = line.vm.count("no-boundaries") == 0;
  options.silhouette = line.vm.count("no-silhouette") == 0;
  const CGAL::IO::Color color = parse_color(color_text);
  Output_files outputs(inputs);
  outputs.add("-o", output);

  std::vector<Loaded_mesh> meshes;
  for (const std::string &path : mesh_paths)
    meshes.push_back(load_mesh(path));
  // Read every label file before the slow part, so that a bad one fails fast.
  std::vector<std::vector<std::size_t>> panel_labels;
  for (const Panel &panel : panels)
    panel_labels.push_back(panel.labels.empty()
                               ? std::vector<std::size_t>()
                               : msseg::io::read_face_labels(
                                     panel.labels, meshes[panel.mesh].input_face_to_face.size()));
  const std::vector<Rgb_image> images =
      render_panels(panels, meshes, panel_labels, width, color, options);
  outputs.write(output, png_bytes(side_by_side(images)));
  outputs.commit();
  return exit_ok;
}

} // namespace

int run_render(const Arguments &args) {
  return run_reporting_errors("render", [&] { return render(args); });
}

} // namespace msseg_tool
