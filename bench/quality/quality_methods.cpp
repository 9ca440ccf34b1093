// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "quality_methods.h"

#include "segmentation_methods.h"

#include <msseg/Automatic_chart_cost.h>
#include <msseg/Crease_chart_cost.h>
#include <msseg/Feature_sensitive_chart_cost.h>
#include <msseg/Mcgim_chart_cost.h>
#include <msseg/parameters.h>
#include <msseg/segment_mesh.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>

namespace quality {

namespace {

namespace mp = msseg::parameters;

template <class NamedParameters>
std::vector<std::size_t> segment(const Mesh &mesh, std::size_t charts, const NamedParameters &np) {
  std::vector<std::size_t> labels(num_faces(mesh), 0);
  msseg::segment_mesh(
      mesh, charts, boost::make_iterator_property_map(labels.begin(), get(CGAL::face_index, mesh)),
      np);
  return labels;
}

} // namespace

const std::vector<std::string> &quality_method_names() {
  static const std::vector<std::string> names = {
      "default", "paper-seeding", "auto-count",   "fig4",          "feature", "crease", "mcgim",
      "auto",    "literal",       "literal-fig4", "no-mean-shift", "vsa",     "sdf",    "sharp"};
  return names;
}

std::string quality_method_descriptions() {
  return "  default        msseg::segment_mesh with no parameter but N (the library's defaults)\n"
         "  paper-seeding  feature_seeding(false): the defaults with the paper's seeding (one\n"
         "                 random seed, then the farthest faces), the default before issue 27\n"
         "  auto-count     automatic_number_of_charts(true), N not given: at most 50 charts\n"
         "  fig4           the defaults with the bandwidths of the paper's Figure 4:\n"
         "                 geometric_bandwidth(0.3), normal_bandwidth(0.5)\n"
         "  feature        chart_cost(Feature_sensitive_chart_cost()), the paper's eq. 3\n"
         "  crease         chart_cost(Crease_chart_cost())\n"
         "  mcgim          chart_cost(Mcgim_chart_cost())\n"
         "  auto           chart_cost(Automatic_chart_cost())\n"
         "  literal        literal(true): the paper to the letter, eq. 3 included\n"
         "  literal-fig4   literal(true) with the bandwidths of fig4\n"
         "  no-mean-shift  use_mean_shift(false), the default chart cost\n"
         "  vsa            CGAL's VSA as msseg compare runs it (L21, N proxies)\n"
         "  sdf            CGAL's SDF segmentation\n"
         "  sharp          CGAL's sharp_edges_segmentation at 25 degrees (takes no N), as\n"
         "                 msseg compare --methods sharp --sharp-angle 25 runs it\n";
}

std::vector<std::string> parse_quality_methods(const std::string &list) {
  std::set<std::string> wanted;
  std::istringstream in(list);
  std::string name;
  const auto &known = quality_method_names();
  while (std::getline(in, name, ','))
    if (!name.empty()) {
      if (std::find(known.begin(), known.end(), name) == known.end())
        throw std::invalid_argument("--methods: unknown method '" + name + "'");
      wanted.insert(name);
    }
  if (wanted.empty())
    throw std::invalid_argument("--methods: no method given");
  std::vector<std::string> methods;
  std::copy_if(known.begin(), known.end(), std::back_inserter(methods),
               [&](const std::string &m) { return wanted.count(m) > 0; });
  return methods;
}

unsigned random_seeds_of(const std::string &name, unsigned wanted) {
  return name == "vsa" || name == "sdf" || name == "sharp" ? 1u : wanted;
}

bool takes_number_of_charts(const std::string &name) {
  return name != "auto-count" && name != "sharp";
}

std::vector<std::size_t> run_quality_method(const std::string &name, const Mesh &mesh,
                                            std::size_t charts, std::size_t sdf_clusters,
                                            unsigned random_seed) {
  const auto seed = CGAL::parameters::random_seed(random_seed);
  if (name == "default")
    return segment(mesh, charts, seed);
  if (name == "paper-seeding")
    return segment(mesh, charts, mp::feature_seeding(false, seed));
  if (name == "auto-count")
    return segment(mesh, msseg::Chart_count_defaults::maximum_number_of_charts,
                   mp::automatic_number_of_charts(true, seed));
  if (name == "fig4")
    return segment(mesh, charts, mp::geometric_bandwidth(0.3, mp::normal_bandwidth(0.5, seed)));
  if (name == "literal-fig4")
    return segment(
        mesh, charts,
        mp::literal(true, mp::geometric_bandwidth(0.3, mp::normal_bandwidth(0.5, seed))));
  if (name == "feature")
    return segment(mesh, charts, mp::chart_cost(msseg::Feature_sensitive_chart_cost(), seed));
  if (name == "crease")
    return segment(mesh, charts, mp::chart_cost(msseg::Crease_chart_cost(), seed));
  if (name == "mcgim")
    return segment(mesh, charts, mp::chart_cost(msseg::Mcgim_chart_cost(), seed));
  if (name == "auto")
    return segment(mesh, charts, mp::chart_cost(msseg::Automatic_chart_cost(), seed));
  if (name == "literal")
    return segment(mesh, charts, mp::literal(true, seed));
  if (name == "no-mean-shift")
    return segment(mesh, charts, mp::use_mean_shift(false, seed));
  msseg_tool::Method_settings settings;
  settings.charts = charts;
  settings.sdf_clusters = sdf_clusters;
  settings.sharp_angle = sharp_method_angle;
  if (name == "vsa" || name == "sdf" || name == "sharp")
    return msseg_tool::run_method(name, mesh, settings).labels;
  throw std::invalid_argument("unknown method '" + name + "'");
}

} // namespace quality
