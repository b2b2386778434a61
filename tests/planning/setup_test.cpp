// planning::make_planning: a planning run's pieces built once (planning/setup.hpp).
#include "slender/planning/setup.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "slender/io/scene_file.hpp"
#include "test_support.hpp"

namespace slender::planning {
namespace {

Scene combustor() { return io::load_scene(test::source_path("scenes/combustor.yaml")); }

TEST(PlanningSetup, WithoutAPathTheScenesOwnIsTakenAndThePlannerIsOnThePiecesHeld) {
  InsertionOptions options;
  options.with_statics = false;
  const auto s = make_planning(test::default_robot(), combustor(), std::nullopt, options);
  ASSERT_NE(s->checker, nullptr);
  ASSERT_NE(s->planner, nullptr);
  const Path expected = path_from_scene(s->scene, s->robot.total_length());
  EXPECT_DOUBLE_EQ(s->path.length(), expected.length());
  EXPECT_DOUBLE_EQ(s->planner->path().length(), s->path.length());
  EXPECT_EQ(&s->planner->checker(), s->checker.get());
  EXPECT_GT(s->planner->full_feed(), 0.0);
}

TEST(PlanningSetup, AGivenPathIsTheOnePlannedOn) {
  const Scene scene = combustor();
  const Path own = path_from_scene(scene, test::default_robot().total_length());
  const Path shorter = path_from_waypoints({own.point(0.0), own.point(0.5 * own.length())});
  InsertionOptions options;
  options.with_statics = false;
  const auto s = make_planning(test::default_robot(), scene, shorter, options);
  EXPECT_DOUBLE_EQ(s->path.length(), shorter.length());
}

TEST(PlanningSetup, BadOptionsAreRefused) {
  InsertionOptions options;
  options.step = -1.0;
  EXPECT_THROW((void)make_planning(test::default_robot(), combustor(), std::nullopt, options), InvalidArgument);
}

}  // namespace
}  // namespace slender::planning
