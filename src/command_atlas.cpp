// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// msseg atlas INPUT -o OUT.obj: segments INPUT (as msseg segment does), then builds a texture
// atlas from the charts with msseg::parameterize_charts and writes the mesh with its UVs (OBJ
// `vt`, `f v/vt`). --png draws the UV layout, --checker the mesh with a checkerboard through
// the UVs. See doc/manual.md, section "Atlas".
#include "chart_colors.h"
#include "commands.h"
#include "mesh_io.h"
#include "mesh_writers.h"
#include "output_files.h"
#include "peak_memory.h"
#include "render_png.h"
#include "thread_limit.h"
#include "tool_options.h"

#include <msseg/atlas_metrics.h>
#include <msseg/internal/atlas_uv_vertices.h>
#include <msseg/parameterize_charts.h>
#include <msseg/segment_mesh.h>

#include <CGAL/Real_timer.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <utility>

namespace msseg_tool {
namespace {

namespace po = boost::program_options;

/// Everything `msseg atlas` reads from its command line.
struct Atlas_options : Segmentation_options {
  std::string png, checker, method = "lscm";
  int resolution = msseg::Atlas_defaults::resolution;
  int gutter = msseg::Atlas_defaults::gutter;
  double max_stretch = msseg::Atlas_defaults::maximum_stretch;
};

const char *const usage_line = "usage: msseg atlas INPUT -o OUT.obj [options]";

/// parses and checks `args`; returns false on --help.
bool parse_atlas_options(const Arguments &args, Atlas_options &o) {
  Command_line line(
      usage_line,
      "Builds a texture atlas: segments INPUT into charts (as msseg segment), cuts each chart\n"
      "to a disk, flattens it (LSCM with a free boundary, or ARAP), splits charts with flipped\n"
      "or overlapping triangles or stretch above --max-stretch, and packs the charts into the\n"
      "unit square. OUT.obj holds the positions bit for bit, the UVs (vt) and f v/vt.");
  add_segmentation_options(line, o, ".obj");
  po::options_description atlas("atlas");
  atlas.add_options()("resolution", po::value(&o.resolution)->default_value(o.resolution),
                      "the atlas's side in texels")(
      "gutter", po::value(&o.gutter)->default_value(o.gutter),
      "texels kept free between charts and along the sides")(
      "method", po::value(&o.method)->default_value(o.method)->value_name("lscm|arap"),
      "how charts are flattened")(
      "max-stretch", po::value(&o.max_stretch)->default_value(o.max_stretch),
      "split charts whose L-infinity stretch is above this (>= 1; inf: never)")(
      "png", po::value(&o.png), "draw the UV layout, charts coloured as in segment")(
      "checker", po::value(&o.checker), "render the mesh with a checkerboard through the UVs");
  line.visible.add(atlas);
  if (!parse_segmentation_options(line, args, o, "atlas", "OUT.obj", {".obj"}))
    return false;
  if (o.method != "lscm" && o.method != "arap")
    throw Usage_error("--method must be lscm or arap, not '" + o.method + "'");
  if (o.gutter < 0)
    throw Usage_error("--gutter must be at least 0");
  if (o.resolution <= 2 * o.gutter || o.resolution > 65536)
    throw Usage_error("--resolution must be above twice the gutter and at most 65536");
  if (!(o.max_stretch >= 1))
    throw Usage_error("--max-stretch must be at least 1");
  check_png_path("--png", o.png);
  check_png_path("--checker", o.checker);
  return true;
}

/// adds the outputs of `o` to `outputs`, which refuses clashes before any work.
void add_outputs(const Atlas_options &o, Output_files &outputs) {
  outputs.add("-o", o.output.path);
  for (const auto &[option, path] :
       {std::pair{"--stats", &o.run.stats_path}, std::pair{"--png", &o.png},
        std::pair{"--checker", &o.checker}})
    if (!path->empty())
      outputs.add(option, *path);
}

/// The atlas as the writers and renderers take it: per face the UV of each corner (in the
/// order of vertices_around_face) and the OBJ numbering.
struct Corner_atlas {
  std::vector<std::array<std::array<double, 2>, 3>> corner_uv;
  Texture_coordinates texture;
};

Corner_atlas corner_atlas(const Mesh &mesh,
                          const Mesh::Property_map<Mesh::Halfedge_index, Kernel::Point_2> &uv) {
  Corner_atlas a;
  a.corner_uv.resize(mesh.num_faces());
  std::vector<std::array<std::size_t, 3>> face_vertices(mesh.num_faces());
  for (auto f : faces(mesh)) {
    int k = 0;
    for (auto h : halfedges_around_face(halfedge(f, mesh), mesh)) {
      a.corner_uv[f][k] = {{uv[h].x(), uv[h].y()}};
      face_vertices[f][k] = std::size_t(target(h, mesh));
      ++k;
    }
  }
  msseg::internal::Uv_vertices numbered =
      msseg::internal::number_uv_vertices(face_vertices, a.corner_uv, mesh.num_vertices());
  a.texture.uv = std::move(numbered.uv);
  a.texture.corner = std::move(numbered.corner);
  return a;
}

/// the PNG of the UV layout: the charts' triangles in the unit square, coloured as msseg
/// segment colours them, outlined.
std::string layout_png(const Mesh &mesh, const std::vector<std::size_t> &chart, std::size_t count,
                       const Corner_atlas &a) {
  Mesh layout;
  for (const auto &uv : a.texture.uv)
    layout.add_vertex(Point(uv[0], uv[1], 0));
  for (auto f : faces(mesh)) {
    const auto &c = a.texture.corner[f];
    layout.add_face(Mesh::Vertex_index(std::uint32_t(c[0])),
                    Mesh::Vertex_index(std::uint32_t(c[1])),
                    Mesh::Vertex_index(std::uint32_t(c[2])));
  }
  // Two unused corners, so that the picture frames the whole unit square.
  layout.add_vertex(Point(0, 0, 0));
  layout.add_vertex(Point(1, 1, 0));
  const std::vector<CGAL::IO::Color> palette = chart_colors(mesh, chart, count);
  std::vector<CGAL::IO::Color> colors(layout.num_faces());
  std::vector<std::size_t> groups(layout.num_faces());
  for (auto f : faces(mesh)) {
    colors[std::size_t(f)] = palette[chart[f]];
    groups[std::size_t(f)] = chart[f];
  }
  Render_options options;
  options.width = options.height = 1024;
  options.views = parse_views("front");
  options.supersampling = 2;
  return png_bytes(render_mesh(layout, colors, groups, options));
}

/// the PNG of the mesh rendered with a checkerboard of 32 x 32 squares through its UVs.
std::string checker_png(const Mesh &mesh, const Corner_atlas &a) {
  Rgb_image checker;
  checker.width = checker.height = 512;
  checker.rgb.resize(std::size_t(3) * 512 * 512);
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) {
      const bool dark = ((x / 16) + (y / 16)) % 2 == 0;
      const unsigned char rgb[3] = {dark ? (unsigned char)60 : (unsigned char)235,
                                    dark ? (unsigned char)70 : (unsigned char)225,
                                    dark ? (unsigned char)110 : (unsigned char)200};
      std::copy_n(rgb, 3, &checker.rgb[3 * (std::size_t(y) * 512 + x)]);
    }
  return png_bytes(render_textured_mesh(mesh, a.corner_uv, checker, Render_options()));
}

nlohmann::ordered_json
statistics_json(const Atlas_options &o, const Loaded_mesh &loaded, std::size_t segments,
                const msseg::Segmentation_statistics &s, const msseg::Atlas_statistics &a,
                const msseg::Atlas_metrics &m, double read, double write, double total) {
  nlohmann::ordered_json js;
  js["input"] = o.input;
  js["input_faces"] = loaded.input_face_to_face.size();
  js["faces"] = num_faces(loaded.mesh);
  js["segmentation_charts"] = segments;
  js["charts"] = a.charts;
  js["metrics"] = {{"l2_stretch", m.l2_stretch},
                   {"linf_stretch", m.linf_stretch},
                   {"angle_distortion_degrees", m.angle_distortion},
                   {"packing_efficiency", m.packing_efficiency},
                   {"charts", m.charts},
                   {"seam_length_ratio", m.seam_length_ratio},
                   {"seam_share_on_creases", m.seam_share_on_creases},
                   {"flipped_triangles", m.flipped_triangles},
                   {"overlapping_triangle_pairs", m.overlapping_triangle_pairs},
                   {"overlapping_charts", m.overlapping_charts}};
  js["atlas"] = {{"input_charts", a.input_charts},
                 {"disconnected_charts_split", a.disconnected_charts_split},
                 {"charts_cut", a.charts_cut},
                 {"cut_edges", a.cut_edges},
                 {"cut_length", a.cut_length},
                 {"closed_charts_split", a.closed_charts_split},
                 {"disk_rule_splits", a.disk_rule_splits},
                 {"parameterizations", a.parameterizations},
                 {"splits_for_flips", a.splits_for_flips},
                 {"splits_for_stretch", a.splits_for_stretch},
                 {"splits_for_overlaps", a.splits_for_overlaps},
                 {"splits_for_failures", a.splits_for_failures},
                 {"unresolved_charts", a.unresolved_charts},
                 {"texels_per_unit", a.texels_per_unit}};
  js["repairs"] = loaded.repairs;
  js["seconds"] = {{"read", read},
                   {"mean_shift", s.mean_shift_seconds},
                   {"growth", s.growth_seconds},
                   {"cut", a.cut_seconds},
                   {"parameterization", a.parameterization_seconds},
                   {"packing", a.packing_seconds},
                   {"write", write},
                   {"total", total}};
  js["peak_resident_megabytes"] = peak_resident_megabytes();
  nlohmann::ordered_json charts = o.growth.charts;
  if (o.growth.automatic_charts)
    charts = "auto";
  js["parameters"] = {{"charts", charts},
                      {"hg", s.geometric_bandwidth},
                      {"hn", s.normal_bandwidth},
                      {"distance", o.growth.chart_cost},
                      {"seed", o.growth.seed},
                      {"threads", o.run.threads},
                      {"method", o.method},
                      {"resolution", o.resolution},
                      {"gutter", o.gutter},
                      {"max_stretch", std::isfinite(o.max_stretch)
                                          ? nlohmann::ordered_json(o.max_stretch)
                                          : nlohmann::ordered_json("inf")}};
  return js;
}

int atlas(const Arguments &args) {
  Atlas_options o;
  if (!parse_atlas_options(args, o))
    return exit_ok;
  Output_files outputs({o.input});
  add_outputs(o, outputs);
  const bool quiet = o.output.quiet;
  const Thread_limit limit(o.run.threads);
  CGAL::Real_timer total, io;
  total.start();
  io.start();
  Progress progress(quiet);
  Loaded_mesh loaded = load_input(o, "atlas", progress);
  const double read_seconds = io.time();

  msseg::Segmentation_statistics seg_stats;
  std::vector<std::size_t> chart(num_faces(loaded.mesh));
  const std::size_t segments = segment_with_options(o, loaded.mesh, chart, seg_stats, progress);

  progress.line("building the atlas");
  const Mesh &mesh = loaded.mesh;
  auto uv = loaded.mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  auto chart_map = boost::make_iterator_property_map(chart.begin(), get(CGAL::face_index, mesh));
  msseg::Atlas_statistics atlas_stats;
  namespace mp = msseg::parameters;
  try {
    msseg::parameterize_charts(
        mesh, chart_map, uv,
        mp::parameterization(
            o.method == "arap" ? msseg::Parameterization::arap : msseg::Parameterization::lscm,
            mp::maximum_stretch(o.max_stretch,
                                mp::atlas_resolution(
                                    o.resolution, mp::atlas_gutter(o.gutter, mp::atlas_statistics(
                                                                                 &atlas_stats))))));
  } catch (const std::invalid_argument &e) {
    throw Usage_error("'" + o.input + "': " + e.what());
  }
  const msseg::Atlas_metrics metrics = msseg::compute_atlas_metrics(mesh, chart_map, uv);
  const Corner_atlas corners = corner_atlas(mesh, uv);

  // Every output is written to its temporary file first; none replaces a file before all are.
  io.reset();
  Face_attributes attributes;
  attributes.texture = &corners.texture;
  outputs.write(o.output.path, mesh_bytes(".obj", mesh, o.output.ascii, attributes));
  if (!o.png.empty())
    outputs.write(o.png, layout_png(mesh, chart, atlas_stats.charts, corners));
  if (!o.checker.empty())
    outputs.write(o.checker, checker_png(mesh, corners));
  const double write_seconds = io.time();
  if (!o.run.stats_path.empty())
    outputs.write(o.run.stats_path,
                  statistics_json(o, loaded, segments, seg_stats, atlas_stats, metrics,
                                  read_seconds, write_seconds, total.time())
                          .dump(2) +
                      "\n");
  outputs.commit();
  if (!quiet)
    std::cout << "msseg atlas: " << num_faces(mesh) << " faces, " << segments
              << " segmentation charts, " << atlas_stats.charts << " atlas charts; L2 stretch "
              << std::fixed << std::setprecision(3) << metrics.l2_stretch << ", packing "
              << metrics.packing_efficiency << ", " << metrics.flipped_triangles << " flips, "
              << metrics.overlapping_charts << " overlapping charts; " << std::setprecision(2)
              << total.time() << " s; wrote " << o.output.path << "\n";
  return exit_ok;
}

} // namespace

int run_atlas(const Arguments &args) {
  return run_reporting_errors("atlas", [&] { return atlas(args); });
}

} // namespace msseg_tool
