// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_CHART_GROWING_H
#define MSSEG_CHART_GROWING_H

#include <msseg/internal/face_adjacency.h>
#include <msseg/internal/face_data.h>
#include <msseg/parameters.h>
#include <msseg/segmentation_statistics.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Random.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/property_map/function_property_map.hpp>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace msseg {

/// Defaults of stage 2.
struct Chart_growing_defaults {
  static constexpr double chart_distance_epsilon = 1e-5; ///< the paper's epsilon
  static constexpr std::size_t maximum_growth_iterations = 100;
  /// charts below this share of the mean chart area cannot grow.
  static constexpr double minimum_chart_share = 0.1;
};

/// Lloyd-style iterated region growing of charts (Yamauchi et al. 2005, section 3, after
/// Sander et al.'s MCGIM chartification), for callers who drive the iterations themselves.
///
/// One iteration is: Phase 1, chart growth from the seeds by a multi-source Dijkstra over the
/// face adjacency graph; then, while there are fewer seeds than charts wanted, the farthest
/// face becomes a new seed; then Phase 2, every seed moves to the most interior face of its
/// chart (largest centroid-path distance, eq. 5, from the chart's boundary). `run()` repeats it
/// until the seeds stop moving, a seed set repeats (a cycle) or the iteration limit is hit.
///
/// Unless `literal` is set, Phase 2 runs on charts regrown with the newly added seed, and a
/// chart whose area stays below `minimum_region_area` once all
/// seeds are placed loses its seed, its faces can no longer receive one, and the farthest
/// face elsewhere gets a seed instead: such charts come from isolated noisy faces and cannot
/// grow (see `doc/manual.md`).
///
/// Each iteration redoes only the work that can change: Phase 1 regrows the charts whose seed
/// moved, and Phase 2 measures again the charts whose faces changed. Equal distances go to the
/// lower chart index, so the charts are those of a full recomputation.
template <class FaceGraph>
class Chart_growing {
public:
  using face_descriptor = typename boost::graph_traits<FaceGraph>::face_descriptor;

  /// prepares growth over `g` with the face normals in `normals` (typically the output of
  /// `mean_shift_face_normals`). Named parameters: `chart_distance`, `chart_distance_epsilon`,
  /// `literal`, `minimum_region_area`, `random_seed`, `maximum_growth_iterations`, and CGAL's
  /// `vertex_point_map`, `geom_traits`, `face_index_map`; see `grow_charts()`.
  template <class FaceNormalMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
  Chart_growing(const FaceGraph& g, const FaceNormalMap& normals,
                const NamedParameters& np = CGAL::parameters::default_values())
      : data_(internal::collect_face_data(g, np)), graph_(internal::build_face_graph(g, np)) {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    auto fim = CGAL::get_initialized_face_index_map(g, np);
    faces_.resize(data_.size());
    normal_.resize(data_.size());
    for (auto f : faces(g)) {
      const std::size_t i = get(fim, f);
      faces_[i] = f;
      const auto n = get(normals, f);
      normal_[i] = internal::Vector3(CGAL::to_double(n.x()), CGAL::to_double(n.y()),
                                     CGAL::to_double(n.z()));
      if (!normal_[i].allFinite())
        throw std::invalid_argument("a face normal given to chart growth is not finite");
    }
    distance_ = choose_parameter(get_parameter(np, internal_np::chart_distance),
                                 Chart_distance::feature_sensitive);
    if (distance_ == Chart_distance::automatic)
      distance_ = choose_distance_automatically();
    epsilon_ = choose_parameter(get_parameter(np, internal_np::chart_distance_epsilon),
                                Chart_growing_defaults::chart_distance_epsilon);
    if (!(epsilon_ >= 0) || !std::isfinite(epsilon_))
      throw std::invalid_argument("chart distance epsilon must be a non-negative number");
    literal_ = choose_parameter(get_parameter(np, internal_np::literal), false);
    min_area_ = choose_parameter(get_parameter(np, internal_np::minimum_region_area), -1.);
    random_seed_ = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
    max_iterations_ = choose_parameter(get_parameter(np, internal_np::maximum_growth_iterations),
                                       Chart_growing_defaults::maximum_growth_iterations);
    components_ = internal::label_components(graph_, component_,
                                             [](std::uint32_t, std::uint32_t) { return true; });
    if (distance_ != Chart_distance::mcgim)
      precompute_static_weights();
    centroid_step_.resize(num_edges(graph_));
    for (auto e : make_iterator_range(edges(graph_)))
      centroid_step_[boost::get(boost::edge_index, graph_, e)] =
          (data_.centroid[source(e, graph_)] - data_.centroid[target(e, graph_)]).norm();
  }

  /// clears the state and places the first seed on a face drawn with `random_seed`.
  void initialize(std::size_t number_of_charts) {
    if (number_of_charts == 0)
      throw std::invalid_argument("the number of charts must be at least 1");
    target_ = std::min(std::max(number_of_charts, components_), data_.size());
    // Relative to the mean chart, so that coarse meshes and small N_c are treated alike.
    const double total = std::accumulate(data_.area.begin(), data_.area.end(), 0.);
    max_small_area_ = Chart_growing_defaults::minimum_chart_share * total / double(target_);
    CGAL::Random random(random_seed_);
    seeds_.assign(1, std::uint32_t(random.get_int(0, int(data_.size()))));
    banned_.assign(data_.size(), false);
    history_.clear();
    iterations_ = 0;
    settled_iterations_ = 0;
    reached_target_ = false;
    removed_seeds_ = 0;
    stop_ = Stop_reason::not_run;
    grown_seeds_.clear();
    recentred_chart_.clear();
    depth_.assign(data_.size(), std::numeric_limits<double>::infinity());
  }

  /// Phase 1 from scratch: grows one chart per seed by a multi-source Dijkstra.
  void grow() {
    label_.assign(data_.size(), unreached);
    for (std::size_t k = 0; k < seeds_.size(); ++k)
      label_[seeds_[k]] = Label{0., std::uint32_t(k)};
    auto label_map = boost::make_iterator_property_map(label_.begin(), boost::identity_property_map());
    if (distance_ == Chart_distance::mcgim) {
      normal_sum_.assign(seeds_.size(), internal::Vector3::Zero());
      auto weight = boost::make_function_property_map<internal::Face_graph::edge_descriptor, double>(
          [this](const internal::Face_graph::edge_descriptor& e) { return mcgim_cost(e); });
      run_dijkstra(label_map, weight, Mcgim_visitor{this});
    } else {
      auto weight = boost::make_function_property_map<internal::Face_graph::edge_descriptor, double>(
          [this](const internal::Face_graph::edge_descriptor& e) {
            return static_weight_[boost::get(boost::edge_index, graph_, e)];
          });
      run_dijkstra(label_map, weight, boost::dijkstra_visitor<boost::null_visitor>());
    }
    grown_seeds_ = seeds_;
  }

  /// Phase 1 after seeds were moved or added since the last growth. The faces of the charts
  /// whose seed moved are cleared; a Dijkstra from the moved and new seeds, and from the faces
  /// bordering the cleared ones, then goes only where it lowers a label. Labels are ordered by
  /// distance, then chart index, so this gives exactly the charts of a full `grow()`.
  /// MCGIM's cost depends on the growth order, so it always regrows fully.
  void regrow() {
    if (distance_ == Chart_distance::mcgim || grown_seeds_.empty()) {
      grow();
      return;
    }
    const std::size_t n = data_.size();
    std::vector<char> moved(seeds_.size(), 0);
    bool any_moved = false;
    for (std::size_t k = 0; k < grown_seeds_.size(); ++k) {
      moved[k] = seeds_[k] != grown_seeds_[k];
      any_moved = any_moved || moved[k];
    }
    if (any_moved)
      for (Label& l : label_)
        if (l.chart != none && moved[l.chart])
          l = unreached;
    std::vector<std::uint32_t> sources;
    for (std::size_t k = 0; k < seeds_.size(); ++k) {
      if (k < grown_seeds_.size() && !moved[k])
        continue;
      label_[seeds_[k]] = Label{0., std::uint32_t(k)};
      sources.push_back(seeds_[k]);
    }
    if (any_moved) {
      for (std::uint32_t f = 0; f < n; ++f) {
        if (label_[f].chart == none)
          continue;
        for (auto e : make_iterator_range(out_edges(f, graph_)))
          if (label_[target(e, graph_)].chart == none) {
            sources.push_back(f);
            break;
          }
      }
    }
    relax_from(
        sources, label_, Label_less(),
        [this](const Label& l, const internal::Face_graph::edge_descriptor& e) {
          return Label{l.distance + static_weight_[boost::get(boost::edge_index, graph_, e)],
                       l.chart};
        },
        [](std::uint32_t, std::uint32_t) { return true; });
    grown_seeds_ = seeds_;
  }

  /// adds the farthest face (largest Phase 1 distance; unreached faces first) as a new seed;
  /// returns false when no face can take one.
  bool add_farthest_seed() {
    std::uint32_t best = none;
    for (std::uint32_t f = 0; f < data_.size(); ++f) {
      if (banned_[f] || label_[f].distance == 0)
        continue;
      if (best == none || label_[f].distance > label_[best].distance)
        best = f;
    }
    if (best == none)
      return false;
    seeds_.push_back(best);
    return true;
  }

  /// removes the seeds of charts whose area is below `minimum_region_area` and bans their
  /// faces from new seeds; returns how many were removed. Keeps one seed per component.
  std::size_t remove_seeds_that_cannot_grow() {
    std::vector<double> area(seeds_.size(), 0.);
    for (std::size_t f = 0; f < data_.size(); ++f)
      if (label_[f].chart != none)
        area[label_[f].chart] += data_.area[f];
    std::vector<std::uint32_t> kept;
    std::vector<bool> drop(seeds_.size(), false);
    for (std::size_t k = 0; k < seeds_.size(); ++k)
      drop[k] = area[k] < (min_area_ >= 0 ? min_area_ : max_small_area_);
    // Never leave a connected component without a chart: an all-small component keeps its seed.
    std::size_t removed = 0;
    for (std::size_t k = 0; k < seeds_.size(); ++k) {
      if (drop[k] && !component_would_lose_all(k, drop)) {
        ++removed;
        for (std::size_t f = 0; f < data_.size(); ++f)
          if (label_[f].chart == k)
            banned_[f] = true;
      } else {
        drop[k] = false;
        kept.push_back(seeds_[k]);
      }
    }
    if (removed) {
      seeds_ = kept;
      removed_seeds_ += removed;
      grown_seeds_.clear(); // chart indices changed: the next growth starts afresh
      recentred_chart_.clear();
    }
    return removed;
  }

  /// Phase 2: moves every seed to the most interior face of its chart; returns whether any
  /// seed moved. The chart boundary is its faces beside another chart or the mesh border.
  /// A chart's depths depend on its own faces alone, so only the charts whose faces changed
  /// since the last Phase 2 are measured again; the others keep their seeds.
  bool recenter_seeds() {
    const std::size_t n = data_.size();
    const bool all = recentred_chart_.size() != n;
    std::vector<char> changed(seeds_.size(), all);
    for (std::size_t f = 0; !all && f < n; ++f) {
      const std::uint32_t before = recentred_chart_[f], now = label_[f].chart;
      if (before == now)
        continue;
      if (before != none && before < seeds_.size())
        changed[before] = 1;
      if (now != none)
        changed[now] = 1;
    }
    std::vector<std::vector<std::uint32_t>> boundary_of(seeds_.size());
    for (std::uint32_t f = 0; f < n; ++f) {
      const std::uint32_t k = label_[f].chart;
      if (k == none || !changed[k])
        continue;
      bool boundary = out_degree(f, graph_) < 3;
      for (auto e : make_iterator_range(out_edges(f, graph_)))
        boundary = boundary || label_[target(e, graph_)].chart != k;
      depth_[f] = boundary ? 0. : std::numeric_limits<double>::infinity();
      if (boundary)
        boundary_of[k].push_back(f);
    }
    // Charts are disjoint, so they are measured in parallel, each by itself: the depths do
    // not depend on the thread count.
    tbb::parallel_for(std::size_t(0), seeds_.size(), [&](std::size_t k) {
      if (changed[k])
        relax_from(
            boundary_of[k], depth_, std::less<double>(),
            [this](double d, const internal::Face_graph::edge_descriptor& e) {
              return d + centroid_step_[boost::get(boost::edge_index, graph_, e)];
            },
            [this](std::uint32_t u, std::uint32_t v) { return label_[u].chart == label_[v].chart; });
    });

    std::vector<std::uint32_t> best(seeds_);
    for (std::uint32_t f = 0; f < n; ++f) {
      const std::uint32_t k = label_[f].chart;
      if (k == none || !changed[k])
        continue;
      const double d = depth_[f], b = depth_[best[k]];
      // Strictly deeper wins; the current seed wins ties, so a converged set stays put.
      if ((std::isinf(d) ? 0. : d) > (std::isinf(b) ? 0. : b))
        best[k] = f;
    }
    const bool moved = best != seeds_;
    seeds_ = best;
    recentred_chart_.resize(n);
    for (std::size_t f = 0; f < n; ++f)
      recentred_chart_[f] = label_[f].chart;
    return moved;
  }

  /// one Lloyd iteration (Phase 1, seed insertion or repair, Phase 2); returns false once the
  /// iterations have stopped, with the reason in `stop_reason()`.
  bool step() {
    if (stop_ != Stop_reason::not_run)
      return false;
    ++iterations_;
    regrow();
    // At most N_c repairs in all, so that a mesh full of tiny noisy features cannot keep
    // trading seeds until the iteration limit.
    if (!literal_ && seeds_.size() == target_ && removed_seeds_ < target_ &&
        remove_seeds_that_cannot_grow() > 0)
      grow();
    const bool seeding = seeds_.size() < target_;
    if (seeding && !add_farthest_seed())
      target_ = seeds_.size(); // every face is a seed or banned: no more charts are possible
    // The paper recentres on the charts grown before the new seed existed; a chart that spans
    // the new seed's feature then sends its seed across the crease, next to the new one. So,
    // unless literal, the charts are regrown with the new seed before Phase 2.
    if (seeding && !literal_)
      regrow();
    const bool moved = recenter_seeds();
    if (seeds_.size() == target_) {
      reached_target_ = true;
      std::vector<std::uint32_t> key(seeds_);
      std::sort(key.begin(), key.end());
      if (!seeding && !moved)
        stop_ = Stop_reason::converged;
      else if (!seeding && !history_.insert(key).second)
        stop_ = Stop_reason::cycle;
    }
    // Once all seeds were placed, every iteration counts towards the limit, seed repairs too.
    if (stop_ == Stop_reason::not_run && reached_target_ && ++settled_iterations_ >= max_iterations_)
      stop_ = Stop_reason::iteration_limit;
    if (stop_ != Stop_reason::not_run)
      finish();
    return stop_ == Stop_reason::not_run;
  }

  /// makes the charts match the seeds once the iterations stop; should the limit cut seed
  /// repairs short, the missing seeds go to the farthest faces, without further Phase 2.
  void finish() {
    regrow();
    while (seeds_.size() < target_ && add_farthest_seed())
      regrow();
  }

  /// runs `initialize(number_of_charts)` then `step()` until it stops; returns the reason.
  /// `visitor(*this)` is called after every iteration; returning false stops early (limit).
  Stop_reason run(std::size_t number_of_charts,
                  const std::function<bool(const Chart_growing&)>& visitor = {}) {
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
  template <class FaceChartMap>
  std::size_t write_charts(FaceChartMap charts) const {
    std::vector<std::uint32_t> renumber(seeds_.size(), none);
    std::uint32_t next = 0;
    for (std::size_t f = 0; f < data_.size(); ++f) {
      std::uint32_t& r = renumber[label_[f].chart];
      if (r == none)
        r = next++;
      put(charts, faces_[f], typename boost::property_traits<FaceChartMap>::value_type(r));
    }
    return next;
  }

  std::size_t number_of_charts() const { return seeds_.size(); }
  /// the seeds in chart-creation order, as faces.
  std::vector<face_descriptor> seeds() const {
    std::vector<face_descriptor> out;
    for (std::uint32_t s : seeds_)
      out.push_back(faces_[s]);
    return out;
  }
  Stop_reason stop_reason() const { return stop_; }
  std::size_t iterations() const { return iterations_; }
  std::size_t removed_seeds() const { return removed_seeds_; }
  Chart_distance distance() const { return distance_; }
  std::size_t number_of_components() const { return components_; }

private:
  static constexpr std::uint32_t none = ~std::uint32_t(0);

  /// a face's Phase 1 distance (eq. 3) to its chart's seed, and the chart.
  struct Label {
    double distance;
    std::uint32_t chart;
  };
  static constexpr Label unreached{std::numeric_limits<double>::infinity(), none};
  /// Equal distances go to the lower chart index: the charts then do not depend on the order
  /// in which faces are settled, so partial and full growth agree.
  struct Label_less {
    bool operator()(const Label& a, const Label& b) const {
      return a.distance < b.distance || (a.distance == b.distance && a.chart < b.chart);
    }
  };
  struct Label_plus {
    Label operator()(const Label& a, double w) const { return Label{a.distance + w, a.chart}; }
  };

  // A face joins its chart's running normal once it is settled (MCGIM's eq. 4).
  struct Mcgim_visitor : boost::default_dijkstra_visitor {
    Chart_growing* self;
    explicit Mcgim_visitor(Chart_growing* s) : self(s) {}
    template <class Vertex, class Graph>
    void examine_vertex(const Vertex& u, const Graph&) {
      self->normal_sum_[self->label_[u].chart] += self->normal_[u];
    }
  };

  template <class LabelMap, class WeightMap, class Visitor>
  void run_dijkstra(LabelMap labels, WeightMap weight, Visitor vis) {
    // Boost 1.74's multi-source overload; the seeds' labels were set by the caller.
    boost::dijkstra_shortest_paths_no_init(graph_, seeds_.begin(), seeds_.end(),
                                           boost::dummy_property_map(), labels, weight,
                                           boost::get(boost::vertex_index, graph_), Label_less(),
                                           Label_plus(), Label{0., 0}, vis);
  }

  /// Dijkstra from `sources`, whose values are set, along the edges `follow` accepts, that
  /// goes only where it lowers a value. Boost's `dijkstra_shortest_paths_no_init` visits every
  /// face it can reach, so updating a few charts through it would cost a full run. The queue
  /// holds (value, face) entries and skips outdated ones: keeping the keys in the queue saves
  /// the cache misses of an indexed heap, and it needs no shared state, so charts can run
  /// concurrently.
  template <class Value, class Less, class Extend, class Follow>
  void relax_from(const std::vector<std::uint32_t>& sources, std::vector<Value>& values, Less less,
                  Extend extend, Follow follow) const {
    using Entry = std::pair<Value, std::uint32_t>;
    const auto later = [less](const Entry& a, const Entry& b) { return less(b.first, a.first); };
    std::priority_queue<Entry, std::vector<Entry>, decltype(later)> queue(later);
    for (std::uint32_t s : sources)
      queue.emplace(values[s], s);
    while (!queue.empty()) {
      const Entry top = queue.top();
      queue.pop();
      const std::uint32_t u = top.second;
      if (less(values[u], top.first))
        continue; // outdated: u was reached more cheaply since
      for (auto e : make_iterator_range(out_edges(u, graph_))) {
        const std::uint32_t v = target(e, graph_);
        if (!follow(u, v))
          continue;
        const Value candidate = extend(top.first, e);
        if (less(candidate, values[v])) {
          values[v] = candidate;
          queue.emplace(candidate, v);
        }
      }
    }
  }

  double edge_cost(std::uint32_t a, std::uint32_t b) const {
    const double d = (normal_[a] - normal_[b]).norm();
    return (distance_ == Chart_distance::crease ? d * d : d) + epsilon_;
  }

  void precompute_static_weights() {
    static_weight_.resize(num_edges(graph_));
    for (auto e : make_iterator_range(edges(graph_)))
      static_weight_[boost::get(boost::edge_index, graph_, e)] =
          edge_cost(source(e, graph_), target(e, graph_));
  }

  // eq. 4: (1 - N_r . N_j) |c_i - c_j|, N_r the mean normal of chart(i)'s settled faces.
  double mcgim_cost(const internal::Face_graph::edge_descriptor& e) const {
    const std::uint32_t i = source(e, graph_), j = target(e, graph_);
    const internal::Vector3& sum = normal_sum_[label_[i].chart];
    const double len = sum.norm();
    const internal::Vector3 n_r = len > 0 ? internal::Vector3(sum / len) : normal_[i];
    const double c = std::max(0., 1. - n_r.dot(normal_[j]));
    return c * (data_.centroid[i] - data_.centroid[j]).norm() + epsilon_;
  }

  bool component_would_lose_all(std::size_t k, const std::vector<bool>& drop) const {
    // A seed is the last of its component when no other kept seed shares the component.
    for (std::size_t j = 0; j < seeds_.size(); ++j)
      if (j != k && !drop[j] && component_[seeds_[j]] == component_[seeds_[k]])
        return false;
    return true;
  }

  // CAD parts turn mostly at creases, natural shapes mostly gently: among the edges whose
  // normals differ by more than 10 degrees, weigh (by length) those above 40 degrees.
  Chart_distance choose_distance_automatically() const {
    double turning = 0, sharp = 0;
    for (auto e : make_iterator_range(edges(graph_))) {
      const std::uint32_t a = source(e, graph_), b = target(e, graph_);
      const double c = normal_[a].dot(normal_[b]);
      if (c < std::cos(10. * CGAL_PI / 180.)) {
        turning += 1;
        if (c < std::cos(40. * CGAL_PI / 180.))
          sharp += 1;
      }
    }
    return turning > 0 && sharp / turning > automatic_sharp_share ? Chart_distance::crease
                                                                  : Chart_distance::feature_sensitive;
  }
  static constexpr double automatic_sharp_share = 0.5;

  internal::Face_data data_;
  internal::Face_graph graph_;
  std::vector<face_descriptor> faces_;
  std::vector<internal::Vector3> normal_;
  std::vector<double> static_weight_;
  std::vector<double> centroid_step_; // Phase 2's edge length (eq. 5)
  std::vector<internal::Vector3> normal_sum_;
  Chart_distance distance_ = Chart_distance::feature_sensitive;
  double epsilon_ = 1e-5;
  bool literal_ = false;
  double min_area_ = 0, max_small_area_ = 0;
  unsigned int random_seed_ = 0;
  std::size_t max_iterations_ = 100;
  std::size_t components_ = 1;
  std::vector<std::uint32_t> component_;

  std::size_t target_ = 0;
  std::vector<std::uint32_t> seeds_;
  std::vector<Label> label_;
  std::vector<std::uint32_t> grown_seeds_;     // the seeds `label_` was grown from
  std::vector<std::uint32_t> recentred_chart_; // each face's chart at the last Phase 2
  std::vector<double> depth_;                  // Phase 2 distance to the chart boundary
  std::vector<bool> banned_;
  std::set<std::vector<std::uint32_t>> history_;
  std::size_t iterations_ = 0, settled_iterations_ = 0, removed_seeds_ = 0;
  Stop_reason stop_ = Stop_reason::not_run;
  bool reached_target_ = false;
};

} // namespace msseg

#endif
