// The C offset outwards against the tool's sag: the path, the scene file's keys, and what it does
// to the loaded arm (docs/planning.md, "The C offset against the tool's sag").
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "slender/core/error.hpp"
#include "slender/io/scene_file.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/path.hpp"
#include "slender/planning/scene.hpp"
#include "planning_test_support.hpp"

namespace slender::planning {
namespace {

const model::RobotModel& robot() { return test::default_robot(); }

Scene offset_scene(double offset) { return test::default_robot_scene_with_c_offset(offset); }

double radius_from_axis(const Scene& s, const Vector3& p) {
  const Vector3 w = p - s.combustor.axis_point_W;
  return (w - w.dot(s.combustor.axis_direction_W) * s.combustor.axis_direction_W).norm();
}

TEST(CPath, TheOffsetCIsContinuousAsLongAsTheMidlineCAndEndsOnItsCircle) {
  const Scene mid = offset_scene(0.0), off = offset_scene(0.025);
  const Path a = path_from_scene(mid, robot().total_length()), b = path_from_scene(off, robot().total_length());
  EXPECT_NEAR(b.length(), a.length(), 1e-9);  // the same full insertion
  const auto& pieces = b.pieces();
  ASSERT_GT(pieces.size(), 100u);
  // Between 1 mm chords the tangent turns by the chord's length times the curvature, at most
  // 1/R_m + 6·offset/ramp² (the smoothstep's) ≈ 5.5 /m here.
  for (size_t i = 0; i + 1 < pieces.size(); ++i) {
    const double end = pieces[i + 1].start;
    EXPECT_LT((b.point(end - 1e-12) - b.point(end + 1e-12)).norm(), 1e-9) << pieces[i].name << " → " << pieces[i + 1].name;
    EXPECT_LT((b.tangent(end - 1e-9) - b.tangent(end + 1e-9)).norm(), 6e-3) << pieces[i].name << " → " << pieces[i + 1].name;
  }
  const double R_m = mid.combustor.midline_radius;
  const double c_start = pieces[1].start + pieces[1].length;  // after the c-turn
  EXPECT_NEAR(radius_from_axis(off, b.point(c_start + 0.5 * off.c_path.start)), R_m, 1e-9);  // still on the mid-line
  EXPECT_NEAR(radius_from_axis(off, b.point(b.length())), R_m + 0.025, 1e-9);
  EXPECT_NEAR(b.curvature(b.length() - 1e-4), 1.0 / (R_m + 0.025), 1e-9);
  // Up to where the ramp begins the two paths are the same.
  EXPECT_LT((a.point(c_start + 0.04) - b.point(c_start + 0.04)).norm(), 1e-9);
}

TEST(CPath, BadOffsetsAreRefusedByKey) {
  auto refused = [](const std::function<void(Scene&)>& change, const std::string& key) {
    Scene s = default_scene(robot().sections()[0].length);
    change(s);
    try {
      validate_scene(s);
      path_from_scene(s, robot().total_length());
      ADD_FAILURE() << "accepted: " << key;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  refused([](Scene& s) { s.c_path.offset = 0.050; }, "c_path.offset_mm");
  refused([](Scene& s) { s.c_path.offset = std::nan(""); }, "c_path.offset_mm");
  refused([](Scene& s) { s.c_path.ramp = 0.0; }, "c_path.ramp_mm");
  refused([](Scene& s) { s.c_path.start = -0.01; }, "c_path.start_mm");
  refused([](Scene& s) { s.c_path.offset = 0.02, s.c_path.ramp = 0.7; }, "c_path.start_mm + ramp_mm");
}

TEST(CPath, TheSceneFileSaysWhereTheCRuns) {
  const Scene s = io::load_scene(std::string(SLENDER_SOURCE_DIR) + "/scenes/combustor.yaml");
  EXPECT_NEAR(s.c_path.offset, 0.025, 1e-12);
  EXPECT_NEAR(s.c_path.start, 0.050, 1e-12);
  EXPECT_NEAR(s.c_path.ramp, 0.200, 1e-12);
  std::ifstream in(std::string(SLENDER_SOURCE_DIR) + "/scenes/combustor.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string bad = text.str();
  bad.replace(bad.find("ramp_mm: 200"), 12, "ramp_mm: 200\n  twist_deg: 3");
  try {
    io::parse_scene(bad, "scene.yaml");
    FAIL() << "accepted an unknown key";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("twist_deg"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace slender::planning
