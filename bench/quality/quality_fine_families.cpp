// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The fine-feature families of issue 27: generated turned and prismatic parts (densified and
// noisy, or as CAD exports), CGAL's CAD meshes as they ship, the paper's Figure 4 and the real
// noisy fandisk, each case in the tune or the test split, scored by every measure of
// quality_scores.h at both conventions for N.
#include "quality_cases.h"
#include "quality_families.h"
#include "quality_methods.h"
#include "quality_parts.h"
#include "quality_scores.h"

#include <CGAL/IO/OFF.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Real_timer.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

namespace quality {

namespace {

namespace fs = std::filesystem;

// Data a family needs and this machine lacks: the family is skipped with a note.
struct Missing_data : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const double part_noise[] = {0.2, 0.4};
// The crease angle of every reference: flood fill and tangent joins.
const double reference_angle = 25;
// Reference patches under this share of the area do not count in N under the 0.5 % convention.
const double least_counted_patch = 0.005;
// CGAL's meshes: crease patches under this share of the area join a neighbour. They are
// the facets of small coarse cylinders (couplingdown's 60 pairs of 0.015 %) and slivers
// (cheese's single triangles of no area). A face count does not tell them apart: cross's arm
// ends and pinion's tooth flanks are real faces of 2 triangles.
const std::size_t least_patch_faces = 0;
const double least_patch_share = 0.001;

// The CGAL meshes of family cgal-cad and their split. Tune: the six that earlier rounds tuned on
// (densified, family cad); test: six that no round has used (doc/benchmarks.md says why each).
const std::vector<std::pair<std::string, std::string>> &cgal_cad_meshes() {
  static const std::vector<std::pair<std::string, std::string>> meshes = {
      {"anchor", "tune"},   {"fandisk", "tune"}, {"joint", "tune"},  {"part", "tune"},
      {"pinion", "tune"},   {"rotor", "tune"},   {"cheese", "test"}, {"couplingdown", "test"},
      {"dragknob", "test"}, {"oblong", "test"},  {"spool", "test"},  {"turbine", "test"}};
  return meshes;
}

struct Fine_case {
  std::string name, split, group;
  Mesh mesh;
  std::vector<std::size_t> reference;
  std::size_t n_all = 0, n_share = 0; // N under each convention
};

using Case_sink = std::function<void(const Fine_case &)>;

std::string split_of_part(std::size_t index) {
  return index % 2 == 0 ? "tune" : "test";
}

bool wants(const Options &options, const std::string &split) {
  return options.split == "both" || options.split == split;
}

std::string two_digits(std::size_t i) {
  return (i < 10 ? "0" : "") + std::to_string(i);
}

std::string noise_text(double noise) {
  return format_score(noise, 1);
}

std::size_t distinct(const std::vector<std::size_t> &labels) {
  return std::set<std::size_t>(labels.begin(), labels.end()).size();
}

std::vector<unsigned> chosen_part_seeds(const Options &options) {
  std::vector<unsigned> seeds = options.part_noise_seeds;
  if (options.quick)
    seeds.resize(1);
  return seeds;
}

double mean_edge(const Mesh &mesh) {
  double sum = 0;
  for (auto e : edges(mesh))
    sum += CGAL::Polygon_mesh_processing::edge_length(e, mesh);
  return sum / double(num_edges(mesh));
}

Generated_part generated(const std::string &kind, std::size_t index, Tessellation tessellation) {
  return kind == "turned" ? turned_part(unsigned(index), tessellation)
                          : prismatic_part(unsigned(index), tessellation);
}

void densified_cases(const std::string &kind, const Options &options, const Case_sink &sink) {
  const std::size_t parts = options.quick ? std::min<std::size_t>(2, options.parts) : options.parts;
  for (std::size_t i = 0; i < parts; ++i) {
    const std::string split = split_of_part(i);
    if (!wants(options, split))
      continue;
    CGAL::Real_timer timer;
    timer.start();
    const Generated_part part = generated(kind, i, Tessellation::fine);
    const Labeled_mesh dense = densify(labeled_mesh_of(part.soup), part.densified_faces);
    const std::vector<std::size_t> reference = tangent_patches(dense, reference_angle);
    const std::string name = kind + " " + two_digits(i);
    Fine_case c{"",
                split,
                "",
                dense.mesh,
                reference,
                distinct(reference),
                count_labels_covering(dense.mesh, reference, least_counted_patch)};
    std::cerr << name << " (" << split << "): " << part.description << "; " << num_faces(dense.mesh)
              << " faces (" << part.densified_faces << " asked; mean edge "
              << format_score(mean_edge(dense.mesh), 2) << "), " << c.n_all << " patches ("
              << c.n_share << " of 0.5 % or more); built in " << timer.time()
              << " s; a 25-degree flood fill matches "
              << format_score(matched_area(dense.mesh, reference, crease_patches(dense.mesh, 25)))
              << " of it\n";
    for (double noise : part_noise)
      for (unsigned seed : chosen_part_seeds(options)) {
        Fine_case noisy = c;
        add_vertex_noise(noisy.mesh, noise, seed);
        noisy.name = name + ", noise " + noise_text(noise) + ", seed " + std::to_string(seed);
        noisy.group = "noise " + noise_text(noise);
        sink(noisy);
      }
  }
}

void cad_export_cases(const Options &options, const Case_sink &sink) {
  const std::size_t parts = options.quick ? std::min<std::size_t>(2, options.parts) : options.parts;
  for (const std::string kind : {"turned", "prismatic"})
    for (std::size_t i = 0; i < parts; ++i) {
      const std::string split = split_of_part(i);
      if (!wants(options, split))
        continue;
      const Generated_part cad = generated(kind, i, Tessellation::cad_export);
      const Labeled_mesh exported = labeled_mesh_of(cad.soup);
      const std::vector<std::size_t> reference = tangent_patches(exported, reference_angle);
      Fine_case c{kind + " " + two_digits(i) + ", CAD export",
                  split,
                  kind,
                  exported.mesh,
                  reference,
                  distinct(reference),
                  count_labels_covering(exported.mesh, reference, least_counted_patch)};
      std::cerr << c.name << " (" << split << "): " << num_faces(c.mesh) << " faces, " << c.n_all
                << " patches\n";
      sink(c);
    }
}

void cgal_cad_cases(const Options &options, const Case_sink &sink) {
  for (const auto &[name, split] : cgal_cad_meshes()) {
    if (!wants(options, split))
      continue;
    const std::string path = options.cgal_meshes + "/" + name + ".off";
    if (!fs::exists(path))
      throw Missing_data("missing CGAL mesh '" + path + "'");
    Fine_case c;
    c.name = name;
    c.split = split;
    c.group = "as shipped";
    c.mesh = msseg_tool::load_mesh(path).mesh;
    c.reference = merge_tiny_patches(c.mesh, crease_patches(c.mesh, reference_angle),
                                     least_patch_faces, least_patch_share);
    c.n_all = distinct(c.reference);
    c.n_share = count_labels_covering(c.mesh, c.reference, least_counted_patch);
    std::cerr << name << " (" << split << "): " << num_faces(c.mesh) << " faces, " << c.n_all
              << " patches (" << distinct(crease_patches(c.mesh, reference_angle))
              << " before tiny ones joined)\n";
    sink(c);
    if (options.quick)
      break;
  }
}

// Fig. 4's seeds 1 and 2 (and the polyhedra's) are tuned on, the others held out.
std::string split_of_noise_seed(unsigned seed) {
  return seed <= 2 ? "tune" : "test";
}

void fig4_cases(const Options &options, const Case_sink &sink) {
  const std::vector<Flat_solid> solids = flat_solids();
  auto add = [&](const Flat_solid &solid, double noise, unsigned seed, const std::string &group) {
    const std::string split = split_of_noise_seed(seed);
    if (!wants(options, split))
      return;
    Labeled_solid s = refine(solid);
    add_vertex_noise(s.mesh, noise, seed);
    sink({solid.name + ", noise " + noise_text(noise) + ", seed " + std::to_string(seed), split,
          group, s.mesh, s.face_label, s.faces_of_solid, s.faces_of_solid});
  };
  for (unsigned seed = 1; seed <= 8; ++seed)
    if (!options.quick || seed == 1 || seed == 3)
      add(solids[0], 0.2, seed, "octahedron (Fig. 4), noise 0.2");
  for (const Flat_solid &solid : solids)
    for (unsigned seed = 1; seed <= 6; ++seed)
      if (!options.quick || seed == 3)
        add(solid, 0.5, seed, "polyhedra, noise 0.5");
}

void fandisk_cases(const Options &options, const Case_sink &sink) {
  const std::string noisy_path = options.shared_data + "/meshes/fandisk_noisy0.1.off";
  const std::string clean_path = options.shared_data + "/meshes/fandisk.obj";
  if (!fs::exists(noisy_path) || !fs::exists(clean_path))
    throw Missing_data("missing " + noisy_path + " or " + clean_path);
  if (!wants(options, "tune"))
    return;
  const Mesh clean = msseg_tool::load_mesh(clean_path).mesh;
  Fine_case c;
  c.name = "fandisk_noisy0.1";
  c.split = "tune";
  c.group = "real noise";
  c.mesh = msseg_tool::load_mesh(noisy_path).mesh;
  if (!same_faces(c.mesh, clean))
    throw std::runtime_error(noisy_path + " and " + clean_path + " have different faces");
  c.reference = crease_patches(clean, 20);
  c.n_all = distinct(c.reference);
  c.n_share = count_labels_covering(clean, c.reference, least_counted_patch);
  sink(c);
}

struct Family_text {
  std::string title, note;
};

Family_text family_text(const std::string &name, const Options &options) {
  std::string seeds;
  for (unsigned s : chosen_part_seeds(options))
    seeds += (seeds.empty() ? "" : ",") + std::to_string(s);
  const std::string generated =
      " Reference: the construction faces, two faces whose shared boundary turns on the clean "
      "mesh by less than 25 degrees on average (a fillet and its tangent sides) joined into one "
      "patch. Split: part index parity (even = tune, odd = test).";
  if (name == "turned" || name == "prismatic")
    return {std::string(name == "turned" ? "Turned" : "Prismatic") +
                " parts, densified and noisy (issue 27)",
            std::string(name == "turned"
                            ? "Random solids of revolution (stepped shafts, shoulders, chamfers, "
                              "grooves, fillets and rounds, through or blind bores)"
                            : "Random plates, L and U brackets and flanges (through holes, bolt "
                              "circles, blind pockets, counterbores, rounded or chamfered "
                              "corners, hubs)") +
                ", tessellated a degree per step, then remeshed by isotropic_remeshing to "
                "8,000-15,000 faces with the construction faces as face_patch_map and their "
                "boundaries constrained; vertex noise 0.2 and 0.4 of the mean edge, seeds " +
                seeds + "." + generated};
  if (name == "cad-export")
    return {"CAD exports: the generated parts as an STL export tessellates them (issue 27)",
            "The same turned and prismatic parts, not remeshed: circles in 16 to 48 segments "
            "from a chord tolerance drawn per part, cylinders as strips of slivers spanning "
            "their length, planar faces triangulated with no interior point; clean." +
                generated};
  if (name == "cgal-cad")
    return {"CGAL's CAD meshes as they ship (issue 27)",
            "build/cgal-data/data/meshes, not densified, clean. Reference: crease patches (25-"
            "degree flood fill), patches under 0.1 % of the area joined to the neighbour they "
            "share the longest boundary with. Split by name: tune = anchor, fandisk, joint, "
            "part, pinion, rotor (tuned on before, densified); test = cheese, couplingdown, "
            "dragknob, oblong, spool, turbine."};
  if (name == "fig4")
    return {"The paper's Figure 4 and the noisy polyhedra (issue 27)",
            "The octahedron of Fig. 4 (3,528 faces) at noise 0.2, seeds 1-8, and the five "
            "polyhedra at noise 0.5, seeds 1-6; exact face labels; N = the faces. Split: noise "
            "seeds 1-2 tune, the others test. Method fig4 is the paper's h_g 0.3, h_n 0.5."};
  return {"Real noisy fandisk at N = 19 and N = 15 (issue 27)",
          "SHARED/meshes/fandisk_noisy0.1.off against the 20-degree crease patches of the clean "
          "SHARED/meshes/fandisk.obj: N = all 19 patches, or the 15 of at least 0.5 % of the "
          "area. Split: tune (earlier rounds were tuned on it)."};
}

// One run of a method on a case: its scores, and its count if it found one.
struct Run {
  Fine_feature_scores scores;
  std::optional<double> matched_all, matched_share;
  std::optional<std::size_t> found;
};

// Sums over the runs of one method on one group of one split.
struct Summary {
  std::size_t runs = 0, failed = 0;
  double matched_all = 0, matched_share = 0;
  std::size_t matched_all_runs = 0, matched_share_runs = 0, perfect = 0;
  Share recall; // pooled over the runs
  double crossed = 0, precision = 0;
  std::size_t crossed_runs = 0, precision_runs = 0;
  std::size_t tiny_charts = 0, breaches = 0;
  std::size_t found = 0, close_all = 0, close_share = 0;

  void add(const Run &run, const Fine_case &c) {
    ++runs;
    if (run.matched_all) {
      matched_all += *run.matched_all;
      ++matched_all_runs;
      perfect += *run.matched_all > 1 - 1e-9;
    }
    if (run.matched_share) {
      matched_share += *run.matched_share;
      ++matched_share_runs;
    }
    recall.hits += run.scores.recall.hits;
    recall.candidates += run.scores.recall.candidates;
    if (const auto x = run.scores.crossed.value()) {
      crossed += *x;
      ++crossed_runs;
    }
    if (const auto x = run.scores.precision.value()) {
      precision += *x;
      ++precision_runs;
    }
    tiny_charts += run.scores.tiny_charts;
    breaches += run.scores.tiny_charts > 0 && !run.scores.reference_has_tiny_patch;
    if (run.found) {
      ++found;
      auto close = [&](std::size_t n) {
        return 4 * (std::max(*run.found, n) - std::min(*run.found, n)) <= n;
      };
      close_all += close(c.n_all);
      close_share += close(c.n_share);
    }
  }
};

std::string mean_text(double sum, std::size_t n) {
  return n ? format_score(sum / double(n)) : "–";
}

std::string share_text(const Share &s) {
  return s.candidates ? format_score(s.value(), 2) + " (" + std::to_string(s.hits) + "/" +
                            std::to_string(s.candidates) + ")"
                      : "–";
}

// A file name for a case: letters, digits, '-' and '_' kept, the rest '_'.
std::string file_stem(const std::string &name) {
  std::string stem;
  for (char ch : name)
    stem += std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' ? ch : '_';
  return stem;
}

void dump_case(const std::string &dir, const std::string &family, const Fine_case &c) {
  const fs::path folder = fs::path(dir) / family;
  fs::create_directories(folder);
  const std::string stem = (folder / file_stem(c.name)).string();
  // 17 significant digits read back as the same doubles.
  if (!CGAL::IO::write_OFF(stem + ".off", c.mesh, CGAL::parameters::stream_precision(17)))
    throw std::runtime_error("cannot write '" + stem + ".off'");
  std::ofstream seg(stem + ".seg");
  for (std::size_t l : c.reference)
    seg << l << "\n";
  if (!seg)
    throw std::runtime_error("cannot write '" + stem + ".seg'");
}

class Family_runner {
public:
  Family_runner(std::string family, const Options &options)
      : family_(std::move(family)), options_(options) {}

  void run(const Fine_case &c) {
    if (!options_.dump_dir.empty())
      dump_case(options_.dump_dir, family_, c);
    std::cerr << c.name << " (" << c.split << "): " << num_faces(c.mesh)
              << " faces, N = " << c.n_all << " / " << c.n_share << "\n";
    ++cases_[c.split];
    for (const std::string &method : options_.methods) {
      const unsigned seeds = random_seeds_of(method, options_.random_seeds);
      for (unsigned seed = 0; seed < seeds; ++seed) {
        Summary &s = summary(c.split, c.group, method);
        const std::optional<Run> r = run_method(method, c, seed);
        if (!r) {
          ++s.runs;
          ++s.failed;
          continue;
        }
        s.add(*r, c);
        if (options_.per_case)
          add_case_row(c, method, seed, *r);
      }
    }
  }

  std::vector<Table> tables() const {
    const Family_text text = family_text(family_, options_);
    std::vector<Table> out;
    for (const std::string split : {"tune", "test"}) {
      if (!wants(options_, split))
        continue;
      Table t;
      t.title = text.title + ": " + split + " split";
      const auto cases = cases_.find(split);
      if (cases == cases_.end()) {
        t.note = "No case of this family is in the " + std::string(split) + " split.";
        out.push_back(t);
        continue;
      }
      t.note = text.note + " Cases: " + std::to_string(cases->second) + ". " + conventions_note();
      t.header = {"group",
                  "method",
                  "runs",
                  "matched, N = all",
                  "matched, N = 0.5 %",
                  "at 1.000",
                  "small-feature recall",
                  "crossed",
                  "boundary precision",
                  "charts < 20 faces",
                  "runs with one the reference lacks",
                  "N auto within 25 % of all / 0.5 %"};
      for (const std::string &group : groups_)
        for (const std::string &method : options_.methods) {
          const auto it = summaries_.find({split, group, method});
          if (it == summaries_.end())
            continue;
          const Summary &s = it->second;
          std::string runs = std::to_string(s.runs);
          if (s.failed)
            runs += " (" + std::to_string(s.failed) + " failed)";
          const std::string n_found =
              s.found ? std::to_string(s.close_all) + "/" + std::to_string(s.found) + " / " +
                            std::to_string(s.close_share) + "/" + std::to_string(s.found)
                      : "";
          t.rows.push_back({group, method, runs, mean_text(s.matched_all, s.matched_all_runs),
                            mean_text(s.matched_share, s.matched_share_runs),
                            s.matched_all_runs ? std::to_string(s.perfect) : "–",
                            share_text(s.recall), mean_text(s.crossed, s.crossed_runs),
                            mean_text(s.precision, s.precision_runs), std::to_string(s.tiny_charts),
                            std::to_string(s.breaches), n_found});
        }
      out.push_back(t);
    }
    if (options_.per_case) {
      Table t;
      t.title = text.title + ": every case";
      t.note = conventions_note();
      t.header = {"case",
                  "split",
                  "faces",
                  "N all",
                  "N 0.5 %",
                  "method",
                  "charts",
                  "matched, N = all",
                  "matched, N = 0.5 %",
                  "small recall",
                  "crossed",
                  "boundary precision",
                  "charts < 20 faces"};
      t.rows = case_rows_;
      out.push_back(t);
    }
    return out;
  }

private:
  std::string conventions_note() const {
    std::string note = "Means over runs (one per case and random seed); small-feature recall "
                       "pooled over the runs (recalled / reference patches under 2 % of the "
                       "faces); crossed and boundary precision as defined in doc/benchmarks.md. ";
    if (options_.n_convention == "share")
      note += "Every measure but matched area at N = all is of the run given N = the patches of "
              "at least 0.5 % of the area.";
    else
      note += "Every measure but matched area at N = 0.5 % is of the run given N = all "
              "reference patches; auto-count and sharp take no N.";
    return note;
  }

  Summary &summary(const std::string &split, const std::string &group, const std::string &method) {
    if (std::find(groups_.begin(), groups_.end(), group) == groups_.end())
      groups_.push_back(group);
    return summaries_[{split, group, method}];
  }

  std::optional<std::vector<std::size_t>> labels_of(const std::string &method, const Fine_case &c,
                                                    std::size_t charts, unsigned seed) const {
    CGAL::Real_timer timer;
    timer.start();
    try {
      auto labels =
          run_quality_method(method, c.mesh, charts, std::max<std::size_t>(2, charts), seed);
      std::cerr << "  " << method
                << (takes_number_of_charts(method) ? " N = " + std::to_string(charts) : "")
                << (seed > 0 ? ", seed " + std::to_string(seed) : "") << ": " << timer.time()
                << " s\n";
      return labels;
    } catch (const std::exception &e) {
      std::cerr << "  " << c.name << " " << method << " failed: " << e.what() << "\n";
      return std::nullopt;
    }
  }

  std::optional<Run> run_method(const std::string &method, const Fine_case &c,
                                unsigned seed) const {
    const bool all = options_.n_convention != "share", share = options_.n_convention != "all";
    Run r;
    std::optional<std::vector<std::size_t>> measured;
    if (!takes_number_of_charts(method)) {
      measured = labels_of(method, c, c.n_all, seed);
      if (!measured)
        return std::nullopt;
      const double m = matched_area(c.mesh, c.reference, *measured);
      if (all)
        r.matched_all = m;
      if (share)
        r.matched_share = m;
      if (method == "auto-count")
        r.found = distinct(*measured);
    } else {
      if (all) {
        measured = labels_of(method, c, c.n_all, seed);
        if (!measured)
          return std::nullopt;
        r.matched_all = matched_area(c.mesh, c.reference, *measured);
      }
      if (share) {
        std::optional<std::vector<std::size_t>> by_share =
            all && c.n_share == c.n_all ? measured : labels_of(method, c, c.n_share, seed);
        if (!by_share)
          return std::nullopt;
        r.matched_share = matched_area(c.mesh, c.reference, *by_share);
        if (!all)
          measured = by_share;
      }
    }
    r.scores = fine_feature_scores(c.mesh, c.reference, *measured);
    return r;
  }

  void add_case_row(const Fine_case &c, const std::string &method, unsigned seed, const Run &r) {
    std::string name = c.name;
    if (seed > 0)
      name += " (random seed " + std::to_string(seed) + ")";
    case_rows_.push_back({name, c.split, std::to_string(num_faces(c.mesh)), std::to_string(c.n_all),
                          std::to_string(c.n_share), method, std::to_string(r.scores.charts),
                          r.matched_all ? format_score(r.matched_all) : "–",
                          r.matched_share ? format_score(r.matched_share) : "–",
                          share_text(r.scores.recall), format_score(r.scores.crossed.value()),
                          format_score(r.scores.precision.value()),
                          std::to_string(r.scores.tiny_charts) +
                              (r.scores.reference_has_tiny_patch ? " (reference too)" : "")});
  }

  std::string family_;
  const Options &options_;
  std::map<std::string, std::size_t> cases_; // per split
  std::vector<std::string> groups_;
  std::map<std::tuple<std::string, std::string, std::string>, Summary> summaries_;
  std::vector<std::vector<std::string>> case_rows_;
};

} // namespace

std::vector<Table> fine_feature_family(const std::string &name, const Options &options) {
  Family_runner runner(name, options);
  const Case_sink sink = [&](const Fine_case &c) { runner.run(c); };
  try {
    if (name == "turned" || name == "prismatic")
      densified_cases(name, options, sink);
    else if (name == "cad-export")
      cad_export_cases(options, sink);
    else if (name == "cgal-cad")
      cgal_cad_cases(options, sink);
    else if (name == "fig4")
      fig4_cases(options, sink);
    else if (name == "fandisk-n")
      fandisk_cases(options, sink);
    else
      throw std::invalid_argument("--families: unknown family '" + name + "'");
  } catch (const Missing_data &e) {
    Table skipped;
    skipped.title = family_text(name, options).title;
    skipped.note = std::string("Skipped: ") + e.what() + ".";
    return {skipped};
  }
  return runner.tables();
}

} // namespace quality
