// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The models of ChartCost on edges whose costs are worked out by hand, and the model for each
// name (chart_cost_by_name.h).
#define BOOST_TEST_MODULE chart_cost
#include <boost/test/unit_test.hpp>

#include <msseg/Automatic_chart_cost.h>
#include <msseg/Crease_and_concavity_chart_cost.h>
#include <msseg/Crease_chart_cost.h>
#include <msseg/Feature_sensitive_chart_cost.h>
#include <msseg/Mcgim_chart_cost.h>
#include <msseg/chart_cost_by_name.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using V = Eigen::Vector3d;

const V up(0, 0, 1), side(1, 0, 0), origin(0, 0, 0), two_along_x(2, 0, 0);

/// the unit normal at `degrees` from `up`, towards `side`.
V tilted(double degrees) {
  const double a = degrees * CGAL_PI / 180;
  return V(std::sin(a), 0, std::cos(a));
}

/// calls `f` on every edge of `normals`, a path of faces (both directions).
struct Path_edges {
  const std::vector<V> &normals;
  template <class F> void operator()(F f) const {
    for (std::size_t i = 0; i + 1 < normals.size(); ++i) {
      f(msseg::Chart_cost_edge{normals[i], normals[i + 1], origin, origin});
      f(msseg::Chart_cost_edge{normals[i + 1], normals[i], origin, origin});
    }
  }
};

} // namespace

BOOST_AUTO_TEST_CASE(a_right_angle_costs_root_two_under_eq_3_and_two_squared) {
  const msseg::Chart_cost_edge crease{up, side, origin, two_along_x};
  BOOST_TEST(msseg::Feature_sensitive_chart_cost()(crease) == std::sqrt(2.),
             boost::test_tools::tolerance(1e-15));
  BOOST_TEST(msseg::Crease_chart_cost()(crease) == 2., boost::test_tools::tolerance(1e-15));
  const msseg::Chart_cost_edge flat{up, up, origin, two_along_x};
  BOOST_TEST(msseg::Feature_sensitive_chart_cost()(flat) == 0.);
  BOOST_TEST(msseg::Crease_chart_cost()(flat) == 0.);
}

BOOST_AUTO_TEST_CASE(
    crease_and_concavity_charges_creases_beyond_the_threshold_and_concave_turning) {
  const msseg::Crease_and_concavity_chart_cost cost; // threshold 0.1, weights 0.2 and 0.2
  const auto close = boost::test_tools::tolerance(1e-14);
  const double root_two = std::sqrt(2.), crease = (root_two - 0.1) * (root_two - 0.1);
  // From the top of a box (normal up) to its side at +x (normal side): the faces bend away
  // from each other, (c_j - c_i) . (N_i - N_j) = (2, 0, 0) . (-1, 0, 1) < 0, so it is convex.
  const V below_side(2, 0, -1);
  BOOST_TEST(cost({up, side, origin, below_side}) == crease + 0.2 * root_two * 0.2, close);
  // The same normals with the side face above, (1, 0, 2) . (-1, 0, 1) > 0: a concave (valley)
  // edge pays all the turning.
  const V above_side(1, 0, 2);
  BOOST_TEST(cost({up, side, origin, above_side}) == crease + 0.2 * root_two, close);
  // A jump of 2 sin(2.5 degrees) = 0.087 < 0.1 is within the noise: turning only.
  const double small = (up - tilted(5)).norm();
  BOOST_TEST(small < 0.1);
  BOOST_TEST(cost({up, tilted(5), origin, origin}) == 0.2 * small, close);
  BOOST_TEST(cost({up, up, origin, two_along_x}) == 0.);
  // A 90-degree turn spread over 18 faces (5-degree jumps) pays no crease term at all, against
  // (sqrt 2 - 0.1)^2 = 1.73 as one crease.
  double spread = 0;
  for (int k = 0; k < 18; ++k)
    spread += cost({tilted(5. * k), tilted(5. * (k + 1)), origin, origin}) -
              0.2 * (tilted(5. * k) - tilted(5. * (k + 1))).norm();
  BOOST_TEST(spread == 0.);
}

BOOST_AUTO_TEST_CASE(mcgim_uses_the_mean_normal_of_the_settled_faces_and_the_step) {
  // (1 - N_r . N_j) |c_i - c_j| with |c_i - c_j| = 2.
  const msseg::Mcgim_chart_cost cost;
  const msseg::Chart_cost_edge edge{up, side, origin, two_along_x};
  msseg::Mcgim_chart_cost::Chart_state chart = cost.empty_chart();
  // No settled face yet: N_r is the face grown from, up, so the cost is (1 - 0) 2.
  BOOST_TEST(cost(chart, edge) == 2.);
  cost.add_face(chart, up);
  cost.add_face(chart, side);
  // N_r = (up + side) / sqrt 2, so 1 - N_r . side = 1 - 1 / sqrt 2.
  BOOST_TEST(cost(chart, edge) == 2. * (1. - 1. / std::sqrt(2.)),
             boost::test_tools::tolerance(1e-15));
  // Facing away never gives a negative cost.
  cost.add_face(chart, side);
  cost.add_face(chart, side);
  BOOST_TEST(cost(chart, msseg::Chart_cost_edge{up, -side, origin, two_along_x}) >= 0.);
}

BOOST_AUTO_TEST_CASE(automatic_picks_crease_when_most_turning_is_sharp) {
  // Turning above 10 degrees: three 60-degree steps against one 20-degree step: crease.
  std::vector<V> cad = {tilted(0), tilted(60), tilted(120), tilted(180), tilted(200)};
  msseg::Automatic_chart_cost on_cad;
  on_cad.prepare(Path_edges{cad});
  BOOST_TEST(on_cad.uses_crease_cost());
  const msseg::Chart_cost_edge crease{up, side, origin, origin};
  BOOST_TEST(on_cad(crease) == msseg::Crease_chart_cost()(crease));
  // Gentle bends of 15 and 20 degrees, one sharp step: eq. 3.
  std::vector<V> natural = {tilted(0), tilted(15), tilted(35), tilted(50), tilted(110)};
  msseg::Automatic_chart_cost on_natural;
  on_natural.prepare(Path_edges{natural});
  BOOST_TEST(!on_natural.uses_crease_cost());
  BOOST_TEST(on_natural(crease) == msseg::Feature_sensitive_chart_cost()(crease));
}

BOOST_AUTO_TEST_CASE(the_models_are_classified_static_or_chart_dependent) {
  BOOST_TEST(!msseg::is_chart_dependent_cost<msseg::Feature_sensitive_chart_cost>::value);
  BOOST_TEST(!msseg::is_chart_dependent_cost<msseg::Crease_chart_cost>::value);
  BOOST_TEST(!msseg::is_chart_dependent_cost<msseg::Crease_and_concavity_chart_cost>::value);
  BOOST_TEST(!msseg::is_chart_dependent_cost<msseg::Automatic_chart_cost>::value);
  BOOST_TEST(msseg::is_chart_dependent_cost<msseg::Mcgim_chart_cost>::value);
}

// chart_cost_by_name.h: each name gives its own model, and an unknown one the list of names.
BOOST_AUTO_TEST_CASE(each_chart_cost_name_gives_its_model) {
  const auto model_of = [](const std::string &name) {
    return msseg::with_chart_cost_named(name, [](const auto &cost) -> std::string {
      using Cost = std::decay_t<decltype(cost)>;
      if constexpr (std::is_same_v<Cost, msseg::Crease_and_concavity_chart_cost>)
        return "Crease_and_concavity_chart_cost";
      else if constexpr (std::is_same_v<Cost, msseg::Feature_sensitive_chart_cost>)
        return "Feature_sensitive_chart_cost";
      else if constexpr (std::is_same_v<Cost, msseg::Crease_chart_cost>)
        return "Crease_chart_cost";
      else if constexpr (std::is_same_v<Cost, msseg::Mcgim_chart_cost>)
        return "Mcgim_chart_cost";
      else
        return "Automatic_chart_cost";
    });
  };
  BOOST_TEST(model_of("crease-concavity") == "Crease_and_concavity_chart_cost");
  BOOST_TEST(model_of("feature") == "Feature_sensitive_chart_cost");
  BOOST_TEST(model_of("crease") == "Crease_chart_cost");
  BOOST_TEST(model_of("mcgim") == "Mcgim_chart_cost");
  BOOST_TEST(model_of("auto") == "Automatic_chart_cost");
  BOOST_TEST(msseg::chart_cost_choices() == "crease-concavity, feature, crease, mcgim or auto");
  std::string message;
  try {
    model_of("Feature");
  } catch (const std::invalid_argument &e) {
    message = e.what();
  }
  BOOST_TEST(message ==
             "the chart cost must be crease-concavity, feature, crease, mcgim or auto, not "
             "'Feature'");
}
