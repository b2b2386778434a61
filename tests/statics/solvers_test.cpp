#include "slender/statics/solvers.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/units.hpp"
#include "slender/kinematics/cable_kinematics.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/statics/friction.hpp"
#include "slender/statics/reversal.hpp"
#include "statics_test_support.hpp"
#include "statics/detail/engine.hpp"

namespace slender::statics {
namespace {

// The engine's convergence test reads rows by their largest magnitude: a NaN row is the worst
// possible, not one std::max passes over (which would read a NaN residual as converged).
TEST(Engine, ANanRowIsNeverMet) {
  VectorX F(4);
  F << 1e-14, std::nan(""), -2e-14, 0.0;
  EXPECT_TRUE(std::isinf(detail::max_abs(F, 0, 4)));
  EXPECT_EQ(detail::max_abs(F, 2, 4), 2e-14);
  EXPECT_EQ(detail::max_abs(F, 0, 1), 1e-14);
}

using kinematics::SectionConfiguration;
using test::default_robot;
using units::deg_to_rad;

// A random admissible configuration: body sections from −9° to 20°, tip sections up to 45° in any
// direction. (Far into the tip's range under payload, its tensioned cables can soften a section
// past buckling, where the inverse may report that it did not converge; docs/statics.md.)
SectionConfiguration random_configuration(const model::RobotModel& model, std::mt19937& rng) {
  SectionConfiguration c(model.section_count());
  std::uniform_real_distribution<double> body(deg_to_rad(-9), deg_to_rad(20)), bend(0, deg_to_rad(45)),
      dir(0, 2 * units::kPi);
  for (int s = 0; s < model.section_count(); ++s) {
    if (model.sections()[s].dof == 1)
      c[s].theta = body(rng);
    else
      c[s] = {bend(rng), dir(rng)};
  }
  return c;
}

TEST(StaticsInverse, DisplacementForwardFromStraightReturnsTheInverse) {
  const auto& model = default_robot();
  std::mt19937 rng(2024);
  Load load;
  load.payload_mass = 0.125;
  // Every inverse must converge, and every forward solve from straight come back to it: Newton's
  // method from straight on an ill-conditioned system (the backbone is weak against the cables and
  // gravity) stalls for about 1 shape in 6, and the solve goes on from the displacements' kinematic
  // shape (docs/statics.md).
  for (auto direction : {FrictionDirection::Pulling, FrictionDirection::Releasing}) {
    const auto dirs = uniform_directions(model, direction);
    for (int trial = 0; trial < 12; ++trial) {
      const auto c = random_configuration(model, rng);
      const StaticsResult inv = solve_inverse(model, c, load, dirs);
      std::string shape;
      for (const auto& b : c)
        shape += fmt::format("{}{:.3f}:{:.3f}", shape.empty() ? "" : ",", units::rad_to_deg(b.theta), units::rad_to_deg(b.phi));
      ASSERT_EQ(inv.status, Status::Converged) << inv.brief_report() << " at " << shape;
      // The shape holds the commanded section sums.
      const auto back = kinematics::sections_from_joints(model, inv.joint_angles);
      for (int s = 0; s < model.section_count(); ++s) EXPECT_NEAR(back[s].theta, c[s].theta, 1e-10);
      for (int k = 0; k < model.cable_count(); ++k) {
        EXPECT_GE(inv.tensions[k], model.cables()[k].pretension - 1e-9);
        EXPECT_LE(inv.tensions[k], model.cables()[k].rated_load);
      }
      const StaticsResult fwd = solve_forward_displacement(model, inv.displacements, load, dirs,
                                                           VectorX::Zero(model.coordinate_count()));
      ASSERT_EQ(fwd.status, Status::Converged) << "forward from straight: " << fwd.full_report() << " at " << shape;
      EXPECT_LT((fwd.joint_angles - inv.joint_angles).cwiseAbs().maxCoeff(), 1e-8) << "trial " << trial;
      EXPECT_LT((fwd.tensions - inv.tensions).cwiseAbs().maxCoeff(), 1e-4) << "trial " << trial;
      // Tension control started at the inverse's shape stays there.
      const StaticsResult ten = solve_forward_tension(model, inv.tensions, load, dirs, inv.joint_angles);
      ASSERT_EQ(ten.status, Status::Converged) << ten.brief_report();
      EXPECT_LT((ten.joint_angles - inv.joint_angles).cwiseAbs().maxCoeff(), 1e-8);
    }
  }
}

// A shape of the robustness sweep (bench/robustness, seed 13, shape 2) whose displacement hold
// stalls from straight: the first iterate's tensions are the stretch of millimetres of
// displacement, kilonewtons. From the displacements' kinematic shape, where the stiff cables are
// nearly at their lengths, Newton goes straight to the inverse's equilibrium. On the rods over the
// pitch (the robot of the sweep; over their free length the stiffer split does not stall).
TEST(StaticsForward, ADisplacementHoldThatStallsFromStraightGoesOnFromItsKinematicShape) {
  const auto& model = test::robot_with_rods_over_the_pitch();
  const double body[] = {5.84, 10.38, -5.57, -5.77, 15.26, -1.11, 8.93, 8.10, 10.91, -0.29};
  SectionConfiguration c(model.section_count());
  for (int s = 0; s < 10; ++s) c[s].theta = deg_to_rad(body[s]);
  c[10] = {deg_to_rad(28.08), deg_to_rad(32.0)};
  c[11] = {deg_to_rad(24.19), deg_to_rad(24.0)};
  c[12] = {deg_to_rad(12.59), deg_to_rad(40.0)};
  Load load;
  load.payload_mass = 0.0815;
  const auto dirs = uniform_directions(model, FrictionDirection::Pulling);
  const StaticsResult inv = solve_inverse(model, c, load, dirs);
  ASSERT_EQ(inv.status, Status::Converged) << inv.brief_report();
  const VectorX straight = VectorX::Zero(model.coordinate_count());
  const StaticsResult fwd = solve_forward_displacement(model, inv.displacements, load, dirs, straight);
  ASSERT_EQ(fwd.status, Status::Converged) << fwd.full_report();
  EXPECT_TRUE(fwd.summary.kinematic_start) << fwd.full_report();
  EXPECT_THAT(fwd.full_report(), testing::HasSubstr("then from the displacements' kinematic shape"));
  EXPECT_LT((fwd.joint_angles - inv.joint_angles).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((fwd.tensions - inv.tensions).cwiseAbs().maxCoeff(), 1e-4);
  // Without fallbacks it is the one Newton solve from straight, which stalls.
  Options one;
  one.fallbacks = false;
  EXPECT_NE(solve_forward_displacement(model, inv.displacements, load, dirs, straight, one).status, Status::Converged);
}

// A frictionless displacement hold is a minimum of the arm's potential energy: the backbone's
// elastic energy, the disks' and the payload's weight, and each taut cable's stretch energy
// ½·(u + ΔL)²/c (its compliance c, which follows the cable's length, held at the solution's, so
// that the energy's gradient there is the hold's −Q exactly). Lower than at every perturbed shape
// within the interlocks, and its Hessian positive definite on the free coordinates.
TEST(StaticsForward, AFrictionlessHoldIsAMinimumOfThePotentialEnergy) {
  const auto& model = default_robot();
  SectionConfiguration c = kinematics::straight_configuration(model);
  c[4].theta = deg_to_rad(6);
  c[8].theta = deg_to_rad(-4);
  c[11] = {deg_to_rad(25), deg_to_rad(60)};
  c[12] = {deg_to_rad(15), deg_to_rad(200)};
  Load load;
  load.payload_mass = 0.05;
  const auto none = uniform_directions(model, FrictionDirection::None);
  const StaticsResult inv = solve_inverse(model, c, load, none);
  ASSERT_EQ(inv.status, Status::Converged) << inv.brief_report();
  const StaticsResult hold = solve_forward_displacement(model, inv.displacements, load, none, inv);
  ASSERT_EQ(hold.status, Status::Converged) << hold.brief_report();
  const VectorX& q_star = hold.joint_angles;
  const VectorX& u = inv.displacements;
  // Each cable's compliance at the solution: its stretch over its tension.
  const VectorX dL_star = kinematics::cable_length_changes(model, q_star);
  VectorX compliance(model.cable_count());
  for (int k = 0; k < model.cable_count(); ++k) {
    ASSERT_GT(hold.tensions[k], 0.0) << model.cables()[k].name << " is slack";
    compliance[k] = (u[k] + dL_star[k]) / hold.tensions[k];
  }
  auto energy = [&](const VectorX& q) {
    const auto kin = kinematics::forward(model, q);
    double E = -(load.payload_mass + model.tool_mass()) * model.gravity_W().dot(kin.X_WT.translation());
    for (int i = 0; i < model.joint_count(); ++i) {
      const auto& j = model.joints()[i];
      E -= j.disk_mass * model.gravity_W().dot(kin.X_WD[i + 1].translation());
      for (int k = 0; k < j.dof; ++k) E += 0.5 * j.stiffness * q[j.coordinate + k] * q[j.coordinate + k];
    }
    const VectorX dL = kinematics::cable_length_changes(model, q);
    for (int k = 0; k < model.cable_count(); ++k) {
      const double stretch = std::max(0.0, u[k] + dL[k]);
      E += 0.5 * stretch * stretch / compliance[k];
    }
    return E;
  };
  std::vector<int> free;
  for (int d = 0; d < q_star.size(); ++d)
    if (!hold.at_limit[d]) free.push_back(d);
  ASSERT_GT(free.size(), 50u);
  // Perturbed admissible shapes: every free coordinate moved by up to 2 mrad, clamped to its limits.
  const double E_star = energy(q_star);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> nudge(-2e-3, 2e-3);
  VectorX lower(q_star.size()), upper(q_star.size());
  for (const auto& j : model.joints())
    for (int k = 0; k < j.dof; ++k) lower[j.coordinate + k] = j.lower, upper[j.coordinate + k] = j.upper;
  for (int trial = 0; trial < 200; ++trial) {
    VectorX q = q_star;
    for (int d : free) q[d] = std::clamp(q[d] + nudge(rng), lower[d], upper[d]);
    EXPECT_GT(energy(q), E_star) << "trial " << trial;
  }
  // The Hessian on the free coordinates, by central differences of the energy.
  const int n = static_cast<int>(free.size());
  const double h = 1e-4;
  MatrixX H(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b) {
      auto at = [&](double sa, double sb) {
        VectorX q = q_star;
        q[free[a]] += sa * h;
        q[free[b]] += sb * h;
        return energy(q);
      };
      H(a, b) = H(b, a) = (at(1, 1) - at(1, -1) - at(-1, 1) + at(-1, -1)) / (4 * h * h);
    }
  const double least = Eigen::SelfAdjointEigenSolver<MatrixX>(H).eigenvalues().minCoeff();
  EXPECT_GT(least, 0.0) << "least eigenvalue of the energy's Hessian on the free coordinates";
}

TEST(StaticsForward, SingleSectionFrictionlessWeightlessMatchesHandSolution) {
  // K·θ_j = T·m(θ_j), m(θ) = d·cos(θ_s − θ/2)/cos θ_s, the lever of the gap formula.
  const auto model = test::variant([](model::RobotDescription& d) { test::no_gravity(d); test::no_friction(d); });
  VectorX T = VectorX::Zero(model.cable_count());
  const int k = model.find_cable("s1+");
  T[k] = 2.0;
  const auto r = solve_forward_tension(model, T, {}, uniform_directions(model, FrictionDirection::None),
                                       VectorX::Zero(model.coordinate_count()));
  ASSERT_EQ(r.status, Status::Converged) << r.brief_report();
  const auto& piece = model.cables()[k].pieces[0];
  for (int j = 0; j < 8; ++j) {
    const double theta = r.joint_angles[j];
    const double lever = piece.lever * std::cos(piece.face_slope - theta / 2) / std::cos(piece.face_slope);
    EXPECT_NEAR(model.joints()[j].stiffness * theta, T[k] * lever, 1e-9 * T[k] * lever);
    EXPECT_NEAR(theta, r.joint_angles[0], 1e-14);  // no friction: all equal
  }
  for (int c = 8; c < model.coordinate_count(); ++c) EXPECT_EQ(r.joint_angles[c], 0.0);
}

TEST(StaticsForward, FrictionMakesJointAnglesDecreaseDistally) {
  const auto model = test::variant(test::no_gravity);
  VectorX T = VectorX::Zero(model.coordinate_count() > 0 ? model.cable_count() : 0);
  const int k = model.find_cable("s1+");
  T[k] = 2.0;
  const auto dirs = uniform_directions(model, FrictionDirection::Pulling);
  const auto r = solve_forward_tension(model, T, {}, dirs, VectorX::Zero(model.coordinate_count()));
  ASSERT_EQ(r.status, Status::Converged) << r.brief_report();
  const auto& piece = model.cables()[k].pieces[0];
  double factor = 1.0;
  for (int j = 0; j < 8; ++j) {
    const Eigen::Vector2d in(0, j == 0 ? 0.0 : r.joint_angles[j - 1]), out(0, r.joint_angles[j]);
    factor *= tension_ratio(model.friction(), in, out, FrictionDirection::Pulling);
    const double theta = r.joint_angles[j];
    const double lever = piece.lever * std::cos(piece.face_slope - theta / 2) / std::cos(piece.face_slope);
    // Each joint sees the tension the friction law leaves after every hole before it.
    EXPECT_NEAR(model.joints()[j].stiffness * theta, T[k] * factor * lever, 1e-12);
    if (j > 0) {
      EXPECT_LT(theta, r.joint_angles[j - 1]);
    }
  }
  EXPECT_LT(factor, 0.98);
}

TEST(StaticsForward, ContinuousBackboneMatchesEulerBernoulliCantilever) {
  // δ = F·L³/(3·E·I). Twenty constant-curvature pieces integrate the bending moment by the midpoint
  // rule; with the small load's geometric nonlinearity the difference stays below 0.5 %.
  const auto& model = test::tdcr_robot();
  Load load;
  const double F = 1e-3;
  load.tool_force_W = Vector3(F, 0, 0);
  const auto r = solve_forward_tension(model, VectorX::Zero(model.cable_count()), load,
                                       uniform_directions(model, FrictionDirection::None),
                                       VectorX::Zero(model.coordinate_count()));
  ASSERT_EQ(r.status, Status::Converged) << r.brief_report();
  const double L = 0.4, E = 54e9, I = units::kPi * std::pow(1.4e-3, 4) / 64;
  const double expected = F * L * L * L / (3 * E * I);
  EXPECT_NEAR(r.X_WT.translation().x(), expected, 0.005 * expected);
  EXPECT_NEAR(r.X_WT.translation().y(), 0.0, 1e-12);
}

TEST(StaticsInverse, PulledCablesNeedMoreTensionThanReleasedOnes) {
  // Hysteresis (model-notes §3), one section bent at a time, weightless: the section's drivers need
  // more input tension pulled in than paid out, frictionless lies between, the spread grows with μ.
  // (In the whole arm bent at once this need not hold cable by cable: a proximal section's driver can
  // need less when pulled, because the distal cables through it then carry more tension.)
  const auto model = test::variant(test::no_gravity);
  const auto doubled = test::variant([](model::RobotDescription& d) {
    test::no_gravity(d);
    for (auto& co : d.friction.coefficients) co *= 2;
  });
  for (int s : {0, 4, 9, 10, 12}) {
    SectionConfiguration c(model.section_count());
    c[s] = model.sections()[s].dof == 1 ? kinematics::SectionBend{deg_to_rad(60), 0}
                                        : kinematics::SectionBend{deg_to_rad(60), deg_to_rad(75)};
    auto inverse = [&](const model::RobotModel& m, const std::vector<FrictionDirection>& dirs) {
      const auto r = solve_inverse(m, c, {}, dirs);
      EXPECT_EQ(r.status, Status::Converged) << r.brief_report();
      return r;
    };
    const auto pull = inverse(model, uniform_directions(model, FrictionDirection::Pulling));
    const auto release = inverse(model, uniform_directions(model, FrictionDirection::Releasing));
    const auto none = inverse(model, uniform_directions(model, FrictionDirection::None));
    const auto pull2 = inverse(doubled, uniform_directions(doubled, FrictionDirection::Pulling));
    const auto release2 = inverse(doubled, uniform_directions(doubled, FrictionDirection::Releasing));
    std::vector<int> drivers;
    for (int k = 0; k < model.cable_count(); ++k)
      if (model.cables()[k].section == s && pull.tensions[k] > model.cables()[k].pretension + 1e-6) drivers.push_back(k);
    ASSERT_EQ(static_cast<int>(drivers.size()), model.sections()[s].dof) << "section " << s + 1;
    double sum_pull = 0, sum_release = 0;
    for (int k : drivers) {
      const auto& name = model.cables()[k].name;
      EXPECT_GT(pull.tensions[k], none.tensions[k]) << name;
      EXPECT_GT(none.tensions[k], release.tensions[k]) << name;
      EXPECT_GT(pull2.tensions[k] - release2.tensions[k], pull.tensions[k] - release.tensions[k]) << name;
      sum_pull += pull.tensions[k];
      sum_release += release.tensions[k];
    }
    if (drivers.size() == 2) {
      // Per cable: one driver pulled, the other paid out, lands in between.
      auto mixed = uniform_directions(model, FrictionDirection::Pulling);
      mixed[drivers[1]] = FrictionDirection::Releasing;
      const auto between = inverse(model, mixed);
      const double sum_between = between.tensions[drivers[0]] + between.tensions[drivers[1]];
      EXPECT_GT(sum_between, sum_release);
      EXPECT_LT(sum_between, sum_pull);
    }
  }
}

TEST(StaticsInverse, InterlockCarriesContactOfTheRightSign) {
  const auto& model = default_robot();
  Load load;
  load.payload_mass = 0.125;
  const auto c = kinematics::cc_configuration(model, 0.56414);
  const auto r = solve_inverse(model, c, load, uniform_directions(model, FrictionDirection::Pulling));
  ASSERT_EQ(r.status, Status::Converged) << r.brief_report();
  int pressing = 0;
  for (int j = 0; j < 8; ++j) {
    EXPECT_TRUE(r.at_limit[j]);
    EXPECT_EQ(r.joint_angles[j], model.joints()[j].upper);
    // At the upper interlock the bevels push back: contact ≤ 0.
    EXPECT_LE(r.contact_moments[j], 1e-9);
    if (r.contact_moments[j] < -1e-6) ++pressing;
  }
  EXPECT_GE(pressing, 1);
  // Beyond the interlock is refused, naming section and joint.
  auto beyond = c;
  beyond[0].theta = deg_to_rad(91);
  EXPECT_THAT([&] { solve_inverse(model, beyond, load, uniform_directions(model, FrictionDirection::Pulling)); },
              testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("section 1, joint 1")));
}

TEST(StaticsForward, UnstableEquilibriumUnderTensionControlIsReported) {
  // Antagonistic tension on a soft backbone: straight is an equilibrium, but each tensioned cable
  // softens the joints by T·|d|·sin(θ_s)/(2 cos θ_s) until the net stiffness is negative.
  const auto model = test::variant([](model::RobotDescription& d) {
    test::no_gravity(d);
    test::no_friction(d);
    for (auto& s : d.sections) s.backbone.youngs_modulus = 5e9;
  });
  VectorX T = VectorX::Zero(model.cable_count());
  T[model.find_cable("s1+")] = 100;
  T[model.find_cable("s1-")] = 100;
  const auto r = solve_forward_tension(model, T, {}, uniform_directions(model, FrictionDirection::None),
                                       VectorX::Zero(model.coordinate_count()));
  ASSERT_TRUE(r.is_converged()) << r.brief_report();
  EXPECT_TRUE(r.stability_checked);
  EXPECT_FALSE(r.stable);
  EXPECT_LT(r.min_stiffness_eigenvalue, 0);
  EXPECT_THAT(r.brief_report(), testing::HasSubstr("UNSTABLE"));
  // The same tensions held by displacement control are stable: the cables are springs.
  const auto held = solve_forward_displacement(model, r.displacements, {}, uniform_directions(model, FrictionDirection::None),
                                               VectorX::Zero(model.coordinate_count()));
  ASSERT_TRUE(held.is_converged()) << held.brief_report();
  EXPECT_LT(held.min_stiffness_eigenvalue, r.min_stiffness_eigenvalue);
}

TEST(StaticsForward, SlackCableIsReportedByName) {
  const auto& model = default_robot();
  VectorX u = VectorX::Constant(model.cable_count(), 1e-4);
  u[model.find_cable("s3-")] = -0.01;  // paid out by 10 mm
  const auto r = solve_forward_displacement(model, u, {}, uniform_directions(model, FrictionDirection::None),
                                            VectorX::Zero(model.coordinate_count()));
  ASSERT_TRUE(r.is_converged()) << r.brief_report();
  EXPECT_THAT(r.slack_cables, testing::Contains("s3-"));
  EXPECT_THAT(r.message, testing::HasSubstr("s3-"));
}

TEST(StaticsInverse, ShapeBeyondTheRatedLoadsIsInfeasibleAndNamesTheCable) {
  const auto& model = default_robot();
  Load load;
  load.payload_mass = 3.0;  // far beyond the tip's capacity
  SectionConfiguration c(model.section_count());
  for (int s = 10; s < 13; ++s) c[s] = {deg_to_rad(80), deg_to_rad(90)};
  const auto r = solve_inverse(model, c, load, uniform_directions(model, FrictionDirection::Pulling));
  EXPECT_EQ(r.status, Status::Infeasible);
  EXPECT_THAT(r.message, testing::HasSubstr("rated load"));
  EXPECT_THAT(r.message, testing::HasSubstr("section"));
}

// Options::fallbacks = false: one Newton solve from the start and nothing after it, for a caller
// with its own fallbacks or a time budget (a control cycle). The cold tension solve from straight
// to the loaded C-c shape needs the tension continuation; without fallbacks it takes none of
// them and says it did not converge.
TEST(StaticsOptions, WithoutFallbacksASolveIsOneNewtonSolve) {
  const auto& model = test::robot_with_rods_over_the_pitch();  // where the cold solve needs the continuation
  const auto dirs = uniform_directions(model, FrictionDirection::Pulling);
  Load load;
  load.payload_mass = 0.125;
  const auto held = solve_inverse(model, kinematics::cc_configuration(model, 0.56414), load, dirs);
  ASSERT_TRUE(held.is_converged()) << held.brief_report();
  const VectorX straight = VectorX::Zero(model.coordinate_count());
  const auto full = solve_forward_tension(model, held.tensions, load, dirs, straight);
  ASSERT_TRUE(full.is_converged()) << full.full_report();
  ASSERT_GT(full.summary.continuation_steps, 0) << "the case no longer needs a fallback: " << full.full_report();
  Options one;
  one.fallbacks = false;
  const auto alone = solve_forward_tension(model, held.tensions, load, dirs, straight, one);
  EXPECT_FALSE(alone.is_converged()) << alone.full_report();
  EXPECT_EQ(alone.summary.continuation_steps, 0);
  EXPECT_EQ(alone.summary.friction_continuation_steps, 0);
  EXPECT_EQ(alone.summary.pseudo_time_steps, 0);
  EXPECT_LT(alone.iterations, full.iterations);
}

TEST(StaticsInputs, BadInputsAreRefusedWithMessages) {
  const auto& model = default_robot();
  const auto dirs = uniform_directions(model, FrictionDirection::None);
  const VectorX q0 = VectorX::Zero(model.coordinate_count());
  VectorX T = VectorX::Constant(model.cable_count(), 5.0);
  T[3] = -1;
  EXPECT_THAT([&] { solve_forward_tension(model, T, {}, dirs, q0); },
              testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("s2-")));
  EXPECT_THAT([&] { solve_forward_tension(model, VectorX::Constant(3, 5.0), {}, dirs, q0); },
              testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("expected 29 tensions")));
  Load bad;
  bad.payload_mass = -0.1;
  EXPECT_THAT([&] { solve_forward_tension(model, VectorX::Constant(model.cable_count(), 5.0), bad, dirs, q0); },
              testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("payload")));
  Options o;
  o.max_iterations = 0;
  EXPECT_THAT([&] { solve_forward_tension(model, VectorX::Constant(model.cable_count(), 5.0), {}, dirs, q0, o); },
              testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("iteration limit")));
  o = {};
  o.pretension_shortfall = 1.0;  // a cable at no tension is slack, not short of its pretension
  EXPECT_THAT([&] { solve_inverse(model, kinematics::straight_configuration(model), {}, dirs, o); },
              testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("pretension shortfall must be in [0, 1)")));
}

TEST(StaticsInverse, AChannelWallCarriesTheArmItGuides) {
  // The straight arm in a tight tube, a sideways force at the tool: without the tube the cables
  // hold the arm straight against it; in the tube the wall takes the force, every disk stays
  // within the tube's free radius plus its push over the wall's stiffness, and the cables need less.
  const auto& model = default_robot();
  const SectionConfiguration straight = kinematics::straight_configuration(model);
  const Isometry3& X_WB = model.X_WB();
  Load load;
  load.tool_force_W = 1.0 * X_WB.linear().col(0);
  const auto dirs = uniform_directions(model, FrictionDirection::Pulling);
  const auto free = solve_inverse(model, straight, load, dirs);
  ASSERT_TRUE(free.is_converged()) << free.brief_report();
  Channel tube;
  tube.entry_W = X_WB.translation() - 0.01 * X_WB.linear().col(2);
  tube.direction_W = X_WB.linear().col(2);
  tube.length = model.total_length() + 0.02;
  tube.free_radius = 0.0001;
  load.channels.push_back(tube);
  const auto guided = solve_inverse(model, straight, load, dirs);
  ASSERT_TRUE(guided.is_converged()) << guided.brief_report();
  kinematics::KinematicsResult kin;
  kinematics::forward(model, guided.joint_angles, kin);
  double worst_offset = 0.0;
  for (const Isometry3& X : kin.X_WD) {
    const Vector3 w = X.translation() - tube.entry_W;
    worst_offset = std::max(worst_offset, (w - w.dot(tube.direction_W) * tube.direction_W).norm());
  }
  EXPECT_LT(worst_offset, tube.free_radius + 1.0 / tube.stiffness);
  EXPECT_GT(worst_offset, tube.free_radius) << "the wall carries some of the force";
  EXPECT_LT(guided.tensions.maxCoeff(), free.tensions.maxCoeff());
  // The wall's pushes are reported, across the tube's axis, against the tool's force.
  ASSERT_FALSE(guided.wall_forces.empty());
  EXPECT_TRUE(free.wall_forces.empty());
  for (const auto& w : guided.wall_forces) {
    EXPECT_NEAR(w.force_W.dot(tube.direction_W), 0.0, 1e-12) << "disk " << w.disk;
    EXPECT_LE(w.force_W.dot(load.tool_force_W), 1e-12) << "disk " << w.disk;
  }
  // Bad channels are named.
  Load bad = load;
  bad.channels[0].direction_W = Vector3(0, 0, 2);
  EXPECT_THAT([&] { solve_inverse(model, straight, bad, dirs); },
              testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("channel 1: its direction must be a unit vector")));
  bad = load;
  bad.channels[0].length = -1;
  EXPECT_THAT([&] { solve_inverse(model, straight, bad, dirs); },
              testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("channel 1: its length must be positive")));
}

TEST(StaticsReversal, WithoutFrictionAReversalChangesNothing) {
  const auto model = test::variant(test::no_friction);
  const auto cc = kinematics::cc_configuration(model, 0.56414);
  Load load;
  load.payload_mass = 0.125;
  const auto report = friction_reversals(model, cc, load, uniform_directions(model, FrictionDirection::Pulling));
  ASSERT_TRUE(report.base.is_converged()) << report.base.brief_report();
  ASSERT_EQ(static_cast<int>(report.cables.size()), model.cable_count());
  for (const auto& r : report.cables) {
    ASSERT_TRUE(r.is_converged()) << model.cables()[r.cable].name << ": " << r.message;
    EXPECT_LT(r.tool_displacement, 1e-9) << model.cables()[r.cable].name;
    EXPECT_NEAR(r.tension_after, r.tension_before, 1e-7) << model.cables()[r.cable].name;
  }
  EXPECT_LT(report.all.tool_displacement, 1e-9);
}

TEST(StaticsReversal, EachReversalIsTheInverseWithThatCableReversedAndTipCablesMoveTheToolMost) {
  // Against independent cold solves; at C-c with the tool the body joints rest on their
  // interlocks, so a body cable's reversal moves nothing, while a tip cable's moves the tool by
  // tenths of a millimetre (0.4 mm; 1.3 mm with the rods over the pitch: docs/planning.md); a
  // pulled driver needs less tension paid out.
  const auto& model = default_robot();
  const auto cc = kinematics::cc_configuration(model, 0.56414);
  Load load;
  load.payload_mass = 0.125;
  const auto dirs = uniform_directions(model, FrictionDirection::Pulling);
  const auto report = friction_reversals(model, cc, load, dirs);
  ASSERT_TRUE(report.base.is_converged()) << report.base.brief_report();
  kinematics::KinematicsResult base, kin;
  kinematics::forward(model, report.base.joint_angles, base);
  double body_most = 0.0, tip_most = 0.0;
  for (const auto& r : report.cables) {
    const auto& cable = model.cables()[r.cable];
    ASSERT_TRUE(r.is_converged()) << cable.name << ": " << r.message;
    auto d = dirs;
    d[r.cable] = FrictionDirection::Releasing;
    const auto alone = solve_inverse(model, cc, load, d);
    ASSERT_TRUE(alone.is_converged()) << alone.brief_report();
    kinematics::forward(model, alone.joint_angles, kin);
    EXPECT_NEAR(r.tool_displacement, (kin.X_WT.translation() - base.X_WT.translation()).norm(), 1e-7) << cable.name;
    EXPECT_NEAR(r.tension_after, alone.tensions[r.cable], 1e-6) << cable.name;
    if (r.tension_before > cable.pretension + 1.0) {
      EXPECT_LT(r.tension_after, r.tension_before) << cable.name;
    }
    double& most = model.sections()[cable.section].dof == 1 ? body_most : tip_most;
    most = std::max(most, r.tool_displacement);
  }
  EXPECT_GT(tip_most, 0.3e-3);
  EXPECT_GT(tip_most, 10 * body_most);
  EXPECT_EQ(model.sections()[model.cables()[report.cables[report.largest()].cable].section].dof, 2);
}

TEST(StaticsInverse, NonConvergenceIsAStatusNotAResult) {
  const auto& model = default_robot();
  Options o;
  o.max_iterations = 1;
  const auto r = solve_inverse(model, kinematics::cc_configuration(model, 0.56414), {},
                               uniform_directions(model, FrictionDirection::Pulling), o);
  EXPECT_FALSE(r.is_converged());
  EXPECT_THAT(r.brief_report(), testing::HasSubstr("not converged"));
}

TEST(StaticsInverse, WarmStartFromANearbySolutionConverges) {
  const auto& model = default_robot();
  Load load;
  load.payload_mass = 0.125;
  const auto dirs = uniform_directions(model, FrictionDirection::Pulling);
  auto c = kinematics::cc_configuration(model, 0.56414);
  const auto first = solve_inverse(model, c, load, dirs);
  ASSERT_EQ(first.status, Status::Converged);
  for (int s = 1; s < model.section_count(); ++s) c[s].theta += deg_to_rad(model.sections()[s].dof == 1 ? -1 : 1);
  const auto cold = solve_inverse(model, c, load, dirs);
  const auto warm = solve_inverse(model, c, load, dirs, {}, &first);
  ASSERT_EQ(warm.status, Status::Converged) << warm.brief_report();
  EXPECT_LE(warm.iterations, cold.iterations);
  EXPECT_LT((warm.joint_angles - cold.joint_angles).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(StaticsInverse, SumSensitivityMatchesCentralDifferences) {
  // ∂q/∂(section sums) at the C-c shape with the tool against central differences of warm solves,
  // for every sum whose ± solves keep the solution's active set (the derivative is that set's).
  const auto& model = default_robot();
  Load load;
  load.payload_mass = 0.125;
  const auto dirs = uniform_directions(model, FrictionDirection::Pulling);
  const auto c = kinematics::cc_configuration(model, 0.56414);
  Options options;
  options.sum_sensitivity = true;
  const auto base = solve_inverse(model, c, load, dirs, options);
  ASSERT_EQ(base.status, Status::Converged) << base.brief_report();
  ASSERT_EQ(base.sum_sensitivity.rows(), model.coordinate_count());
  ASSERT_EQ(base.sum_sensitivity.cols(), model.dof());
  int column = 0, checked = 0;
  constexpr double h = 1e-5;
  for (int s = 0; s < model.section_count(); ++s) {
    const auto& sec = model.sections()[s];
    for (int d = 0; d < sec.dof; ++d, ++column) {
      auto shifted = [&](double delta) {
        SectionConfiguration cc = c;
        if (sec.dof == 1) {
          cc[s].theta += delta;
        } else {
          double tx = cc[s].theta * std::cos(cc[s].phi), ty = cc[s].theta * std::sin(cc[s].phi);
          (d == 0 ? tx : ty) += delta;
          cc[s].theta = std::hypot(tx, ty);
          cc[s].phi = std::atan2(ty, tx);
          if (cc[s].phi < 0) cc[s].phi += 2 * units::kPi;
        }
        return solve_inverse(model, cc, load, dirs, {}, &base);
      };
      // The sums are linear constraints: this column moves its own sum by 1 and every other by 0.
      for (int s2 = 0; s2 < model.section_count(); ++s2) {
        const auto sums = kinematics::section_sums(model, base.sum_sensitivity.col(column), s2);
        const bool own = s2 == s;
        const double towards_y = own && (sec.dof == 1 || d == 1) ? 1.0 : 0.0;
        const double towards_x = own && sec.dof == 2 && d == 0 ? 1.0 : 0.0;
        EXPECT_NEAR(sums.towards_y, towards_y, 1e-9) << "column " << column << ", section " << s2 + 1;
        EXPECT_NEAR(sums.towards_x, towards_x, 1e-9) << "column " << column << ", section " << s2 + 1;
      }
      // Section 1 holds the c-turn on its interlocks: no two-sided difference there.
      if (s == 0) continue;
      const auto plus = shifted(h), minus = shifted(-h);
      ASSERT_TRUE(plus.is_converged() && minus.is_converged()) << "section " << s + 1;
      if (plus.at_limit != base.at_limit || minus.at_limit != base.at_limit) continue;
      const VectorX fd = (plus.joint_angles - minus.joint_angles) / (2 * h);
      EXPECT_LT((fd - base.sum_sensitivity.col(column)).cwiseAbs().maxCoeff(), 2e-3) << "section " << s + 1 << " sum " << d;
      ++checked;
    }
  }
  EXPECT_GE(checked, model.dof() / 2);
  // Without the option there is none.
  EXPECT_EQ(solve_inverse(model, c, load, dirs).sum_sensitivity.size(), 0);
}

// The C-c shape with the tool and a warm start from its solution 1° away in every section, as a
// control loop would call the forward solves.
struct NearbyCase {
  Load load;
  std::vector<FrictionDirection> dirs;
  StaticsResult target, nearby;
};
NearbyCase cc_nearby_case() {
  const auto& model = default_robot();
  NearbyCase n;
  n.load.payload_mass = 0.125;
  n.dirs = uniform_directions(model, FrictionDirection::Pulling);
  auto c = kinematics::cc_configuration(model, 0.56414);
  n.target = solve_inverse(model, c, n.load, n.dirs);
  for (int s = 1; s < model.section_count(); ++s) c[s].theta += deg_to_rad(model.sections()[s].dof == 1 ? -1 : 1);
  n.nearby = solve_inverse(model, c, n.load, n.dirs);
  return n;
}

TEST(StaticsForward, DisplacementControlWarmStartedFromANearbySolutionReturnsTheInverse) {
  const auto& model = default_robot();
  const auto n = cc_nearby_case();
  ASSERT_EQ(n.target.status, Status::Converged);
  ASSERT_EQ(n.nearby.status, Status::Converged);
  const auto warm = solve_forward_displacement(model, n.target.displacements, n.load, n.dirs, n.nearby);
  ASSERT_EQ(warm.status, Status::Converged) << warm.brief_report();
  EXPECT_LT((warm.joint_angles - n.target.joint_angles).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((warm.tensions - n.target.tensions).cwiseAbs().maxCoeff(), 1e-4);
  // Starting from the nearby tensions as well as its angles is what makes it a warm start: the
  // angles alone (tensions from the stretch there) take more Newton steps to the same answer.
  const auto angles_only =
      solve_forward_displacement(model, n.target.displacements, n.load, n.dirs, n.nearby.joint_angles);
  ASSERT_EQ(angles_only.status, Status::Converged) << angles_only.brief_report();
  EXPECT_LT((angles_only.joint_angles - n.target.joint_angles).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT(warm.iterations, angles_only.iterations);
}

TEST(StaticsForward, TensionControlFromStraightReachesAnEquilibriumByContinuation) {
  const auto& model = default_robot();
  const auto n = cc_nearby_case();
  ASSERT_EQ(n.target.status, Status::Converged);
  const VectorX straight = VectorX::Zero(model.coordinate_count());
  const auto r = solve_forward_tension(model, n.target.tensions, n.load, n.dirs, straight);
  ASSERT_TRUE(r.is_converged()) << r.brief_report();
  EXPECT_LE(r.residual, 1e-9);
  // An equilibrium: started there, the solve stays (the one the continuation reaches, which under
  // tension control need not be the inverse's).
  const auto again = solve_forward_tension(model, n.target.tensions, n.load, n.dirs, r.joint_angles);
  ASSERT_TRUE(again.is_converged()) << again.brief_report();
  EXPECT_LT((again.joint_angles - r.joint_angles).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace slender::statics
