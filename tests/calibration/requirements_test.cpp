// `slender check`'s slack margin (issue 16, model-notes §7): the C-c shape set unloaded, the tool
// hung on it with the motors holding their displacements.
#include <algorithm>

#include <gtest/gtest.h>

#include "slender/calibration/requirements.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/statics/solvers.hpp"
#include "test_support.hpp"

namespace slender::calibration {
namespace {

TEST(SlackMargin, TheDefaultRobotsAntagonistsGoSlackUnderTheToolAsTheNotesMeasured) {
  const auto& model = test::default_robot();
  const auto c = check_requirements(model);
  ASSERT_TRUE(c.slack.solved) << c.slack.message;
  // Model-notes §7 counts eleven in test iv at 5 N pretension with the rods over the pitch; over
  // their free length (the default since issue 16) the last body section's antagonist joins them.
  EXPECT_EQ(c.slack.slack_cables.size(), 12u);
  EXPECT_NE(std::find(c.slack.slack_cables.begin(), c.slack.slack_cables.end(), "s3-"), c.slack.slack_cables.end());
  EXPECT_EQ(c.slack.least_tension, 0.0) << "a slack cable carries nothing (one-sided)";
  // The same solves by hand: the margin is the held solve's least tension, its cable the slack one.
  const auto cc = kinematics::cc_configuration(model, Requirements{}.cc_radius);
  const auto pulling = statics::uniform_directions(model, statics::FrictionDirection::Pulling);
  statics::Options options;
  options.stability = statics::StabilityCheck::None;
  const auto unloaded = statics::solve_inverse(model, cc, statics::Load{}, pulling, options);
  statics::Load tool;
  tool.payload_mass = Requirements{}.payload_mass;
  const auto held = statics::solve_forward_displacement(model, unloaded.displacements, tool, pulling, unloaded, options);
  ASSERT_TRUE(held.is_converged());
  EXPECT_EQ(held.slack_cables, c.slack.slack_cables);
  EXPECT_DOUBLE_EQ(held.tensions.minCoeff(), c.slack.least_tension);
  // With the motors keeping every cable at or above its pretension none is slack: each that was
  // is held at its floor.
  ASSERT_TRUE(c.slack.taut_solved);
  EXPECT_TRUE(c.slack.taut_slack_cables.empty());
  for (const auto& name : c.slack.slack_cables)
    EXPECT_NE(std::find(c.slack.floored_cables.begin(), c.slack.floored_cables.end(), name), c.slack.floored_cables.end())
        << name;
}

TEST(SlackMargin, WithoutTheToolNoCableGoesSlack) {
  // Hanging nothing on the shape the motors hold changes nothing: every cable keeps at least its
  // pretension, and the least is one of them.
  Requirements q;
  q.payload_mass = 0.0;
  const auto& model = test::default_robot();
  const auto c = check_requirements(model, q);
  ASSERT_TRUE(c.slack.solved) << c.slack.message;
  EXPECT_TRUE(c.slack.slack_cables.empty());
  EXPECT_GE(c.slack.least_tension, model.cables()[0].pretension - 1e-6);
}

}  // namespace
}  // namespace slender::calibration
