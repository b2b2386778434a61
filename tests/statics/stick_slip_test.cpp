#include "slender/statics/stick_slip.hpp"

#include <cmath>
#include <iostream>

#include <Eigen/LU>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "slender/core/units.hpp"
#include "slender/kinematics/cable_kinematics.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/statics/friction.hpp"
#include "slender/statics/generalized_forces.hpp"
#include "slender/statics/reversal.hpp"
#include "statics/detail/engine.hpp"
#include "statics_test_support.hpp"

namespace slender::statics {
namespace {

using test::default_robot;
using units::deg_to_rad;

// The state of a cable at one tension throughout at joint angles q, and the motor displacement
// that state has (L_rest − Σ M).
FrictionState uniform_state(const model::RobotModel& model, const VectorX& q, double tension, VectorX& displacements) {
  StaticsResult r;
  r.joint_angles = q;
  r.tensions = VectorX::Constant(model.cable_count(), tension);
  ConfigurationTerms terms;
  evaluate_terms(model, q, {}, direction_mask(uniform_directions(model, FrictionDirection::None)), false, terms);
  r.displacements.resize(model.cable_count());
  for (int k = 0; k < model.cable_count(); ++k)
    r.displacements[k] = -terms.delta_L[k] + tension * stretch_compliance(model, terms, k, FrictionDirection::None);
  displacements = r.displacements;
  return sliding_state(model, r, uniform_directions(model, FrictionDirection::None));
}

TEST(StickSlip, HoleLimitGradientMatchesCentralDifferences) {
  const auto& friction = default_robot().friction();
  const Eigen::Vector2d beta_in(0.03, -0.12), beta_out(-0.05, 0.2);
  const double t_in = 12.0, t_out = 10.5;
  Eigen::Matrix<double, 6, 1> gradient;
  const double value = hole_friction_limit(friction, beta_in, beta_out, t_in, t_out, &gradient);
  EXPECT_NEAR(value, hole_friction_limit(friction, beta_in, beta_out, t_in, t_out), 1e-15);
  Eigen::Matrix<double, 6, 1> x;
  x << beta_in, beta_out, t_in, t_out;
  auto f = [&](const Eigen::Matrix<double, 6, 1>& y) {
    return hole_friction_limit(friction, y.head<2>(), y.segment<2>(2), y[4], y[5]);
  };
  for (int i = 0; i < 6; ++i) {
    const double h = i < 4 ? 1e-6 : 1e-4;
    Eigen::Matrix<double, 6, 1> p = x, m = x;
    p[i] += h;
    m[i] -= h;
    EXPECT_NEAR(gradient[i], (f(p) - f(m)) / (2 * h), 1e-7) << "component " << i;
  }
}

// Model-notes §3 at slip, in the plane: T_out = T_in·(1 ∓ μ sin a)/(1 ± μ sin b), a and b the
// leans of the pieces into and out of the hole, the upper sign for a cable pulled in. With only the
// first joint bent by θ (to the round-off of the pieces' stretch, 1e-11 N in 10 N), the cable arrives at the base disk along the axis (a = 0, b = θ/2) and
// leaves disk 1 straight (a = θ/2, b = 0); every other hole is a straight pass.
TEST(StickSlip, ACableOverOneHoleSlipsAtTheCapstanLikeClosedForm) {
  const auto& model = default_robot();
  VectorX q = VectorX::Zero(model.coordinate_count());
  const double theta = deg_to_rad(10.0);
  q[0] = theta;
  VectorX u;
  const FrictionState state = uniform_state(model, q, 10.0, u);
  const int k = model.find_cable("s1+");
  for (const double pull : {5e-5, -5e-5}) {  // pulled in, paid out
    FrictionState next;
    ASSERT_TRUE(slide_cable(model, q, state, k, u[k] + pull, next));
    const VectorX T = piece_tensions(model, q, next, k);
    const double s = std::sin(theta / 2), mu = model.friction().mu(theta / 2);
    const double sign = pull > 0 ? 1.0 : -1.0;
    EXPECT_NEAR(T[1] / T[0], 1.0 / (1.0 + sign * mu * s), 1e-11) << "base disk, pull " << pull;
    EXPECT_NEAR(T[2] / T[1], 1.0 - sign * mu * s, 1e-11) << "disk 1, pull " << pull;
    for (int g = 3; g < T.size(); ++g) EXPECT_NEAR(T[g], T[2], 1e-9) << "straight pass at disk " << g - 1;
    // The same as the sliding model's ratios.
    EXPECT_NEAR(T[1] / T[0],
                tension_ratio(model.friction(), Eigen::Vector2d::Zero(), Eigen::Vector2d(0, theta),
                              pull > 0 ? FrictionDirection::Pulling : FrictionDirection::Releasing),
                1e-11);
    const auto holes = hole_friction(model, q, next, k);
    EXPECT_NEAR(std::abs(holes[0].force), holes[0].limit, 1e-9);
    EXPECT_EQ(holes[0].slip > 0, pull < 0) << "paid out, the cable slides towards the anchor";
  }
}

TEST(StickSlip, AHoleSticksBelowItsLimitAndHoldsTheCableBeyondIt) {
  const auto& model = default_robot();
  VectorX q = VectorX::Zero(model.coordinate_count());
  q[0] = deg_to_rad(10.0);
  VectorX u;
  const FrictionState state = uniform_state(model, q, 10.0, u);
  const int k = model.find_cable("s1+");
  // 0.1 µm of pull raises the motor side by ~0.02 N, below μF_N ≈ 0.1 N at the base disk: the
  // hole holds, and nothing beyond it changes.
  FrictionState next;
  ASSERT_TRUE(slide_cable(model, q, state, k, u[k] + 1e-7, next));
  const VectorX T = piece_tensions(model, q, next, k);
  EXPECT_GT(T[0], 10.01);
  for (int g = 1; g < T.size(); ++g) EXPECT_NEAR(T[g], 10.0, 1e-9);
  const auto holes = hole_friction(model, q, next, k);
  EXPECT_EQ(holes[0].slip, 0.0);
  EXPECT_LT(std::abs(holes[0].force), holes[0].limit);
}

// The problem of a hold as the engine sees it, at joint angles q.
struct HoldFixture {
  const model::RobotModel& model;
  detail::HoldProblem hold;
  detail::Problem problem;
  HoldFixture(const model::RobotModel& m, const VectorX& u, const Load& load, const FrictionState& start,
              std::vector<bool> stick = {})
      : model(m),
        hold{stick.empty() ? std::vector<bool>(m.cable_count(), true) : stick, start},
        problem{detail::Mode::Hold, m, load, uniform_directions(m, FrictionDirection::Pulling),
                direction_mask(uniform_directions(m, FrictionDirection::Pulling)), u, {}, {}} {
    problem.hold = &hold;
  }
  void evaluate(const VectorX& q, detail::Evaluation& e, bool derivatives) const {
    detail::State s{q, VectorX::Zero(model.cable_count()), detail::limits_at(model, q), {}, {}};
    detail::evaluate_values(problem, s, e);
    if (derivatives) detail::evaluate_derivatives(problem, s, e);
  }
};

// A robot of the default's first two sections, weightless (no joint rests on an interlock), and
// the inverse of a bend of both, every cable pulled.
model::RobotModel two_sections() {
  return test::variant([](model::RobotDescription& d) {
    d.sections.resize(2);
    std::vector<model::CableDescription> cables;
    for (const auto& c : d.cables)
      if (c.section < 2) cables.push_back(c);
    d.cables = cables;
    test::no_gravity(d);
  });
}

// Every cable on stick–slip, and the antagonists (s1−, s2−) left sliding as the sliding model has
// them (`--friction pull,s1+=stick,s2+=stick`): their springs eliminated in the same solve.
class EliminatedJacobian : public ::testing::TestWithParam<bool> {};
INSTANTIATE_TEST_SUITE_P(StickSlip, EliminatedJacobian, ::testing::Values(false, true));

TEST_P(EliminatedJacobian, MatchesCentralDifferences) {
  const auto model = two_sections();
  const auto directions = uniform_directions(model, FrictionDirection::Pulling);
  kinematics::SectionConfiguration c(2);
  c[0].theta = deg_to_rad(20);
  c[1].theta = deg_to_rad(-5);
  const StaticsResult inverse = solve_inverse(model, c, {}, directions);
  ASSERT_TRUE(inverse.is_converged()) << inverse.brief_report();
  Load load;
  load.tool_force_W = Vector3(0.0, 0.3, -0.2);
  std::vector<bool> stick(model.cable_count(), true);
  if (GetParam())
    for (int k = 0; k < model.cable_count(); ++k) stick[k] = model.cables()[k].name.back() == '+';
  const HoldFixture f(model, inverse.displacements, load, sliding_state(model, inverse, directions), stick);
  // Away from the start, where some holes stick and some slip.
  VectorX q = inverse.joint_angles;
  for (int i = 0; i < q.size(); ++i) q[i] += 3e-6 * std::sin(1.0 + i);
  detail::Evaluation e, ep, em;
  f.evaluate(q, e, true);
  int stuck = 0, slipping = 0;
  for (int k = 0; k < model.cable_count(); ++k)
    if (stick[k])
      for (auto b : e.hold.cables[k].branch) (b == 0 ? stuck : slipping)++;
  EXPECT_GT(stuck, 0);
  EXPECT_GT(slipping, 0);
  // A piece is stiff (EA/ℓ ≈ 9e6 N/m): 1e-8 rad on a 5.7 mm lever is 0.5 mN of tension, enough
  // above the tensions' round-off (1e-11 N) and below the margin of the holes' branches.
  const double h = 1e-8;
  double largest = 0;
  for (int d = 0; d < q.size(); ++d) {
    VectorX qp = q, qm = q;
    qp[d] += h;
    qm[d] -= h;
    f.evaluate(qp, ep, false);
    f.evaluate(qm, em, false);
    const VectorX fd = (ep.Q - em.Q) / (2 * h);
    for (int c2 = 0; c2 < q.size(); ++c2)
      EXPECT_NEAR(e.dQ_dq(c2, d), fd[c2], 1e-5 + 1e-5 * std::abs(fd[c2])) << "∂Q_" << c2 << "/∂q_" << d;
    largest = std::max(largest, fd.lpNorm<Eigen::Infinity>());
  }
  EXPECT_GT(largest, 10.0);  // the cables' stiffness is in it [N·m/rad]
}

// The two-section robot bent by 20° and 8°, by the inverse with the given friction directions:
// the start of the holds below.
StaticsResult bent_inverse(const model::RobotModel& model, const std::vector<FrictionDirection>& directions) {
  kinematics::SectionConfiguration c(2);
  c[0].theta = deg_to_rad(20);
  c[1].theta = deg_to_rad(8);
  return solve_inverse(model, c, {}, directions);
}

// A mixed hold: a sliding cable's pieces keep its direction's tension ratios (every hole at its
// limit), its stick partner's holes hold what they can.
TEST(StickSlip, ACableLeftSlidingKeepsItsSlidingRatiosInAHold) {
  const auto model = two_sections();
  const auto directions = uniform_directions(model, FrictionDirection::Pulling);
  const StaticsResult inverse = bent_inverse(model, directions);
  ASSERT_TRUE(inverse.is_converged()) << inverse.brief_report();
  HoldFriction friction = stick_all(model, directions);
  const int sliding = model.find_cable("s1-");
  friction.stick[sliding] = false;
  Load load;
  load.tool_force_W = Vector3(0.0, -0.2, 0.0);
  const StaticsResult hold = solve_hold(model, inverse.displacements, load, friction, inverse);
  ASSERT_TRUE(hold.is_converged()) << hold.brief_report();
  for (const auto& h : hole_friction(model, hold.joint_angles, hold.friction_state, sliding))
    EXPECT_NEAR(h.force, -h.limit, 1e-9);  // pulled: less tension towards the anchor, at the limit
  for (int k = 0; k < model.cable_count(); ++k)
    for (const auto& h : hole_friction(model, hold.joint_angles, hold.friction_state, k))
      EXPECT_LE(std::abs(h.force), h.limit + 1e-9) << model.cables()[k].name;
  // The sliding cable is the displacement-controlled spring: its stretch is u + ΔL.
  EXPECT_NEAR(hold.stretches[sliding], inverse.displacements[sliding] + hold.length_changes[sliding], 1e-15);
}

// The same hold solved with every slip an unknown beside the joint angles, in one dense Newton
// system (finite-difference Jacobian), against solve_hold's per-cable elimination.
TEST(StickSlip, PerCableEliminationEqualsTheDenseSolve) {
  const auto model = two_sections();
  const auto directions = uniform_directions(model, FrictionDirection::Pulling);
  const StaticsResult inverse = bent_inverse(model, directions);
  ASSERT_TRUE(inverse.is_converged()) << inverse.brief_report();
  Load load;
  load.tool_force_W = Vector3(0.0, -0.2, 0.0);
  const FrictionState start = sliding_state(model, inverse, directions);
  const StaticsResult hold = solve_hold(model, inverse.displacements, load, stick_all(model, directions), inverse);
  ASSERT_TRUE(hold.is_converged()) << hold.brief_report();
  for (size_t i = 0; i < hold.at_limit.size(); ++i)
    ASSERT_FALSE(hold.at_limit[i]) << "coordinate " << i << " on its interlock (" << hold.joint_angles[i]
                                   << " rad): not the dense solve's problem";

  const int nq = model.coordinate_count(), m = model.cable_count();
  std::vector<int> offset(m + 1, nq);
  for (int k = 0; k < m; ++k) offset[k + 1] = offset[k] + static_cast<int>(model.cables()[k].pieces.size());
  const int n = offset[m];
  // F = (Q(q, T(q, s)) [N·m], each hole's equation [N] scaled by 1e-3 m).
  auto residual = [&](const VectorX& x) {
    const VectorX q = x.head(nq);
    ConfigurationTerms terms;
    evaluate_terms(model, q, load, direction_mask(directions), false, terms);
    VectorX F(n);
    F.head(nq) = terms.Q_passive;
    for (int k = 0; k < m; ++k) {
      const auto& cable = model.cables()[k];
      const int holes = offset[k + 1] - offset[k];
      detail::CableGeometry g;
      detail::cable_geometry(model, q, terms, k, g);
      detail::CableSlips slips;
      detail::evaluate_cable_slips(g, start[k].rest_lengths, detail::cable_material(cable, inverse.displacements[k]),
                                   x.segment(offset[k], holes), slips);
      F.segment(offset[k], holes) = 1e-3 * slips.residual;
      for (int p = 0; p < holes; ++p) {
        const auto& joint = model.joints()[cable.pieces[p].joint];
        for (int cc = joint.coordinate; cc < joint.coordinate + joint.dof; ++cc)
          F[cc] -= slips.tensions[p + 1] * terms.J_L(k, cc);
      }
    }
    return F;
  };
  // solve_hold's answer solves the dense system.
  VectorX answer(n);
  answer.head(nq) = hold.joint_angles;
  for (int k = 0; k < m; ++k) answer.segment(offset[k], offset[k + 1] - offset[k]) = hold.friction_state[k].slips;
  EXPECT_LT(residual(answer).lpNorm<Eigen::Infinity>(), 1e-11);
  // And the dense solve from the start (Newton on all 64 unknowns, a difference Jacobian, steps
  // halved until |F| falls: the holes' kinks) finds the same.
  VectorX x = VectorX::Zero(n);
  x.head(nq) = inverse.joint_angles;
  VectorX F = residual(x);
  for (int iteration = 0; iteration < 300 && F.lpNorm<Eigen::Infinity>() >= 1e-13; ++iteration) {
    MatrixX J(n, n);
    for (int i = 0; i < n; ++i) {
      const double h = i < nq ? 1e-8 : 1e-11;
      VectorX xp = x, xm = x;
      xp[i] += h;
      xm[i] -= h;
      J.col(i) = (residual(xp) - residual(xm)) / (2 * h);
    }
    VectorX step = -J.partialPivLu().solve(F);
    const double longest = step.head(nq).lpNorm<Eigen::Infinity>();
    if (longest > 0.01) step *= 0.01 / longest;
    for (int halving = 0; halving < 40; ++halving, step *= 0.5) {
      const VectorX Ft = residual(x + step);
      if (Ft.squaredNorm() < F.squaredNorm()) {
        x += step;
        F = Ft;
        break;
      }
    }
  }
  EXPECT_LT(F.lpNorm<Eigen::Infinity>(), 1e-12);
  for (int c2 = 0; c2 < nq; ++c2) EXPECT_NEAR(hold.joint_angles[c2], x[c2], 1e-10) << "coordinate " << c2;
  for (int k = 0; k < m; ++k) {
    const int holes = offset[k + 1] - offset[k];
    for (int i = 0; i < holes; ++i)
      EXPECT_NEAR(hold.friction_state[k].slips[i], x[offset[k] + i], 1e-10) << model.cables()[k].name << " hole " << i;
  }
}

// The hold of the issue: from the C-c inverse's state (the shape reached by pulling), 45.4 g
// added in three increments and taken off in three, the motors fixed.
struct HoldRun {
  std::vector<StaticsResult> steps;
  double residual = 0.0;  // |Δp| of the tool between the start and the end [m]
  double worst_excess = -1e300;  // max over increments and holes of |f| − μF_N [N]
};

HoldRun hold_cycle(const model::RobotModel& model, const HoldFriction& friction) {
  const auto directions = uniform_directions(model, FrictionDirection::Pulling);
  const auto cc = kinematics::cc_configuration(model, 0.56414);
  const StaticsResult inverse = solve_inverse(model, cc, {}, directions);
  EXPECT_TRUE(inverse.is_converged()) << inverse.brief_report();
  HoldRun run;
  StaticsResult at = inverse;
  const double step = 0.0454 / 3;
  for (int i = 1; i <= 6; ++i) {
    Load load;
    load.payload_mass = step * (i <= 3 ? i : 6 - i);
    StaticsResult next = solve_hold(model, inverse.displacements, load, friction, at);
    EXPECT_TRUE(next.is_converged()) << "increment " << i << ": " << next.brief_report();
    if (!next.is_converged()) break;
    for (int k = 0; k < model.cable_count(); ++k) {
      for (const auto& h : hole_friction(model, next.joint_angles, next.friction_state, k))
        run.worst_excess = std::max(run.worst_excess, std::abs(h.force) - h.limit);
    }
    run.steps.push_back(next);
    at = std::move(next);
  }
  run.residual = (at.X_WT.translation() - inverse.X_WT.translation()).norm();
  return run;
}

TEST(StickSlipHold, AHeldCcArmLoadedAndUnloadedDoesNotReturn) {
  // On the rods over the pitch: with the default rods over their free length the hold's fifth
  // increment (unloading) does not converge (issue 14 stays open on it; docs/statics.md).
  const auto& model = test::robot_with_rods_over_the_pitch();
  const HoldRun run = hold_cycle(model, stick_all(model, uniform_directions(model, FrictionDirection::Pulling)));
  ASSERT_EQ(run.steps.size(), 6u);
  EXPECT_GE(run.residual, 1e-5) << "the tool came back: no hysteresis";
  EXPECT_LE(run.worst_excess, 1e-9) << "a hole holds more than μF_N";
  std::cout << fmt::format("[ hold ] C-c, +45.4 g and back in 3+3 increments: tool residual {:.4f} mm, "
                           "largest |f| − μF_N {:.3e} N\n",
                           1e3 * run.residual, run.worst_excess);
  // Loading deflects it: the tool sinks while the payload grows.
  EXPECT_LT(run.steps[2].X_WT.translation().z(), run.steps[0].X_WT.translation().z());
}

TEST(StickSlipHold, WithoutFrictionAHeldArmReturns) {
  const auto model = test::variant(test::no_friction);
  const HoldRun run = hold_cycle(model, stick_all(model, uniform_directions(model, FrictionDirection::Pulling)));
  ASSERT_EQ(run.steps.size(), 6u);
  EXPECT_LT(run.residual, 1e-9);
}

// statics reversal --held: a cable's motor turned back past its whole-cable stick travel on the
// held arm gives its holes back one by one; the tool moves continuously, the other motors fixed.
TEST(StickSlip, AHeldTurnPastTheStickTravelSlipsTheCablesHolesBack) {
  const auto model = two_sections();
  const auto directions = uniform_directions(model, FrictionDirection::Pulling);
  kinematics::SectionConfiguration c(2);
  c[0].theta = deg_to_rad(20);
  c[1].theta = deg_to_rad(8);
  const ReversalReport report = friction_reversals(model, c, {}, directions, {}, true);
  ASSERT_TRUE(report.base.is_converged()) << report.base.brief_report();
  ASSERT_EQ(report.cables.size(), 4u);
  for (const auto& r : report.cables) {
    const auto& name = model.cables()[r.cable].name;
    ASSERT_TRUE(r.held.computed) << name;
    ASSERT_TRUE(r.held.is_converged()) << name;
    EXPECT_NEAR(r.held.travel,
                kHeldTurnFactor * reversal_travel(model, report.base.joint_angles, report.base.tensions, r.cable,
                                                  FrictionDirection::Pulling),
                1e-15)
        << name;
    EXPECT_EQ(r.held.holes, static_cast<int>(model.cables()[r.cable].pieces.size())) << name;
    EXPECT_GT(r.held.holes_reversed, 0) << name;
    EXPECT_LE(r.held.holes_reversed, r.held.holes) << name;
  }
}

TEST(StickSlip, BadInputsAreRefusedWithMessages) {
  const auto& model = default_robot();
  const auto directions = uniform_directions(model, FrictionDirection::Pulling);
  const StaticsResult inverse = solve_inverse(model, kinematics::SectionConfiguration(model.section_count()), {}, directions);
  ASSERT_TRUE(inverse.is_converged());
  FrictionState state = sliding_state(model, inverse, directions);
  state.pop_back();
  EXPECT_THROW(
      {
        try {
          check_friction_state(model, state);
        } catch (const InvalidArgument& e) {
          EXPECT_NE(std::string(e.what()).find("28 cables for the robot's 29"), std::string::npos) << e.what();
          throw;
        }
      },
      InvalidArgument);
  HoldFriction friction = stick_all(model, directions);
  friction.stick.pop_back();
  EXPECT_THROW(solve_hold(model, inverse.displacements, {}, friction, inverse), InvalidArgument);
}

}  // namespace
}  // namespace slender::statics
