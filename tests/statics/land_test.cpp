// The pivot land (issue 16 item 5, model-notes §7's hypothesis; docs/statics.md, "The pivot land"):
// a joint held at 0 while its moment stays within C·w/2, free above with the land resisting, in the
// engine's active set; the land moment's Jacobian against finite differences; no land by default.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "slender/kinematics/configuration.hpp"
#include "slender/statics/generalized_forces.hpp"
#include "slender/statics/solvers.hpp"
#include "statics/detail/engine.hpp"
#include "statics_test_support.hpp"

namespace slender::statics {
namespace {

constexpr double kLand = 1e-3;      // w [m]
constexpr double kTension = 10.0;   // each cable's input tension [N]

/// The paper robot's first section cut to one joint of one pitch with its two cables, frictionless
/// and without gravity unless asked: C = ΣT exactly.
model::RobotModel one_joint(double land, bool friction = false) {
  return test::variant([&](model::RobotDescription& d) {
    d.sections.resize(1);
    d.sections[0].length /= d.sections[0].joint_count;
    d.sections[0].joint_count = 1;
    d.sections[0].joint_land = land;
    std::erase_if(d.cables, [](const model::CableDescription& c) { return c.section > 0; });
    test::no_gravity(d);
    if (!friction) test::no_friction(d);
  });
}

/// Q of the rest of the model (no land's moment) at q under input tensions T.
using test::total_Q;

/// A tool moment whose generalized force on the one joint is `m` [N·m] (its axis in W).
Load moment_on_joint(const model::RobotModel& model, double m, const std::vector<FrictionDirection>& directions) {
  Vector3 axis;
  for (int i = 0; i < 3; ++i) {
    Load unit;
    unit.tool_moment_W = Vector3::Unit(i);
    axis[i] = total_Q(model, VectorX::Zero(1), VectorX::Zero(model.cable_count()), unit, directions)[0];
  }
  EXPECT_NEAR(axis.norm(), 1.0, 1e-12);  // ω of a revolute joint is a unit vector
  Load load;
  load.tool_moment_W = m * axis;
  return load;
}

struct Case {
  model::RobotModel model = one_joint(kLand);
  std::vector<FrictionDirection> directions = std::vector<FrictionDirection>(2, FrictionDirection::Pulling);
  VectorX T = VectorX::Constant(2, kTension);
  double capacity = 0.5 * kLand * 2 * kTension;  // C·w/2, C = ΣT
};

TEST(PivotLand, BelowItsCapacityTheJointIsHeldAtZeroByAMomentWithinIt) {
  Case c;
  for (double fraction : {0.5, -0.9}) {
    const Load load = moment_on_joint(c.model, fraction * c.capacity, c.directions);
    const auto r = solve_forward_tension(c.model, c.T, load, c.directions, VectorX::Constant(1, 0.01));
    ASSERT_TRUE(r.is_converged()) << r.brief_report();
    EXPECT_EQ(r.joint_angles[0], 0.0) << fraction;
    ASSERT_EQ(r.on_land.size(), 1u);
    EXPECT_TRUE(r.on_land[0]);
    EXPECT_FALSE(r.at_limit[0]);
    EXPECT_NEAR(r.land_capacity[0], c.capacity, 1e-15);
    // The land's moment balances the rest: λ = −Q_rest(0), within ±C·w/2.
    const double rest = total_Q(c.model, r.joint_angles, c.T, load, c.directions)[0];
    EXPECT_NEAR(r.contact_moments[0], -rest, 1e-15);
    EXPECT_NEAR(rest, fraction * c.capacity, 1e-12);
    EXPECT_LE(std::abs(r.contact_moments[0]), c.capacity);
  }
}

TEST(PivotLand, AboveItsCapacityTheJointTurnsWithTheLandResistingByItsCapacity) {
  Case c;
  const Load load = moment_on_joint(c.model, 2.0 * c.capacity, c.directions);
  const auto r = solve_forward_tension(c.model, c.T, load, c.directions, VectorX::Zero(1));
  ASSERT_TRUE(r.is_converged()) << r.brief_report();
  EXPECT_GT(r.joint_angles[0], 1e-3);
  EXPECT_FALSE(r.on_land[0]);
  EXPECT_FALSE(r.at_limit[0]);
  // Q_rest(θ) − C·w/2 = 0: the land resists the turn by its capacity, no more.
  EXPECT_NEAR(total_Q(c.model, r.joint_angles, c.T, load, c.directions)[0], c.capacity, 1e-10);
  // Without the land the same load turns it further.
  const auto plain = solve_forward_tension(one_joint(0.0), c.T, load, c.directions, VectorX::Zero(1));
  ASSERT_TRUE(plain.is_converged());
  EXPECT_GT(plain.joint_angles[0], r.joint_angles[0]);
  EXPECT_TRUE(plain.on_land.empty());
}

TEST(PivotLand, TheMotorsHoldingTheDisplacementsOfAnEquilibriumKeepIt) {
  Case c;
  for (double fraction : {0.5, 2.0}) {
    const Load load = moment_on_joint(c.model, fraction * c.capacity, c.directions);
    const auto by_tension = solve_forward_tension(c.model, c.T, load, c.directions, VectorX::Zero(1));
    ASSERT_TRUE(by_tension.is_converged());
    const auto held = solve_forward_displacement(c.model, by_tension.displacements, load, c.directions,
                                                 VectorX::Constant(1, fraction > 1 ? 0.0 : 0.02));
    ASSERT_TRUE(held.is_converged()) << held.brief_report();
    EXPECT_NEAR(held.joint_angles[0], by_tension.joint_angles[0], 1e-9) << fraction;
    EXPECT_EQ(held.on_land[0], fraction < 1) << fraction;
    EXPECT_NEAR((held.tensions - c.T).cwiseAbs().maxCoeff(), 0.0, 1e-6) << fraction;
  }
}

TEST(PivotLand, TheInverseHoldsTheStraightJointOnItsLand) {
  Case c;
  const Load load = moment_on_joint(c.model, 0.3 * c.capacity, c.directions);
  const auto r = solve_inverse(c.model, kinematics::straight_configuration(c.model), load, c.directions);
  ASSERT_TRUE(r.is_converged()) << r.brief_report();
  EXPECT_EQ(r.joint_angles[0], 0.0);
  EXPECT_LE(std::abs(r.contact_moments[0]), r.land_capacity[0] + 1e-12);
  const auto held = solve_forward_displacement(c.model, r.displacements, load, c.directions, r);
  ASSERT_TRUE(held.is_converged()) << held.brief_report();
  EXPECT_EQ(held.joint_angles[0], 0.0);
}

// The Newton system of joints turning on their land's edge — the cables lengthened by (w/2)·s·θ,
// −s·C·w/2 in Q with C through the tensions (unknowns under displacement control) and the friction
// factors (q), the springs' rows with the lengthening — against central differences on a fixed
// active set: two body sections with friction, every joint off its land.
TEST(PivotLand, TheLandsJacobianMatchesFiniteDifferences) {
  using namespace detail;
  const auto model = test::variant([](model::RobotDescription& d) {
    d.sections.resize(2);
    for (auto& s : d.sections) {
      s.length /= 2;
      s.joint_count = 4;
      s.joint_land = 0.8e-3;
    }
    std::erase_if(d.cables, [](const model::CableDescription& c) { return c.section > 1; });
  });
  const int nq = model.coordinate_count(), m = model.cable_count();
  std::vector<FrictionDirection> directions(m, FrictionDirection::Pulling);
  directions[1] = FrictionDirection::Releasing;
  Problem p{Mode::Displacement, model, Load{}, directions, direction_mask(directions), VectorX::Constant(m, 2e-3), {}, {}};
  State s;
  s.q = VectorX(nq);
  for (int c = 0; c < nq; ++c) s.q[c] = (c % 2 ? -0.008 : 0.03) + 0.002 * c;
  s.tensions = VectorX::LinSpaced(m, 8.0, 20.0);
  s.limit.assign(nq, Limit::Free);
  s.land_side.resize(nq);
  for (int c = 0; c < nq; ++c) s.land_side[c] = s.q[c] > 0 ? 1 : -1;
  const auto joint_of = joint_of_coordinate(model);
  auto residual = [&](const State& at, Evaluation& e, System& sys) {
    evaluate_values(p, at, e);
    apply_land(p, at, e);
    build_residual(p, at, e, joint_of, sys);
  };
  auto jacobian = [&](const State& at) {
    Evaluation e;
    System sys;
    residual(at, e, sys);
    EXPECT_GT(e.land_capacity.minCoeff(), 0.0);
    EXPECT_TRUE(std::none_of(e.slack.begin(), e.slack.end(), [](bool b) { return b; }));
    evaluate_derivatives(p, at, e);
    build_jacobian(p, at, e, sys);
    return MatrixX(sys.J);
  };
  const MatrixX J = jacobian(s);
  const int nu = nq + m;
  ASSERT_EQ(J.cols(), nu);
  MatrixX fd(J.rows(), nu);
  for (int u = 0; u < nu; ++u) {
    const double h = u < nq ? 1e-7 : 1e-5;
    State plus = s, minus = s;
    if (u < nq) {
      plus.q[u] += h;
      minus.q[u] -= h;
    } else {
      plus.tensions[u - nq] += h;
      minus.tensions[u - nq] -= h;
    }
    Evaluation ep, em;
    System sp, sm;
    residual(plus, ep, sp);
    residual(minus, em, sm);
    fd.col(u) = (sp.F - sm.F) / (2 * h);
  }
  const double scale = J.cwiseAbs().maxCoeff();
  Eigen::Index worst_row = 0, worst_column = 0;
  const double worst = (fd - J).cwiseAbs().maxCoeff(&worst_row, &worst_column);
  EXPECT_LT(worst, 1e-6 * scale) << "largest entry " << scale << "; worst at row " << worst_row << ", column "
                                 << worst_column << ": " << J(worst_row, worst_column) << " against "
                                 << fd(worst_row, worst_column);
  // The land's part is no small share of it: checked, not lost in the rest.
  State off_land = s;
  std::fill(off_land.land_side.begin(), off_land.land_side.end(), 0);
  EXPECT_GT((J - jacobian(off_land)).cwiseAbs().maxCoeff(), 1e-3 * scale);
}

TEST(PivotLand, TheDefaultRobotHasNoLandInItsResults) {
  const auto& model = test::default_robot();
  const auto r = solve_inverse(model, kinematics::straight_configuration(model), {},
                               std::vector<FrictionDirection>(model.cable_count(), FrictionDirection::Pulling));
  ASSERT_TRUE(r.is_converged());
  EXPECT_TRUE(r.on_land.empty());
  EXPECT_EQ(r.land_capacity.size(), 0);
}

}  // namespace
}  // namespace slender::statics
