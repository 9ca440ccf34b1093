// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_CHART_GROWING_H
#define MSSEG_CHART_GROWING_H

#include <msseg/Chart_growing_defaults.h>
#include <msseg/Crease_and_concavity_chart_cost.h>
#include <msseg/internal/Chart_interiors.h>
#include <msseg/internal/Seeded_growth.h>
#include <msseg/internal/bandwidths.h>
#include <msseg/internal/faces_and_dual_graph.h>
#include <msseg/internal/feature_patches.h>
#include <msseg/internal/merge_weakest_boundaries.h>
#include <msseg/internal/raw_normal_roughness.h>
#include <msseg/internal/recover_narrow_features.h>
#include <msseg/internal/renumber_by_lowest_face.h>
#include <msseg/parameters.h>
#include <msseg/segmentation_statistics.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Random.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numeric>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

namespace msseg {

/// \ingroup PkgMSSegSegmentation
/// Lloyd-style iterated region growing of charts (Yamauchi et al. 2005, section 3, after
/// Sander et al.'s MCGIM chartification), for callers who drive the iterations themselves.
///
/// One iteration (`step()`) is: Phase 1, chart growth from the seeds by a multi-source
/// Dijkstra over the face adjacency graph with the edge costs of `Cost`, a model of
/// `ChartCost`; then, while there are fewer seeds than charts wanted, the farthest face becomes
/// a new seed; then Phase 2, every seed moves to the most interior face of its chart.
/// `run()` repeats it until the seeds stop moving, a seed set repeats (a cycle), an iteration
/// moves less than `settled_area_share` of the area to another chart (settled), or the
/// iteration limit is hit. `doc/manual.md` gives the choices made where the paper is silent
/// (feature seeding, regrowth before Phase 2, seed repair, noise charts), each off under
/// `literal`.
///
/// Feature seeding (the `feature_seeding` parameter of `grow_charts()`) places all seeds at
/// once, before the first iteration: stage 1's regions of nearly equal normals, merged the
/// weakest boundary first until N_c remain, each seeded at its deepest face.
///
/// \tparam FaceGraph a model of `FaceListGraph`, triangles only
/// \tparam Cost a model of `ChartCost`
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` (needs TBB) or
///         `CGAL::Parallel_if_available_tag` (the default: parallel when TBB is linked); the
///         charts are the same with each
template <class FaceGraph, class Cost = Crease_and_concavity_chart_cost,
          class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Chart_growing {
public:
  /// a face of the mesh.
  using face_descriptor = typename boost::graph_traits<FaceGraph>::face_descriptor;

  /// prepares growth over `g` with the face normals in `normals` (typically the output of
  /// `mean_shift_face_normals()`). Takes the named parameters of `grow_charts()`.
  ///
  /// \pre the normals are unit vectors (or null, for a face without one)
  /// \pre `g` keeps its faces while this object is used (`seeds()` and `write_charts()`
  ///      return them)
  /// \throws std::invalid_argument if `g` is not a non-empty triangle mesh, a normal is not
  ///         finite, `chart_distance_epsilon` is not a positive number or
  ///         `settled_area_share` is not in [0, 1]
  template <class FaceNormalMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
  Chart_growing(const FaceGraph &g, const FaceNormalMap &normals,
                const NamedParameters &np = CGAL::parameters::default_values())
      : Chart_growing(g, internal::collect_faces_and_dual_graph(g, np), normals, np) {}

  /// \cond SKIP_IN_MANUAL
  // The same on the faces and dual graph of `g` built beforehand (by `segment_mesh()`, for
  // both stages), which it takes over.
  template <class FaceNormalMap, class NamedParameters>
  Chart_growing(const FaceGraph &g, internal::Faces_and_dual_graph &&prepared,
                const FaceNormalMap &normals, const NamedParameters &np)
      : data_(std::move(prepared.data)), graph_(std::move(prepared.graph)),
        literal_(CGAL::parameters::choose_parameter(
            CGAL::parameters::get_parameter(np, internal_np::literal), false)),
        growth_(make_growth(g, normals, np)), interiors_(graph_, data_.centroid) {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    auto fim = CGAL::get_initialized_face_index_map(g, np);
    faces_.resize(data_.size());
    for (auto f : faces(g))
      faces_[get(fim, f)] = f;
    user_minimum_area_ = choose_parameter(get_parameter(np, internal_np::minimum_region_area), -1.);
    random_seed_ = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
    max_iterations_ = choose_parameter(get_parameter(np, internal_np::maximum_growth_iterations),
                                       Chart_growing_defaults::maximum_growth_iterations);
    settled_share_ = choose_parameter(get_parameter(np, internal_np::settled_area_share),
                                      literal_ ? 0. : Chart_growing_defaults::settled_area_share);
    if (!(settled_share_ >= 0 && settled_share_ <= 1))
      throw std::invalid_argument("the settled area share must be a number in [0, 1]");
    total_area_ = std::accumulate(data_.area.begin(), data_.area.end(), 0.);
    components_ = internal::label_components(graph_, component_,
                                             [](std::uint32_t, std::uint32_t) { return true; });
  }
  /// \endcond

  /// clears the state and places the seeds of feature seeding, or else the first seed on a
  /// face drawn with `random_seed`.
  /// \throws std::invalid_argument if `number_of_charts` is 0
  void initialize(std::size_t number_of_charts) {
    if (number_of_charts == 0)
      throw std::invalid_argument("the number of charts must be at least 1");
    target_ = std::min(std::max(number_of_charts, components_), data_.size());
    // Relative to the mean chart, so that coarse meshes and small N_c are treated alike.
    minimum_chart_area_ = user_minimum_area_ >= 0 ? user_minimum_area_
                                                  : Chart_growing_defaults::minimum_chart_share *
                                                        total_area_ / double(target_);
    banned_.assign(data_.size(), false);
    history_.clear();
    previous_chart_.clear();
    iterations_ = settled_iterations_ = removed_seeds_ = removed_noise_charts_ = 0;
    reached_target_ = false;
    stop_ = Stop_reason::running;
    growth_.invalidate();
    interiors_.invalidate();
    seeds_.clear();
    if (feature_seeding_)
      seed_merged_regions();
    if (seeds_.empty()) {
      CGAL::Random random(random_seed_);
      seeds_.assign(1, std::uint32_t(random.get_int(0, int(data_.size()))));
    }
  }

  /// merges stage 1's regions to the charts wanted, the weakest boundary first
  /// (`internal::merge_weakest_boundaries()`), and seeds each at its deepest face; should fewer
  /// regions remain, the farthest faces take the other seeds, one by one.
  void seed_merged_regions() {
    feature_region_ = regions_;
    const std::size_t count = internal::merge_weakest_boundaries(
        graph_, data_, region_normal_, feature_region_, region_count_, target_, least_face_area(),
        Chart_growing_defaults::least_region_faces, noise_, raw_turn_exponent_);
    internal::Patch_depths depths =
        internal::patch_depths_and_faces(graph_, data_, feature_region_, count);
    for (std::uint32_t face : depths.deepest_face)
      seeds_.push_back(face);
    grow();
    while (seeds_.size() < target_ && add_farthest_seed())
      regrow();
  }

  /// Phase 1 from scratch: grows one chart per seed.
  /// \pre `initialize()` was called
  void grow() { growth_.grow(graph_, seeds_); }

  /// Phase 1 after seeds were moved or added: regrows only the charts that can change, which
  /// gives exactly the charts of `grow()`.
  /// \pre `initialize()` was called
  void regrow() { growth_.update(graph_, seeds_); }

  /// adds the farthest face (largest Phase 1 distance; unreached faces first) as a new seed;
  /// returns false when no face can take one.
  /// \pre the charts were grown from the current seeds (`grow()` or `regrow()`)
  bool add_farthest_seed() {
    const std::vector<internal::Chart_label> &label = growth_.labels();
    std::uint32_t best = internal::no_index;
    for (std::uint32_t f = 0; f < data_.size(); ++f) {
      if (banned_[f] || label[f].distance == 0)
        continue;
      if (best == internal::no_index || label[f].distance > label[best].distance)
        best = f;
    }
    if (best == internal::no_index)
      return false;
    seeds_.push_back(best);
    return true;
  }

  /// removes the seeds of charts whose area is below the minimum chart area, bans their faces
  /// from new seeds and lets the other charts grow over them; returns how many were removed.
  /// Keeps one seed per component.
  /// \pre the charts were grown from the current seeds (`grow()` or `regrow()`)
  std::size_t remove_seeds_that_cannot_grow() {
    const std::vector<double> area = chart_areas();
    std::vector<bool> drop(seeds_.size(), false);
    // The only seed in a merged region holds a face of the part, however small.
    std::vector<std::size_t> seeds_in_region(feature_seeding_ ? region_count_ : 0, 0);
    if (feature_seeding_)
      for (std::uint32_t seed : seeds_)
        ++seeds_in_region[feature_region_[seed]];
    for (std::size_t k = 0; k < seeds_.size(); ++k)
      drop[k] = area[k] < minimum_chart_area_ &&
                !(feature_seeding_ && seeds_in_region[feature_region_[seeds_[k]]] == 1);
    const std::size_t removed = remove_charts(drop, true);
    removed_seeds_ += removed;
    return removed;
  }

  /// under feature seeding, on a mesh with vertex noise
  /// (`Chart_growing_defaults::noise_chart_level`), removes the charts that are too small to
  /// be a face of the part (fewer faces than `Chart_growing_defaults::least_region_faces` and
  /// less area than a disc of radius h_g, the test by which seeding merges stage 1's regions
  /// first) and too small to grow (below the minimum chart area, seed repair's test, so that
  /// many charts asked of a coarse mesh stay). The charts beside them grow over their faces; no
  /// seed replaces them, so fewer charts than asked remain. Keeps one chart per component;
  /// returns how many were removed.
  /// \pre the charts were grown from the current seeds (`grow()` or `regrow()`)
  std::size_t remove_noise_charts() {
    if (!feature_seeding_ || vertex_noise_ < Chart_growing_defaults::noise_chart_level)
      return 0;
    const std::vector<double> area = chart_areas();
    std::vector<std::size_t> faces(seeds_.size(), 0);
    for (const internal::Chart_label &l : growth_.labels())
      if (l.chart != internal::no_index)
        ++faces[l.chart];
    std::vector<bool> drop(seeds_.size(), false);
    for (std::size_t k = 0; k < seeds_.size(); ++k)
      drop[k] = internal::face_of_the_part_share(area[k], double(faces[k]), least_face_area(),
                                                 Chart_growing_defaults::least_region_faces) < 1 &&
                area[k] < minimum_chart_area_;
    const std::size_t removed = remove_charts(drop, false);
    removed_noise_charts_ += removed;
    target_ = std::min(target_, seeds_.size()); // so that `finish()` does not seed them again
    return removed;
  }

  /// Phase 2: moves every seed to the most interior face of its chart; returns whether any
  /// seed moved.
  /// \pre the charts were grown from the current seeds (`grow()` or `regrow()`)
  bool recenter_seeds() {
    std::vector<std::uint32_t> best =
        interiors_.most_interior_faces(graph_, growth_.labels(), seeds_);
    const bool moved = best != seeds_;
    seeds_ = std::move(best);
    return moved;
  }

  /// one Lloyd iteration (Phase 1, seed insertion or repair, Phase 2); returns false once the
  /// iterations have stopped, with the reason in `stop_reason()`, or before `initialize()`.
  bool step() {
    if (stop_ != Stop_reason::running)
      return false;
    ++iterations_;
    regrow();
    const bool settled = charts_settled();
    // At most N_c repairs in all, so that a mesh full of tiny noisy features cannot keep
    // trading seeds until the iteration limit.
    const std::size_t removed_before = removed_seeds_;
    if (!literal_ && seeds_.size() == target_ && removed_seeds_ < target_)
      remove_seeds_that_cannot_grow();
    const bool seeding = seeds_.size() < target_;
    if (seeding && !add_farthest_seed())
      target_ = seeds_.size(); // every face is a seed or banned: no more charts are possible
    // The paper recentres on the charts grown before the new seed existed; a chart that spans
    // the new seed's feature then sends its seed across the crease. So, unless literal, the
    // charts are regrown with the new seed before Phase 2.
    if (seeding && !literal_)
      regrow();
    const bool moved = recenter_seeds();
    reached_target_ = reached_target_ || seeds_.size() == target_;
    stop_ = stop_reason_after(seeding, moved);
    if (stop_ == Stop_reason::running && settled && seeds_.size() == target_ && !seeding &&
        removed_seeds_ == removed_before)
      stop_ = Stop_reason::settled;
    if (stop_ != Stop_reason::running)
      finish();
    return stop_ == Stop_reason::running;
  }

  /// makes the charts match the seeds once the iterations stop; should the limit cut seed
  /// repairs short, the missing seeds go to the farthest faces, without further Phase 2.
  /// Then removes the noise charts (`remove_noise_charts()`).
  /// \pre `initialize()` was called
  void finish() {
    regrow();
    while (seeds_.size() < target_ && add_farthest_seed())
      regrow();
    remove_noise_charts();
  }

  /// runs `initialize(number_of_charts)` then `step()` until it stops; returns the reason.
  /// `visitor(*this)` is called after every iteration; returning false stops early (limit).
  Stop_reason run(std::size_t number_of_charts,
                  const std::function<bool(const Chart_growing &)> &visitor = {}) {
    initialize(number_of_charts);
    while (step()) {
      if (visitor && !visitor(*this)) {
        stop_ = Stop_reason::iteration_limit;
        finish();
        break;
      }
    }
    return stop_;
  }

  /// writes chart ids in [0, number_of_charts() - 1], numbered by their lowest face index.
  /// \pre every face is in a chart: after `run()`, `finish()`, or `step()` returned false
  template <class FaceChartMap> std::size_t write_charts(FaceChartMap charts) const {
    using Chart_id = typename boost::property_traits<FaceChartMap>::value_type;
    const std::vector<internal::Chart_label> &label = growth_.labels();
    const internal::Lowest_face_numbering numbering = internal::number_by_lowest_face(
        data_.size(), seeds_.size(), [&](std::size_t f) { return label[f].chart; });
    for (std::size_t f = 0; f < data_.size(); ++f)
      put(charts, faces_[f], Chart_id(numbering.number[label[f].chart]));
    return numbering.count;
  }

  /// the number of seeds, so of charts once grown.
  std::size_t number_of_charts() const { return seeds_.size(); }
  /// the seeds in chart-creation order, as faces.
  std::vector<face_descriptor> seeds() const {
    std::vector<face_descriptor> out;
    for (std::uint32_t s : seeds_)
      out.push_back(faces_[s]);
    return out;
  }
  /// where the iterations stand: `Stop_reason::not_run` before `initialize()`, `running` until
  /// they stop, then why they stopped.
  Stop_reason stop_reason() const { return stop_; }
  /// the iterations since `initialize()`.
  std::size_t iterations() const { return iterations_; }
  /// the seeds removed by `remove_seeds_that_cannot_grow()` since `initialize()`.
  std::size_t removed_seeds() const { return removed_seeds_; }
  /// the charts removed as noise once the iterations stopped (`remove_noise_charts()`).
  std::size_t removed_noise_charts() const { return removed_noise_charts_; }
  /// the chart cost, as prepared for this mesh (see `Automatic_chart_cost`).
  const Cost &cost() const { return growth_.cost(); }
  /// the number of edge-connected components of the mesh, each of which gets a chart.
  std::size_t number_of_components() const { return components_; }

private:
  template <class FaceNormalMap, class NamedParameters>
  internal::Seeded_growth<Cost, ConcurrencyTag>
  make_growth(const FaceGraph &g, const FaceNormalMap &normals, const NamedParameters &np) {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    const double epsilon = choose_parameter(get_parameter(np, internal_np::chart_distance_epsilon),
                                            Chart_growing_defaults::chart_distance_epsilon);
    // A zero-cost edge would tie faces at the seed's distance: no farthest face, no new seed.
    if (!(epsilon > 0) || !std::isfinite(epsilon))
      throw std::invalid_argument("chart distance epsilon must be a positive number");
    std::vector<internal::Vector3> normal = internal::face_normal_vectors(g, normals, np);
    if (!std::all_of(normal.begin(), normal.end(),
                     [](const internal::Vector3 &n) { return n.allFinite(); }))
      throw std::invalid_argument("a face normal given to chart growth is not finite");
    feature_seeding_ = choose_parameter(get_parameter(np, internal_np::feature_seeding), !literal_);
    if (feature_seeding_) {
      h_g_ = internal::absolute_geometric_bandwidth(data_, np);
      const double h_n = internal::normal_bandwidth(graph_, data_, np);
      noise_ = internal::noise_level(graph_, data_);
      // Raw turns tell a fillet from a crease on noisy meshes only: on a clean one the
      // tessellation's facets turn as sharply (CAD exports lost), and a clean natural shape's
      // parts meet at gradual bends that people cut at (PSB lost). No roughness pass where the
      // noise level already makes the exponent 0.
      vertex_noise_ =
          noise_ > 0 ? noise_ * internal::rough_share(internal::raw_normal_roughness(graph_, data_))
                     : 0.;
      raw_turn_exponent_ = Chart_growing_defaults::raw_turn_trust * vertex_noise_;
      internal::recover_narrow_features(graph_, data_, normal, h_n,
                                        Chart_growing_defaults::narrow_feature_sweeps, noise_ == 0);
      const double jump = Chart_growing_defaults::region_jump_in_h_n * h_n;
      region_count_ =
          internal::label_components(graph_, regions_, [&](std::uint32_t a, std::uint32_t b) {
            return (normal[a] - normal[b]).squaredNorm() < jump * jump;
          });
      region_normal_ = normal;
    }
    return internal::Seeded_growth<Cost, ConcurrencyTag>(
        graph_, std::move(normal), data_.centroid,
        choose_parameter(get_parameter(np, internal_np::chart_cost), Cost()), epsilon);
  }

  // Once all seeds were placed, every iteration counts towards the limit, seed repairs too.
  Stop_reason stop_reason_after(bool seeding, bool moved) {
    if (seeds_.size() == target_ && !seeding) {
      if (!moved)
        return Stop_reason::converged;
      std::vector<std::uint32_t> key(seeds_);
      std::sort(key.begin(), key.end());
      if (!history_.insert(key).second)
        return Stop_reason::cycle;
    }
    return reached_target_ && ++settled_iterations_ >= max_iterations_
               ? Stop_reason::iteration_limit
               : Stop_reason::running;
  }

  // Whether the charts just grown moved less than the settled share of the area from those
  // of the iteration before, with the same seeds counted (chart k is seed k's in both); keeps
  // these charts for the next call.
  bool charts_settled() {
    if (!(settled_share_ > 0))
      return false;
    const std::vector<internal::Chart_label> &label = growth_.labels();
    const bool comparable = previous_chart_.size() == label.size() &&
                            previous_seed_count_ == seeds_.size() && seeds_.size() == target_;
    double moved_area = 0;
    if (comparable)
      for (std::size_t f = 0; f < label.size(); ++f)
        if (label[f].chart != previous_chart_[f])
          moved_area += data_.area[f];
    previous_chart_.resize(label.size());
    for (std::size_t f = 0; f < label.size(); ++f)
      previous_chart_[f] = label[f].chart;
    previous_seed_count_ = seeds_.size();
    return comparable && moved_area < settled_share_ * total_area_;
  }

  // A face of the part has at least the area of a disc of radius h_g, or
  // `Chart_growing_defaults::least_region_faces` faces.
  double least_face_area() const { return CGAL_PI * h_g_ * h_g_; }

  std::vector<double> chart_areas() const {
    std::vector<double> area(seeds_.size(), 0.);
    const std::vector<internal::Chart_label> &label = growth_.labels();
    for (std::size_t f = 0; f < data_.size(); ++f)
      if (label[f].chart != internal::no_index)
        area[label[f].chart] += data_.area[f];
    return area;
  }

  // Removes the seeds of the charts `drop` marks, but never a component's last one, and lets
  // the other charts grow over their faces; `ban` keeps those faces from taking a new seed.
  std::size_t remove_charts(std::vector<bool> drop, bool ban) {
    const std::vector<internal::Chart_label> &label = growth_.labels();
    std::vector<std::uint32_t> kept, new_index(seeds_.size(), internal::no_index);
    std::size_t removed = 0;
    for (std::size_t k = 0; k < seeds_.size(); ++k) {
      // Never leave a connected component without a chart: an all-small one keeps its seed.
      if (drop[k] && !component_would_lose_all(k, drop)) {
        ++removed;
        if (ban)
          for (std::size_t f = 0; f < data_.size(); ++f)
            if (label[f].chart == k)
              banned_[f] = true;
      } else {
        drop[k] = false;
        new_index[k] = std::uint32_t(kept.size());
        kept.push_back(seeds_[k]);
      }
    }
    if (removed) {
      seeds_ = kept;
      growth_.remove_charts(graph_, new_index, seeds_);
      interiors_.renumber_charts(new_index);
    }
    return removed;
  }

  bool component_would_lose_all(std::size_t k, const std::vector<bool> &drop) const {
    for (std::size_t j = 0; j < seeds_.size(); ++j)
      if (j != k && !drop[j] && component_[seeds_[j]] == component_[seeds_[k]])
        return false;
    return true;
  }

  // The mesh, fixed at construction.
  internal::Face_data data_;
  internal::Dual_graph graph_;
  std::vector<face_descriptor> faces_; // face descriptor by face index
  std::vector<std::uint32_t> component_;
  std::size_t components_ = 1;
  // Parameters.
  bool literal_ = false;
  // Feature seeding: stage 1's regions, on the normals after narrow-feature recovery, and how
  // noisy the mesh is (0: clean); `feature_region_` holds them merged to the charts wanted.
  bool feature_seeding_ = false;
  double h_g_ = 0, noise_ = 1, raw_turn_exponent_ = 0;
  // Noisy by both measures: no coplanar edges (which a clean natural shape lacks too) and rough
  // raw normals (which it does not have); in [0, 1].
  double vertex_noise_ = 0;
  std::vector<std::uint32_t> regions_, feature_region_;
  std::size_t region_count_ = 0;
  std::vector<internal::Vector3> region_normal_;
  double user_minimum_area_ = -1; // negative: a share of the mean chart area
  unsigned int random_seed_ = 0;
  std::size_t max_iterations_ = 100;
  double settled_share_ = 0, total_area_ = 0;
  // Phase 1 and Phase 2 state, each regrowing or measuring only what changed.
  internal::Seeded_growth<Cost, ConcurrencyTag> growth_;
  internal::Chart_interiors<ConcurrencyTag> interiors_;
  // The iterations. Between two steps: `seeds_[k]` is chart k's seed face; `target_` the
  // number of charts wanted (lowered when no face can take a seed); faces in `banned_` belong
  // to removed charts and take no new seed; `history_` holds every sorted seed set seen once
  // all seeds were placed (cycle detection); `reached_target_` whether all seeds were ever
  // placed, and `settled_iterations_` the iterations since.
  std::size_t target_ = 0;
  double minimum_chart_area_ = 0; // charts below it lose their seed (unless literal)
  std::vector<std::uint32_t> seeds_;
  std::vector<bool> banned_;
  std::set<std::vector<std::uint32_t>> history_;
  std::vector<std::uint32_t> previous_chart_; // the charts of the last Phase 1, for `settled`
  std::size_t previous_seed_count_ = 0;
  std::size_t iterations_ = 0, settled_iterations_ = 0, removed_seeds_ = 0;
  std::size_t removed_noise_charts_ = 0;
  Stop_reason stop_ = Stop_reason::not_run;
  bool reached_target_ = false;
};

} // namespace msseg

#endif
