#pragma once
// The check of the statics-stall regression tests (statics_stalls_test.cpp and its long part):
// an insertion at a feed step and payload that must complete with a physical statics at every step.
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

namespace slender::planning::test {

/// Plans the insertion to `to_feed` (NaN: the full insertion) and expects it complete, with every
/// step's statics within the joints' interlocks and on its shape (each section's sums those of the
/// configuration), every tension finite and at least its cable's pretension.
inline void expect_physical_insertion(double step, double payload_mass, double to_feed) {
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

}  // namespace slender::planning::test
