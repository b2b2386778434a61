// The port's wall as rigid walls in the planned statics (PortWall::Rim, `--port-wall rim`): the
// bore on the disks' rims and the mouth's edge as a ring on the backbone (docs/planning.md). A
// `long` test: it plans 230 mm twice and solves every third step again (13 s in Release, 157 s
// under the sanitizers). The penalty wall against no wall (a minute under the sanitizers). And the
// combustor's walls: the loaded arm of a C on the liner's mid-line rests on the inner liner.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "slender/core/error.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/path.hpp"
#include "slender/planning/scene.hpp"
#include "slender/statics/solvers.hpp"
#include "planning_test_support.hpp"

namespace slender::planning {
namespace {

const model::RobotModel& robot() { return test::default_robot(); }
Scene scene() { return test::default_robot_scene(); }

TEST(PlanningStatics, ThePortsRimWallAndMouthHoldTheLoadedArmClearWithForcesThatBalance) {
  // The same insertion with the port as rigid walls (PortWall::Rim): the bore on the disks' rims
  // and the mouth's edge on the backbone. Every statics step's loaded arm is clear of the port (the
  // checker's rim samples and capsules, not the gap functions), every reported contact (of every
  // third step) pushes (λ ≥ 0 on a gap within 1e-9 m of zero), the mouth's edge carries the backbone somewhere on the
  // way, and the plan followed is the penalty wall's.
  const Scene s = scene();
  const SceneDistanceChecker checker(s, robot());
  const Path path = path_from_scene(s, robot().total_length());
  InsertionOptions o;
  o.final_feed = 0.230;
  o.port_contact = true;
  const auto penalty = InsertionPlanner(robot(), s, path, checker, o).insert();
  o.port_wall = PortWall::Rim;
  const InsertionPlanner planner(robot(), s, path, checker, o);
  const auto rim = planner.insert();
  ASSERT_TRUE(rim.is_complete()) << rim.message;
  ASSERT_TRUE(penalty.is_complete()) << penalty.message;
  int mouth = 0, bore = 0;
  for (const auto& st : rim.steps) {
    if (!st.has_statics) continue;
    EXPECT_GE(st.loaded_clearance.distance, 0.0) << "feed " << st.feed << ", " << st.loaded_clearance.surface;
    // The contacts of every third step, solved again to read their multipliers (a plan keeps only the peak).
    if (st.index % 3 != 0) continue;
    const auto load = planner.step_load(st.feed);
    ASSERT_EQ(load.walls.size(), 3u);  // the bore, its entry's edge and its mouth's
    ASSERT_TRUE(load.channels.empty());
    // From the step's own loaded shape and tensions: a cold solve need not find the branch the
    // plan followed.
    statics::StaticsResult start;
    start.joint_angles = st.statics_joint_angles;
    start.tensions = st.tensions;
    const auto again = statics::solve_inverse(planner.model(), st.configuration, load, st.directions,
                                              planner.options().statics, &start);
    ASSERT_TRUE(again.is_converged()) << "feed " << st.feed << ": " << again.brief_report();
    for (const auto& c : again.wall_contacts) {
      EXPECT_GE(c.force, 0.0);
      EXPECT_LE(std::abs(c.gap), 1e-9) << c.wall_name << " disk " << c.disk;
      if (c.wall_name == "port mouth") ++mouth;
      if (c.wall_name == "port wall") ++bore;
    }
    EXPECT_GE(again.min_wall_gap, -1e-9);
  }
  EXPECT_GT(bore, 0) << "the bore carries the loaded arm";
  EXPECT_GT(mouth, 0) << "the mouth's edge carries its backbone";
  ASSERT_EQ(rim.steps.size(), penalty.steps.size());
  EXPECT_EQ(rim.steps.back().numbers, penalty.steps.back().numbers);
}

TEST(PlanningStatics, ALoadedArmPlannedIntoTheInnerLinerRestsOnIt) {
  // On the rods over the pitch: over their free length (the default since session 15) the loaded
  // arm of the mid-line C no longer reaches the inner liner before 240 mm.
  // The C on the liner's mid-line (no offset for the tool's sag): from about 233 mm of feed the
  // inverse's loaded tip (the planned configuration held) hangs into the inner liner. The planner
  // rests it there: the displacement hold at the inverse's displacements with the combustor's
  // walls. Every statics step's loaded arm is clear, and the inner liner carries it.
  // (A re-solve of such a step from its own joint angles and tensions, without the contacts'
  // multipliers, stalls: the engine's known limit, docs/statics.md.)
  Scene s = scene();
  s.c_path.offset = 0.0;
  const SceneDistanceChecker checker(s, test::robot_with_rods_over_the_pitch());
  const Path path = path_from_scene(s, test::robot_with_rods_over_the_pitch().total_length());
  InsertionOptions o;
  // To 240 mm: further on, the rest does not converge at every step (docs/planning.md, known limit).
  o.final_feed = 0.240;
  o.port_contact = true;
  const InsertionPlanner planner(test::robot_with_rods_over_the_pitch(), s, path, checker, o);
  const auto walls = planner.scene_walls(0.1);
  ASSERT_EQ(walls.size(), 4u);
  EXPECT_EQ(walls[0].name, "outer liner");
  EXPECT_EQ(walls[1].name, "inner liner");
  const auto plan = planner.insert();
  ASSERT_TRUE(plan.is_complete()) << plan.message;
  int rested = 0;
  for (const auto& st : plan.steps) {
    if (!st.has_statics) continue;
    EXPECT_GE(st.loaded_clearance.distance, 0.0) << "feed " << st.feed << ", " << st.loaded_clearance.surface;
    EXPECT_TRUE(st.unrested.empty()) << "feed " << st.feed << ": " << st.unrested;
    const bool on_liner = std::any_of(st.wall_pushes.begin(), st.wall_pushes.end(),
                                      [](const auto& w) { return w.surface == "inner liner"; });
    if (!on_liner) continue;
    ++rested;
    // It rests on it: the checker (rim samples and capsules, not the gap functions) measures the
    // loaded arm within a few hundredths of a millimetre of a wall.
    EXPECT_LT(st.loaded_clearance.distance, 5e-5) << "feed " << st.feed << ", " << st.loaded_clearance.surface;
    for (const auto& w : st.wall_pushes) EXPECT_TRUE(std::isfinite(w.force) && w.force > 0) << w.surface;
  }
  EXPECT_GE(rested, 1) << "the inner liner carries the loaded tip";
}

TEST(PlanningStatics, ThePortWallCarriesTheLoadedArmThatWouldOtherwisePassThroughIt) {
  // The penalty wall (PortWall::Penalty). Into the C (feed 185–230 mm) the loaded arm of the even plan presses sideways on the port:
  // without the wall in the statics it is reported a fraction of a millimetre inside the wall;
  // with it, it is held clear (the wall pushes from 0.2 mm inside the measured clearance). At
  // 226–228 mm the warm solve stalls where a disk comes onto the wall, and the planner walks to the
  // equilibrium from the step before (InsertionPlanner::statics_continuation).
  const Scene s = scene();
  const SceneDistanceChecker checker(s, robot());
  InsertionOptions o;
  o.final_feed = 0.230;
  const Path path = path_from_scene(s, robot().total_length());
  const auto open = InsertionPlanner(robot(), s, path, checker, o).insert();
  o.port_contact = true;
  o.port_wall = PortWall::Penalty;  // the rim walls: port_rim_long_test.cpp
  const auto walled = InsertionPlanner(robot(), s, path, checker, o).insert();
  ASSERT_TRUE(open.is_complete()) << open.message;
  ASSERT_TRUE(walled.is_complete()) << walled.message;
  int through = 0;
  for (const auto& st : open.steps)
    if (st.loaded_clearance.distance < 0) {
      ++through;
      EXPECT_EQ(st.loaded_clearance.surface, "port wall") << "feed " << st.feed;
    }
  EXPECT_GT(through, 0) << "the test needs steps whose loaded arm passes through the wall";
  for (const auto& st : walled.steps) EXPECT_GE(st.loaded_clearance.distance, 0.0) << "feed " << st.feed;
  const auto summary = summarize(robot(), walled);
  EXPECT_GT(summary.wall_steps, 0);
  EXPECT_GT(summary.peak_wall_force.value, 0.0);
  EXPECT_LT(summary.peak_wall_force.value, 20.0) << "within the allowance, so the disks stay clear";
  EXPECT_EQ(summarize(robot(), open).wall_steps, 0);
  // The plans are the same: the wall changes the loaded arm, not the even split followed.
  ASSERT_EQ(open.steps.size(), walled.steps.size());
  EXPECT_EQ(open.steps.back().numbers, walled.steps.back().numbers);
  o.with_statics = false;
  EXPECT_THROW(InsertionPlanner(robot(), s, path, checker, o), InvalidArgument);
}

}  // namespace
}  // namespace slender::planning
