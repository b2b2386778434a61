// The URDF export read back by urdfdom's parser and turned into an Orocos KDL chain: its forward
// kinematics is the hinge chain's, and within the documented bound of the model's arc chain.
#include "slender/io/urdf.hpp"

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <urdf_parser/urdf_parser.h>

#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/kinematics/hinge_chain.hpp"
#include "test_support.hpp"

namespace slender::io {
namespace {

using test::default_robot;
using test::tdcr_robot;

KDL::Frame to_kdl(const urdf::Pose& pose) {
  return KDL::Frame(KDL::Rotation::Quaternion(pose.rotation.x, pose.rotation.y, pose.rotation.z, pose.rotation.w),
                    KDL::Vector(pose.position.x, pose.position.y, pose.position.z));
}

// The chain from the URDF's root to `tip`, one KDL segment per URDF joint (as a URDF reader
// does it: the joint's axis at its origin in the parent link's frame, the child at the origin).
KDL::Chain chain_to(const urdf::ModelInterface& urdf, const std::string& tip) {
  std::vector<urdf::JointConstSharedPtr> joints;
  for (auto link = urdf.getLink(tip); link && link->parent_joint; link = urdf.getLink(link->parent_joint->parent_link_name))
    joints.insert(joints.begin(), link->parent_joint);
  KDL::Chain chain;
  for (const auto& j : joints) {
    const KDL::Frame F = to_kdl(j->parent_to_joint_origin_transform);
    const bool moves = j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS;
    const KDL::Joint joint = moves ? KDL::Joint(j->name, F.p, F.M * KDL::Vector(j->axis.x, j->axis.y, j->axis.z), KDL::Joint::RotAxis)
                                   : KDL::Joint(j->name, KDL::Joint::None);
    chain.addSegment(KDL::Segment(j->child_link_name, joint, F));
  }
  return chain;
}

Isometry3 to_eigen(const KDL::Frame& F) {
  Isometry3 X = Isometry3::Identity();
  for (int r = 0; r < 3; ++r) {
    X.translation()[r] = F.p[r];
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = F.M(r, c);
  }
  return X;
}

VectorX random_shape(const model::RobotModel& model, std::mt19937& rng) {
  VectorX q(model.coordinate_count());
  for (const auto& j : model.joints()) {
    // A continuous piece within ±5°, as `export urdf --report` draws it.
    std::uniform_real_distribution<double> u(std::isfinite(j.lower) ? j.lower : -0.0873, std::isfinite(j.upper) ? j.upper : 0.0873);
    for (int k = 0; k < j.dof; ++k) q[j.coordinate + k] = u(rng);
  }
  return q;
}

TEST(Urdf, KdlFromTheParsedUrdfIsTheHingeChainAndNearTheArcChain) {
  for (const auto* model : {&default_robot(), &tdcr_robot()}) {
    const auto urdf = urdf::parseURDF(robot_to_urdf(*model));
    ASSERT_TRUE(urdf) << model->description().name << ": urdfdom refused the export";
    const KDL::Chain chain = chain_to(*urdf, "tool");
    ASSERT_EQ(static_cast<int>(chain.getNrOfJoints()), model->coordinate_count());
    KDL::ChainFkSolverPos_recursive fk(chain);
    std::mt19937 rng(3);
    for (int trial = 0; trial < 20; ++trial) {
      const VectorX q = random_shape(*model, rng);
      KDL::JntArray qk(chain.getNrOfJoints());
      for (int i = 0; i < q.size(); ++i) qk(i) = q[i];
      KDL::Frame F;
      ASSERT_GE(fk.JntToCart(qk, F), 0);
      const Isometry3 X_kdl = to_eigen(F);
      const auto hinge = kinematics::hinge_forward(*model, q);
      EXPECT_LT((X_kdl.translation() - hinge.X_WT.translation()).norm(), 1e-12) << model->description().name;
      EXPECT_LT((X_kdl.linear() - hinge.X_WT.linear()).norm(), 1e-12);
      // The model's own (arc) chain: within the bound docs/interop.md states for it (4 mm where
      // the pieces also twist: the hinge's bend-then-twist and the arc's split twist differ at
      // second order too).
      const auto arc = kinematics::forward(*model, q);
      EXPECT_LT((X_kdl.translation() - arc.X_WT.translation()).norm(), model->has_twist() ? 4e-3 : 2e-3)
          << model->description().name;
    }
  }
}

TEST(Urdf, JointsLimitsAndMassesAreTheModels) {
  const auto& model = default_robot();
  const auto urdf = urdf::parseURDF(robot_to_urdf(model));
  ASSERT_TRUE(urdf);
  int revolute = 0;
  for (const auto& [name, joint] : urdf->joints_) {
    if (joint->type != urdf::Joint::REVOLUTE) continue;
    ++revolute;
    ASSERT_TRUE(joint->limits) << name;
  }
  EXPECT_EQ(revolute, 110) << "the paper's robot: 110 one-DoF joints";
  // Section 1, joint 1: its interlocks; section 12 joint 1, a twin-pivot joint, likewise.
  const auto& j0 = model.joints()[0];
  const auto s1j1 = urdf->getJoint("s01_j01");
  ASSERT_TRUE(s1j1);
  EXPECT_DOUBLE_EQ(s1j1->limits->lower, j0.lower);
  EXPECT_DOUBLE_EQ(s1j1->limits->upper, j0.upper);
  EXPECT_GT(s1j1->limits->effort, 0.0);
  double mass = 0, disks = 0;
  for (const auto& [name, link] : urdf->links_)
    if (link->inertial) mass += link->inertial->mass;
  for (const auto& j : model.joints()) disks += j.disk_mass;
  disks += model.description().sections[0].disk.mass + model.tool_mass();
  EXPECT_NEAR(mass, disks, 1e-12);
}

TEST(Urdf, ContinuousPiecesAreTwoHingesAtOnePoint) {
  const auto& model = tdcr_robot();
  const auto urdf = urdf::parseURDF(robot_to_urdf(model));
  ASSERT_TRUE(urdf);
  const auto bx = urdf->getJoint("s01_j01_bx");
  const auto by = urdf->getJoint("s01_j01_by");
  ASSERT_TRUE(bx && by);
  EXPECT_EQ(by->parent_link_name, bx->child_link_name);
  EXPECT_DOUBLE_EQ(by->parent_to_joint_origin_transform.position.z, 0.0);
  // A twisting piece's third hinge, about +z at the same point, without limits.
  const auto tz = urdf->getJoint("s01_j01_tz");
  ASSERT_TRUE(tz);
  EXPECT_EQ(tz->parent_link_name, by->child_link_name);
  EXPECT_DOUBLE_EQ(tz->parent_to_joint_origin_transform.position.z, 0.0);
  EXPECT_DOUBLE_EQ(tz->axis.z, 1.0);
  EXPECT_EQ(tz->type, urdf::Joint::CONTINUOUS);
}

TEST(Urdf, RollPitchYawRebuildsTheRotation) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 100; ++i) {
    const Matrix3 R = (Eigen::AngleAxisd(u(rng), Vector3::UnitZ()) * Eigen::AngleAxisd(u(rng) / 2, Vector3::UnitY()) *
                       Eigen::AngleAxisd(u(rng), Vector3::UnitX())).toRotationMatrix();
    const Vector3 rpy = urdf_rpy(R);
    const Matrix3 back = (Eigen::AngleAxisd(rpy.z(), Vector3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vector3::UnitY()) *
                          Eigen::AngleAxisd(rpy.x(), Vector3::UnitX())).toRotationMatrix();
    EXPECT_LT((R - back).norm(), 1e-12);
  }
  // The default base, R_X(180°), and a pole.
  const Matrix3 pole = Eigen::AngleAxisd(std::numbers::pi / 2, Vector3::UnitY()).toRotationMatrix();
  const Vector3 rpy = urdf_rpy(pole);
  const Matrix3 back = (Eigen::AngleAxisd(rpy.z(), Vector3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vector3::UnitY()) *
                        Eigen::AngleAxisd(rpy.x(), Vector3::UnitX())).toRotationMatrix();
  EXPECT_LT((pole - back).norm(), 1e-12);
}

}  // namespace
}  // namespace slender::io
