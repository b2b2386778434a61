// The C offset outwards against the tool's sag, on the loaded arm of a planned insertion: two
// 400 mm plans with the statics at every step (docs/planning.md, "The C offset against the tool's
// sag"). A `long` test: about 8 s in Release, a minute under the sanitizers.
#include <gtest/gtest.h>

#include <algorithm>

#include "slender/planning/distance.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/path.hpp"
#include "slender/planning/scene.hpp"
#include "planning_test_support.hpp"

namespace slender::planning {
namespace {

// The rods over the pitch (the robot before session 15): over their free length the mid-line plan's
// loaded arm stays out of the inner liner to 400 mm (docs/planning.md).
const model::RobotModel& robot() { return test::robot_with_rods_over_the_pitch(); }
Scene offset_scene(double offset) { return test::default_robot_scene_with_c_offset(offset); }  // the same for both robots

TEST(CPath, OffsetOutwardsTheLoadedArmStaysClearOfTheLinersWhereOnTheMidlineItSagsIntoTheInnerOne) {
  // Feed 0–400 mm with the 125 g tool (the mid-line plan's loaded arm is deepest in the inner liner
  // at 364 mm: docs/planning.md). The even-split plan is clear either way; the loaded arm is not.
  struct Liners {
    int inner = 0, outer = 0;
    double worst_inner = 0.0, worst_outer = 0.0;
  };
  auto loaded_on_the_liners = [](double offset) {
    const Scene s = offset_scene(offset);
    const SceneDistanceChecker checker(s, robot());
    InsertionOptions o;
    o.final_feed = 0.400;
    const InsertionPlanner planner(robot(), s, path_from_scene(s, robot().total_length()), checker, o);
    const auto plan = planner.insert();
    EXPECT_TRUE(plan.is_complete()) << plan.message;
    Liners l;
    for (const auto& st : plan.steps) {
      if (!st.has_statics || st.loaded_clearance.distance >= 0) continue;
      if (st.loaded_clearance.surface == "inner liner") ++l.inner, l.worst_inner = std::min(l.worst_inner, st.loaded_clearance.distance);
      if (st.loaded_clearance.surface == "outer liner") ++l.outer, l.worst_outer = std::min(l.worst_outer, st.loaded_clearance.distance);
    }
    return l;
  };
  const Liners mid = loaded_on_the_liners(0.0), off = loaded_on_the_liners(0.025);
  EXPECT_GT(mid.inner, 40);
  EXPECT_LT(mid.worst_inner, -0.010);  // centimetres into the inner liner
  EXPECT_EQ(off.inner, 0);
  // Out at 25 mm the loaded arm can graze the outer liner where it sags least (by less than half a
  // millimetre on one step here; with the port's wall in the statics, on none: docs/planning.md).
  EXPECT_LE(off.outer, 2);
  EXPECT_GT(off.worst_outer, -0.5e-3);
}

}  // namespace
}  // namespace slender::planning
