// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "quality_families.h"

#include "quality_cases.h"
#include "quality_methods.h"
#include "quality_scores.h"

#include <msseg/smooth_mesh_with_mean_shift.h>

#include <CGAL/Real_timer.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <iostream>
#include <optional>
#include <stdexcept>

namespace quality {

namespace {

const double polyhedron_noise[] = {0.15, 0.3, 0.5};
const double cad_noise[] = {0.2, 0.4};
// Reference patches under this share of the area do not count in N.
const double least_counted_patch = 0.005;

std::string fraction_text(double x) {
  return format_score(x, 2);
}

// "1 and 2", "3, 4 and 5".
std::string seeds_text(const std::vector<unsigned> &seeds) {
  std::string text;
  for (std::size_t i = 0; i < seeds.size(); ++i)
    text += (i == 0 ? "" : i + 1 == seeds.size() ? " and " : ", ") + std::to_string(seeds[i]);
  return text;
}

// Labels from `method` with `random_seed`, or none (and a line on stderr) when it throws.
std::optional<std::vector<std::size_t>> try_method(const std::string &method, const Mesh &mesh,
                                                   std::size_t charts, const std::string &name,
                                                   unsigned random_seed) {
  CGAL::Real_timer timer;
  timer.start();
  try {
    auto labels =
        run_quality_method(method, mesh, charts, std::max<std::size_t>(2, charts), random_seed);
    std::cerr << "  " << name << " " << method
              << (random_seed > 0 ? ", seed " + std::to_string(random_seed) : "") << ": "
              << timer.time() << " s\n";
    return labels;
  } catch (const std::exception &e) {
    std::cerr << "  " << name << " " << method << " failed: " << e.what() << "\n";
    return std::nullopt;
  }
}

// The mean of `score(seed)` over the random seeds `method` takes (`Options::random_seeds`);
// none if a run failed.
std::optional<double>
mean_over_random_seeds(const Options &options, const std::string &method,
                       const std::function<std::optional<double>(unsigned)> &score) {
  const unsigned seeds = random_seeds_of(method, options.random_seeds);
  double sum = 0;
  for (unsigned seed = 0; seed < seeds; ++seed) {
    const std::optional<double> s = score(seed);
    if (!s)
      return std::nullopt;
    sum += *s;
  }
  return sum / double(seeds);
}

// The scores of one case per method, and the charts auto-count found (with seed 0; the
// count does not depend on the seed).
struct Case_scores {
  std::vector<std::optional<double>> scores;
  std::optional<std::size_t> found;
};

Case_scores matched_area_per_method(const Options &options, const Mesh &mesh,
                                    const std::vector<std::size_t> &reference, std::size_t charts,
                                    const std::string &name) {
  Case_scores out;
  for (const std::string &method : options.methods)
    out.scores.push_back(
        mean_over_random_seeds(options, method, [&](unsigned seed) -> std::optional<double> {
          const auto labels = try_method(method, mesh, charts, name, seed);
          if (!labels)
            return std::nullopt;
          if (seed == 0 && method == "auto-count")
            out.found = *std::max_element(labels->begin(), labels->end()) + 1;
          return matched_area(mesh, reference, *labels);
        }));
  return out;
}

std::vector<Flat_solid> chosen_solids(const Options &options) {
  std::vector<Flat_solid> solids = flat_solids();
  if (options.quick)
    solids.resize(1); // the octahedron
  return solids;
}

std::vector<std::string> chosen_parts(const Options &options) {
  std::vector<std::string> parts = cad_part_names();
  if (options.quick)
    parts.resize(1); // fandisk
  return parts;
}

Table polyhedra_family(const Options &options) {
  Score_table table("Noisy polyhedra and polycubes (matched area)",
                    "Exact labels; vertices moved uniformly in a ball of radius noise x mean "
                    "edge (seed 1); N = the true number of planar faces.",
                    options.methods);
  for (double noise : polyhedron_noise) {
    if (options.quick && noise != 0.3)
      continue;
    for (const Flat_solid &solid : chosen_solids(options)) {
      Labeled_solid s = refine(solid);
      add_vertex_noise(s.mesh, noise, 1);
      const std::string name = solid.name + ", noise " + fraction_text(noise);
      std::cerr << name << "\n";
      const Case_scores c =
          matched_area_per_method(options, s.mesh, s.face_label, s.faces_of_solid, name);
      table.add("noise " + fraction_text(noise), name, num_faces(s.mesh), s.faces_of_solid,
                c.scores, c.found);
    }
  }
  return table.table();
}

// A clean densified part, its crease patches and N.
struct Cad_part {
  Mesh clean;
  std::vector<std::size_t> reference;
  std::size_t charts = 0;
};

Cad_part prepare_part(const Options &options, const std::string &name) {
  Cad_part part;
  part.clean = densified_part(options.cgal_meshes, name);
  part.reference = crease_patches(part.clean, 25);
  part.charts = count_labels_covering(part.clean, part.reference, least_counted_patch);
  return part;
}

Table cad_family(const Options &options) {
  Score_table table("Noisy densified CAD parts (matched area)",
                    "CGAL's meshes remeshed to about 12,000 faces with their 25-degree sharp "
                    "edges constrained; reference = crease patches of the clean remeshed part "
                    "(25-degree flood fill); N = the patches of at least 0.5% of the area "
                    "(smaller ones stay in the reference, unmatched); noise seeds " +
                        seeds_text(options.cad_noise_seeds) + ".",
                    options.methods);
  for (const std::string &name : chosen_parts(options)) {
    const Cad_part part = prepare_part(options, name);
    for (double noise : cad_noise)
      for (unsigned seed : options.cad_noise_seeds) {
        if (options.quick && (noise != cad_noise[0] || seed != options.cad_noise_seeds[0]))
          continue;
        Mesh noisy = part.clean;
        add_vertex_noise(noisy, noise, seed);
        const std::string case_name =
            name + ", noise " + fraction_text(noise) + ", seed " + std::to_string(seed);
        std::cerr << case_name << "\n";
        const Case_scores c =
            matched_area_per_method(options, noisy, part.reference, part.charts, case_name);
        table.add("noise " + fraction_text(noise), case_name, num_faces(noisy), part.charts,
                  c.scores, c.found);
      }
  }
  return table.table();
}

Table fandisk_family(const Options &options) {
  Score_table table("Real noisy fandisk (matched area)",
                    "SHARED/meshes/fandisk_noisy0.1.off against the crease patches of the clean "
                    "SHARED/meshes/fandisk.obj (20-degree flood fill), which has the same faces "
                    "(CGAL's fandisk.off has them in another order); N = the patches of at least "
                    "0.5% of the area.",
                    options.methods);
  const std::string noisy_path = options.shared_data + "/meshes/fandisk_noisy0.1.off";
  const std::string clean_path = options.shared_data + "/meshes/fandisk.obj";
  std::string skip;
  if (!std::filesystem::exists(noisy_path) || !std::filesystem::exists(clean_path))
    skip = "missing " + noisy_path + " or " + clean_path;
  Mesh noisy, clean;
  if (skip.empty()) {
    noisy = msseg_tool::load_mesh(noisy_path).mesh;
    clean = msseg_tool::load_mesh(clean_path).mesh;
    if (!same_faces(noisy, clean))
      skip = noisy_path + " and " + clean_path + " have different faces";
  }
  if (!skip.empty()) {
    Table skipped = table.table();
    skipped.note = "Skipped: " + skip + ".";
    return skipped;
  }
  const std::vector<std::size_t> reference = crease_patches(clean, 20);
  const std::size_t charts = count_labels_covering(clean, reference, least_counted_patch);
  const Case_scores c =
      matched_area_per_method(options, noisy, reference, charts, "fandisk_noisy0.1");
  table.add("fandisk", "fandisk_noisy0.1", num_faces(noisy), charts, c.scores, c.found);
  return table.table();
}

// Matched area between the charts of a part and those of its 1-to-4 split, faces of the
// split mapped to their parent triangle.
Table resolution_family(const Options &options) {
  Score_table table("Resolution: a clean part against its 1-to-4 split (matched area)",
                    "Clean densified CAD parts as above, and the same surface with every "
                    "triangle split in four at its edge midpoints; score = matched area between "
                    "the two segmentations on the split mesh (each face takes its parent's "
                    "chart); N = the part's crease patches as above; faces = the split mesh's.",
                    options.methods);
  for (const std::string &name : chosen_parts(options)) {
    const Cad_part part = prepare_part(options, name);
    std::vector<std::size_t> parent;
    const Mesh fine = split_in_four(part.clean, parent);
    std::cerr << name << " (resolution)\n";
    std::vector<std::optional<double>> scores;
    std::optional<std::size_t> found; // auto-count's charts on the split mesh
    for (const std::string &method : options.methods)
      scores.push_back(
          mean_over_random_seeds(options, method, [&](unsigned seed) -> std::optional<double> {
            const auto coarse_labels = try_method(method, part.clean, part.charts, name, seed);
            const auto fine_labels = try_method(method, fine, part.charts, name + " split", seed);
            if (seed == 0 && fine_labels && method == "auto-count")
              found = *std::max_element(fine_labels->begin(), fine_labels->end()) + 1;
            if (!coarse_labels || !fine_labels)
              return std::nullopt;
            std::vector<std::size_t> inherited(parent.size());
            for (std::size_t f = 0; f < parent.size(); ++f)
              inherited[f] = (*coarse_labels)[parent[f]];
            return matched_area(fine, inherited, *fine_labels);
          }));
    table.add("resolution", name, num_faces(fine), part.charts, scores, found);
  }
  return table.table();
}

Table stage1_family(const Options &options) {
  Table table;
  table.title = "Stage 1 at high noise (mean normal error, degrees)";
  table.note = "Noisy polyhedra at noise 0.3 (seed 1) before and after "
               "msseg::smooth_mesh_with_mean_shift with its defaults; the error is the mean "
               "over faces of the angle to the true face normal; ratio = before / after. "
               "ball: uniform in a ball of radius 0.3 mean edge; Gaussian: standard deviation "
               "0.3 mean edge per coordinate (issue 10's noise: about 28 degrees).";
  table.header = {"case", "noise", "faces", "before", "after", "ratio"};
  for (const bool gaussian : {false, true}) {
    double before_sum = 0, after_sum = 0;
    std::size_t cases = 0;
    for (const Flat_solid &solid : chosen_solids(options)) {
      Labeled_solid s = refine(solid);
      if (gaussian)
        add_gaussian_vertex_noise(s.mesh, 0.3, 1);
      else
        add_vertex_noise(s.mesh, 0.3, 1);
      const double before = mean_normal_error_degrees(s.mesh, s.true_normal);
      std::cerr << solid.name << " (stage 1)\n";
      msseg::smooth_mesh_with_mean_shift(s.mesh);
      const double after = mean_normal_error_degrees(s.mesh, s.true_normal);
      before_sum += before;
      after_sum += after;
      ++cases;
      table.rows.push_back({solid.name, gaussian ? "Gaussian" : "ball",
                            std::to_string(num_faces(s.mesh)), format_score(before, 2),
                            format_score(after, 2), format_score(before / after, 2)});
    }
    table.rows.push_back({"**mean**", gaussian ? "Gaussian" : "ball", "",
                          format_score(before_sum / double(cases), 2),
                          format_score(after_sum / double(cases), 2),
                          format_score(before_sum / after_sum, 2)});
  }
  return table;
}

} // namespace

const std::vector<std::string> &family_names() {
  static const std::vector<std::string> names = {"polyhedra",  "cad",      "fandisk", "psb",
                                                 "resolution", "stage1",   "turned",  "prismatic",
                                                 "cad-export", "cgal-cad", "fig4",    "fandisk-n"};
  return names;
}

const std::vector<std::string> &default_family_names() {
  static const std::vector<std::string> names = {"polyhedra", "cad",        "fandisk",
                                                 "psb",       "resolution", "stage1"};
  return names;
}

bool is_fine_feature_family(const std::string &name) {
  const auto &all = family_names(), &old = default_family_names();
  return std::find(all.begin(), all.end(), name) != all.end() &&
         std::find(old.begin(), old.end(), name) == old.end();
}

std::vector<Table> run_family(const std::string &name, const Options &options) {
  if (is_fine_feature_family(name))
    return fine_feature_family(name, options);
  if (name == "polyhedra")
    return {polyhedra_family(options)};
  if (name == "cad")
    return {cad_family(options)};
  if (name == "fandisk")
    return {fandisk_family(options)};
  if (name == "psb")
    return {psb_family(options)};
  if (name == "resolution")
    return {resolution_family(options)};
  if (name == "stage1")
    return {stage1_family(options)};
  throw std::invalid_argument("--families: unknown family '" + name + "'");
}

} // namespace quality
