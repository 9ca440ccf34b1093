// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The PSB family: the subset in SHARED/psb, scored with msseg's benchmark metrics against
// every human segmentation of a model, N from nSeg-ByModel.txt.
#include "quality_families.h"
#include "quality_methods.h"

#include "evaluation_report.h"

#include <CGAL/Real_timer.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <stdexcept>

namespace quality {

namespace {

namespace fs = std::filesystem;

// SDF clusters, as `msseg benchmark` runs it (doc/benchmarks.md).
const std::size_t psb_sdf_clusters = 5;

std::vector<std::size_t> segment_counts(const fs::path &path) {
  std::ifstream in(path);
  std::vector<std::size_t> counts;
  long value = 0;
  while (in >> value)
    counts.push_back(value > 0 ? std::size_t(value) : 0);
  if (counts.empty())
    throw std::runtime_error("cannot read segment counts from '" + path.string() + "'");
  return counts;
}

std::vector<int> model_ids(const fs::path &off_dir, std::size_t limit) {
  std::set<int> ids;
  for (const auto &entry : fs::directory_iterator(off_dir)) {
    const std::string stem = entry.path().stem().string();
    if (entry.path().extension() == ".off" && !stem.empty() &&
        stem.find_first_not_of("0123456789") == std::string::npos)
      ids.insert(std::stoi(stem));
  }
  std::vector<int> sorted(ids.begin(), ids.end());
  if (limit > 0 && sorted.size() > limit)
    sorted.resize(limit);
  return sorted;
}

std::vector<std::vector<std::size_t>> human_segmentations(const fs::path &root, int id,
                                                          const msseg_tool::Loaded_mesh &loaded) {
  std::vector<std::vector<std::size_t>> references;
  const std::string name = std::to_string(id);
  for (int k = 0;; ++k) {
    const fs::path seg =
        root / "seg" / "Benchmark" / name / (name + "_" + std::to_string(k) + ".seg");
    if (!fs::exists(seg))
      return references;
    references.push_back(msseg_tool::read_mesh_face_labels(loaded, seg.string()));
  }
}

// Sums of 1-RI, HD, GCE, LCE and CD (over the runs where CD is defined), and the ratios of
// the segment count to the humans' (nSeg-ByModel), over every run of every model.
struct Metric_sums {
  std::size_t models = 0, runs = 0, cd_runs = 0;
  double one_minus_ri = 0, hd = 0, gce = 0, lce = 0, cd = 0;
  std::vector<double> count_ratios;
  void add(const msseg::Segmentation_metrics &m, std::size_t segments, std::size_t human,
           bool first_run_of_model) {
    count_ratios.push_back(double(segments) / double(human));
    models += first_run_of_model;
    ++runs;
    one_minus_ri += 1 - m.rand_index;
    hd += m.hamming.distance;
    gce += m.consistency.gce;
    lce += m.consistency.lce;
    if (m.cut_discrepancy) {
      cd += *m.cut_discrepancy;
      ++cd_runs;
    }
  }
  std::vector<std::string> row(const std::string &method) const {
    const double n = double(runs);
    std::vector<double> ratios = count_ratios;
    std::sort(ratios.begin(), ratios.end());
    const std::size_t m = ratios.size();
    const double median = m % 2 ? ratios[m / 2] : (ratios[m / 2 - 1] + ratios[m / 2]) / 2;
    return {method,
            std::to_string(models),
            format_score(one_minus_ri / n),
            format_score(hd / n),
            format_score(gce / n),
            format_score(lce / n),
            cd_runs ? format_score(cd / double(cd_runs)) : "n/a",
            format_score(median, 2)};
  }
};

} // namespace

Table psb_family(const Options &options) {
  Table table;
  table.title = "PSB subset (benchmark metrics, lower is better)";
  table.header = {"method", "models", "1-RI", "HD", "GCE", "LCE", "CD", "N / nSeg"};
  const fs::path root = fs::path(options.shared_data) / "psb";
  if (!fs::is_directory(root / "off")) {
    table.note = "Skipped: no PSB folder at " + root.string() + ".";
    return table;
  }
  const std::vector<std::size_t> counts = segment_counts(root / "nSeg-ByModel.txt");
  const std::vector<int> ids = model_ids(root / "off", options.quick ? 1 : options.psb_limit);
  table.note = "The first " + std::to_string(ids.size()) +
               " models by id of SHARED/psb; N from nSeg-ByModel.txt; each segmentation scored "
               "against every human one of its model (msseg/metrics/segmentation_metrics.h), "
               "means over models (CD over the runs where defined); SDF with 5 clusters; "
               "N / nSeg = the median over models of the segments found over nSeg (auto-count "
               "is not given nSeg).";
  std::map<std::string, Metric_sums> sums;
  for (int id : ids) {
    if (std::size_t(id) > counts.size() || counts[id - 1] == 0)
      throw std::runtime_error("nSeg-ByModel.txt has no segment count for model " +
                               std::to_string(id));
    const auto loaded =
        msseg_tool::load_mesh((root / "off" / (std::to_string(id) + ".off")).string());
    const auto references = human_segmentations(root, id, loaded);
    std::cerr << "PSB model " << id << " (" << references.size() << " references)\n";
    if (references.empty())
      continue;
    for (const std::string &method : options.methods) {
      const unsigned seeds = random_seeds_of(method, options.random_seeds);
      for (unsigned seed = 0; seed < seeds; ++seed) {
        CGAL::Real_timer timer;
        timer.start();
        const auto labels =
            run_quality_method(method, loaded.mesh, counts[id - 1], psb_sdf_clusters, seed);
        std::cerr << "  " << id << " " << method
                  << (seed > 0 ? ", seed " + std::to_string(seed) : "") << ": " << timer.time()
                  << " s\n";
        const std::size_t segments = std::set<std::size_t>(labels.begin(), labels.end()).size();
        sums[method].add(msseg_tool::mean_against(loaded.mesh, labels, references), segments,
                         counts[id - 1], seed == 0);
      }
    }
  }
  for (const std::string &method : options.methods)
    if (sums[method].models > 0)
      table.rows.push_back(sums[method].row(method));
  return table;
}

} // namespace quality
