// The inverse's least-tension rule where no choice of spare cables holds every cable at its
// pretension (statics::Options::pretension_shortfall, issue 13): along the 2 mm insertion with the
// port's wall, section 12's spare choice cycles at 238 mm (each of its drivers, when it drives,
// needs a little less than its pretension). The solve takes the choice least below and says so;
// the plan goes on and reports the step. Asked for no shortfall, the same step is infeasible and
// its message names the same cable and tension.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include <fmt/format.h>

#include "slender/io/robot_file.hpp"
#include "slender/io/scene_file.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/path.hpp"
#include "slender/planning/scene.hpp"
#include "slender/statics/solvers.hpp"
#include "test_support.hpp"

namespace slender::planning {
namespace {

TEST(PlanningPretension, ACycleOfSpareChoicesTakesTheLeastShortfallAndSaysSo) {
  // On the rods over the pitch, where the case arose: over their free length (the default since
  // session 15) no step of this plan needs it.
  const auto& robot = test::robot_with_rods_over_the_pitch();
  const Scene scene = io::load_scene(std::string(SLENDER_SOURCE_DIR) + "/scenes/combustor.yaml");
  const SceneDistanceChecker checker(scene, robot);
  InsertionOptions o;
  o.step = 0.002;
  o.port_contact = true;
  o.port_wall = PortWall::Penalty;  // the case was found with the penalty wall
  o.final_feed = 0.240;
  const auto path = path_from_scene(scene, robot.total_length());
  const InsertionPlanner planner(robot, scene, path, checker, o);
  const auto plan = planner.insert();
  ASSERT_TRUE(plan.is_complete()) << plan.message;
  const auto summary = summarize(planner.model(), plan);
  ASSERT_GT(summary.below_pretension_steps, 0) << "no step below its pretension: the case no longer tests it";
  const auto& model = planner.model();
  int cable = -1;
  for (int k = 0; k < model.cable_count(); ++k)
    if (model.cables()[k].name == summary.least_tension_cable) cable = k;
  ASSERT_GE(cable, 0);
  const double pretension = model.cables()[cable].pretension;
  EXPECT_LT(summary.least_tension, pretension);
  EXPECT_GE(summary.least_tension, (1 - statics::Options{}.pretension_shortfall) * pretension);

  // The step is an equilibrium: solved again from its answer, the same angles and tensions.
  const InsertionStep& st = plan.steps[summary.least_tension_step];
  statics::StaticsResult start;
  start.joint_angles = st.statics_joint_angles;
  start.tensions = st.tensions;
  const auto again =
      statics::solve_inverse(model, st.configuration, planner.step_load(st.feed), st.directions, o.statics, &start);
  ASSERT_TRUE(again.is_converged()) << again.brief_report();
  EXPECT_THAT(again.message, ::testing::HasSubstr("below its pretension"));
  EXPECT_LT((again.joint_angles - st.statics_joint_angles).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((again.tensions - st.tensions).cwiseAbs().maxCoeff(), 1e-6) << again.full_report();

  // Asked for none below: that step is infeasible, and says which cable came closest.
  InsertionOptions strict = o;
  strict.statics.pretension_shortfall = 0.0;
  const InsertionPlanner strict_planner(robot, scene, path, checker, strict);
  const auto stopped = strict_planner.insert();
  EXPECT_EQ(stopped.status, PlanStatus::RatedLoadExceeded) << stopped.message;
  EXPECT_THAT(stopped.message, ::testing::HasSubstr("no choice of spare cables"));
  EXPECT_THAT(stopped.message, ::testing::HasSubstr("the closest leaves cable " + summary.least_tension_cable));
  EXPECT_THAT(stopped.message, ::testing::HasSubstr(fmt::format("(feed {:.1f} mm)", 1e3 * st.feed)));
}

}  // namespace
}  // namespace slender::planning
