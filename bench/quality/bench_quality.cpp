// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The quality benchmark (issue 10): segmentation quality of msseg's default, its chart costs
// and ablations, and CGAL's VSA and SDF, on cases it builds itself from fixed seeds. Prints
// one Markdown table per case family; progress and timings go to stderr.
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
std::vector<unsigned> parse_noise_seeds(const std::string &list) {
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
      throw std::invalid_argument("--noise-seeds: '" + item + "' is not a seed from 0 to 1000000");
    if (std::find(seeds.begin(), seeds.end(), unsigned(seed)) != seeds.end())
      throw std::invalid_argument("--noise-seeds: seed " + item + " given twice");
    seeds.push_back(unsigned(seed));
  }
  if (seeds.empty())
    throw std::invalid_argument("--noise-seeds: no seed given");
  return seeds;
}

po::options_description visible_options(quality::Options &o, std::string &methods,
                                        std::string &families, std::string &noise_seeds,
                                        std::string &output, int &threads) {
  po::options_description visible("options");
  visible.add_options()("help,h", "print this help and exit")(
      "cgal-data", po::value<std::string>(&o.cgal_meshes)->default_value(o.cgal_meshes),
      "CGAL's data/meshes folder (libcgal-demo's data, extracted by the build)")(
      "shared-data", po::value<std::string>(&o.shared_data)->default_value(o.shared_data),
      "the folder with meshes/fandisk_noisy0.1.off and psb/")(
      "methods", po::value<std::string>(&methods)->default_value(methods), "comma-separated")(
      "families", po::value<std::string>(&families)->default_value(families), "comma-separated")(
      "threads", po::value<int>(&threads)->default_value(0),
      "TBB threads (0: all cores)")("quick", "one case per family (a smoke run)")(
      "psb-limit", po::value<std::size_t>(&o.psb_limit)->default_value(0),
      "run only the first K PSB models (0: all)")(
      "random-seeds", po::value<unsigned>(&o.random_seeds)->default_value(1),
      "score our methods as the mean over stage 2's random seeds 0 to K-1 (VSA and SDF run "
      "once)")("noise-seeds", po::value<std::string>(&noise_seeds)->default_value(noise_seeds),
               "comma-separated seeds of the CAD parts' vertex noise (1,2 are the cases tuned "
               "on; others are held out)")("output,o", po::value<std::string>(&output),
                                           "write the Markdown tables to FILE");
  return visible;
}

} // namespace

int main(int argc, char **argv) {
  quality::Options options;
  options.cgal_meshes = MSSEG_BENCH_CGAL_MESHES;
  options.shared_data = MSSEG_BENCH_SHARED_DATA;
  std::string methods = all_of(quality::quality_method_names());
  std::string families = all_of(quality::family_names()), output, noise_seeds = "1,2";
  int threads = 0;
  try {
    const po::options_description visible =
        visible_options(options, methods, families, noise_seeds, output, threads);
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, visible), vm);
    if (vm.count("help")) {
      std::cout << "usage: bench_quality [options]\n\nmethods:\n"
                << quality::quality_method_descriptions() << "families: " << families << "\n\n"
                << visible << "\n";
      return 0;
    }
    po::notify(vm);
    options.quick = vm.count("quick") > 0;
    options.methods = quality::parse_quality_methods(methods);
    options.cad_noise_seeds = parse_noise_seeds(noise_seeds);
    const std::vector<std::string> chosen = parse_families(families);
    if (threads < 0)
      throw std::invalid_argument("--threads must be 0 or more");
    const Thread_limit limit{std::size_t(threads)};
    if (options.random_seeds == 0)
      throw std::invalid_argument("--random-seeds must be at least 1");
    std::ostringstream markdown;
    if (options.random_seeds > 1)
      markdown << "Each score of ours below is the mean over stage 2's random seeds 0 to "
               << options.random_seeds - 1 << " (`--random-seeds " << options.random_seeds
               << "`); VSA and SDF run once. The PSB means are over models and seeds.\n\n";
    for (const std::string &family : chosen)
      markdown << quality::to_markdown(quality::run_family(family, options));
    if (output.empty()) {
      std::cout << markdown.str();
    } else {
      std::ofstream out(output);
      if (!(out << markdown.str()))
        throw std::runtime_error("cannot write '" + output + "'");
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
