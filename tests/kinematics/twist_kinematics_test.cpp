// The twist coordinate of continuous-backbone joints (issue 17): the step, the frames, the tool and
// cable Jacobians against finite differences, and the robot's coordinate list.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "slender/core/units.hpp"
#include "slender/kinematics/cable_kinematics.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "test_support.hpp"

namespace slender::kinematics {
namespace {

using test::default_robot;
using test::tdcr_robot;

Matrix3 rotation_exp(const Vector3& omega) {
  const double angle = omega.norm();
  return angle == 0 ? Matrix3::Identity() : Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix();
}

// Every coordinate uniform in ±limit (the TDCR has no limits), so that twists are non-zero too.
VectorX random_coordinates(const model::RobotModel& model, std::mt19937& rng, double limit) {
  std::uniform_real_distribution<double> u(-limit, limit);
  VectorX q(model.coordinate_count());
  for (Eigen::Index c = 0; c < q.size(); ++c) q[c] = u(rng);
  return q;
}

TEST(TwistKinematics, TheTdcrHasThreeCoordinatesPerJointNamedBendXBendYTwist) {
  const auto& model = tdcr_robot();
  ASSERT_EQ(model.joint_count(), 20);
  EXPECT_EQ(model.coordinate_count(), 60);
  EXPECT_TRUE(model.has_twist());
  EXPECT_EQ(model.dof(), 4);  // the section configuration is still (θ, φ) per section
  const auto names = coordinate_names(model);
  EXPECT_EQ(names[0], "s1j1.bend_x");
  EXPECT_EQ(names[1], "s1j1.bend_y");
  EXPECT_EQ(names[2], "s1j1.twist");
  EXPECT_EQ(names[59], "s2j10.twist");
  for (const auto& j : model.joints()) {
    EXPECT_TRUE(j.twists);
    EXPECT_EQ(j.dof, 3);
    // G = E/(2(1 + ν)), ν = 0.3 by default; J = 2I = π d⁴/32 for the one rod; Δℓ = 20 mm.
    const double G = 54e9 / (2 * 1.3), J = units::kPi * std::pow(1.4e-3, 4) / 32;
    EXPECT_NEAR(j.torsional_stiffness, G * J / 0.02, 1e-12 * j.torsional_stiffness);
    EXPECT_EQ(j.stiffness_of(2), j.torsional_stiffness);
    EXPECT_EQ(j.stiffness_of(0), j.stiffness);
    EXPECT_FALSE(std::isfinite(j.lower_of(2)));
  }
}

TEST(TwistKinematics, ThePapersJointsHaveNoTwist) {
  const auto& model = default_robot();
  EXPECT_FALSE(model.has_twist());
  EXPECT_FALSE(has_multi_coordinate_joints(model));
  EXPECT_EQ(model.coordinate_count(), model.joint_count());
  EXPECT_EQ(coordinate_name(model, 0), "s1j1");
}

TEST(TwistKinematics, AStraightPieceTwistedByPsiIsRzOfPsiWithItsOriginOnTheAxis) {
  JointStep step;
  joint_step(0.02, Eigen::Vector2d::Zero(), 0.3, step);
  EXPECT_NEAR((step.R - Eigen::AngleAxisd(0.3, Vector3::UnitZ()).toRotationMatrix()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((step.P - Vector3(0, 0, 0.02)).norm(), 0.0, 1e-18);
  EXPECT_NEAR((step.omega_dtwist - Vector3::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(step.dP_dtwist.norm(), 0.0, 1e-18);
}

TEST(TwistKinematics, TheSplitStepAgreesWithTheConstantStrainPieceToSecondOrder) {
  // R = R_z(ψ/2)·R_arc(β)·R_z(ψ/2) against exp([(−β_y, β_x, ψ)]×): the difference is third order
  // in the angles, so halving them divides it by about 8.
  double previous = 0;
  for (double scale : {0.2, 0.1, 0.05}) {
    const Eigen::Vector2d beta = scale * Eigen::Vector2d(0.8, -0.5);
    const double psi = scale * 0.6;
    JointStep step;
    joint_step(0.02, beta, psi, step);
    const double error = (step.R - rotation_exp(Vector3(-beta.y(), beta.x(), psi))).norm();
    if (previous > 0) {
      EXPECT_NEAR(previous / error, 8.0, 0.5) << scale;
    }
    previous = error;
  }
}

TEST(TwistKinematics, TheStepsDerivativesMatchFiniteDifferences) {
  const Eigen::Vector2d beta(0.21, -0.13);
  const double psi = 0.17, h = 1e-6, L = 0.02;
  JointStep step, plus, minus;
  joint_step(L, beta, psi, step);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d db = k < 2 ? Eigen::Vector2d(k == 0 ? h : 0, k == 1 ? h : 0) : Eigen::Vector2d::Zero();
    const double dt = k == 2 ? h : 0;
    joint_step(L, beta + db, psi + dt, plus);
    joint_step(L, beta - db, psi - dt, minus);
    const Vector3 dP = (plus.P - minus.P) / (2 * h);
    const Eigen::AngleAxisd turn(plus.R * minus.R.transpose());
    const Vector3 omega = turn.axis() * turn.angle() / (2 * h);
    const Vector3 dP_analytic = k < 2 ? Vector3(step.dP_dbeta.col(k)) : step.dP_dtwist;
    const Vector3 omega_analytic = k < 2 ? Vector3(step.omega_dbeta.col(k)) : step.omega_dtwist;
    EXPECT_NEAR((dP - dP_analytic).norm(), 0.0, 1e-11) << "∂P/∂q_" << k;
    EXPECT_NEAR((omega - omega_analytic).norm(), 0.0, 1e-9) << "ω per q_" << k;
  }
}

TEST(TwistKinematics, ToolJacobianOfTwistsMatchesFiniteDifferences) {
  const auto& model = tdcr_robot();
  std::mt19937 rng(17);
  const double h = 1e-6;
  for (double limit : {0.1, 1e-3}) {  // 1e-3: the arc's series branch
    const VectorX q = random_coordinates(model, rng, limit);
    const auto kin = forward(model, q, true);
    for (const auto& j : model.joints()) {
      const int c = j.coordinate + model::Joint::kTwist;
      VectorX qp = q, qm = q;
      qp[c] += h;
      qm[c] -= h;
      const auto kp = forward(model, qp), km = forward(model, qm);
      const Vector3 v = (kp.X_WT.translation() - km.X_WT.translation()) / (2 * h);
      const Eigen::AngleAxisd turn(kp.X_WT.linear() * km.X_WT.linear().transpose());
      const Vector3 w = turn.axis() * turn.angle() / (2 * h);
      EXPECT_NEAR((kin.J_T_q.block<3, 1>(0, c) - v).norm(), 0.0, 1e-9) << coordinate_name(model, c);
      EXPECT_NEAR((kin.J_T_q.block<3, 1>(3, c) - w).norm(), 0.0, 1e-8) << coordinate_name(model, c);
    }
  }
}

TEST(TwistKinematics, CableJacobianOfTwistsMatchesFiniteDifferences) {
  const auto& model = tdcr_robot();
  std::mt19937 rng(18);
  const VectorX q = random_coordinates(model, rng, 0.1);
  const MatrixX J = cable_jacobian(model, q);
  const double h = 1e-6;
  for (int c = 0; c < model.coordinate_count(); ++c) {
    VectorX qp = q, qm = q;
    qp[c] += h;
    qm[c] -= h;
    const VectorX numeric = (cable_length_changes(model, qp) - cable_length_changes(model, qm)) / (2 * h);
    EXPECT_NEAR((J.col(c) - numeric).cwiseAbs().maxCoeff(), 0.0, 1e-10) << coordinate_name(model, c);
  }
}

TEST(TwistKinematics, TwistingAStraightPieceLengthensEveryCableThroughItAsAHelix) {
  // Straight, a twist ψ of one joint turns its distal hole by ψ: the chord between holes at pitch
  // radius r is √(Δℓ² + (2r·sin(ψ/2))²).
  const auto& model = tdcr_robot();
  VectorX q = VectorX::Zero(model.coordinate_count());
  const double psi = 0.05, r = 0.010, L = 0.02;
  q[model.joints()[3].coordinate + model::Joint::kTwist] = psi;
  const VectorX dL = cable_length_changes(model, q);
  const double chord = std::hypot(L, 2 * r * std::sin(psi / 2));
  for (int k = 0; k < model.cable_count(); ++k) EXPECT_NEAR(dL[k], chord - L, 1e-15) << model.cables()[k].name;
  // A joint of section 2 moves only the cables that pass it: section 2's.
  VectorX q2 = VectorX::Zero(model.coordinate_count());
  q2[model.joints()[14].coordinate + model::Joint::kTwist] = psi;
  const VectorX dL2 = cable_length_changes(model, q2);
  for (int k = 0; k < model.cable_count(); ++k)
    EXPECT_NEAR(dL2[k], model.cables()[k].section == 1 ? chord - L : 0.0, 1e-15) << model.cables()[k].name;
}

TEST(TwistKinematics, TheEvenSplitLeavesTwistAtZeroAndSectionsIgnoreIt) {
  const auto& model = tdcr_robot();
  SectionConfiguration c = straight_configuration(model);
  c[0] = {0.5, 1.0};
  c[1] = {0.3, 4.0};
  VectorX q = joints_from_sections(model, c);
  for (const auto& j : model.joints()) EXPECT_EQ(q[j.coordinate + model::Joint::kTwist], 0.0);
  for (const auto& j : model.joints()) q[j.coordinate + model::Joint::kTwist] = 0.01;
  const auto back = sections_from_joints(model, q);
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(back[s].theta, c[s].theta, 1e-14);
    EXPECT_NEAR(back[s].phi, c[s].phi, 1e-14);
    EXPECT_NEAR(section_twist(model, q, s), 0.1, 1e-15);
  }
}

}  // namespace
}  // namespace slender::kinematics
