// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The models of ChartCost on edges whose costs are worked out by hand.
#define BOOST_TEST_MODULE chart_cost
#include <boost/test/unit_test.hpp>

#include <msseg/Automatic_chart_cost.h>
#include <msseg/Crease_chart_cost.h>
#include <msseg/Feature_sensitive_chart_cost.h>
#include <msseg/Mcgim_chart_cost.h>

#include <cmath>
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
  BOOST_TEST(!msseg::is_chart_dependent_cost<msseg::Automatic_chart_cost>::value);
  BOOST_TEST(msseg::is_chart_dependent_cost<msseg::Mcgim_chart_cost>::value);
}
