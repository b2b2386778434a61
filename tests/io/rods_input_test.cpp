// The robot-file keys of the rods between pivot disks (issue 16, model-notes §7): their free length
// and NiTi's plateau stress; what they set, their round trip and every bad value's message.
#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "robot_text_support.hpp"
#include "slender/io/robot_file.hpp"

namespace slender::io {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

/// The paper robot's file with its body stage's backbone line (the first) given `extra` keys.
std::string with_body_backbone_keys(const std::string& extra) {
  return test_text::with_backbone_keys("robots/aeroengine-16dof.yaml", extra);
}

using test_text::error_of;

TEST(RodsRobotFile, FreeLengthAndPlateauSetTheJointsLaw) {
  const auto robot = parse_robot(with_body_backbone_keys(", free_length_mm: 3.875, plateau_stress_mpa: 450"), "r.yaml");
  const auto plain = parse_robot(with_body_backbone_keys(""), "p.yaml");
  const auto& body = robot.joints()[0];
  EXPECT_NEAR(body.stiffness / plain.joints()[0].stiffness, 6.875 / 3.875, 1e-12);
  EXPECT_NEAR(body.moment_limit, 2 * 450e6 * 0.6e-3 * 0.6e-3 * 0.6e-3 / 6, 1e-15);
  // The tip stage's joints keep the linear law over their pitch.
  const auto& tip = robot.joints().back();
  EXPECT_EQ(tip.stiffness, plain.joints().back().stiffness);
  EXPECT_FALSE(std::isfinite(tip.moment_limit));
}

TEST(RodsRobotFile, TheKeysRoundTripThroughTheFlatFormAndDefaultsAreNotWritten) {
  const auto d = parse_robot_description(with_body_backbone_keys(", free_length_mm: 3.875, plateau_stress_mpa: 450"), "in.yaml");
  const auto again = parse_robot_description(format_robot_yaml(d), "flat.yaml");
  for (std::size_t s = 0; s < d.sections.size(); ++s) {
    EXPECT_EQ(again.sections[s].backbone.free_length, d.sections[s].backbone.free_length);
    EXPECT_EQ(again.sections[s].backbone.plateau_stress, d.sections[s].backbone.plateau_stress);
  }
  const std::string flat = format_robot_yaml(parse_robot_description(with_body_backbone_keys(""), "p.yaml"));
  EXPECT_THAT(flat, Not(HasSubstr("free_length")));
  EXPECT_THAT(flat, Not(HasSubstr("plateau")));
}

TEST(RodsRobotFileErrors, ZeroOrNegativeValuesNameFileLineAndKey) {
  for (const std::string extra : {", free_length_mm: 0", ", free_length_mm: -1", ", plateau_stress_mpa: 0",
                                  ", plateau_stress_mpa: -450"}) {
    const std::string e = error_of(with_body_backbone_keys(extra));
    EXPECT_THAT(e, HasSubstr("bad.yaml:36:")) << extra;
    EXPECT_THAT(e, HasSubstr(extra.substr(2, extra.find(':') - 2))) << extra;
    EXPECT_THAT(e, HasSubstr("greater than zero")) << extra;
  }
}

TEST(RodsRobotFileErrors, AFreeLengthLongerThanThePitchIsRefused) {
  const std::string e = error_of(with_body_backbone_keys(", free_length_mm: 7"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:36:"));
  EXPECT_THAT(e, HasSubstr("free_length_mm"));
  EXPECT_THAT(e, HasSubstr("must not exceed the pitch, 6.875 mm"));
}

TEST(RodsRobotFileErrors, TheKeysOnAContinuousBackboneAreRefused) {
  const std::string e = error_of(test_text::with_backbone_keys("robots/tdcr-two-segment.yaml", ", free_length_mm: 1"));
  EXPECT_THAT(e, HasSubstr("free_length_mm"));
}

}  // namespace
}  // namespace slender::io
