// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The quality benchmark (issues 10 and 27): segmentation quality of msseg's default, its chart
// costs and ablations, and CGAL's VSA, SDF and sharp-edge segmentations, on cases it builds
// itself from fixed seeds. Prints Markdown tables per case family (the fine-feature families one
// per split); progress and timings go to stderr. --self-test checks the measures instead.
#include "quality_families.h"
#include "quality_methods.h"
#include "thread_limit.h"

#include <boost/program_options.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace {

namespace po = boost::program_options;

std::vector<std::string> parse_families(const std::string &list) {
  std::vector<std::string> wanted, families;
  std::istringstream in(list);
  std::string name;
  const auto &known = quality::family_names();
  while (std::getline(in, name, ','))
    if (!name.empty()) {
      if (std::find(known.begin(), known.end(), name) == known.end())
        throw std::invalid_argument("--families: unknown family '" + name + "'");
      wanted.push_back(name);
    }
  for (const std::string &f : known)
    if (std::find(wanted.begin(), wanted.end(), f) != wanted.end())
      families.push_back(f);
  if (families.empty())
    throw std::invalid_argument("--families: no family given");
  return families;
}

std::string all_of(const std::vector<std::string> &names) {
  std::string list;
  for (const std::string &n : names)
    list += (list.empty() ? "" : ",") + n;
  return list;
}

// "3,4,5" -> {3, 4, 5}: distinct seeds, in the order given.
std::vector<unsigned> parse_noise_seeds(const std::string &list, const std::string &option) {
  std::vector<unsigned> seeds;
  std::istringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t end = 0;
    unsigned long seed = 0;
    try {
      seed = std::stoul(item, &end);
    } catch (const std::exception &) {
      end = 0;
    }
    if (item.empty() || end != item.size() || item[0] == '-' || seed > 1000000)
      throw std::invalid_argument(option + ": '" + item + "' is not a seed from 0 to 1000000");
    if (std::find(seeds.begin(), seeds.end(), unsigned(seed)) != seeds.end())
      throw std::invalid_argument(option + ": seed " + item + " given twice");
    seeds.push_back(unsigned(seed));
  }
  if (seeds.empty())
    throw std::invalid_argument(option + ": no seed given");
  return seeds;
}

void check_choice(const std::string &option, const std::string &value,
                  const std::vector<std::string> &choices) {
  if (std::find(choices.begin(), choices.end(), value) == choices.end())
    throw std::invalid_argument(option + ": '" + value + "' is not one of " + all_of(choices));
}

// The methods run when none are named: those of issue 10 (sharp, fig4 and literal-fig4 on
// request).
std::string default_methods() {
  std::vector<std::string> methods;
  for (const std::string &m : quality::quality_method_names())
    if (m != "sharp" && m != "fig4" && m != "literal-fig4")
      methods.push_back(m);
  return all_of(methods);
}

struct Lists {
  std::string methods, families, noise_seeds = "1,2", part_noise_seeds = "1,2", output;
};

po::options_description visible_options(quality::Options &o, Lists &lists, int &threads) {
  po::options_description visible("options");
  visible.add_options()("help,h", "print this help and exit")(
      "cgal-data", po::value<std::string>(&o.cgal_meshes)->default_value(o.cgal_meshes),
      "CGAL's data/meshes folder (libcgal-demo's data, extracted by the build)")(
      "shared-data", po::value<std::string>(&o.shared_data)->default_value(o.shared_data),
      "the folder with meshes/fandisk_noisy0.1.off and psb/")(
      "methods", po::value<std::string>(&lists.methods)->default_value(lists.methods),
      "comma-separated")("families",
                         po::value<std::string>(&lists.families)->default_value(lists.families),
                         "comma-separated (the fine-feature families of issue 27 on request)")(
      "threads", po::value<int>(&threads)->default_value(0),
      "TBB threads (0: all cores)")("quick", "one case per family (a smoke run)")(
      "psb-limit", po::value<std::size_t>(&o.psb_limit)->default_value(0),
      "run only the first K PSB models (0: all)")(
      "random-seeds", po::value<unsigned>(&o.random_seeds)->default_value(1),
      "score our methods as the mean over stage 2's random seeds 0 to K-1 (VSA and SDF run "
      "once)")("noise-seeds",
               po::value<std::string>(&lists.noise_seeds)->default_value(lists.noise_seeds),
               "comma-separated seeds of the CAD parts' vertex noise (1,2 are the cases tuned "
               "on; others are held out)")("output,o", po::value<std::string>(&lists.output),
                                           "write the Markdown tables to FILE");
  po::options_description fine("fine-feature families (issue 27)");
  fine.add_options()("split", po::value<std::string>(&o.split)->default_value(o.split),
                     "the cases run: tune, test or both (each split gets its own table)")(
      "n-convention", po::value<std::string>(&o.n_convention)->default_value(o.n_convention),
      "N = all reference patches, share (those of at least 0.5 % of the area) or both")(
      "parts", po::value<std::size_t>(&o.parts)->default_value(o.parts),
      "generated parts of each kind (turned, prismatic); even indices tune, odd test")(
      "part-noise-seeds",
      po::value<std::string>(&lists.part_noise_seeds)->default_value(lists.part_noise_seeds),
      "comma-separated vertex noise seeds of the densified generated parts")(
      "dump", po::value<std::string>(&o.dump_dir),
      "write each case's mesh (DIR/FAMILY/CASE.off) and reference (CASE.seg) there")(
      "per-case", "also print a table with one row per case and method")(
      "self-test", "check every measure and the part generators on cases with known answers, "
                   "then exit (non-zero if a check fails)");
  visible.add(fine);
  return visible;
}

} // namespace

int main(int argc, char **argv) {
  quality::Options options;
  options.cgal_meshes = MSSEG_BENCH_CGAL_MESHES;
  options.shared_data = MSSEG_BENCH_SHARED_DATA;
  Lists lists;
  lists.methods = default_methods();
  lists.families = all_of(quality::default_family_names());
  int threads = 0;
  try {
    const po::options_description visible = visible_options(options, lists, threads);
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, visible), vm);
    if (vm.count("help")) {
      std::cout << "usage: bench_quality [options]\n\nmethods:\n"
                << quality::quality_method_descriptions()
                << "families: " << all_of(quality::family_names()) << "\n\n"
                << visible << "\n";
      return 0;
    }
    po::notify(vm);
    options.quick = vm.count("quick") > 0;
    options.per_case = vm.count("per-case") > 0;
    options.methods = quality::parse_quality_methods(lists.methods);
    options.cad_noise_seeds = parse_noise_seeds(lists.noise_seeds, "--noise-seeds");
    options.part_noise_seeds = parse_noise_seeds(lists.part_noise_seeds, "--part-noise-seeds");
    check_choice("--split", options.split, {"tune", "test", "both"});
    check_choice("--n-convention", options.n_convention, {"all", "share", "both"});
    if (options.parts == 0 || options.parts > 1000)
      throw std::invalid_argument("--parts must be from 1 to 1000");
    const std::vector<std::string> chosen = parse_families(lists.families);
    if (threads < 0)
      throw std::invalid_argument("--threads must be 0 or more");
    const Thread_limit limit{std::size_t(threads)};
    if (options.random_seeds == 0)
      throw std::invalid_argument("--random-seeds must be at least 1");
    if (vm.count("self-test"))
      return quality::run_self_test(std::cout, options) == 0 ? 0 : 1;
    std::ostringstream markdown;
    if (options.random_seeds > 1)
      markdown << "Each score of ours below is the mean over stage 2's random seeds 0 to "
               << options.random_seeds - 1 << " (`--random-seeds " << options.random_seeds
               << "`); VSA and SDF run once. The PSB means are over models and seeds.\n\n";
    for (const std::string &family : chosen)
      for (const quality::Table &table : quality::run_family(family, options))
        markdown << quality::to_markdown(table);
    if (lists.output.empty()) {
      std::cout << markdown.str();
    } else {
      std::ofstream out(lists.output);
      if (!(out << markdown.str()))
        throw std::runtime_error("cannot write '" + lists.output + "'");
    }
    return 0;
  } catch (const po::error &e) {
    std::cerr << "bench_quality: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const std::exception &e) {
    std::cerr << "bench_quality: " << e.what() << "\n";
    return 1;
  }
}
