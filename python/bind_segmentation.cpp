// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// segment_mesh, mean_shift_face_normals and smooth_mesh over NumPy arrays. Each converts
// its arguments with the GIL held, then runs the library with the GIL released. Each has one
// return type; the keyword `statistics`, a dict, is filled with the run's statistics, as the
// named parameter `statistics(&s)` fills `s` in C++.
#include "bindings.h"
#include "mesh_from_arrays.h"
#include "thread_limit.h"

#include <msseg/chart_cost_by_name.h>
#include <msseg/segment_mesh.h>
#include <msseg/smooth_mesh_with_mean_shift.h>

#include <pybind11/stl.h>

#include <charconv>
#include <cmath>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

namespace msseg_python {

namespace {

namespace mp = msseg::parameters;
using namespace pybind11::literals;

/// more threads than this is a typing error (the tool's bound, see command_segment.cpp).
constexpr long long max_threads = 4096;

/// The keyword arguments of stage 1, shared by the three functions.
struct Mean_shift_options {
  std::optional<double> geometric_bandwidth, normal_bandwidth;
  unsigned int number_of_iterations = msseg::Mean_shift_defaults::number_of_iterations;
  double convergence_tolerance = msseg::Mean_shift_defaults::convergence_tolerance;
  double mode_merge_tolerance = msseg::Mean_shift_defaults::mode_merge_tolerance;
  bool literal = false;
};

/// `x` as the shortest text that reads back as it (the library's message would print
/// -1e-9 as -0.000000).
std::string shortest_text(double x) {
  char text[32];
  const std::to_chars_result r = std::to_chars(text, text + sizeof text, x);
  return std::string(text, r.ptr);
}

/// throws `std::invalid_argument` unless the bandwidth `h` given is positive and finite.
void check_bandwidth(const std::optional<double> &h, const char *name) {
  if (h && !(*h > 0 && std::isfinite(*h)))
    throw std::invalid_argument(std::string(name) + " must be a positive finite number, got " +
                                shortest_text(*h));
}

Mean_shift_options mean_shift_options(std::optional<double> hg, std::optional<double> hn,
                                      long long iterations, double tolerance, double merge,
                                      bool literal) {
  check_bandwidth(hg, "geometric bandwidth h_g");
  check_bandwidth(hn, "normal bandwidth h_n");
  Mean_shift_options o;
  o.geometric_bandwidth = hg;
  o.normal_bandwidth = hn;
  o.number_of_iterations =
      unsigned(checked_integer(iterations, 0, 1000000000, "number_of_iterations"));
  o.convergence_tolerance = tolerance;
  o.mode_merge_tolerance = merge;
  o.literal = literal;
  return o;
}

/// calls `run` with `np` plus the stage-1 parameters; bandwidths only when given, so that the
/// library's defaults apply otherwise (as the tool does).
template <class NamedParameters, class Run>
void with_mean_shift_parameters(const Mean_shift_options &o, const NamedParameters &np, Run run) {
  const auto all = mp::literal(
      o.literal, mp::convergence_tolerance(
                     o.convergence_tolerance,
                     mp::mode_merge_tolerance(o.mode_merge_tolerance,
                                              np.number_of_iterations(o.number_of_iterations))));
  if (o.geometric_bandwidth && o.normal_bandwidth)
    run(mp::geometric_bandwidth(*o.geometric_bandwidth,
                                mp::normal_bandwidth(*o.normal_bandwidth, all)));
  else if (o.geometric_bandwidth)
    run(mp::geometric_bandwidth(*o.geometric_bandwidth, all));
  else if (o.normal_bandwidth)
    run(mp::normal_bandwidth(*o.normal_bandwidth, all));
  else
    run(all);
}

/// `chart_cost` as its name, one of the library's (`msseg::chart_cost_names`); none is the
/// library's default (`feature`, the paper's eq. 3, under `literal`).
std::string parse_chart_cost(const std::optional<std::string> &name, bool literal) {
  if (!name)
    return literal ? "feature" : "crease-concavity";
  std::string choices;
  const std::size_t n = std::size(msseg::chart_cost_names);
  for (std::size_t k = 0; k < n; ++k) {
    if (*name == msseg::chart_cost_names[k].name)
      return *name;
    choices += std::string(k == 0       ? ""
                           : k + 1 == n ? " or "
                                        : ", ") +
               "'" + msseg::chart_cost_names[k].name + "'";
  }
  throw std::invalid_argument("chart_cost must be " + choices + ", not '" + *name + "'");
}

/// returns `run(np')`, with `np'` = `np` plus `chart_cost` set to the model named `name`.
template <class NamedParameters, class Run>
auto run_with_chart_cost(const std::string &name, const NamedParameters &np, Run run) {
  return msseg::with_chart_cost_named(
      name, [&](const auto &cost) { return run(mp::chart_cost(cost, np)); });
}

/// `value` for Python: a stop reason by its name, the chart count estimate as a dict.
template <class T> py::object statistic_object(const T &value) {
  if constexpr (std::is_same_v<T, msseg::Stop_reason>) {
    return py::str(msseg::to_string(value));
  } else if constexpr (std::is_same_v<T, msseg::Chart_count_estimate>) {
    py::dict d;
    msseg::for_each_field(value, [&](const char *name, const auto &field, msseg::Statistic_kind) {
      d[name] = statistic_object(field);
    });
    return std::move(d);
  } else {
    return py::cast(value);
  }
}

/// the mesh's statistics: its faces before and after the repair, and the repairs.
py::dict mesh_statistics(const Loaded_mesh &loaded) {
  return py::dict("input_faces"_a = loaded.report.input_face_to_face.size(),
                  "faces"_a = num_faces(loaded.mesh), "repairs"_a = loaded.report.actions);
}

/// a visitor of the library's lists of statistics (`msseg::for_each_field()`) that adds each
/// to `d` under its name, flat (all kinds at the top, as the keys of the tool's --stats), and
/// `chart_count` only `with_chart_count`.
auto add_statistics_to(py::dict &d, bool with_chart_count) {
  return [&d, with_chart_count](const std::string &name, const auto &value, msseg::Statistic_kind) {
    if (name != "chart_count" || with_chart_count)
      d[name.c_str()] = statistic_object(value);
  };
}

/// the mesh's statistics and stage 1's.
py::dict mean_shift_statistics(const Loaded_mesh &loaded, const msseg::Segmentation_statistics &s) {
  py::dict d = mesh_statistics(loaded);
  msseg::for_each_mean_shift_field(s, add_statistics_to(d, false));
  return d;
}

/// one row of 3 per input face, from the mesh face that carries it.
py::array_t<double> normals_of_input_faces(const Loaded_mesh &loaded,
                                           const std::vector<Kernel::Vector_3> &n) {
  return rows_of_three(loaded.report.input_face_to_face.size(), [&](std::size_t k, double *out) {
    const auto &v = n[loaded.report.input_face_to_face[k]];
    out[0] = v.x();
    out[1] = v.y();
    out[2] = v.z();
  });
}

struct Segment_request {
  std::size_t charts = 20; ///< N_c, or its upper bound when `automatic`
  bool automatic = false;
  double patch_share = msseg::Chart_count_defaults::minimum_patch_share;
  Mean_shift_options mean_shift;
  std::string chart_cost = "crease-concavity";
  unsigned int seed = 0;
  bool use_mean_shift = true, feature_seeding = true;
  std::size_t max_iterations = msseg::Chart_growing_defaults::maximum_growth_iterations;
  double settled_share = msseg::Chart_growing_defaults::settled_area_share;
  long long threads = 0;
};

py::array_t<std::int32_t> segment(const Segment_request &request, Soup soup,
                                  const std::optional<py::dict> &statistics) {
  Loaded_mesh loaded;
  std::vector<std::size_t> chart;
  msseg::Segmentation_statistics stats;
  {
    py::gil_scoped_release release;
    Thread_limit limit;
    limit_threads(limit, std::size_t(request.threads));
    loaded = mesh_from_soup(std::move(soup));
    chart.assign(num_faces(loaded.mesh), 0);
    auto chart_map =
        boost::make_iterator_property_map(chart.begin(), get(CGAL::face_index, loaded.mesh));
    const auto np = mp::automatic_number_of_charts(
        request.automatic,
        mp::minimum_patch_share(
            request.patch_share,
            mp::feature_seeding(
                request.feature_seeding,
                mp::use_mean_shift(
                    request.use_mean_shift,
                    mp::maximum_growth_iterations(
                        request.max_iterations,
                        mp::settled_area_share(request.settled_share,
                                               mp::statistics(&stats, CGAL::parameters::random_seed(
                                                                          request.seed))))))));
    with_mean_shift_parameters(request.mean_shift, np, [&](const auto &params) {
      run_with_chart_cost(request.chart_cost, params, [&](const auto &all) {
        return msseg::segment_mesh(loaded.mesh, request.charts, chart_map, all);
      });
    });
  }
  py::array_t<std::int32_t> result =
      vector_to_array<std::int32_t>(values_of_input_rows(loaded, chart));
  if (!statistics)
    return result;
  py::dict d = mesh_statistics(loaded);
  msseg::for_each_field(stats, add_statistics_to(d, request.automatic));
  d["parameters"] = py::dict(
      "charts"_a = request.charts, "distance"_a = request.chart_cost,
      "mean_shift"_a = request.use_mean_shift, "literal"_a = request.mean_shift.literal,
      "seeding"_a = request.feature_seeding ? "features" : "paper", "seed"_a = request.seed,
      "threads"_a = request.threads, "max_iterations"_a = request.max_iterations,
      "settled_share"_a = request.settled_share);
  fill_statistics(statistics, d);
  return result;
}

py::array_t<std::int32_t>
segment_mesh(const py::object &V, const py::object &F, long long charts, std::optional<double> hg,
             std::optional<double> hn, const std::optional<std::string> &chart_cost,
             long long random_seed, bool literal, bool use_mean_shift,
             long long maximum_growth_iterations, std::optional<double> settled_area_share,
             long long number_of_iterations, double convergence_tolerance,
             double mode_merge_tolerance, bool automatic_number_of_charts,
             double minimum_patch_share, const std::optional<std::string> &seeding,
             long long threads, const std::optional<py::dict> &statistics) {
  Segment_request request;
  request.charts = std::size_t(checked_integer(charts, 1, 1LL << 40, "charts"));
  request.automatic = automatic_number_of_charts;
  if (!(minimum_patch_share > 0 && minimum_patch_share <= 1))
    throw py::value_error("minimum_patch_share must be in (0, 1], got " +
                          std::to_string(minimum_patch_share));
  request.patch_share = minimum_patch_share;
  request.mean_shift = mean_shift_options(hg, hn, number_of_iterations, convergence_tolerance,
                                          mode_merge_tolerance, literal);
  request.chart_cost = parse_chart_cost(chart_cost, literal);
  // As the tool's --seeding: the paper's under literal unless given.
  const std::string seeding_name = seeding.value_or(literal ? "paper" : "features");
  if (seeding_name != "features" && seeding_name != "paper")
    throw py::value_error("seeding must be 'features' or 'paper', got '" + seeding_name + "'");
  request.feature_seeding = seeding_name == "features";
  request.seed = unsigned(checked_integer(random_seed, 0, 4294967295LL, "random_seed"));
  request.use_mean_shift = use_mean_shift;
  request.max_iterations = std::size_t(
      checked_integer(maximum_growth_iterations, 0, 1LL << 40, "maximum_growth_iterations"));
  // As the tool's --settled-share: 0 under literal unless given.
  request.settled_share =
      settled_area_share.value_or(literal ? 0. : msseg::Chart_growing_defaults::settled_area_share);
  if (!(request.settled_share >= 0 && request.settled_share <= 1))
    throw py::value_error("settled_area_share must be in [0, 1], got " +
                          std::to_string(request.settled_share));
  request.threads = checked_integer(threads, 0, max_threads, "threads");
  return segment(request, soup_from_arrays(V, F), statistics);
}

py::tuple mean_shift_face_normals(const py::object &V, const py::object &F,
                                  std::optional<double> hg, std::optional<double> hn,
                                  long long number_of_iterations, double convergence_tolerance,
                                  double mode_merge_tolerance, bool literal, long long threads,
                                  const std::optional<py::dict> &statistics) {
  const Mean_shift_options options = mean_shift_options(
      hg, hn, number_of_iterations, convergence_tolerance, mode_merge_tolerance, literal);
  checked_integer(threads, 0, max_threads, "threads");
  Soup soup = soup_from_arrays(V, F);
  Loaded_mesh loaded;
  std::vector<Kernel::Vector_3> normals;
  std::vector<std::int32_t> modes;
  msseg::Segmentation_statistics stats;
  {
    py::gil_scoped_release release;
    Thread_limit limit;
    limit_threads(limit, std::size_t(threads));
    loaded = mesh_from_soup(std::move(soup));
    normals.resize(num_faces(loaded.mesh));
    modes.assign(num_faces(loaded.mesh), -1); // -1: no mode (a component of degenerate faces)
    const auto index = get(CGAL::face_index, loaded.mesh);
    auto normal_map = boost::make_iterator_property_map(normals.begin(), index);
    const auto np = mp::statistics(
        &stats, mp::face_mode_map(boost::make_iterator_property_map(modes.begin(), index)));
    with_mean_shift_parameters(options, np, [&](const auto &params) {
      msseg::mean_shift_face_normals(loaded.mesh, normal_map, params);
    });
  }
  py::array_t<double> result = normals_of_input_faces(loaded, normals);
  py::array_t<std::int32_t> mode_ids =
      vector_to_array<std::int32_t>(values_of_input_rows(loaded, modes));
  fill_statistics(statistics, mean_shift_statistics(loaded, stats));
  return py::make_tuple(result, mode_ids);
}

/// new positions of `input` rows: a vertex the repair merged moves with the mesh vertex at
/// its coordinates (the first such), one no face uses stays where it is.
py::array_t<double> positions_of_input_vertices(const std::vector<Point> &input,
                                                const std::vector<Point> &before,
                                                const Mesh &after) {
  std::map<Point, std::size_t> vertex_at;
  for (std::size_t v = before.size(); v-- > 0;)
    vertex_at[before[v]] = v;
  return rows_of_three(input.size(), [&](std::size_t i, double *out) {
    const auto found = vertex_at.find(input[i]);
    const Point &p = found == vertex_at.end()
                         ? input[i]
                         : after.point(Mesh::Vertex_index(Mesh::size_type(found->second)));
    out[0] = p.x();
    out[1] = p.y();
    out[2] = p.z();
  });
}

py::array_t<double> smooth_mesh(const py::object &V, const py::object &F, std::optional<double> hg,
                                std::optional<double> hn, long long number_of_iterations,
                                long long number_of_fitting_iterations,
                                double convergence_tolerance, double mode_merge_tolerance,
                                bool literal, long long threads,
                                const std::optional<py::dict> &statistics) {
  const Mean_shift_options options = mean_shift_options(
      hg, hn, number_of_iterations, convergence_tolerance, mode_merge_tolerance, literal);
  const unsigned int fitting = unsigned(
      checked_integer(number_of_fitting_iterations, 0, 1000000000, "number_of_fitting_iterations"));
  checked_integer(threads, 0, max_threads, "threads");
  Soup soup = soup_from_arrays(V, F);
  const std::vector<Point> input = soup.points;
  Loaded_mesh loaded;
  std::vector<Point> before;
  msseg::Segmentation_statistics stats;
  {
    py::gil_scoped_release release;
    Thread_limit limit;
    limit_threads(limit, std::size_t(threads));
    loaded = mesh_from_soup(std::move(soup));
    before.assign(loaded.mesh.points().begin(), loaded.mesh.points().end());
    const auto np = mp::statistics(&stats, mp::number_of_fitting_iterations(fitting));
    with_mean_shift_parameters(options, np, [&](const auto &params) {
      msseg::smooth_mesh_with_mean_shift(loaded.mesh, params);
    });
  }
  py::array_t<double> result = positions_of_input_vertices(input, before, loaded.mesh);
  fill_statistics(statistics, mean_shift_statistics(loaded, stats));
  return result;
}

} // namespace

void bind_segmentation(py::module_ &m) {
  m.def("segment_mesh", &segment_mesh, py::arg("V"), py::arg("F"), py::arg("charts") = 20,
        py::kw_only(), py::arg("geometric_bandwidth") = py::none(),
        py::arg("normal_bandwidth") = py::none(), py::arg("chart_cost") = py::none(),
        py::arg("random_seed") = 0, py::arg("literal") = false, py::arg("use_mean_shift") = true,
        py::arg("maximum_growth_iterations") =
            msseg::Chart_growing_defaults::maximum_growth_iterations,
        py::arg("settled_area_share") = py::none(),
        py::arg("number_of_iterations") = msseg::Mean_shift_defaults::number_of_iterations,
        py::arg("convergence_tolerance") = msseg::Mean_shift_defaults::convergence_tolerance,
        py::arg("mode_merge_tolerance") = msseg::Mean_shift_defaults::mode_merge_tolerance,
        py::arg("automatic_number_of_charts") = false,
        py::arg("minimum_patch_share") = msseg::Chart_count_defaults::minimum_patch_share,
        py::arg("seeding") = py::none(), py::arg("threads") = 0, py::arg("statistics") = py::none(),
        "Cuts the triangle mesh (V, F) into charts exactly as `msseg segment` does: returns\n"
        "one int32 chart id per row of F. The keywords are the C++ named parameters; a dict\n"
        "given as `statistics` is filled with the keys of `msseg segment --stats`. See\n"
        "doc/manual.md, section Python.");
  m.def("mean_shift_face_normals", &mean_shift_face_normals, py::arg("V"), py::arg("F"),
        py::kw_only(), py::arg("geometric_bandwidth") = py::none(),
        py::arg("normal_bandwidth") = py::none(),
        py::arg("number_of_iterations") = msseg::Mean_shift_defaults::number_of_iterations,
        py::arg("convergence_tolerance") = msseg::Mean_shift_defaults::convergence_tolerance,
        py::arg("mode_merge_tolerance") = msseg::Mean_shift_defaults::mode_merge_tolerance,
        py::arg("literal") = false, py::arg("threads") = 0, py::arg("statistics") = py::none(),
        "Returns (normals, modes): the unit filtered normal of every row of F (m x 3 float64)\n"
        "and its mode id (int32 in [0, statistics['modes'] - 1], -1 for a face without one).\n"
        "A dict given as `statistics` is filled with stage 1's statistics.");
  m.def("smooth_mesh", &smooth_mesh, py::arg("V"), py::arg("F"), py::kw_only(),
        py::arg("geometric_bandwidth") = py::none(), py::arg("normal_bandwidth") = py::none(),
        py::arg("number_of_iterations") = msseg::Mean_shift_defaults::number_of_iterations,
        py::arg("number_of_fitting_iterations") =
            msseg::Smoothing_defaults::number_of_fitting_iterations,
        py::arg("convergence_tolerance") = msseg::Mean_shift_defaults::convergence_tolerance,
        py::arg("mode_merge_tolerance") = msseg::Mean_shift_defaults::mode_merge_tolerance,
        py::arg("literal") = false, py::arg("threads") = 0, py::arg("statistics") = py::none(),
        "Feature-sensitive smoothing as `msseg smooth` (normal_bandwidth as its --hn): returns\n"
        "the new position of every row of V (n x 3 float64). A dict given as `statistics` is\n"
        "filled with stage 1's statistics.");
}

} // namespace msseg_python
