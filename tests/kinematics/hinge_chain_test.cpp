#include "slender/kinematics/hinge_chain.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "test_support.hpp"

namespace slender::kinematics {
namespace {

using test::default_robot;
using test::tdcr_robot;

TEST(HingeChain, StraightIsTheArcChainsStraightArm) {
  for (const auto* model : {&default_robot(), &tdcr_robot()}) {
    const VectorX q = VectorX::Zero(model->coordinate_count());
    const auto arc = forward(*model, q);
    const auto hinge = hinge_forward(*model, q);
    ASSERT_EQ(hinge.X_WD.size(), arc.X_WD.size());
    for (size_t i = 0; i < arc.X_WD.size(); ++i)
      EXPECT_NEAR((arc.X_WD[i].matrix() - hinge.X_WD[i].matrix()).norm(), 0.0, 1e-14) << "disk " << i;
    EXPECT_NEAR((arc.X_WT.matrix() - hinge.X_WT.matrix()).norm(), 0.0, 1e-14);
  }
}

TEST(HingeChain, OneJointDiffersFromItsArcByTheClosedForm) {
  // Joint 0 alone bent by θ: the arc puts the distal disk at Δℓ·[0, (1−cos θ)/θ, sin θ/θ], the
  // hinge at Δℓ/2·[0, sin θ, 1 + cos θ] in the base disk's frame, with the same rotation.
  const auto& model = default_robot();
  const double theta = units::deg_to_rad(1.25);
  VectorX q = VectorX::Zero(model.coordinate_count());
  q[model.joints()[0].coordinate] = theta;
  const double dl = model.joints()[0].segment_length;
  const auto arc = forward(model, q);
  const auto hinge = hinge_forward(model, q);
  const Isometry3 X_BA = model.X_WB().inverse() * arc.X_WD[1];
  const Isometry3 X_BH = model.X_WB().inverse() * hinge.X_WD[1];
  EXPECT_NEAR((X_BA.linear() - X_BH.linear()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(X_BH.translation().y(), dl / 2 * std::sin(theta), 1e-15);
  EXPECT_NEAR(X_BH.translation().z(), dl / 2 * (1 + std::cos(theta)), 1e-15);
  const double dz = X_BA.translation().z() - X_BH.translation().z();
  EXPECT_NEAR(dz, dl * (std::sin(theta) / theta - (1 + std::cos(theta)) / 2), 1e-16);
  EXPECT_NEAR(dz, dl * theta * theta / 12, 1e-3 * dl * theta * theta / 12) << "Δℓ·θ²/12 to leading order";
}

TEST(HingeChain, TheToolDifferenceShrinksAsTheSquareOfTheBend) {
  // Second order: half the bend, a quarter of the tool's distance from the arc chain.
  for (const auto* model : {&default_robot(), &tdcr_robot()}) {
    const VectorX q = VectorX::LinSpaced(model->coordinate_count(), -0.01, 0.02);
    auto distance = [&](double scale) {
      const VectorX qs = q * scale;
      return (forward(*model, qs).X_WT.translation() - hinge_forward(*model, qs).X_WT.translation()).norm();
    };
    const double full = distance(0.1), half = distance(0.05);
    ASSERT_GT(full, 0.0);
    EXPECT_NEAR(full / half, 4.0, 0.1);
  }
}

TEST(HingeChain, TheRandomComparisonIsSeededAndRefusesBadRequests) {
  const auto& model = default_robot();
  std::mt19937_64 a(7), b(7);
  const auto da = hinge_arc_difference(model, 50, a);
  const auto db = hinge_arc_difference(model, 50, b);
  EXPECT_EQ(da.worst_tool_distance, db.worst_tool_distance);
  EXPECT_GT(da.worst_tool_distance, 0.0);
  EXPECT_LE(da.mean_tool_distance, da.worst_tool_distance);
  ASSERT_EQ(da.worst_q.size(), model.coordinate_count());
  EXPECT_NO_THROW(check_joint_limits(model, da.worst_q));
  std::mt19937_64 rng(1);
  EXPECT_THROW(hinge_arc_difference(model, 0, rng), InvalidArgument);
  EXPECT_THROW(hinge_arc_difference(model, 10, rng, 0.0), InvalidArgument);
}

}  // namespace
}  // namespace slender::kinematics
