#include "slender/io/robot_file.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "test_support.hpp"
#include "slender/core/units.hpp"

namespace slender::io {
namespace {

using test::read_file;

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kDefaultPath = std::string(SLENDER_SOURCE_DIR) + "/robots/aeroengine-16dof.yaml";
const std::string kTdcrPath = std::string(SLENDER_SOURCE_DIR) + "/robots/tdcr-two-segment.yaml";

const std::string& default_text() {
  static const std::string text = read_file(kDefaultPath);
  return text;
}

/// The default robot file with `from` (which must occur exactly once) replaced by `to`.
std::string substituted(const std::string& from, const std::string& to) {
  std::string text = default_text();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "not in the default robot file: " << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "more than once in the default robot file: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// 1-based line of the first occurrence of needle.
int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

/// Parses and compiles text as "bad.yaml"; returns the ParseError (fails the test when none is thrown).
ParseError parse_error(const std::string& text) {
  try {
    (void)parse_robot(text, "bad.yaml");
  } catch (const ParseError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a ParseError, got: " << e.what();
    return ParseError("", 0, "", "");
  }
  ADD_FAILURE() << "expected a ParseError, but the file parsed";
  return ParseError("", 0, "", "");
}

/// Asserts the error names file and line, the key and the reason.
void expect_error(const std::string& text, int line, const std::string& key, const std::string& reason) {
  const ParseError e = parse_error(text);
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.key(), key) << e.what();
  EXPECT_THAT(std::string(e.what()), HasSubstr("bad.yaml:" + std::to_string(line) + ":"));
  EXPECT_THAT(std::string(e.what()), HasSubstr("key '" + key + "'"));
  EXPECT_THAT(std::string(e.what()), HasSubstr(reason));
}

// ---------------------------------------------------------------------------------------------
// The two robot files

TEST(RobotFile, DefaultRobotHasThePapersTopology) {
  const model::RobotModel m = load_robot(kDefaultPath);
  EXPECT_EQ(m.description().name, "aeroengine-16dof");
  EXPECT_EQ(m.section_count(), 13);
  EXPECT_EQ(m.joint_count(), 110);
  EXPECT_EQ(m.coordinate_count(), 110);
  EXPECT_EQ(m.cable_count(), 29);
  EXPECT_EQ(m.dof(), 16);
  EXPECT_NEAR(m.total_length(), 0.715, 1e-12);
  EXPECT_NEAR(m.outer_diameter(), 12.7e-3, 1e-15);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(m.sections()[i].stage, "body");
  for (int i = 10; i < 13; ++i) EXPECT_EQ(m.sections()[i].stage, "tip");
}

TEST(RobotFile, DefaultRobotJointValues) {
  const model::RobotModel m = load_robot(kDefaultPath);
  const model::Joint& body = m.joints().front();
  EXPECT_EQ(body.kind, model::JointKind::Bevelled);
  EXPECT_NEAR(body.segment_length, 6.875e-3, 1e-15);
  const double inertia = 2.0 * units::kPi * std::pow(0.6e-3, 4) / 64.0;
  const double stiffness = 58e9 * inertia / (6.875e-3 - 3e-3);  // over the pitch less the disk
  EXPECT_NEAR(body.stiffness, stiffness, 1e-12 * stiffness);
  EXPECT_NEAR(body.upper, units::deg_to_rad(11.25), 1e-15);
  EXPECT_NEAR(body.lower, -units::deg_to_rad(1.25), 1e-15);
  EXPECT_NEAR(body.disk_mass, 141.17e-3 / 80, 1e-15);

  const model::Joint& tip = m.joints()[80];
  EXPECT_EQ(tip.kind, model::JointKind::TwinPivot);
  EXPECT_EQ(tip.axis, model::JointAxis::Y);
  EXPECT_NEAR(tip.segment_length, 5.5e-3, 1e-15);
  EXPECT_NEAR(tip.upper, units::deg_to_rad(18.0), 1e-15);
  EXPECT_NEAR(tip.disk_mass, 51.99e-3 / 30, 1e-15);
}

TEST(RobotFile, DefaultRobotCableValues) {
  const model::RobotModel m = load_robot(kDefaultPath);
  const model::Cable& body = m.cables()[m.find_cable("s1+")];
  const double body_ea = 100e9 * units::kPi * 0.9e-3 * 0.9e-3 / 4.0;
  EXPECT_NEAR(body.axial_stiffness, body_ea, 1e-12 * body_ea);
  EXPECT_NEAR(body.diameter, 0.9e-3, 1e-15);
  EXPECT_DOUBLE_EQ(body.breaking_load, 560.0);
  EXPECT_DOUBLE_EQ(body.rated_load, 185.0);
  EXPECT_DOUBLE_EQ(body.pretension, 5.0);
  EXPECT_NEAR(body.outside_length, 0.3, 1e-15);
  EXPECT_EQ(body.section, 0);

  const model::Cable& tip = m.cables()[m.find_cable("s13c2")];
  const double tip_ea = 100e9 * units::kPi * 0.75e-3 * 0.75e-3 / 4.0;
  EXPECT_NEAR(tip.axial_stiffness, tip_ea, 1e-12 * tip_ea);
  EXPECT_EQ(tip.section, 12);
  EXPECT_EQ(static_cast<int>(tip.pieces.size()), 110);

  const auto& d = m.description();
  EXPECT_NEAR(d.cables[0].hole.pitch_radius, 5.7e-3, 1e-15);
  EXPECT_NEAR(d.cables[0].hole.phase, units::kPi / 2, 1e-15);
  EXPECT_NEAR(d.cables[0].hole.diameter, 1.0e-3, 1e-15);
}

TEST(RobotFile, DefaultRobotPoseAndGravity) {
  const auto d = load_robot_description(kDefaultPath);
  EXPECT_EQ(d.gravity_W, Vector3(0, 0, -9.81));
  EXPECT_EQ(d.base.rotation_xyz, Vector3(units::kPi, 0, 0));
  EXPECT_EQ(d.base.position, Vector3::Zero());
  EXPECT_EQ(d.tool_mass, 0.0);
}

/// The default robot file with its mu_coefficients line replaced.
std::string with_friction(const std::string& psi_unit, const std::string& coefficients) {
  std::string text = substituted("psi_unit: deg", "psi_unit: " + psi_unit);
  const auto at = text.find("mu_coefficients: [");
  const auto end = text.find('\n', at);
  text.replace(at, end - at, "mu_coefficients: " + coefficients);
  return text;
}

TEST(RobotFile, FrictionInDegreesIsConvertedToRadians) {
  const auto d = parse_robot_description(with_friction("deg", "[0.12, 0.004, 0.0002]"), "friction.yaml");
  EXPECT_DOUBLE_EQ(d.friction.coefficients[0], 0.12);
  EXPECT_DOUBLE_EQ(d.friction.coefficients[1], 0.004 * units::kDegPerRad);
  EXPECT_DOUBLE_EQ(d.friction.coefficients[2], 0.0002 * units::kDegPerRad * units::kDegPerRad);
  EXPECT_NEAR(d.friction.mu(units::deg_to_rad(10.0)), 0.12 + 0.04 + 0.02, 1e-12);
  const auto r = parse_robot_description(with_friction("rad", "[0.1, 0.2, 0.3]"), "friction.yaml");
  EXPECT_EQ(r.friction.coefficients, (std::array<double, 3>{0.1, 0.2, 0.3}));
}

TEST(RobotFile, TdcrParses) {
  const model::RobotModel m = load_robot(kTdcrPath);
  EXPECT_EQ(m.section_count(), 2);
  EXPECT_EQ(m.coordinate_count(), 60);  // 20 continuous joints × (bend_x, bend_y, twist)
  EXPECT_EQ(m.cable_count(), 6);
  EXPECT_EQ(m.dof(), 4);
  EXPECT_FALSE(m.description().sections[0].has_limits);
  EXPECT_DOUBLE_EQ(m.cables()[0].axial_stiffness, 20000.0);
  EXPECT_TRUE(std::isinf(m.joints()[0].upper));
}

TEST(RobotFile, DefaultRobotPathFindsTheFile) {
  const std::string path = default_robot_path();
  EXPECT_TRUE(std::filesystem::is_regular_file(path)) << path;
  EXPECT_THAT(path, HasSubstr("robots/aeroengine-16dof.yaml"));
  EXPECT_TRUE(std::filesystem::is_directory(std::filesystem::path(data_directory()) / "robots"));
}

// ---------------------------------------------------------------------------------------------
// Round trip

void expect_equal(const model::RobotDescription& a, const model::RobotDescription& b) {
  EXPECT_EQ(a.format_version, b.format_version);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.summary, b.summary);
  EXPECT_EQ(a.gravity_W, b.gravity_W);
  EXPECT_EQ(a.base.position, b.base.position);
  EXPECT_EQ(a.base.rotation_xyz, b.base.rotation_xyz);
  EXPECT_EQ(a.tool.position, b.tool.position);
  EXPECT_EQ(a.tool.rotation_xyz, b.tool.rotation_xyz);
  EXPECT_EQ(a.tool_mass, b.tool_mass);
  EXPECT_EQ(a.friction.coefficients, b.friction.coefficients);
  ASSERT_EQ(a.sections.size(), b.sections.size());
  for (std::size_t i = 0; i < a.sections.size(); ++i) {
    SCOPED_TRACE("section " + std::to_string(i));
    const auto& s = a.sections[i];
    const auto& t = b.sections[i];
    EXPECT_EQ(s.stage, t.stage);
    EXPECT_EQ(s.joint_kind, t.joint_kind);
    EXPECT_EQ(s.length, t.length);
    EXPECT_EQ(s.joint_count, t.joint_count);
    EXPECT_EQ(s.disk.outer_diameter, t.disk.outer_diameter);
    EXPECT_EQ(s.disk.inner_diameter, t.disk.inner_diameter);
    EXPECT_EQ(s.disk.thickness, t.disk.thickness);
    EXPECT_EQ(s.disk.mass, t.disk.mass);
    EXPECT_EQ(s.interlock_positive, t.interlock_positive);
    EXPECT_EQ(s.interlock_negative, t.interlock_negative);
    EXPECT_EQ(s.has_limits, t.has_limits);
    EXPECT_EQ(s.backbone.youngs_modulus, t.backbone.youngs_modulus);
    EXPECT_EQ(s.backbone.rod_diameter, t.backbone.rod_diameter);
    EXPECT_EQ(s.backbone.rod_count, t.backbone.rod_count);
    EXPECT_EQ(s.backbone.rod_offset, t.backbone.rod_offset);
  }
  ASSERT_EQ(a.cables.size(), b.cables.size());
  auto same_hole = [](const model::HoleDescription& h, const model::HoleDescription& k) {
    return h.pitch_radius == k.pitch_radius && h.phase == k.phase && h.diameter == k.diameter;
  };
  for (std::size_t i = 0; i < a.cables.size(); ++i) {
    SCOPED_TRACE("cable " + std::to_string(i));
    const auto& c = a.cables[i];
    const auto& d = b.cables[i];
    EXPECT_EQ(c.name, d.name);
    EXPECT_EQ(c.section, d.section);
    EXPECT_TRUE(same_hole(c.hole, d.hole));
    ASSERT_EQ(c.stage_holes.size(), d.stage_holes.size());
    for (const auto& [stage, hole] : c.stage_holes) {
      ASSERT_TRUE(d.stage_holes.count(stage)) << stage;
      EXPECT_TRUE(same_hole(hole, d.stage_holes.at(stage))) << stage;
    }
    EXPECT_EQ(c.diameter, d.diameter);
    EXPECT_EQ(c.axial_stiffness, d.axial_stiffness);
    EXPECT_EQ(c.breaking_load, d.breaking_load);
    EXPECT_EQ(c.rated_load, d.rated_load);
    EXPECT_EQ(c.pretension, d.pretension);
    EXPECT_EQ(c.outside_length, d.outside_length);
  }
}

TEST(RobotFileRoundTrip, DefaultRobotIsExact) {
  const auto original = load_robot_description(kDefaultPath);
  const std::string flat = format_robot_yaml(original);
  const auto again = parse_robot_description(flat, "flat.yaml");
  expect_equal(original, again);
  EXPECT_EQ(format_robot_yaml(again), flat);
  EXPECT_NO_THROW((void)parse_robot(flat, "flat.yaml"));
  // Flat: no stage defaults, explicit EA, ψ in rad.
  EXPECT_THAT(flat, HasSubstr("axial_stiffness_n:"));
  EXPECT_THAT(flat, Not(HasSubstr("effective_modulus_gpa")));
  EXPECT_THAT(flat, HasSubstr("psi_unit: rad"));
  EXPECT_THAT(flat, HasSubstr("length_mm: 55\n"));
  EXPECT_THAT(flat, HasSubstr("outer_diameter_mm: 12.7,"));
}

TEST(RobotFileRoundTrip, TdcrIsExact) {
  const auto original = load_robot_description(kTdcrPath);
  const std::string flat = format_robot_yaml(original);
  expect_equal(original, parse_robot_description(flat, "flat.yaml"));
  EXPECT_THAT(flat, Not(HasSubstr("interlock_deg")));
}

TEST(RobotFileRoundTrip, AwkwardValuesAreExact) {
  auto d = load_robot_description(kDefaultPath);
  d.name = "robot: \"#1\"";
  d.summary = "two\nlines, with 'quotes' and ø";
  d.sections[3].length = 0.1 / 3.0;  // no short decimal in mm
  d.sections[3].disk.mass = 1.0 / 7.0 * 1e-3;
  d.sections[3].interlock_positive = 0.123456789012345678;
  d.cables[5].hole.phase = -2.0 / 3.0;
  d.cables[5].axial_stiffness = std::nextafter(63617.0, 1e9);
  d.cables[25].stage_holes["tip"] = {4.3e-3, 1.0 / 3.0, 0.85e-3};
  d.base.rotation_xyz = Vector3(0.1, -0.2, std::nextafter(units::kPi, 0.0));
  d.friction.coefficients = {0.1, 1.0 / 3.0, -1e-17};
  const auto again = parse_robot_description(format_robot_yaml(d), "flat.yaml");
  expect_equal(d, again);
}

TEST(RobotFileRoundTrip, ContinuousLimits) {
  auto d = load_robot_description(kTdcrPath);
  d.sections[1].has_limits = true;
  d.sections[1].interlock_positive = units::deg_to_rad(30.0);
  d.sections[1].interlock_negative = units::deg_to_rad(20.0);
  const std::string flat = format_robot_yaml(d);
  EXPECT_THAT(flat, HasSubstr("limits_deg: {positive: "));
  expect_equal(d, parse_robot_description(flat, "flat.yaml"));
}

// ---------------------------------------------------------------------------------------------
// Stage overrides

TEST(RobotFile, SectionOverridesItsStage) {
  const std::string text = substituted("  - {stage: body}   # section 3",
                                       "  - {stage: body, length_mm: 50, disk: {outer_diameter_mm: 12, "
                                       "inner_diameter_mm: 6, thickness_mm: 2, mass_g: 1.5}}");
  const auto d = parse_robot_description(text, "override.yaml");
  EXPECT_DOUBLE_EQ(d.sections[2].length, 0.050);
  EXPECT_DOUBLE_EQ(d.sections[2].disk.outer_diameter, 0.012);
  EXPECT_DOUBLE_EQ(d.sections[2].disk.mass, 1.5e-3);
  EXPECT_EQ(d.sections[2].joint_count, 8);  // from the stage
  EXPECT_DOUBLE_EQ(d.sections[1].length, 0.055);
}

TEST(RobotFile, CableOverridesItsStageDefaults) {
  const std::string text = substituted("{name: s1-, section: 1, hole: {pitch_radius_mm: 5.7, phase_deg: -90, diameter_mm: 1.0}}",
                                       "{name: s1-, section: 1, hole: {pitch_radius_mm: 5.7, phase_deg: -90, diameter_mm: 1.0}, "
                                       "axial_stiffness_n: 50000, pretension_n: 7, holes: {tip: {pitch_radius_mm: 4.2, "
                                       "phase_deg: -90, diameter_mm: 1.0}}}");
  const auto d = parse_robot_description(text, "override.yaml");
  EXPECT_DOUBLE_EQ(d.cables[1].axial_stiffness, 50000.0);
  EXPECT_DOUBLE_EQ(d.cables[1].pretension, 7.0);
  EXPECT_DOUBLE_EQ(d.cables[1].breaking_load, 560.0);
  ASSERT_EQ(d.cables[1].stage_holes.count("tip"), 1u);
  EXPECT_DOUBLE_EQ(d.cables[1].stage_holes.at("tip").pitch_radius, 4.2e-3);
}

// ---------------------------------------------------------------------------------------------
// Bad input: one clear error each, naming file, line, key and reason

TEST(RobotFileErrors, UnknownKey) {
  const std::string text = substituted("  mass_g: 0\n", "  mass_g: 0\n  colour: red\n");
  expect_error(text, line_of(text, "colour"), "tool.colour", "unknown key 'colour'");
}

TEST(RobotFileErrors, MisspelledKeySuggestsTheClosest) {
  const std::string text =
      substituted("{name: s3+, section: 3, hole: {pitch_radius_mm", "{name: s3+, section: 3, hole: {pitch_radious_mm");
  expect_error(text, line_of(text, "s3+"), "cables[4].hole.pitch_radious_mm", "did you mean 'pitch_radius_mm'?");
}

TEST(RobotFileErrors, MissingKey) {
  const std::string text = substituted("inner_diameter_mm: 6.5, thickness_mm: 3.0, mass_g: 1.764625",
                                       "inner_diameter_mm: 6.5, mass_g: 1.764625");
  expect_error(text, line_of(text, "mass_g: 1.764625"), "stages.body.disk.thickness_mm", "missing key 'thickness_mm'");
}

TEST(RobotFileErrors, MissingKeyInASection) {
  const std::string text = substituted("    joints: 8\n", "");
  expect_error(text, line_of(text, "{stage: body}   # section 1"), "sections[0].joints",
               "neither this section nor its stage 'body' gives it");
}

TEST(RobotFileErrors, MissingTopLevelKey) {
  const std::string text = substituted("gravity_m_s2: [0, 0, -9.81]\n", "");
  expect_error(text, 1, "gravity_m_s2", "missing key 'gravity_m_s2'");
}

TEST(RobotFileErrors, UnitMissing) {
  const std::string text = substituted("    length_mm: 55\n    joints: 8", "    length: 55\n    joints: 8");
  expect_error(text, line_of(text, "length: 55"), "stages.body.length", "give the unit in the key: length_mm");
}

TEST(RobotFileErrors, WrongUnit) {
  const std::string text = substituted("    length_mm: 55\n    joints: 8", "    length_cm: 5.5\n    joints: 8");
  expect_error(text, line_of(text, "length_cm"), "stages.body.length_cm", "unknown unit 'cm'; this key takes mm");
}

TEST(RobotFileErrors, NegativeLength) {
  const std::string text = substituted("    length_mm: 55\n    joints: 8", "    length_mm: -55\n    joints: 8");
  expect_error(text, line_of(text, "length_mm: -55"), "stages.body.length_mm", "must be greater than zero, got -55 mm");
}

TEST(RobotFileErrors, ZeroLengthInASection) {
  const std::string text = substituted("  - {stage: body}   # section 3", "  - {stage: body, length_mm: 0}");
  expect_error(text, line_of(text, "length_mm: 0}"), "sections[2].length_mm", "must be greater than zero, got 0 mm");
}

TEST(RobotFileErrors, NonNumericValue) {
  const std::string text = substituted("mass_g: 1.764625}", "mass_g: heavy}");
  expect_error(text, line_of(text, "heavy"), "stages.body.disk.mass_g", "expected a number in g, got 'heavy'");
}

TEST(RobotFileErrors, WholeNumberExpected) {
  const std::string text = substituted("    joints: 10\n", "    joints: 10.5\n");
  expect_error(text, line_of(text, "joints: 10.5"), "stages.tip.joints", "expected a whole number, got '10.5'");
}

TEST(RobotFileErrors, WrongType) {
  const std::string text = substituted("base:\n  position_mm: [0, 0, 0]\n  rotation_deg: [180, 0, 0]\n", "base: 5\n");
  expect_error(text, line_of(text, "base: 5"), "base", "expected base (a map of keys), got a single value");
}

TEST(RobotFileErrors, ListOfWrongLength) {
  const std::string text = substituted("gravity_m_s2: [0, 0, -9.81]", "gravity_m_s2: [0, -9.81]");
  expect_error(text, line_of(text, "gravity_m_s2"), "gravity_m_s2", "expected a list of 3 numbers, got 2");
}

TEST(RobotFileErrors, ModulusAndStiffnessBoth) {
  const std::string text = substituted("{diameter_mm: 0.75, effective_modulus_gpa: 100,",
                                       "{diameter_mm: 0.75, effective_modulus_gpa: 100, axial_stiffness_n: 44000,");
  expect_error(text, line_of(text, "axial_stiffness_n: 44000"), "stages.tip.cable.axial_stiffness_n",
               "not both");
}

TEST(RobotFileErrors, DuplicateKey) {
  const std::string text = substituted("    joints: 10\n", "    joints: 10\n    joints: 12\n");
  expect_error(text, line_of(text, "joints: 12"), "stages.tip.joints",
               "duplicate key; it is already given on line " + std::to_string(line_of(text, "joints: 10")));
}

TEST(RobotFileErrors, BadPsiUnit) {
  const std::string text = substituted("psi_unit: deg", "psi_unit: degrees");
  expect_error(text, line_of(text, "psi_unit: degrees"), "friction.psi_unit", "expected deg or rad");
}

TEST(RobotFileErrors, HoleOutsideTheDisk) {
  const std::string text = substituted("{name: s1+, section: 1, hole: {pitch_radius_mm: 5.7,",
                                       "{name: s1+, section: 1, hole: {pitch_radius_mm: 6.5,");
  expect_error(text, line_of(text, "s1+"), "cables[0].hole", "lies outside the ø12.700 mm disk");
}

TEST(RobotFileErrors, HoleInsideTheWorkingChannel) {
  const std::string text = substituted("{name: s1+, section: 1, hole: {pitch_radius_mm: 5.7,",
                                       "{name: s1+, section: 1, hole: {pitch_radius_mm: 3.4,");
  expect_error(text, line_of(text, "s1+"), "cables[0].hole", "cuts into the ø6.500 mm working channel");
}

TEST(RobotFileErrors, TwoHolesOverlap) {
  const std::string text = substituted("{name: s2+, section: 2, hole: {pitch_radius_mm: 5.7, phase_deg: 72,",
                                       "{name: s2+, section: 2, hole: {pitch_radius_mm: 5.7, phase_deg: 85,");
  expect_error(text, line_of(text, "s2+"), "cables[2].hole", "overlaps the hole of cable 's1+'");
}

TEST(RobotFileErrors, HoleOverlapsABackboneRod) {
  const std::string text = substituted("{name: s1+, section: 1, hole: {pitch_radius_mm: 5.7, phase_deg: 90,",
                                       "{name: s1+, section: 1, hole: {pitch_radius_mm: 4.2, phase_deg: 0,");
  expect_error(text, line_of(text, "s1+"), "cables[0].hole", "overlaps a backbone rod of section 1");
}

TEST(RobotFileErrors, StageHoleErrorPointsAtTheStageHole) {
  const std::string text = substituted(
      "{name: s1+, section: 1, hole: {pitch_radius_mm: 5.7, phase_deg: 90, diameter_mm: 1.0}}",
      "{name: s1+, section: 1, hole: {pitch_radius_mm: 5.7, phase_deg: 90, diameter_mm: 1.0},\n"
      "     holes: {body: {pitch_radius_mm: 6.5, phase_deg: 90, diameter_mm: 1.0}}}");
  expect_error(text, line_of(text, "holes: {body"), "cables[0].holes.body", "lies outside");
}

TEST(RobotFileErrors, CableAtASectionThatDoesNotExist) {
  const std::string text = substituted("{name: s13c2, section: 13,", "{name: s13c2, section: 14,");
  expect_error(text, line_of(text, "s13c2"), "cables[28].section",
               "anchored at section 14, but the robot has sections 1 to 13");
}

TEST(RobotFileErrors, InterlockAngleZero) {
  const std::string text = substituted("interlock_deg: {positive: 11.25,", "interlock_deg: {positive: 0,");
  const ParseError e = parse_error(text);
  expect_error(text, line_of(text, "positive: 0,"), "sections[0].interlock_deg.positive",
               "interlock angle must lie in (0°, 90°), got 0°");
  EXPECT_THAT(std::string(e.what()), HasSubstr("stages.body.interlock_deg.positive"));
}

TEST(RobotFileErrors, InterlockAngle95) {
  const std::string text = substituted("interlock_deg: {positive: 18,", "interlock_deg: {positive: 95,");
  expect_error(text, line_of(text, "positive: 95,"), "sections[10].interlock_deg.positive",
               "interlock angle must lie in (0°, 90°), got 95°");
}

TEST(RobotFileErrors, InterlockOnAContinuousJoint) {
  std::string text = read_file(kTdcrPath);
  const std::string from = "    joints: 10\n";
  text.replace(text.find(from), from.size(), from + "    interlock_deg: {positive: 10, negative: 10}\n");
  const ParseError e = [&] {
    try {
      (void)parse_robot(text, "bad.yaml");
    } catch (const ParseError& error) {
      return error;
    }
    return ParseError("", 0, "", "no error");
  }();
  EXPECT_EQ(e.line(), line_of(text, "interlock_deg"));
  EXPECT_EQ(e.key(), "stages.segment.interlock_deg");
  EXPECT_THAT(std::string(e.what()), HasSubstr("limits_deg"));
}

TEST(RobotFileErrors, UnknownStage) {
  const std::string text = substituted("  - {stage: tip}    # section 11", "  - {stage: tipp}   # section 11");
  expect_error(text, line_of(text, "stage: tipp"), "sections[10].stage", "unknown stage 'tipp'; did you mean 'tip'?");
}

TEST(RobotFileErrors, YamlSyntaxError) {
  const std::string text = substituted("  - {stage: body}   # section 4", "  - {stage: body}}  # section 4");
  const ParseError e = parse_error(text);
  const int line = line_of(text, "section 4");
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_THAT(std::string(e.what()), HasSubstr("bad.yaml:" + std::to_string(line) + ":"));
  EXPECT_THAT(std::string(e.what()), HasSubstr("YAML syntax error"));
}

TEST(RobotFileErrors, StrayCommaIsASyntaxErrorNotAHang) {
  // yaml-cpp 0.7 neither reports nor gets past a document that starts with ','.
  const std::string text = substituted("# Values are the paper's", ", Values are the paper's");
  const ParseError e = parse_error(text);
  EXPECT_EQ(e.line(), 2) << e.what();
  EXPECT_THAT(std::string(e.what()), HasSubstr("YAML syntax error: unexpected ','"));
}

TEST(RobotFileErrors, TwoDocuments) {
  const ParseError e = parse_error(default_text() + "---\nname: other\n");
  EXPECT_THAT(std::string(e.what()), HasSubstr("more than one YAML document"));
}

TEST(RobotFileErrors, EmptyFile) {
  const ParseError e = parse_error("# nothing here\n");
  EXPECT_THAT(std::string(e.what()), HasSubstr("holds no robot description"));
}

TEST(RobotFileErrors, MissingFile) {
  const std::string path = "/nonexistent/slender/no-such-robot.yaml";
  try {
    (void)load_robot(path);
    ADD_FAILURE() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_THAT(std::string(e.what()), HasSubstr(path));
    EXPECT_THAT(std::string(e.what()), HasSubstr("cannot read the robot file: no such file"));
  }
}

TEST(RobotFileErrors, FormatVersion2) {
  const std::string text = substituted("format_version: 1", "format_version: 2");
  expect_error(text, line_of(text, "format_version"), "format_version",
               "unsupported format version 2 (this build reads version 1)");
}

TEST(RobotFileErrors, SectionCannotSetCableProperties) {
  const std::string text = substituted("  - {stage: body}   # section 5", "  - {stage: body, cable: {pretension_n: 3}}");
  expect_error(text, line_of(text, "cable: {pretension_n: 3}"), "sections[4].cable", "cannot set cable properties");
}

}  // namespace
}  // namespace slender::io
