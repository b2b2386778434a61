// The robot-file keys of a continuous backbone's torsion and the joint-coordinate input and output
// of a robot that twists (issue 17).
#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "slender/io/configuration_input.hpp"
#include "slender/io/json_output.hpp"
#include "robot_text_support.hpp"
#include "slender/io/robot_file.hpp"
#include "test_support.hpp"

namespace slender::io {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string& tdcr_text() {
  static const std::string text = test::read_file(test::source_path("robots/tdcr-two-segment.yaml"));
  return text;
}

/// The TDCR file with its backbone line's closing brace replaced by `extra` + "}".
std::string with_backbone_keys(const std::string& extra) {
  return test_text::with_backbone_keys("robots/tdcr-two-segment.yaml", extra);
}

using test_text::error_of;

TEST(TwistRobotFile, PoissonRatioDefaultsTo03AndSetsG) {
  const auto d = parse_robot_description(tdcr_text(), "tdcr.yaml");
  EXPECT_EQ(d.sections[0].backbone.poisson_ratio, 0.3);
  EXPECT_EQ(d.sections[0].backbone.shear_modulus, 0.0);
  EXPECT_EQ(d.sections[0].backbone.torsion, model::Torsion::Free);
  EXPECT_NEAR(model::shear_modulus(d.sections[0].backbone), 54e9 / 2.6, 1e-3);
  const auto robot = parse_robot(with_backbone_keys(", poisson_ratio: 0.35"), "nu.yaml");
  EXPECT_NEAR(robot.joints()[0].torsional_stiffness,
              54e9 / 2.7 * 3.14159265358979323846 * std::pow(1.4e-3, 4) / 32 / 0.02, 1e-12);
}

TEST(TwistRobotFile, ShearModulusInGpaGivesGItself) {
  const auto d = parse_robot_description(with_backbone_keys(", shear_modulus_gpa: 20"), "g.yaml");
  EXPECT_EQ(d.sections[0].backbone.shear_modulus, 20e9);
  EXPECT_EQ(model::shear_modulus(d.sections[0].backbone), 20e9);
}

TEST(TwistRobotFile, TorsionRigidDropsTheTwistCoordinate) {
  const auto robot = parse_robot(with_backbone_keys(", torsion: rigid"), "rigid.yaml");
  EXPECT_EQ(robot.coordinate_count(), 40);
  EXPECT_FALSE(robot.has_twist());
}

TEST(TwistRobotFile, TheKeysRoundTripThroughTheFlatForm) {
  for (const std::string extra : {", poisson_ratio: 0.33", ", shear_modulus_gpa: 21.5", ", torsion: rigid"}) {
    const auto d = parse_robot_description(with_backbone_keys(extra), "in.yaml");
    const auto again = parse_robot_description(format_robot_yaml(d), "flat.yaml");
    for (std::size_t s = 0; s < d.sections.size(); ++s) {
      EXPECT_EQ(again.sections[s].backbone.poisson_ratio, d.sections[s].backbone.poisson_ratio) << extra;
      EXPECT_EQ(again.sections[s].backbone.shear_modulus, d.sections[s].backbone.shear_modulus) << extra;
      EXPECT_EQ(again.sections[s].backbone.torsion, d.sections[s].backbone.torsion) << extra;
    }
  }
  // Defaults are not written out.
  const std::string flat = format_robot_yaml(parse_robot_description(tdcr_text(), "tdcr.yaml"));
  EXPECT_THAT(flat, Not(HasSubstr("poisson_ratio")));
  EXPECT_THAT(flat, Not(HasSubstr("torsion")));
}

TEST(TwistRobotFileErrors, APoissonRatioOutsideItsRangeNamesKeyAndLine) {
  const std::string e = error_of(with_backbone_keys(", poisson_ratio: 0.6"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:17:"));
  EXPECT_THAT(e, HasSubstr("poisson_ratio"));
  EXPECT_THAT(e, HasSubstr("(-1, 0.5)"));
}

TEST(TwistRobotFileErrors, PoissonRatioAndShearModulusTogetherAreRefused) {
  const std::string e = error_of(with_backbone_keys(", poisson_ratio: 0.35, shear_modulus_gpa: 20"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:17:"));
  EXPECT_THAT(e, HasSubstr("not both"));
}

TEST(TwistRobotFileErrors, AnUnknownTorsionWordSuggestsTheClosest) {
  const std::string e = error_of(with_backbone_keys(", torsion: rigd"));
  EXPECT_THAT(e, HasSubstr("expected free or rigid, got 'rigd'"));
  EXPECT_THAT(e, HasSubstr("did you mean 'rigid'?"));
}

TEST(TwistRobotFileErrors, TorsionKeysOnABevelledSectionAreRefused) {
  std::string text = test::read_file(test::source_path("robots/aeroengine-16dof.yaml"));
  const std::string from = "material: NiTi";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "material: NiTi, poisson_ratio: 0.33");
  const std::string e = error_of(text);
  EXPECT_THAT(e, HasSubstr("torsion-rigid"));
  EXPECT_THAT(e, HasSubstr("backbone"));
}

TEST(TwistJointInput, JointsDegTakesThreeNumbersPerContinuousJointAndSaysSo) {
  const auto& model = test::tdcr_robot();
  std::string forty;
  for (int i = 0; i < 40; ++i) forty += (i ? "," : "") + std::string("1");
  try {
    (void)parse_joints_deg(model, forty);
    ADD_FAILURE() << "40 numbers for 60 coordinates parsed";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(std::string(e.what()),
                HasSubstr("--joints-deg: expected 60 joint coordinates for 20 joints (3 per continuous joint: bend_x, "
                          "bend_y, twist), got 40"));
  }
  std::string sixty = forty;
  for (int i = 0; i < 20; ++i) sixty += ",2";
  const VectorX q = parse_joints_deg(model, sixty);
  EXPECT_NEAR(q[59], 2.0 * 3.14159265358979323846 / 180.0, 1e-15);
}

TEST(TwistJointInput, ThePapersRobotKeepsItsMessage) {
  try {
    (void)parse_joints_deg(test::default_robot(), "1,2");
    ADD_FAILURE();
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("expected 110 joint angles, got 2"));
  }
}

TEST(TwistJson, RobotAndConfigurationNameEveryCoordinate) {
  const auto& model = test::tdcr_robot();
  const auto j = robot_to_json(model);
  ASSERT_EQ(j["joint_coordinates"].size(), 60u);
  EXPECT_EQ(j["joint_coordinates"][2], "s1j1.twist");
  EXPECT_EQ(j["joints"][0]["coordinates"], nlohmann::json({"bend_x", "bend_y", "twist"}));
  EXPECT_GT(j["joints"][0]["torsional_stiffness_nm_per_rad"].get<double>(), 0.0);
  VectorX q = VectorX::Zero(60);
  q[2] = 0.01;
  q[5] = 0.02;
  const auto c = configuration_to_json(model, q);
  EXPECT_NEAR(c[0]["twist_rad"].get<double>(), 0.03, 1e-15);
  const auto paper = robot_to_json(test::default_robot());
  EXPECT_FALSE(paper.contains("joint_coordinates"));
  EXPECT_FALSE(paper["joints"][0].contains("coordinates"));
}

}  // namespace
}  // namespace slender::io
