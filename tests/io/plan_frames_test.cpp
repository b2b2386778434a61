// `slender export frames --plan`: the frames of every step of a written plan are the planner's.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "slender/io/frame_export.hpp"
#include "slender/io/planning_output.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/path.hpp"
#include "slender/planning/scene.hpp"
#include "test_support.hpp"

namespace slender::io {
namespace {

using ::testing::HasSubstr;

TEST(PlanFrames, EveryStepsFramesAreThePlannersAtItsFeedPlannedAndLoaded) {
  const auto& robot = test::default_robot();
  const planning::Scene scene = planning::default_scene();
  const planning::SceneDistanceChecker checker{scene, robot};
  planning::InsertionOptions o;
  o.final_feed = 0.012;
  o.statics_every = 3;  // steps between statics solves have no loaded shape of their own
  const planning::InsertionPlanner planner(robot, scene, planning::path_from_scene(scene, robot.total_length()), checker, o);
  const planning::InsertionResult plan = planner.insert();
  ASSERT_TRUE(plan.is_complete()) << plan.message;
  nlohmann::json j = plan_to_json(planner.model(), plan, planning::summarize(planner.model(), plan));
  const auto path = std::filesystem::temp_directory_path() / ("slender-plan-" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << j.dump(1);

  // The export takes the robot file's model (its own base), not the planner's.
  const auto planned = plan_frames_from_file(robot, path.string(), false, false);
  ASSERT_EQ(planned.size(), plan.steps.size());
  const auto loaded = plan_frames_from_file(robot, path.string(), true, false);
  size_t with_statics = 0, k = 0;
  for (const auto& st : plan.steps) {
    const auto expected = planner.disk_frames(st.feed, st.joint_angles);
    const auto& got = planned[static_cast<size_t>(st.index)];
    ASSERT_EQ(got.step, st.index);
    ASSERT_EQ(got.frames.size(), expected.size());
    for (size_t i = 0; i < expected.size(); ++i) EXPECT_TRUE(got.frames[i].isApprox(expected[i], 1e-12)) << st.index << " " << i;
    if (!st.has_statics) continue;
    ++with_statics;
    const auto loaded_expected = planner.disk_frames(st.feed, st.statics_joint_angles);
    ASSERT_LT(k, loaded.size());
    EXPECT_EQ(loaded[k].step, st.index);
    for (size_t i = 0; i < expected.size(); ++i)
      EXPECT_LT((loaded[k].frames[i].translation() - loaded_expected[i].translation()).norm(), 1e-12);
    ++k;
  }
  EXPECT_EQ(loaded.size(), with_statics);
  EXPECT_LT(with_statics, plan.steps.size());

  // One step, and the tool frame after the disks.
  const auto one = plan_frames_from_file(robot, path.string(), false, true, 5);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].frames.size(), planned[5].frames.size() + 1);
  const std::string csv = plan_frames_csv(planned);
  EXPECT_EQ(csv.substr(0, 9), "step,g11,");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), static_cast<long>(1 + plan.steps.size() * planned[0].frames.size()));

  // What it refuses, naming the key.
  auto error_of = [&](bool loaded_shape, int step) -> std::string {
    try {
      (void)plan_frames_from_file(robot, path.string(), loaded_shape, false, step);
    } catch (const ParseError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_THAT(error_of(false, 999), HasSubstr("the plan has no step 999"));
  EXPECT_THAT(error_of(true, 1), HasSubstr("step 1 has no statics"));
  j["step_details"][2].erase("X_WB");
  std::ofstream(path, std::ios::trunc) << j.dump();
  EXPECT_THAT(error_of(false, -1), HasSubstr("step_details[2].X_WB"));
  j["robot"] = "tdcr-two-segment";
  std::ofstream(path, std::ios::trunc) << j.dump();
  EXPECT_THAT(error_of(false, -1), HasSubstr("of robot 'tdcr-two-segment'"));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace slender::io
