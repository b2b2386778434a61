// The statics of a continuous backbone that twists (issue 17): the closed form of a straight rod
// under a pure tip torque, the equilibrium of a bent robot under an out-of-plane tip force against
// an independent minimisation of its potential energy (twist_statics_long_test.cpp: minutes under
// the sanitizers), and the torsion-rigid variant.
#include <cmath>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "slender/core/units.hpp"
#include "slender/kinematics/cable_kinematics.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/statics/solvers.hpp"
#include "twist_test_support.hpp"

namespace slender::statics {
namespace {

using test::frictionless;
using test::tdcr_robot;
using test::tight;
using test::torsion_rigid;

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
