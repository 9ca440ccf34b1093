// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// What the subcommands share: the command line and its --help, the option groups (mean shift,
// chart growth, mesh output, run), error reporting, progress on stderr, small output helpers.
#ifndef MSSEG_TOOL_OPTIONS_H
#define MSSEG_TOOL_OPTIONS_H

#include "chart_cost_option.h"
#include "commands.h"
#include "exit_codes.h"
#include "mesh_io.h"

#include <msseg/parameters.h>
#include <msseg/segmentation_statistics.h>

#include <boost/program_options.hpp>

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace msseg_tool {

/// A bad option as Boost.Program_options reports it; its message adds a pointer to --help.
struct Option_error : Usage_error {
  using Usage_error::Usage_error;
};

/// The command line of one subcommand: its --help text, its options and its positionals.
struct Command_line {
  /// `usage` is the "usage: msseg ..." line, `description` the paragraph --help prints
  /// between it and the options.
  Command_line(std::string usage, std::string description)
      : usage(std::move(usage)), description(std::move(description)) {}

  const std::string usage, description;
  boost::program_options::options_description visible{"options"};
  boost::program_options::options_description hidden; ///< the positional arguments
  boost::program_options::positional_options_description positional;
  boost::program_options::variables_map vm;

  /// parses `args` into `vm`; prints the help and returns false on --help; throws
  /// `Option_error` on a bad option.
  bool parse(const Arguments &args);
};

/// runs `body` of the subcommand `name`; a `Usage_error` or `msseg::io::Input_error` becomes one
/// line "msseg NAME: error: ..." on stderr and exit status 2 (`Option_error` adds a pointer to
/// --help); any other exception one such line and exit status 1.
int run_reporting_errors(const std::string &name, const std::function<int()> &body);

/// --hg and --hn; unset when not given, so that the library's defaults apply.
struct Bandwidths {
  std::optional<double> hg, hn;
};
/// the two bandwidth options; `hn_default` says what h_n is when not given.
boost::program_options::options_description bandwidth_options(Bandwidths &b,
                                                              const std::string &hn_default);
/// throws `Usage_error` unless each bandwidth given is positive and finite.
void check_bandwidths(const Bandwidths &b);

/// calls `f(np')`, where np' is `np` with the bandwidths given added.
template <class NamedParameters, class F>
auto with_bandwidths(const Bandwidths &b, const NamedParameters &np, F &&f) {
  namespace mp = msseg::parameters;
  if (b.hg && b.hn)
    return f(mp::geometric_bandwidth(*b.hg, mp::normal_bandwidth(*b.hn, np)));
  if (b.hg)
    return f(mp::geometric_bandwidth(*b.hg, np));
  if (b.hn)
    return f(mp::normal_bandwidth(*b.hn, np));
  return f(np);
}

/// --chart-cost and its earlier name --distance, as given.
struct Chart_cost_text {
  std::string name = "crease-concavity"; ///< --chart-cost
  std::string alias;                     ///< --distance
};
/// adds --chart-cost (its help: `help`, the names, `note`) and --distance, read into `text`.
void add_chart_cost_options(boost::program_options::options_description &options,
                            Chart_cost_text &text, const std::string &help,
                            const std::string &note);
/// the model named by --chart-cost or --distance, `fallback` when neither is given; throws
/// `Usage_error` when both are given or the name is none of the table's
/// (`chart_cost_names()`; `allow_mcgim` as `parse_chart_cost()`'s).
std::string chart_cost_given(const Chart_cost_text &text,
                             const boost::program_options::variables_map &vm,
                             const std::string &fallback, bool allow_mcgim);

/// The options of chart growth.
struct Growth_settings {
  std::size_t charts = 20;        ///< N_c, or its upper bound when `automatic_charts`
  std::string charts_text = "20"; ///< --charts as given: a count or "auto"
  bool automatic_charts = false;  ///< --charts auto
  std::size_t max_charts = 0;     ///< --max-charts; set to the library's default
  double patch_share = 0;         ///< --patch-share; set to the library's default
  Chart_cost_text chart_cost_text;
  /// `chart_cost_text`, parsed: `feature` under --literal unless given
  std::string chart_cost = "crease-concavity";
  bool literal = false, use_mean_shift = true;
  std::string seeding = "features"; ///< `paper` under --literal unless given
  bool feature_seeding = true;      ///< `seeding`, parsed
  unsigned int seed = 0;
  std::size_t max_iterations = 0; ///< set to the library's default by `growth_options`
  double settled_share = 0;       ///< the library's default, 0 under --literal unless given
};
boost::program_options::options_description growth_options(Growth_settings &g);
/// checks `g` after parsing (the flags are read from `vm`); throws `Usage_error`.
void finish_growth_settings(Growth_settings &g, const boost::program_options::variables_map &vm);

struct Method_settings;
/// --sdf-clusters and --chart-cost of the methods compare and benchmark run; `chart_cost`
/// gets the name given, for `finish_method_settings`.
boost::program_options::options_description method_options(Method_settings &s,
                                                           Chart_cost_text &chart_cost);
/// checks `s` and sets its chart cost from `chart_cost`; throws `Usage_error`.
void finish_method_settings(Method_settings &s, const Chart_cost_text &chart_cost,
                            const boost::program_options::variables_map &vm);

/// The written mesh: -o, --ascii and --quiet.
struct Mesh_output {
  std::string path;
  bool ascii = false, quiet = false;
};
/// `formats` names the accepted extensions in the help of -o.
boost::program_options::options_description mesh_output_options(Mesh_output &o,
                                                                const std::string &formats);
void finish_mesh_output(Mesh_output &o, const boost::program_options::variables_map &vm);

/// How a run goes and what it reports besides the mesh: --threads and --stats.
struct Run_settings {
  unsigned int threads = 0;
  std::string stats_path;
};
boost::program_options::options_description run_options(Run_settings &r);
/// throws `Usage_error` for too many threads.
void check_run_settings(const Run_settings &r);

/// What `msseg segment` and `msseg atlas` read alike: INPUT, -o, and the options of the
/// segmentation (chart growth, the bandwidths, --threads and --stats).
struct Segmentation_options {
  std::string input;
  Mesh_output output;
  Growth_settings growth;
  Bandwidths bandwidths;
  Run_settings run;
};
/// adds to `line` --help, -o (`formats` names its extensions in the help), the growth,
/// bandwidth and run options, and the positional INPUT, all read into `o`.
void add_segmentation_options(Command_line &line, Segmentation_options &o,
                              const std::string &formats);
/// parses `args` with `line` (see `Command_line::parse`) and checks what
/// `add_segmentation_options` added: INPUT and -o given (the messages call -o's value
/// `output_name` and point to `msseg command --help`), -o ending in one of `extensions`, the
/// growth, run and bandwidth options. Returns false on --help; throws `Usage_error`.
bool parse_segmentation_options(Command_line &line, const Arguments &args, Segmentation_options &o,
                                const std::string &command, const std::string &output_name,
                                const std::vector<std::string> &extensions);

/// throws `Usage_error` unless `path` is empty or ends in .png (`option` writes PNG only).
void check_png_path(const std::string &option, const std::string &path);

/// Boost.Program_options reads "-3" into an unsigned option as 2^64 - 3 (lexical_cast wraps):
/// throws `Usage_error` when one of the unsigned options `names` (long, short) is negative.
void reject_negative_values(const Arguments &args,
                            const std::vector<std::pair<std::string, std::string>> &names);

/// the lower-case extension of `path`, with its dot ("" if none).
std::string extension_of(const std::string &path);

/// one label per line (the Princeton Segmentation Benchmark's .seg format).
std::string labels_text(const std::vector<std::size_t> &labels);

/// Progress on stderr: a bar when stderr is a terminal, sparse plain lines otherwise.
class Progress {
public:
  explicit Progress(bool quiet);
  void line(const std::string &message);
  void fraction(double done); // in [0, 1]
  void done();

private:
  bool quiet_, terminal_;
  int last_step_ = -1;
};

/// loads `o.input` (see `load_mesh()`), saying so on `progress` and each repair on stderr
/// (after "msseg command: ") unless -o's --quiet.
Loaded_mesh load_input(const Segmentation_options &o, const std::string &command,
                       Progress &progress);

/// segments `mesh` into `chart` (one id per face) with the options of `o`, as `msseg segment`
/// does, reporting the growth on `progress`; returns the number of charts. A mesh the library
/// refuses (all slivers) becomes a `Usage_error` naming `o.input`.
std::size_t segment_with_options(const Segmentation_options &o, const Mesh &mesh,
                                 std::vector<std::size_t> &chart,
                                 msseg::Segmentation_statistics &stats, Progress &progress);

} // namespace msseg_tool

#endif
