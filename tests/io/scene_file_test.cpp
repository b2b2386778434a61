// Scene and configuration files read through the robot file's reader: file:line:key, suggestions,
// exact decimals and physical ranges.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "slender/io/configuration_input.hpp"
#include "slender/io/robot_file.hpp"
#include "slender/io/scene_file.hpp"

namespace slender::io {
namespace {

using ::testing::HasSubstr;

const std::string kScene = R"(format_version: 1
name: test
combustor:
  midline_radius_mm: 564
  annulus_height_mm: 100
  axial_depth_mm: 80
port:
  entry_mm: [0, 35.0141, 653.0008]
  direction: [0, 0, -1]
  diameter_mm: 16
  length_mm: 40
)";

std::string with(const std::string& from, const std::string& to) {
  std::string t = kScene;
  t.replace(t.find(from), from.size(), to);
  return t;
}

std::string scene_error(const std::string& text) {
  try {
    (void)parse_scene(text, "scene.yaml");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SceneFileReader, SuggestsTheKeyMeant) {
  EXPECT_THAT(scene_error(with("diameter_mm: 16", "diamter_mm: 16")),
              HasSubstr("scene.yaml:10: key 'port.diamter_mm': unknown key 'diamter_mm'; did you mean 'diameter_mm'?"));
  EXPECT_THAT(scene_error(with("diameter_mm: 16", "diameter_cm: 1.6")),
              HasSubstr("scene.yaml:10: key 'port.diameter_cm': unknown key 'diameter_cm': unknown unit 'cm'; this key "
                        "takes mm: write diameter_mm"));
  EXPECT_THAT(scene_error(with("  length_mm: 40\n", "  length: 40\n")),
              HasSubstr("scene.yaml:11: key 'port.length': 'length' has no unit; give the unit in the key: length_mm"));
  EXPECT_THAT(scene_error(with("combustor:", "combuster:")), HasSubstr("did you mean 'combustor'?"));
}

TEST(SceneFileReader, RefusesValuesOutsideTheirRange) {
  EXPECT_THAT(scene_error(with("diameter_mm: 16", "diameter_mm: 1e300")),
              HasSubstr("scene.yaml:10: key 'port.diameter_mm': must lie in (0, 10000) mm, got 1e+300 mm"));
  EXPECT_THAT(scene_error(kScene + "tool: {mass_g: 20000}\n"),
              HasSubstr("key 'tool.mass_g': must lie in [0, 10000) g, got 20000 g"));
  EXPECT_THAT(scene_error(with("direction: [0, 0, -1]", "direction: [0, 0, .nan]")),
              HasSubstr("key 'port.direction[2]': expected a number, got '.nan'"));
  EXPECT_THAT(scene_error(kScene + "obstacles:\n  - {name: b, box: {center_mm: [0, 0, 0], size_mm: [1, 0, 1]}}\n"),
              HasSubstr("scene.yaml:13: key 'obstacles[0].box.size_mm[1]': must be greater than zero, got 0 mm"));
}

// c_path.offset_mm takes a number or "auto" (chosen from the loaded arm when the planning is set
// up); another word is refused, named.
TEST(SceneFileReader, TheCOffsetIsANumberOrAuto) {
  EXPECT_FALSE(parse_scene(kScene + "c_path: {offset_mm: 12}\n", "scene.yaml").c_path.auto_offset);
  EXPECT_DOUBLE_EQ(parse_scene(kScene + "c_path: {offset_mm: 12}\n", "scene.yaml").c_path.offset, 0.012);
  EXPECT_TRUE(parse_scene(kScene + "c_path: {offset_mm: auto}\n", "scene.yaml").c_path.auto_offset);
  EXPECT_THAT(scene_error(kScene + "c_path: {offset_mm: automatic}\n"),
              HasSubstr("key 'c_path.offset_mm': expected a number"));
}

TEST(SceneFileReader, ReadsDecimalsExactlyAsTheRobotFileDoes) {
  const planning::Scene s = parse_scene(with("diameter_mm: 16", "diameter_mm: 16.1"), "scene.yaml");
  EXPECT_EQ(s.port.diameter, 0.0161);  // the double nearest 16.1 mm, not 16.1 × 1e-3
  EXPECT_EQ(s.port.entry_W.y(), 0.0350141);
}

TEST(SceneFileReader, GuardsAgainstTheEmptyDocumentLoopAndSecondDocuments) {
  EXPECT_THAT(scene_error(", " + kScene), HasSubstr("YAML syntax error: unexpected ','"));
  EXPECT_THAT(scene_error(kScene + "---\nname: other\n"), HasSubstr("more than one YAML document"));
  EXPECT_THAT(scene_error("# nothing\n"), HasSubstr("holds no scene"));
}

std::string configuration_error(const std::string& text) {
  static const model::RobotModel robot = load_robot(std::string(SLENDER_SOURCE_DIR) + "/robots/aeroengine-16dof.yaml");
  const auto path = std::filesystem::temp_directory_path() / ("slender-config-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << text;
  std::string what = "no error";
  try {
    (void)load_configuration_file(robot, path.string());
  } catch (const ParseError& e) {
    what = e.what();
  }
  std::filesystem::remove(path);
  return what;
}

TEST(ConfigurationFileReader, NamesLineAndKeyWithSuggestionsAndRanges) {
  EXPECT_THAT(configuration_error("section_deg: [1]\n"), HasSubstr(":1: key 'section_deg': unknown key 'section_deg'; "
                                                                   "did you mean 'sections_deg'?"));
  const std::string sections = "sections_deg: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0,\n  [0, 0], [0, 0], [0, 1e300]]\n";
  EXPECT_THAT(configuration_error(sections), HasSubstr(":2: key 'sections_deg[12][1]': must lie in [-360°, 360°], got 1e+300°"));
  EXPECT_THAT(configuration_error("sections_deg: [1, 2]\n"), HasSubstr(":1: key 'sections_deg': expected a list of 13 entries"));
  EXPECT_EQ(configuration_error("sections_deg: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, [0, 0], [0, 0], [5, 90]]\n"), "no error");
}

}  // namespace
}  // namespace slender::io
