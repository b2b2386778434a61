// Steps whose holes hold the arm short of sliding (statics::Options::accept_sticking, issue 13):
// where the sliding equilibrium's branch from the frictionless arm ends short of μ, the planner's
// last attempt keeps that branch's last equilibrium. Each such step must be an equilibrium of the
// arm with friction at that fraction of its sliding limit at every hole — the same shape when
// solved afresh on a robot whose μ(ψ) is scaled by it — and the plan must not stop there.
#include <gtest/gtest.h>

#include <string>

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

// 2 mm steps with a 150 g tool: the insertion stopped at 248 mm, and its retraction has steps
// with no sliding equilibrium on the branch.
TEST(PlanningSticking, StepsHeldShortOfSlidingAreEquilibriaAtTheirFrictionFraction) {
  // On the rods over the pitch, where the case arose: over their free length (the default since
  // session 15) no step of this plan needs it.
  const auto& robot = test::robot_with_rods_over_the_pitch();
  Scene scene = io::load_scene(std::string(SLENDER_SOURCE_DIR) + "/scenes/combustor.yaml");
  scene.tool.mass = 0.150;
  const SceneDistanceChecker checker(scene, robot);
  InsertionOptions o;
  o.step = 0.002;
  o.payload_mass = 0.150;
  const InsertionPlanner planner(robot, scene, path_from_scene(scene, robot.total_length()), checker, o);
  const auto insertion = planner.insert();
  ASSERT_NE(insertion.status, PlanStatus::StaticsFailed) << insertion.message;
  const auto retraction = planner.retract(insertion);
  ASSERT_NE(retraction.status, PlanStatus::StaticsFailed) << retraction.message;
  EXPECT_NEAR(retraction.steps.back().feed, 0.0, 1e-12);

  int held = 0;
  for (const auto* plan : {&insertion, &retraction}) {
    for (const auto& st : plan->steps) {
      if (!st.has_statics || st.friction_fraction == 1.0) continue;
      ++held;
      EXPECT_GT(st.friction_fraction, 0.0);
      EXPECT_LT(st.friction_fraction, 1.0);
      model::RobotDescription d = planner.model().description();
      for (double& c : d.friction.coefficients) c *= st.friction_fraction;
      const auto scaled = model::RobotModel::compile(d);
      statics::StaticsResult start;
      start.joint_angles = st.statics_joint_angles;
      start.tensions = st.tensions;
      statics::Options options;
      options.friction_continuation = false;
      const auto again = statics::solve_inverse(scaled, st.configuration, planner.step_load(st.feed), st.directions,
                                                options, &start);
      ASSERT_TRUE(again.is_converged()) << "feed " << st.feed << ": " << again.brief_report();
      EXPECT_LT((again.joint_angles - st.statics_joint_angles).cwiseAbs().maxCoeff(), 1e-8) << "feed " << st.feed;
      EXPECT_LT((again.tensions - st.tensions).cwiseAbs().maxCoeff(), 1e-6) << "feed " << st.feed;
    }
  }
  EXPECT_GT(held, 0) << "no step held short of sliding: the case no longer tests it";
}

}  // namespace
}  // namespace slender::planning
