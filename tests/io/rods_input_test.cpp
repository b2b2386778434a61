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

TEST(RodsRobotFile, TheDefaultRodsBendOverThePitchLessTheDisk) {
  // Two rods ø0.6 mm, E 58 GPa: the body bends them over 6.875 − 3 mm, the tip over 5.5 − 3 mm;
  // linear (the default robot file gives no plateau).
  const auto robot = parse_robot(test::read_file(test::source_path("robots/aeroengine-16dof.yaml")), "r.yaml");
  const double inertia = 2 * M_PI * std::pow(0.6e-3, 4) / 64;
  const auto& body = robot.joints()[0];
  const auto& tip = robot.joints().back();
  EXPECT_NEAR(body.stiffness, 58e9 * inertia / 3.875e-3, 1e-12);
  EXPECT_NEAR(tip.stiffness, 58e9 * inertia / 2.5e-3, 1e-12);
  EXPECT_FALSE(std::isfinite(body.moment_limit));
  EXPECT_NEAR(body.rod_strain_per_rad, 0.6e-3 / (2 * 3.875e-3), 1e-15);
  EXPECT_NEAR(tip.rod_strain_per_rad, 0.6e-3 / (2 * 2.5e-3), 1e-15);
  EXPECT_EQ(body.rod_strain_limit, 0.06);
}

TEST(RodsRobotFile, AGivenFreeLengthAndPlateauSetTheJointsLaw) {
  const auto robot = parse_robot(with_body_backbone_keys(", free_length_mm: 6.875, plateau_stress_mpa: 450"), "p.yaml");
  const auto plain = parse_robot(test::read_file(test::source_path("robots/aeroengine-16dof.yaml")), "r.yaml");
  EXPECT_NEAR(plain.joints()[0].stiffness / robot.joints()[0].stiffness, 6.875 / 3.875, 1e-12);
  EXPECT_NEAR(robot.joints()[0].moment_limit, 2 * 450e6 * std::pow(0.6e-3, 3) / 6, 1e-15);
  // The tip stage keeps the default: linear over its free length.
  EXPECT_EQ(robot.joints().back().stiffness, plain.joints().back().stiffness);
  EXPECT_FALSE(std::isfinite(robot.joints().back().moment_limit));
}

TEST(RodsRobotFile, TheKeysRoundTripThroughTheFlatFormAndDefaultsAreNotWritten) {
  const auto d = parse_robot_description(
      with_body_backbone_keys(", free_length_mm: 3.5, plateau_stress_mpa: 450, strain_limit_pct: 4"), "in.yaml");
  const auto again = parse_robot_description(format_robot_yaml(d), "flat.yaml");
  EXPECT_EQ(d.sections[0].backbone.strain_limit, 0.04);
  for (std::size_t s = 0; s < d.sections.size(); ++s) {
    EXPECT_EQ(again.sections[s].backbone.free_length, d.sections[s].backbone.free_length);
    EXPECT_EQ(again.sections[s].backbone.plateau_stress, d.sections[s].backbone.plateau_stress);
    EXPECT_EQ(again.sections[s].backbone.strain_limit, d.sections[s].backbone.strain_limit);
  }
  const std::string flat = format_robot_yaml(
      parse_robot_description(test::read_file(test::source_path("robots/aeroengine-16dof.yaml")), "p.yaml"));
  EXPECT_THAT(flat, Not(HasSubstr("free_length")));
  EXPECT_THAT(flat, Not(HasSubstr("strain_limit")));
  EXPECT_THAT(flat, Not(HasSubstr("plateau")));
}

TEST(RodsRobotFileErrors, ZeroOrNegativeValuesNameFileLineAndKey) {
  for (const std::string extra : {", free_length_mm: 0", ", free_length_mm: -1", ", strain_limit_pct: 0",
                                  ", plateau_stress_mpa: 0", ", plateau_stress_mpa: -450"}) {
    const std::string e = error_of(with_body_backbone_keys(extra));
    EXPECT_THAT(e, HasSubstr("bad.yaml:36:")) << extra;
    EXPECT_THAT(e, HasSubstr(extra.substr(2, extra.find(':') - 2))) << extra;
    EXPECT_THAT(e, HasSubstr("greater than zero")) << extra;
  }
}

TEST(RodsRobotFileErrors, AStrainLimitAboveTenPercentIsRefused) {
  const std::string e = error_of(with_body_backbone_keys(", strain_limit_pct: 12"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:36:"));
  EXPECT_THAT(e, HasSubstr("strain_limit_pct"));
  EXPECT_THAT(e, HasSubstr("10"));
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
