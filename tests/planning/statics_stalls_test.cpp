// Insertions that used to stop with "statics did not converge" (issue 13), as regression tests:
// the default insertion (`slender navigate`: the scene's path, its surfaces, statics every 1 mm of
// feed, the port's wall out of the statics) at a feed step and payload must now complete, and
// every step's statics be a physical answer for its shape.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "slender/io/robot_file.hpp"
#include "slender/io/scene_file.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/path.hpp"
#include "slender/planning/scene.hpp"

namespace slender::planning {
namespace {

/// Plans the insertion to `to_feed` (NaN: the full insertion) and expects it complete, with every
/// step's statics within the joints' interlocks and on its shape (each section's sums those of the
/// configuration), every tension finite and at least its cable's pretension.
void expect_physical_insertion(double step, double payload_mass, double to_feed) {
  const auto robot = io::load_robot(std::string(SLENDER_SOURCE_DIR) + "/robots/aeroengine-16dof.yaml");
  Scene scene = io::load_scene(std::string(SLENDER_SOURCE_DIR) + "/scenes/combustor.yaml");
  scene.tool.mass = payload_mass;
  const Path path = path_from_scene(scene, robot.total_length());
  const SceneDistanceChecker checker(scene, robot);
  InsertionOptions o;
  o.step = step;
  o.statics_every = std::max(1, static_cast<int>(std::lround(0.001 / step)));  // the CLI's: every 1 mm
  o.payload_mass = payload_mass;
  o.final_feed = to_feed;
  const InsertionPlanner planner(robot, scene, path, checker, o);
  const auto r = planner.insert();
  ASSERT_TRUE(r.is_complete()) << r.message;
  int solved = 0;
  for (const auto& s : r.steps) {
    if (!s.has_statics) continue;
    ++solved;
    EXPECT_NO_THROW(kinematics::check_joint_limits(robot, s.statics_joint_angles)) << "feed " << s.feed;
    for (int sec = 0; sec < robot.section_count(); ++sec) {
      const auto want = kinematics::section_sums(robot, s.joint_angles, sec);
      const auto got = kinematics::section_sums(robot, s.statics_joint_angles, sec);
      EXPECT_NEAR(got.towards_x, want.towards_x, 1e-9) << "section " << sec + 1 << ", feed " << s.feed;
      EXPECT_NEAR(got.towards_y, want.towards_y, 1e-9) << "section " << sec + 1 << ", feed " << s.feed;
    }
    for (int k = 0; k < robot.cable_count(); ++k) {
      EXPECT_TRUE(std::isfinite(s.tensions[k]));
      EXPECT_GE(s.tensions[k], robot.cables()[k].pretension - 1e-9) << robot.cables()[k].name << ", feed " << s.feed;
    }
  }
  EXPECT_GT(solved, 0);
  EXPECT_NEAR(r.steps.back().feed, std::isnan(to_feed) ? planner.full_feed() : to_feed, 1e-9);
}


// 2 mm steps with the 125 g tool (the scene's default payload) stopped at 588 mm: section 5,
// four joints on each of its asymmetric interlocks (−1.25°, +11.25°), its sum 0.022° inside that
// extreme; the active set freed a joint the sum then held at −1.272°, past its interlock, and
// every fallback ended there or at its iteration cap.
TEST(PlanningStalls, TwoMillimetreStepsWithTheToolPass588mm) {
  expect_physical_insertion(0.002, 0.125, 0.600);
}

// The same stop at 0.5 mm steps (main: 588 mm): the whole insertion, about 8 s in Release.
TEST(PlanningStalls, HalfMillimetreStepsInsertFully) {
  expect_physical_insertion(0.0005, 0.125, std::numeric_limits<double>::quiet_NaN());
}

}  // namespace
}  // namespace slender::planning
