// The statics of a continuous backbone that twists (issue 17): the closed form of a straight rod
// under a pure tip torque, the equilibrium of a bent robot under an out-of-plane tip force against
// an independent minimisation of its potential energy, and the torsion-rigid variant.
#include <cmath>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "slender/core/units.hpp"
#include "slender/kinematics/cable_kinematics.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/statics/solvers.hpp"
#include "statics_test_support.hpp"

namespace slender::statics {
namespace {

using test::tdcr_robot;

model::RobotModel torsion_rigid(const model::RobotModel& base) {
  return test::variant(
      [](model::RobotDescription& d) {
        for (auto& s : d.sections) s.backbone.torsion = model::Torsion::Rigid;
      },
      base);
}

std::vector<FrictionDirection> frictionless(const model::RobotModel& model) {
  return uniform_directions(model, FrictionDirection::None);
}

Options tight() {
  Options o;
  o.stability = StabilityCheck::None;
  return o;
}

// GJ of the TDCR's rod: G = E/(2(1 + ν)), J = π d⁴/32.
double tdcr_GJ() { return 54e9 / (2 * 1.3) * units::kPi * std::pow(1.4e-3, 4) / 32; }

TEST(TwistStatics, AStraightRodUnderAPureTipTorqueTwistsByTauLOverGJ) {
  const auto& model = tdcr_robot();
  const double tau = 1e-3;  // N·m about the straight rod's axis, +z in W
  Load load;
  load.tool_moment_W = Vector3(0, 0, tau);
  const VectorX T = VectorX::Zero(model.cable_count());
  const auto r = solve_forward_tension(model, T, load, frictionless(model), VectorX::Zero(model.coordinate_count()),
                                       tight());
  ASSERT_TRUE(r.is_converged()) << r.message;
  const double expected = tau * model.total_length() / tdcr_GJ();
  const double twist = kinematics::section_twist(model, r.joint_angles, 0) + kinematics::section_twist(model, r.joint_angles, 1);
  EXPECT_NEAR(twist, expected, 1e-9);
  // Each piece carries the whole torque: ψ = τ·Δℓ/GJ, and the rod stays straight.
  for (const auto& j : model.joints()) {
    EXPECT_NEAR(r.joint_angles[j.coordinate + model::Joint::kTwist], tau * j.segment_length / tdcr_GJ(), 1e-10);
    EXPECT_NEAR(r.joint_angles[j.coordinate], 0.0, 1e-12);
    EXPECT_NEAR(r.joint_angles[j.coordinate + 1], 0.0, 1e-12);
  }
  const Eigen::AngleAxisd turn(r.X_WT.linear());
  EXPECT_NEAR(turn.angle(), expected, 1e-9);
  EXPECT_NEAR((turn.axis() - Vector3::UnitZ()).norm(), 0.0, 1e-9);
  EXPECT_NEAR((r.X_WT.translation() - Vector3(0, 0, 0.4)).norm(), 0.0, 1e-12);
}

TEST(TwistStatics, ATorsionRigidRodCarriesATipTorqueWithoutTurning) {
  const auto model = torsion_rigid(tdcr_robot());
  EXPECT_EQ(model.coordinate_count(), 40);
  EXPECT_FALSE(model.has_twist());
  Load load;
  load.tool_moment_W = Vector3(0, 0, 1e-3);
  const auto r = solve_forward_tension(model, VectorX::Zero(model.cable_count()), load, frictionless(model),
                                       VectorX::Zero(model.coordinate_count()), tight());
  ASSERT_TRUE(r.is_converged()) << r.message;
  EXPECT_NEAR(Eigen::AngleAxisd(r.X_WT.linear()).angle(), 0.0, 1e-12);
}

/// V(q) = ½ Σ K_c q_c² + Σ T_k ΔL_k(q) − F·p_T(q): the potential energy of the frictionless robot
/// under fixed tensions T and a fixed tip force F (the cables' and the force's work).
double potential_energy(const model::RobotModel& model, const VectorX& q, const VectorX& T, const Vector3& F) {
  double elastic = 0.0;
  for (int c = 0; c < model.coordinate_count(); ++c) {
    const model::Joint& j = model.joints()[model.joint_of_coordinate(c)];
    elastic += 0.5 * j.stiffness_of(model.index_in_joint(c)) * q[c] * q[c];
  }
  return elastic + T.dot(kinematics::cable_length_changes(model, q)) -
         F.dot(kinematics::forward(model, q).X_WT.translation());
}

/// The minimiser of V by Newton's method on central differences of V alone (gradient h = 1e-6,
/// Hessian from differences of that gradient, h = 1e-4): nothing of the statics' own derivatives.
VectorX minimise_energy(const model::RobotModel& model, const VectorX& T, const Vector3& F, VectorX q) {
  const int n = model.coordinate_count();
  auto gradient = [&](const VectorX& x) {
    VectorX g(n);
    const double h = 1e-6;
    for (int c = 0; c < n; ++c) {
      VectorX xp = x, xm = x;
      xp[c] += h;
      xm[c] -= h;
      g[c] = (potential_energy(model, xp, T, F) - potential_energy(model, xm, T, F)) / (2 * h);
    }
    return g;
  };
  MatrixX H(n, n);
  bool fresh_hessian = true;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const VectorX g = gradient(q);
    if (fresh_hessian) {
      const double h = 1e-4;
      for (int c = 0; c < n; ++c) {
        VectorX xp = q, xm = q;
        xp[c] += h;
        xm[c] -= h;
        H.col(c) = (gradient(xp) - gradient(xm)) / (2 * h);
      }
      H = 0.5 * (H + H.transpose()).eval();
    }
    VectorX step = -H.ldlt().solve(g);
    // Far from the minimum, no step of more than 0.1 rad in any coordinate.
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > 0.1) step *= 0.1 / largest;
    q += step;
    // Near the minimum the Hessian hardly changes: keep it (the iteration converges all the same).
    fresh_hessian = largest > 1e-6;
    if (largest < 1e-13) break;
  }
  return q;
}

TEST(TwistStatics, ABentRobotsTipUnderAnOutOfPlaneForceMovesAsTheEnergysMinimiserDoes) {
  const auto& model = tdcr_robot();
  // Segment 1 bent towards +y, segment 2 towards −30°: a spatial shape.
  VectorX T = VectorX::Zero(model.cable_count());
  T[model.find_cable("seg1t0")] = 2.0;
  T[model.find_cable("seg2t1")] = 1.0;
  const Vector3 F(0.05, 0.0, 0.0);  // out of segment 1's bending plane (y–z)
  Load unloaded, loaded;
  loaded.tool_force_W = F;
  const VectorX q0 = VectorX::Zero(model.coordinate_count());
  const auto r0 = solve_forward_tension(model, T, unloaded, frictionless(model), q0, tight());
  const auto r1 = solve_forward_tension(model, T, loaded, frictionless(model), r0.joint_angles, tight());
  ASSERT_TRUE(r0.is_converged()) << r0.message;
  ASSERT_TRUE(r1.is_converged()) << r1.message;

  const VectorX e0 = minimise_energy(model, T, Vector3::Zero(), q0);
  const VectorX e1 = minimise_energy(model, T, F, e0);
  const Vector3 tip_statics = r1.X_WT.translation() - r0.X_WT.translation();
  const Vector3 tip_energy =
      kinematics::forward(model, e1).X_WT.translation() - kinematics::forward(model, e0).X_WT.translation();
  EXPECT_GT(tip_statics.norm(), 1e-3);  // a real deflection: millimetres
  EXPECT_NEAR((tip_statics - tip_energy).norm(), 0.0, 1e-9);
  EXPECT_NEAR((r1.joint_angles - e1).cwiseAbs().maxCoeff(), 0.0, 1e-8);
  // The force twists the backbone, and the twist moves the tip.
  EXPECT_GT(std::abs(kinematics::section_twist(model, r1.joint_angles, 0) -
                     kinematics::section_twist(model, r0.joint_angles, 0)),
            1e-3);
  const auto rigid = torsion_rigid(model);
  const auto s0 = solve_forward_tension(rigid, T, unloaded, frictionless(rigid), VectorX::Zero(40), tight());
  const auto s1 = solve_forward_tension(rigid, T, loaded, frictionless(rigid), s0.joint_angles, tight());
  ASSERT_TRUE(s1.is_converged()) << s1.message;
  EXPECT_GT((tip_statics - (s1.X_WT.translation() - s0.X_WT.translation())).norm(), 1e-4);
}

TEST(TwistStatics, TheInverseStaticsHoldsASectionConfigurationUnderAnOutOfPlaneForceWithTwist) {
  const auto& model = tdcr_robot();
  kinematics::SectionConfiguration c = kinematics::straight_configuration(model);
  c[0] = {units::deg_to_rad(30), units::deg_to_rad(90)};
  c[1] = {units::deg_to_rad(20), units::deg_to_rad(330)};
  Load load;
  load.tool_force_W = Vector3(0.05, 0, 0);
  const auto r = solve_inverse(model, c, load, frictionless(model), tight());
  ASSERT_TRUE(r.is_converged()) << r.message;
  const auto held = kinematics::sections_from_joints(model, r.joint_angles);
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(held[s].theta, c[s].theta, 1e-9);
    EXPECT_NEAR(held[s].phi, c[s].phi, 1e-9);
  }
  EXPECT_GT(std::abs(kinematics::section_twist(model, r.joint_angles, 0)), 1e-3);
}

}  // namespace
}  // namespace slender::statics
