// c_path.offset_mm: auto on the default scene: the C moved out by the loaded tool's mean sag on
// the mid-line, larger for a heavier tool, and what make_planning then plans on.
#include <gtest/gtest.h>

#include "slender/planning/c_offset.hpp"
#include "slender/planning/setup.hpp"
#include "test_support.hpp"

namespace slender::planning {
namespace {

Scene auto_scene() {
  Scene s = default_scene(test::default_robot().sections()[0].length);
  s.c_path.auto_offset = true;
  return s;
}

TEST(COffset, TheCIsMovedOutByTheLoadedToolsSagAndMoreForAHeavierTool) {
  const model::RobotModel& robot = test::default_robot();
  InsertionOptions with_tool;  // the scene's 125 g tool
  InsertionOptions bare;
  bare.payload_mass = 0.0;
  const COffsetChoice heavy = choose_c_offset(robot, auto_scene(), with_tool);
  const COffsetChoice light = choose_c_offset(robot, auto_scene(), bare);
  EXPECT_GT(heavy.samples, 50);
  // Of the order of the hand-set 25 mm the default scene carries; the sag is towards the axis.
  EXPECT_GT(heavy.offset, 0.015);
  EXPECT_LT(heavy.offset, 0.040);
  EXPECT_LE(heavy.least_sag, heavy.offset);
  EXPECT_GE(heavy.largest_sag, heavy.offset);
  EXPECT_GT(heavy.offset, light.offset + 0.005);  // the tool's own sag
  // make_planning plans on the choice.
  const auto setup = make_planning(robot, auto_scene(), std::nullopt, with_tool);
  ASSERT_TRUE(setup->c_offset_choice.has_value());
  EXPECT_DOUBLE_EQ(setup->scene.c_path.offset, setup->c_offset_choice->offset);
  EXPECT_DOUBLE_EQ(setup->c_offset_choice->offset, heavy.offset);
  InsertionOptions kinematic;
  kinematic.with_statics = false;
  EXPECT_THROW(choose_c_offset(robot, auto_scene(), kinematic), InvalidArgument);
}

}  // namespace
}  // namespace slender::planning
