// The robot-file key of the pivot land (issue 16 item 5, model-notes §7's hypothesis):
// joint_land_mm at a stage or a section; what it sets, its round trip and every bad value's message.
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "robot_text_support.hpp"
#include "slender/io/robot_file.hpp"
#include "test_support.hpp"

namespace slender::io {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using test_text::error_of;

/// `file` with `line` inserted after the first line that is exactly `after` (line 34 of the paper
/// robot's file for its body stage's "    joints: 8").
std::string with_line_after(const std::string& file, const std::string& after, const std::string& line) {
  std::string text = test::read_file(test::source_path(file));
  const auto at = text.find("\n" + after + "\n");
  EXPECT_NE(at, std::string::npos) << file;
  if (at != std::string::npos) text.insert(at + after.size() + 2, line + "\n");
  return text;
}

std::string with_body_land(const std::string& value) {
  return with_line_after("robots/aeroengine-16dof.yaml", "    joints: 8", "    joint_land_mm: " + value);
}

TEST(LandRobotFile, TheStageKeySetsItsJointsLandAndOnlyTheirs) {
  const auto robot = parse_robot(with_body_land("0.8"), "r.yaml");
  for (const auto& j : robot.joints()) {
    if (j.kind == model::JointKind::Bevelled) EXPECT_DOUBLE_EQ(j.land_width, 0.8e-3);
    else EXPECT_EQ(j.land_width, 0.0);
  }
  // A section's own key overrides its stage's.
  std::string text = with_body_land("0.8");
  const std::string first = "  - {stage: body}   # section 1";
  text.replace(text.find(first), first.size(), "  - {stage: body, joint_land_mm: 0.3}");
  const auto overridden = parse_robot(text, "o.yaml");
  EXPECT_DOUBLE_EQ(overridden.joints()[0].land_width, 0.3e-3);
  EXPECT_DOUBLE_EQ(overridden.joints()[8].land_width, 0.8e-3);
}

TEST(LandRobotFile, TheDefaultRobotHasNoLand) {
  for (const auto& j : test::default_robot().joints()) EXPECT_FALSE(j.has_land());
}

TEST(LandRobotFile, TheKeyRoundTripsThroughTheFlatFormAndZeroIsNotWritten) {
  const auto d = parse_robot_description(with_body_land("0.8"), "in.yaml");
  const auto again = parse_robot_description(format_robot_yaml(d), "flat.yaml");
  for (std::size_t s = 0; s < d.sections.size(); ++s) EXPECT_EQ(again.sections[s].joint_land, d.sections[s].joint_land);
  EXPECT_THAT(format_robot_yaml(parse_robot_description(with_body_land("0"), "z.yaml")), Not(HasSubstr("joint_land")));
}

TEST(LandRobotFileErrors, ANegativeLandNamesFileLineAndKey) {
  const std::string e = error_of(with_body_land("-0.5"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:34:"));
  EXPECT_THAT(e, HasSubstr("joint_land_mm"));
}

TEST(LandRobotFileErrors, ALandWiderThanTheDiskNamesFileLineAndKey) {
  const std::string e = error_of(with_body_land("13"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:34:"));
  EXPECT_THAT(e, HasSubstr("joint_land_mm"));
  EXPECT_THAT(e, HasSubstr("must not be wider than the disk (12.7 mm)"));
}

TEST(LandRobotFileErrors, TheKeyOnAContinuousBackboneIsRefused) {
  const std::string e =
      error_of(with_line_after("robots/tdcr-two-segment.yaml", "    joints: 10", "    joint_land_mm: 0.5"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:16:"));
  EXPECT_THAT(e, HasSubstr("joint_land_mm"));
  EXPECT_THAT(e, HasSubstr("continuous backbone has no pivot ridge"));
}

}  // namespace
}  // namespace slender::io
