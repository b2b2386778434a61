// The tool placed over the repair patch's centre from the default insertion's work site, as moves
// a controller plays (planning::place_tool): the reach's shape at the end, statics at every move.
#include <gtest/gtest.h>

#include "slender/control/reference.hpp"
#include "slender/core/error.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/planning/placement.hpp"
#include "slender/planning/setup.hpp"
#include "test_support.hpp"

namespace slender::planning {
namespace {

TEST(Placement, TheToolIsPlacedOverThePatchsCentreInMovesWithTheirStatics) {
  const auto setup =
      make_planning(test::default_robot(), default_scene(test::default_robot().sections()[0].length), std::nullopt, {});
  const InsertionResult plan = setup->planner->insert();
  ASSERT_TRUE(plan.is_complete()) << plan.message;
  PatchOptions patch;
  patch.offset = setup->scene.repair_patch.circumferential_offset;
  const Placement placement = place_tool(*setup->planner, setup->scene, plan, patch, 10);
  ASSERT_TRUE(placement.is_complete()) << placement.message;
  ASSERT_EQ(placement.moves.size(), 10u);
  const model::RobotModel& model = setup->planner->model();
  const VectorX goal = kinematics::configuration_numbers(model, placement.reach.configuration);
  for (const InsertionStep& move : placement.moves) {
    EXPECT_TRUE(move.has_statics);
    EXPECT_DOUBLE_EQ(move.feed, plan.steps.back().feed);  // the body stays at full insertion
  }
  EXPECT_LE((placement.moves.back().numbers - goal).cwiseAbs().maxCoeff(), 1e-12);
  // The reach's pose is its statics' loaded arm; the last move's own statics (the friction of the
  // motion to it, the port's walls) hangs the tool a few millimetres from it (4.1 mm measured),
  // which the controller's targets take out (control::PlanReference).
  const double feed = plan.steps.back().feed;
  const auto tool_W = [&](const VectorX& q) { return (setup->planner->disk_frames(feed, q).back() * model.X_LT()).translation(); };
  ASSERT_TRUE(placement.reach.has_statics);
  EXPECT_LE((tool_W(placement.reach.statics.joint_angles) - placement.reach.X_WT.translation()).norm(), 1e-9);
  EXPECT_LE((tool_W(placement.moves.back().statics_joint_angles) - placement.reach.X_WT.translation()).norm(), 10e-3);
  const control::ShapeController shape(model, control::ControllerOptions{});
  const control::PlanReference played(*setup->planner, plan, control::PlayDirection::Insert, 4, 8, 0.0, shape,
                                      control::TargetShape::Loaded, &placement);
  EXPECT_STREQ(played.stretch(played.cycles() - 10), "placement");
  EXPECT_STREQ(played.stretch(played.cycles() - 1), "work site");
  EXPECT_LE((played.tool_target(played.cycles() - 1) - control::tool_point(model, placement.reach.statics.joint_angles)).norm(),
            1e-12);
  // The body's numbers do not move, only the tip sections'.
  const VectorX change = placement.moves.back().numbers - plan.steps.back().numbers;
  const auto& sections = model.sections();
  int number = 0;
  for (int s = 0; s < model.section_count(); ++s)
    for (int d = 0; d < sections[s].dof; ++d, ++number)
      if (s < model.section_count() - 3) EXPECT_EQ(change[number], 0.0) << "section " << s + 1;
  EXPECT_THROW(place_tool(*setup->planner, setup->scene, plan, patch, 0), InvalidArgument);
  InsertionResult without = plan;
  without.steps.back().has_statics = false;
  EXPECT_THROW(place_tool(*setup->planner, setup->scene, without, patch), InvalidArgument);
}

}  // namespace
}  // namespace slender::planning
