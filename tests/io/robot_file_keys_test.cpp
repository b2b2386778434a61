// The robot file's field list: the key table of docs/robot-file.md is the list's, and every value
// outside its physical range is refused by key.
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "test_support.hpp"
#include "slender/io/json_output.hpp"
#include "slender/io/robot_file.hpp"
#include "slender/io/scene_file.hpp"

namespace slender::io {
namespace {

using test::read_file;

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kDefaultPath = std::string(SLENDER_SOURCE_DIR) + "/robots/aeroengine-16dof.yaml";
const std::string kTdcrPath = std::string(SLENDER_SOURCE_DIR) + "/robots/tdcr-two-segment.yaml";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string error_of(const std::string& text) {
  try {
    (void)parse_robot(text, "bad.yaml");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RobotFileKeys, TheDocsKeyTableIsTheFieldList) {
  const std::string doc = read_file(std::string(SLENDER_SOURCE_DIR) + "/docs/robot-file.md");
  const std::string begin = "<!-- key table: begin -->\n";
  const std::string end = "<!-- key table: end -->";
  const auto from = doc.find(begin);
  const auto to = doc.find(end);
  ASSERT_NE(from, std::string::npos) << "docs/robot-file.md has no " << begin;
  ASSERT_NE(to, std::string::npos) << "docs/robot-file.md has no " << end;
  const std::string table = doc.substr(from + begin.size(), to - from - begin.size());
  EXPECT_EQ(table, robot_file_key_table()) << "docs/robot-file.md's key table differs from the field list "
                                              "(src/io/detail/robot_schema.hpp); put this between the markers:\n"
                                           << robot_file_key_table();
}

TEST(RobotFileKeys, RangeMessagesNameTheRangeAndUnitReadably) {
  const std::string text = read_file(kDefaultPath);
  const std::string huge = error_of(replaced(text, "    length_mm: 55", "    length_mm: 1e300"));
  EXPECT_THAT(huge, HasSubstr("bad.yaml:32: key 'stages.body.length_mm': must lie in (0, 10000) mm, got 1e+300 mm"));
  const std::string digits = error_of(replaced(text, "    length_mm: 55", "    length_mm: 1" + std::string(308, '0')));
  EXPECT_THAT(digits, HasSubstr("got 1e+308 mm")) << digits;
  EXPECT_LT(digits.size(), 200u) << digits;
  EXPECT_THAT(error_of(replaced(text, "mass_g: 1.764625}", "mass_g: 12000}")),
              HasSubstr("key 'stages.body.disk.mass_g': must lie in [0, 10000) g, got 12000 g"));
  EXPECT_THAT(error_of(replaced(text, "    joints: 8", "    joints: 20001")),
              HasSubstr("key 'stages.body.joints': must be at most 1000, got 20001; the range is [1, 1000]"));
}

TEST(RobotFileKeys, FrictionStaysBetweenZeroAndTenOverTheTurnsACableCanMake) {
  const std::string text = read_file(kDefaultPath);
  const std::string negative =
      error_of(replaced(text, "mu_coefficients: [0.124102, 0.00352734, 0.000213522]", "mu_coefficients: [-0.5, 0, 0]"));
  EXPECT_THAT(negative, HasSubstr("key 'friction.mu_coefficients': μ(ψ) = c0 + c1·ψ + c2·ψ² is -0.5 at ψ = 0°"));
  // Negative past ψ = 11°, inside the 18° a tip joint can turn.
  const std::string falling = error_of(replaced(text, "mu_coefficients: [0.124102, 0.00352734, 0.000213522]",
                                                "mu_coefficients: [0.12, 0, -0.001]"));
  EXPECT_THAT(falling, HasSubstr("from 0° to 18°")) << falling;
  EXPECT_THAT(error_of(replaced(text, "mu_coefficients: [0.124102, 0.00352734, 0.000213522]",
                                "mu_coefficients: [1e300, 0, 0]")),
              HasSubstr("key 'friction.mu_coefficients[0]': must lie in [-1000000, 1000000], got 1e+300"));
  const std::string huge = error_of(replaced(text, "mu_coefficients: [0.124102, 0.00352734, 0.000213522]",
                                             "mu_coefficients: [0.12, 0, 0.1]"));
  EXPECT_THAT(huge, HasSubstr("is 32.52 at ψ = 18°; it must lie in [0, 10]")) << huge;
}

TEST(RobotFileKeys, CablesSharingAHoleMustFitInIt) {
  // Two ø0.5 mm cables share each ø1.0 mm hole of the TDCR benchmark; four fit (Σd² = 1 mm²), five do not.
  std::string text = read_file(kTdcrPath);
  auto with_cables = [&](int extra) {
    std::string more;
    for (int i = 0; i < extra; ++i)
      more += "  - {name: extra" + std::to_string(i) + ", section: 2, hole: {pitch_radius_mm: 10, phase_deg: 90, diameter_mm: 1.0}}\n";
    return text + more;
  };
  EXPECT_EQ(error_of(with_cables(2)), "no error");
  const std::string five = error_of(with_cables(3));
  EXPECT_THAT(five, HasSubstr("key 'cables[8].hole'")) << five;
  EXPECT_THAT(five, HasSubstr("do not fit")) << five;
}

TEST(RobotFileKeys, RobotShowJsonCarriesTheDescriptionInSi) {
  const model::RobotModel model = load_robot(kDefaultPath);
  const auto& d = model.description();
  const nlohmann::json j = robot_to_json(model)["description"];
  EXPECT_EQ(j["name"], "aeroengine-16dof");
  EXPECT_EQ(j["friction"]["psi_unit"], "rad");
  EXPECT_EQ(j["friction"]["mu_coefficients"][1].get<double>(), d.friction.coefficients[1]);
  EXPECT_EQ(j["tool"]["mass_kg"].get<double>(), 0.0);
  ASSERT_EQ(j["sections"].size(), 13u);
  EXPECT_EQ(j["sections"][0]["length_m"].get<double>(), 0.055);
  EXPECT_EQ(j["sections"][0]["disk"]["mass_kg"].get<double>(), 1.764625e-3);
  EXPECT_EQ(j["sections"][0]["interlock_rad"]["positive"].get<double>(), d.sections[0].interlock_positive);
  EXPECT_EQ(j["sections"][0]["backbone"]["youngs_modulus_pa"].get<double>(), 58e9);
  ASSERT_EQ(j["cables"].size(), 29u);
  EXPECT_EQ(j["cables"][0]["section"], 1);
  EXPECT_EQ(j["cables"][0]["hole"]["phase_rad"].get<double>(), d.cables[0].hole.phase);
  EXPECT_EQ(j["cables"][0]["axial_stiffness_n"].get<double>(), d.cables[0].axial_stiffness);
  EXPECT_FALSE(j["cables"][0].contains("effective_modulus_gpa"));
}

}  // namespace
}  // namespace slender::io
