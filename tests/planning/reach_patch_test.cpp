// The repair patch's place in the scene file (docs/scene-file.md).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "slender/core/error.hpp"
#include "slender/io/scene_file.hpp"
#include "slender/planning/scene.hpp"

namespace slender::planning {
namespace {

std::string scene_text_with(const std::string& from, const std::string& to) {
  std::ifstream in(std::string(SLENDER_SOURCE_DIR) + "/scenes/combustor.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string t = ss.str();
  const auto at = t.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) t.replace(at, from.size(), to);
  return t;
}

std::string scene_error(const std::string& text) {
  try {
    io::parse_scene(text, "scene.yaml");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SceneFile, RepairPatchOffsetIsReadInMillimetres) {
  const Scene s = io::parse_scene(scene_text_with("circumferential_offset_mm: 0", "circumferential_offset_mm: 12.5"),
                                  "scene.yaml");
  EXPECT_NEAR(s.repair_patch.circumferential_offset, 0.0125, 1e-12);
}

TEST(SceneFile, ABadRepairPatchNamesFileLineAndKey) {
  const std::string wide = scene_error(scene_text_with("circumferential_offset_mm: 0", "circumferential_offset_mm: 5000"));
  EXPECT_EQ(wide.find("scene.yaml:"), 0u) << wide;
  EXPECT_NE(wide.find("key 'repair_patch.circumferential_offset_mm'"), std::string::npos) << wide;
  EXPECT_NE(wide.find("half the outer liner's circumference"), std::string::npos) << wide;
  const std::string word = scene_error(scene_text_with("circumferential_offset_mm: 0", "circumferential_offset_mm: back"));
  EXPECT_NE(word.find("key 'repair_patch.circumferential_offset_mm': expected a number, got 'back'"), std::string::npos) << word;
  const std::string unknown = scene_error(scene_text_with("circumferential_offset_mm: 0", "offset_mm: -20"));
  EXPECT_NE(unknown.find("key 'repair_patch.offset_mm': unknown key 'offset_mm'; repair_patch takes: circumferential_offset_mm"),
            std::string::npos)
      << unknown;
}

}  // namespace
}  // namespace slender::planning
