#include "slender/kinematics/forward_kinematics.hpp"

#include <cmath>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/units.hpp"
#include "slender/kinematics/configuration.hpp"
#include "test_support.hpp"

namespace slender::kinematics {
namespace {

using test::default_robot;
using test::tdcr_robot;
using units::deg_to_rad;

// Random joint coordinates within every joint's limits (continuous joints within ±limit_rad).
VectorX random_joints(const model::RobotModel& model, std::mt19937& rng, double limit_rad = 0.3) {
  VectorX q(model.coordinate_count());
  for (const auto& j : model.joints()) {
    const double lo = std::isfinite(j.lower) ? j.lower : -limit_rad;
    const double hi = std::isfinite(j.upper) ? j.upper : limit_rad;
    std::uniform_real_distribution<double> u(lo, hi);
    for (int k = 0; k < j.dof; ++k) q[j.coordinate + k] = u(rng);
  }
  return q;
}

TEST(ForwardKinematics, StraightRobotToolAtFullLength) {
  const auto& model = default_robot();
  const VectorX q = VectorX::Zero(model.coordinate_count());
  const auto kin = forward(model, q);
  ASSERT_EQ(kin.X_WD.size(), 111u);
  const Isometry3 X_BT = model.X_WB().inverse() * kin.X_WT;
  EXPECT_NEAR((X_BT.translation() - Vector3(0, 0, 0.715)).norm(), 0.0, 1e-12);
  // The default base hangs the arm down: R_X(180°).
  EXPECT_NEAR((kin.X_WT.translation() - Vector3(0, 0, -0.715)).norm(), 0.0, 1e-12);
}

TEST(ForwardKinematics, BentSectionLiesOnCircleOfRadiusLengthOverTheta) {
  const auto& model = default_robot();
  for (double theta_deg : {-10.0, 20.0, 60.0, 90.0}) {
    SectionConfiguration c = straight_configuration(model);
    c[0].theta = deg_to_rad(theta_deg);
    const auto kin = forward(model, joints_from_sections(model, c));
    const double radius = 0.055 / std::abs(c[0].theta);
    // Bending towards +y (or −y for negative θ): the centre is at (0, ±R, 0) in the base frame.
    const Vector3 centre(0, theta_deg > 0 ? radius : -radius, 0);
    for (int i = 0; i <= 8; ++i) {
      const Vector3 p_B = model.X_WB().inverse() * kin.X_WD[i].translation();
      EXPECT_NEAR((p_B - centre).norm(), radius, 1e-12) << "disk " << i << " at θ = " << theta_deg;
      EXPECT_NEAR(p_B.x(), 0.0, 1e-15);
    }
  }
}

TEST(ForwardKinematics, PlanarBodyConfigurationStaysInBendingPlane) {
  const auto& model = default_robot();
  std::mt19937 rng(7);
  VectorX q = random_joints(model, rng);
  for (const auto& j : model.joints())
    if (j.section >= 10) q[j.coordinate] = 0.0;  // tip straight
  const auto kin = forward(model, q);
  for (const auto& X : kin.X_WD) {
    const Isometry3 X_BD = model.X_WB().inverse() * X;
    EXPECT_NEAR(X_BD.translation().x(), 0.0, 1e-15);
    EXPECT_NEAR(X_BD.linear()(0, 2), 0.0, 1e-15);
  }
}

// An independent planar chain of arcs in the y–z plane, for the C-c shape (all bends in the plane).
Vector3 planar_chain_tip(const model::RobotModel& model, const VectorX& q) {
  double heading = 0, y = 0, z = 0;
  for (const auto& j : model.joints()) {
    // The y-bending joints of the tip are straight here (cos 270° = 0) but still add their length.
    if (j.axis == model::JointAxis::Y) {
      EXPECT_NEAR(q[j.coordinate], 0.0, 1e-12);
    }
    const double d = j.axis == model::JointAxis::Y ? 0.0 : q[j.coordinate], l = j.segment_length;
    const double along = std::abs(d) < 1e-12 ? l : l * std::sin(d) / d;
    const double side = std::abs(d) < 1e-12 ? 0 : l * (1 - std::cos(d)) / d;
    y += along * std::sin(heading) + side * std::cos(heading);
    z += along * std::cos(heading) - side * std::sin(heading);
    heading += d;
  }
  return {0, y, z};
}

TEST(ForwardKinematics, CcConfigurationPinned) {
  const auto& model = default_robot();
  const auto c = cc_configuration(model, 0.56414);
  EXPECT_DOUBLE_EQ(c[0].theta, deg_to_rad(90));
  EXPECT_NEAR(units::rad_to_deg(c[1].theta), -5.586, 1e-3);
  EXPECT_NEAR(units::rad_to_deg(c[12].phi), 270.0, 1e-12);
  const VectorX q = joints_from_sections(model, c);
  const auto kin = forward(model, q);
  const Vector3 p_BT = model.X_WB().inverse() * kin.X_WT.translation();
  EXPECT_NEAR((p_BT - planar_chain_tip(model, q)).norm(), 0.0, 1e-12);
  // Pinned: the tool of the C-c shape in the base frame [m].
  EXPECT_NEAR(p_BT.x(), 0.0, 1e-12);
  EXPECT_NEAR(p_BT.y(), 0.555112352948, 1e-9);
  EXPECT_NEAR(p_BT.z(), 0.378594425401, 1e-9);
}

TEST(ForwardKinematics, TipSectionAt45DegreesMatchesTheNotes) {
  // model-notes §1: (90°, 45°) gives about 89.6° towards 49.5°, with 9° of twist.
  const auto& model = default_robot();
  SectionConfiguration c = straight_configuration(model);
  c[10] = {deg_to_rad(90), deg_to_rad(45)};
  const auto kin = forward(model, joints_from_sections(model, c));
  const auto& sec = model.sections()[10];
  const Isometry3 X = kin.X_WD[sec.first_joint].inverse() * kin.X_WD[sec.first_joint + sec.joint_count];
  const Vector3 z = X.linear().col(2);
  EXPECT_NEAR(units::rad_to_deg(std::acos(z.z())), 89.6, 0.1);
  EXPECT_NEAR(units::rad_to_deg(std::atan2(z.y(), z.x())), 49.5, 0.1);
}

// Central differences of the tool pose; the angular part from log(R(q+h)·R(q−h)ᵀ)/2h.
Matrix6X numeric_tool_jacobian(const model::RobotModel& model, const VectorX& q, double h) {
  Matrix6X J(6, q.size());
  for (int i = 0; i < q.size(); ++i) {
    VectorX qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const auto kp = forward(model, qp), km = forward(model, qm);
    J.block<3, 1>(0, i) = (kp.X_WT.translation() - km.X_WT.translation()) / (2 * h);
    const Eigen::AngleAxisd aa(kp.X_WT.linear() * km.X_WT.linear().transpose());
    J.block<3, 1>(3, i) = aa.axis() * aa.angle() / (2 * h);
  }
  return J;
}

void expect_tool_jacobian_matches(const model::RobotModel& model, const VectorX& q) {
  const auto kin = forward(model, q, true);
  const Matrix6X J_num = numeric_tool_jacobian(model, q, 1e-6);
  EXPECT_LT((kin.J_T_q - J_num).cwiseAbs().maxCoeff(), 1e-7) << "analytic vs numeric tool Jacobian";
}

TEST(ForwardKinematics, ToolJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3; ++trial) expect_tool_jacobian_matches(default_robot(), random_joints(default_robot(), rng));
  expect_tool_jacobian_matches(default_robot(), VectorX::Zero(default_robot().coordinate_count()));
}

TEST(ForwardKinematics, ContinuousToolJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 3; ++trial) expect_tool_jacobian_matches(tdcr_robot(), random_joints(tdcr_robot(), rng));
  // Tiny bends exercise the series branch of the arc coefficients.
  expect_tool_jacobian_matches(tdcr_robot(), random_joints(tdcr_robot(), rng, 1e-3));
}

TEST(ForwardKinematics, JointStepMatchesRodriguesOnBothSidesOfTheSeriesThreshold) {
  // Below |β| = 1e-2 the step uses series; both branches must match the closed forms.
  for (double theta : {0.0099, 0.0101, 0.3}) {
    const double dir = 0.7;
    const Eigen::Vector2d beta = theta * Eigen::Vector2d(std::cos(dir), std::sin(dir));
    JointStep step;
    joint_step(0.01, beta, step);
    const Matrix3 R = Eigen::AngleAxisd(theta, Vector3(-std::sin(dir), std::cos(dir), 0)).toRotationMatrix();
    const Vector3 P = 0.01 / theta * Vector3((1 - std::cos(theta)) * std::cos(dir), (1 - std::cos(theta)) * std::sin(dir),
                                             std::sin(theta));
    EXPECT_NEAR((step.R - R).norm(), 0.0, 1e-14) << theta;
    EXPECT_NEAR((step.P - P).norm(), 0.0, 1e-16) << theta;
  }
}

TEST(Configuration, SectionsRoundTripThroughJoints) {
  const auto& model = default_robot();
  SectionConfiguration c = straight_configuration(model);
  for (int s = 0; s < 10; ++s) c[s].theta = deg_to_rad(-8.0 + 9.0 * s);
  c[10] = {deg_to_rad(30), deg_to_rad(45)};
  c[11] = {deg_to_rad(60), deg_to_rad(200)};
  c[12] = {deg_to_rad(10), deg_to_rad(300)};
  const auto back = sections_from_joints(model, joints_from_sections(model, c));
  for (int s = 0; s < model.section_count(); ++s) {
    EXPECT_NEAR(back[s].theta, c[s].theta, 1e-12) << "section " << s + 1;
    if (model.sections()[s].dof == 2) {
      EXPECT_NEAR(back[s].phi, c[s].phi, 1e-12) << "section " << s + 1;
    }
  }
}

TEST(Configuration, BeyondInterlockIsRefusedWithSectionAndJoint) {
  const auto& model = default_robot();
  SectionConfiguration c = straight_configuration(model);
  c[2].theta = deg_to_rad(95);
  EXPECT_THAT([&] { joints_from_sections(model, c); },
              testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("section 3, joint 1")));
  c[2].theta = deg_to_rad(-11);
  EXPECT_THAT([&] { joints_from_sections(model, c); },
              testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("beyond its interlock")));
  // Clamping happens only when asked for.
  const VectorX q = joints_from_sections(model, c, /*clamp=*/true);
  EXPECT_DOUBLE_EQ(q[model.sections()[2].first_joint], -deg_to_rad(1.25));
  // A tip section is limited per plane: 95° towards +x passes 5 × 18°.
  c = straight_configuration(model);
  c[12] = {deg_to_rad(95), 0};
  EXPECT_THAT([&] { joints_from_sections(model, c); },
              testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("section 13, joint 1")));
  c[12] = {deg_to_rad(-5), 0};
  EXPECT_THAT([&] { joints_from_sections(model, c); },
              testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("must be ≥ 0")));
}

TEST(Configuration, ExactInterlockIsAccepted) {
  const auto& model = default_robot();
  SectionConfiguration c = straight_configuration(model);
  c[0].theta = deg_to_rad(90);
  c[1].theta = deg_to_rad(-10);
  const VectorX q = joints_from_sections(model, c);
  EXPECT_EQ(q[0], model.joints()[0].upper);
  EXPECT_EQ(q[model.sections()[1].first_joint], model.joints()[8].lower);
}

TEST(Configuration, FirstBeyondLimitNamesWhatCheckJointLimitsThrows) {
  const auto& model = default_robot();
  SectionConfiguration c = straight_configuration(model);
  EXPECT_FALSE(first_beyond_limit(model, c).has_value());
  EXPECT_FALSE(first_beyond_limit(model, joints_from_sections(model, c)).has_value());
  c[2].theta = deg_to_rad(95);
  const auto beyond = first_beyond_limit(model, c);
  ASSERT_TRUE(beyond.has_value());
  const int joint = model.sections()[2].first_joint;
  EXPECT_EQ(beyond->section, 2);
  EXPECT_EQ(beyond->joint, joint);
  EXPECT_EQ(beyond->coordinate, model.joints()[joint].coordinate);
  EXPECT_THAT(beyond->message, testing::HasSubstr("section 3, joint 1: angle"));
  EXPECT_THAT([&] { joints_from_sections(model, c); }, testing::ThrowsMessage<InvalidArgument>(testing::StrEq(beyond->message)));
  // The joint form: the same message as check_joint_limits, the first coordinate outside.
  VectorX q = joints_from_sections(model, straight_configuration(model));
  q[5] = std::nan("");
  q[7] = 1.0;
  const auto not_finite = first_beyond_limit(model, q);
  ASSERT_TRUE(not_finite.has_value());
  EXPECT_EQ(not_finite->coordinate, 5);
  EXPECT_THAT([&] { check_joint_limits(model, q); }, testing::ThrowsMessage<InvalidArgument>(testing::StrEq(not_finite->message)));
}

TEST(Configuration, CcConfigurationErrorIsWhatCcConfigurationThrows) {
  const auto& model = default_robot();
  EXPECT_FALSE(cc_configuration_error(model, 0.2).has_value());
  const auto error = cc_configuration_error(model, -1.0);
  ASSERT_TRUE(error.has_value());
  EXPECT_THAT([&] { cc_configuration(model, -1.0); }, testing::ThrowsMessage<InvalidArgument>(testing::StrEq(*error)));
}

}  // namespace
}  // namespace slender::kinematics
