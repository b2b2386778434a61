// The rig's pose (issue 16, model-notes §7): vertical (gravity in the bending plane, the default)
// and horizontal (the bending plane horizontal, gravity across it).
#include <cmath>

#include <gtest/gtest.h>

#include "slender/calibration/experiments.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/model/mounting.hpp"
#include "slender/statics/stiffness.hpp"
#include "test_support.hpp"

namespace slender::calibration {
namespace {

model::RobotModel on_rig(model::Rig rig, const model::RobotModel& m = test::default_robot()) {
  return model::remount(m, model::rig_base(rig, m.description().base));
}

TEST(RigPose, TheHorizontalRigIsTheVerticalOneTurnedAboutTheBaseAxis) {
  const Matrix3 v = on_rig(model::Rig::Vertical).X_WB().linear(), h = on_rig(model::Rig::Horizontal).X_WB().linear();
  EXPECT_TRUE(v.col(2).isApprox(Vector3::UnitY(), 1e-15));  // both: the base axis along world +Y
  EXPECT_TRUE(h.col(2).isApprox(Vector3::UnitY(), 1e-15));
  EXPECT_TRUE(v.col(1).isApprox(Vector3::UnitZ(), 1e-15));  // a positive bend goes up ...
  EXPECT_TRUE(h.col(1).isApprox(Vector3::UnitX(), 1e-15));  // ... or sideways, along world +X
  EXPECT_TRUE(h.col(0).isApprox(Vector3::UnitZ(), 1e-15));  // the pivot line stands up
  // The file's base is the file's.
  EXPECT_TRUE(on_rig(model::Rig::File).X_WB().isApprox(test::default_robot().X_WB(), 1e-15));
}

// Positions in the rig's plane are y along the base axis and z towards the bend on every rig: the same
// shape has the same planar coordinates. Gravity across the horizontal plane has no moment about a
// body joint's pivot line, so test ii there is the vertical rig's without gravity — with or without its
// payload.
TEST(RigPose, TestIiOnTheHorizontalRigIsTheVerticalRigsWithoutGravity) {
  SectionTestOptions o;
  o.steps = 3;
  model::RobotDescription weightless = test::default_robot().description();
  weightless.gravity_W.setZero();
  const auto vertical = predict_section_test(
      model::RobotModel::compile(section_test_robot(weightless, o, model::test_rig_base())), o);
  const auto horizontal = predict_section_test(
      model::RobotModel::compile(section_test_robot(test::default_robot().description(), o, model::horizontal_rig_base())),
      o);
  ASSERT_TRUE(vertical.is_predicted()) << vertical.message;
  ASSERT_TRUE(horizontal.is_predicted()) << horizontal.message;
  ASSERT_EQ(horizontal.runs.size(), 2u);
  for (const auto& run : horizontal.runs) {
    const SectionRun& same = *vertical.find_run(run.payload_mass);
    for (size_t s = 0; s < run.steps.size(); ++s)
      for (size_t d = 0; d < run.steps[s].disks.size(); ++d)
        EXPECT_LT((run.steps[s].disks[d] - same.steps[s].disks[d]).norm(), 1e-9)
            << "payload " << run.payload_mass << " step " << s << " disk " << d;
  }
  // The last step is bent 90° towards +z: the end disk is off the axis, along z. (A planar point's
  // [0] is the rig's y, [1] its z.)
  EXPECT_GT(horizontal.runs[0].steps.back().disks.back()[0], 0.02);
  EXPECT_GT(horizontal.runs[0].steps.back().disks.back()[1], 0.02);
}

// The straight arm held on the horizontal rig sags across its bending plane: every body joint stays
// straight (gravity has no moment about its pivot line), the tip's y-joints give, and the unloaded tool
// sits below the plane (model-notes §7: about 7.8 mm), not off the axis within it.
TEST(RigPose, TheHorizontalRigsStraightArmSagsAcrossTheBendingPlane) {
  const model::RobotModel m = on_rig(model::Rig::Horizontal);
  const auto straight = kinematics::straight_configuration(m);
  const std::vector<statics::FrictionDirection> none(m.cable_count(), statics::FrictionDirection::None);
  const auto sweep = statics::stiffness_sweep(m, straight, {0.0, 0.1362}, statics::Hold::Displacement, none);
  ASSERT_TRUE(sweep.is_complete()) << sweep.message;
  const VectorX& q = sweep.unloaded.joint_angles;
  double tip_y_joints = 0.0;
  for (const auto& j : m.joints()) {
    if (j.kind == model::JointKind::Bevelled || j.axis == model::JointAxis::X)
      EXPECT_NEAR(q[j.coordinate], 0.0, 1e-9) << "joint " << j.coordinate;
    else
      tip_y_joints += std::abs(q[j.coordinate]);
  }
  EXPECT_GT(tip_y_joints, 1e-3);
  const Vector3 sag = sweep.unloaded.X_WT.translation() - m.X_WB().translation();
  EXPECT_LT(sag.z(), -2e-3);                    // below the axis, across the plane (3.5 mm)
  EXPECT_NEAR(sag.x(), 0.0, 1e-9);              // not within it
  EXPECT_NEAR(to_bending_plane(m, sweep.unloaded.X_WT.translation())[0], sag.y(), 1e-12);
  // Loaded, the tool goes down, across the plane; the tip cables' tension changes couple a little of it
  // into the plane (0.8 mm of 44 mm at 136.2 g).
  const Vector3 dp = sweep.points[1].displacement_W;
  EXPECT_LT(dp.z(), -1e-2);
  EXPECT_LT(std::abs(dp.x()), 0.05 * std::abs(dp.z()));
}

}  // namespace
}  // namespace slender::calibration
