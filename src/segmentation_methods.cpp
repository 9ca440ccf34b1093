// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "segmentation_methods.h"

#include <msseg/parameters.h>
#include <msseg/segment_mesh.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh_approximation/L21_metric_plane_proxy.h>
#include <CGAL/Variational_shape_approximation.h>
#include <CGAL/mesh_segmentation.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <sstream>

namespace msseg_tool {

namespace {

using face_descriptor = Mesh::Face_index;

std::vector<std::size_t> run_ours(const Mesh &mesh, const std::string &name,
                                  const Method_settings &settings) {
  std::vector<std::size_t> labels(num_faces(mesh), 0);
  auto map = boost::make_iterator_property_map(labels.begin(), get(CGAL::face_index, mesh));
  const std::string distance = name == "ours-mcgim" ? "mcgim" : settings.distance;
  run_with_chart_cost(
      distance, msseg::parameters::use_mean_shift(name != "ours-no-ms"),
      [&](const auto &np) { return msseg::segment_mesh(mesh, settings.charts, map, np); });
  return labels;
}

// As Yamauchi et al. compare with it (section 4): L21 metric, hierarchical seeding with
// relaxations, Lloyd iterations, then region teleportation and more iterations.
std::vector<std::size_t> run_vsa(const Mesh &mesh, std::size_t charts) {
  using Vertex_point_map = boost::property_map<Mesh, CGAL::vertex_point_t>::const_type;
  using L21_metric = CGAL::Surface_mesh_approximation::L21_metric_plane_proxy<Mesh>;
  using Approximation = CGAL::Variational_shape_approximation<Mesh, Vertex_point_map, L21_metric>;
  const Vertex_point_map vpm = get(CGAL::vertex_point, mesh);
  L21_metric metric(mesh, vpm);
  Approximation approximation(mesh, vpm, metric);
  approximation.initialize_seeds(
      CGAL::parameters::seeding_method(CGAL::Surface_mesh_approximation::HIERARCHICAL)
          .max_number_of_proxies(charts)
          .number_of_relaxations(5));
  approximation.run(20);
  approximation.teleport_proxies(std::max<std::size_t>(1, charts / 4), 5, false);
  approximation.run(10);
  std::vector<std::size_t> labels(num_faces(mesh), 0);
  approximation.proxy_map(
      boost::make_iterator_property_map(labels.begin(), get(CGAL::face_index, mesh)));
  return labels;
}

std::vector<std::size_t> run_sdf(const Mesh &mesh, std::size_t clusters) {
  std::vector<double> sdf(num_faces(mesh), 0);
  std::vector<std::size_t> labels(num_faces(mesh), 0);
  const auto index = get(CGAL::face_index, mesh);
  auto sdf_map = boost::make_iterator_property_map(sdf.begin(), index);
  CGAL::sdf_values(mesh, sdf_map);
  CGAL::segmentation_from_sdf_values(
      mesh, sdf_map, boost::make_iterator_property_map(labels.begin(), index), clusters);
  return labels;
}

std::vector<std::size_t> run_sharp(const Mesh &mesh, double angle) {
  Mesh copy = mesh; // the detection stores its edge marks in the mesh's property maps
  auto is_sharp = copy.add_property_map<Mesh::Edge_index, bool>("e:msseg_sharp", false).first;
  std::vector<std::size_t> labels(num_faces(copy), 0);
  CGAL::Polygon_mesh_processing::sharp_edges_segmentation(
      copy, angle, is_sharp,
      boost::make_iterator_property_map(labels.begin(), get(CGAL::face_index, copy)));
  return labels;
}

} // namespace

const std::vector<std::string> &method_names() {
  static const std::vector<std::string> names = {"ours", "ours-no-ms", "ours-mcgim",
                                                 "vsa",  "sdf",        "sharp"};
  return names;
}

std::string method_descriptions() {
  return "  ours        mean-shift filtered normals, then chart growth (msseg segment)\n"
         "  ours-no-ms  the same on the raw face normals (the paper's ablation)\n"
         "              (both with the chart cost of --chart-cost)\n"
         "  ours-mcgim  chart growth with MCGIM's edge cost (Sander et al. 2003)\n"
         "  vsa         CGAL Variational_shape_approximation: L21 metric, hierarchical\n"
         "              seeding, relaxation, region teleportation\n"
         "  sdf         CGAL sdf_values + segmentation_from_sdf_values\n"
         "  sharp       CGAL Polygon_mesh_processing::sharp_edges_segmentation\n";
}

std::vector<std::string> parse_methods(const std::string &list) {
  std::vector<std::string> methods;
  std::istringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name.empty())
      continue;
    const auto &known = method_names();
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw Usage_error("--methods: unknown method '" + name + "' (known: ours, ours-no-ms, " +
                        "ours-mcgim, vsa, sdf, sharp)");
    if (std::find(methods.begin(), methods.end(), name) == methods.end())
      methods.push_back(name);
  }
  if (methods.empty())
    throw Usage_error("--methods: no method given");
  return methods;
}

Method_result run_method(const std::string &name, const Mesh &mesh,
                         const Method_settings &settings) {
  CGAL::Real_timer timer;
  timer.start();
  Method_result result;
  if (name.rfind("ours", 0) == 0)
    result.labels = run_ours(mesh, name, settings);
  else if (name == "vsa")
    result.labels = run_vsa(mesh, settings.charts);
  else if (name == "sdf")
    result.labels = run_sdf(mesh, settings.sdf_clusters);
  else if (name == "sharp")
    result.labels = run_sharp(mesh, settings.sharp_angle);
  else
    throw Usage_error("unknown method '" + name + "'");
  timer.stop();
  result.seconds = timer.time();
  return result;
}

} // namespace msseg_tool
