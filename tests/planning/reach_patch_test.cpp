// Tool placement over the default repair patch (docs/planning.md, "Tool placement"): the body fixed
// at full insertion, the three tip sections place the 125 g flame-spray tool; a target counts only
// when the loaded nozzle (inverse statics) is within tolerance, held within the rated loads, clear.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/robot_file.hpp"
#include "slender/io/scene_file.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/path.hpp"
#include "slender/planning/reach.hpp"
#include "slender/statics/solvers.hpp"

namespace slender::planning {
namespace {

struct Site {
  model::RobotModel robot;
  Scene scene;
  Path path;
  std::unique_ptr<SceneDistanceChecker> checker;
  std::unique_ptr<InsertionPlanner> planner;
  InsertionStep full;  ///< the last step of the (kinematic) insertion: full insertion
  std::unique_ptr<ReachSolver> solver;
};

/// The default robot and a scene file, the body at full insertion, one solver for the work site.
Site make_site(double c_offset) {
  Site w;
  w.robot = io::load_robot(std::string(SLENDER_SOURCE_DIR) + "/robots/aeroengine-16dof.yaml");
  w.scene = io::load_scene(std::string(SLENDER_SOURCE_DIR) + "/scenes/combustor.yaml");
  if (!std::isnan(c_offset)) w.scene.c_path.offset = c_offset;
  w.path = path_from_scene(w.scene, w.robot.total_length());
  w.checker = std::make_unique<SceneDistanceChecker>(w.scene, w.robot);
  InsertionOptions o;
  o.with_statics = false;
  w.planner = std::make_unique<InsertionPlanner>(w.robot, w.scene, w.path, *w.checker, o);
  const auto plan = w.planner->insert();
  EXPECT_TRUE(plan.is_complete()) << plan.message;
  w.full = plan.steps.back();
  w.solver = std::make_unique<ReachSolver>(*w.planner, w.full.feed, w.full.configuration, w.scene.tool);
  return w;
}

/// The scene file as it is (its C offset outwards against the tool's sag).
const Site& site() {
  static const Site s = make_site(std::nan(""));
  return s;
}

/// The same with the C on the liner mid-line (model-notes §6).
const Site& midline_site() {
  static const Site s = make_site(0.0);
  return s;
}

/// The patch's targets, its centre `offset` along the outer liner from above the tool at full insertion.
std::vector<ReachTarget> patch(double size, int n, double offset, const Site& s = site()) {
  return liner_patch(s.scene, s.full.p_WT, size, n, offset, s.path.tangent(s.path.length()));
}

Vector3 goal_of(const ReachTarget& t) { return t.point_W + site().scene.tool.stand_off * t.normal_W.normalized(); }

/// Checks a success independently of the solver: a cold inverse statics of its configuration with
/// the tool's mass, the nozzle of that loaded arm on the goal, the scene's checker clear, rated loads.
void expect_loaded_pose_on_goal(const ReachResult& r, const ReachTarget& t) {
  const Site& s = site();
  statics::Load load;
  load.payload_mass = s.scene.tool.mass;
  const auto st = statics::solve_inverse(s.planner->model(), r.configuration, load,
                                         statics::uniform_directions(s.planner->model(), statics::FrictionDirection::Pulling));
  ASSERT_EQ(st.status, statics::Status::Converged) << st.message;
  const auto X = s.planner->disk_frames(s.full.feed, st.joint_angles);
  const Isometry3 X_WT = X.back() * s.planner->model().X_LT();
  const Vector3 z = X_WT.linear().col(2);
  const Vector3 nozzle = X_WT.translation() + s.scene.tool.nozzle_offset * z;
  EXPECT_LT((nozzle - goal_of(t)).norm(), 0.5e-3);
  EXPECT_LT(std::acos(std::clamp(-z.dot(t.normal_W.normalized()), -1.0, 1.0)), units::deg_to_rad(1.0));
  EXPECT_GE(s.checker->clearance(X).distance, 0.0);
  for (int k = 0; k < st.tensions.size(); ++k)
    EXPECT_LE(st.tensions[k], s.planner->model().cables()[k].rated_load) << s.planner->model().cables()[k].name;
}

TEST(ReachPatch, TheSceneFilePutsTheDefaultPatch20MmBackAlongTheLiner) {
  EXPECT_NEAR(site().scene.repair_patch.circumferential_offset, -0.020, 1e-12);
  EXPECT_NEAR(default_scene().repair_patch.circumferential_offset, -0.020, 1e-12);
  // Back along the liner = towards the port: the centre is nearer the tip sections' base than the
  // point radially above the tool at full insertion.
  const auto X = site().planner->disk_frames(site().full.feed, site().full.joint_angles);
  const Vector3 tip_base = X[site().robot.sections()[10].first_joint].translation();
  EXPECT_LT((patch(0.0, 1, -0.020).front().point_W - tip_base).norm(), (patch(0.0, 1, 0.0).front().point_W - tip_base).norm());
}

TEST(ReachPatch, TheCentreOfTheDefaultPatchIsReachedAndHeldUnderLoad) {
  const auto t = patch(0.0, 1, site().scene.repair_patch.circumferential_offset).front();
  const ReachResult r = site().solver->solve(t);
  ASSERT_TRUE(r.is_success()) << r.message;
  EXPECT_TRUE(r.reached);
  EXPECT_TRUE(r.held);
  EXPECT_TRUE(r.clear);
  EXPECT_LE(r.position_error, 0.5e-3);
  EXPECT_LE(r.angle_error, units::deg_to_rad(1.0));
  EXPECT_NEAR((r.p_nozzle_W - goal_of(t)).norm(), r.position_error, 1e-9);
  // The statics' joint split moves the nozzle centimetres from the even split of the same
  // configuration: judging the even split would be judging another arm.
  EXPECT_GT(r.statics_offset, 5e-3);
  expect_loaded_pose_on_goal(r, t);
}

TEST(ReachPatch, TheCentreModelNotesNameIsOutOfReachWithTheLastTipSectionOnItsInterlock) {
  // Radially above the tool at full insertion (model-notes §6): the tip would have to turn further
  // towards the liner than its last section's 90° interlock allows.
  const auto t = patch(0.0, 1, 0.0).front();
  const ReachResult r = site().solver->solve(t);
  EXPECT_EQ(r.status, ReachStatus::OutOfReach);
  EXPECT_FALSE(r.is_success());
  EXPECT_GT(r.position_error, 1e-3);
  EXPECT_LT(r.position_error, 10e-3);
  EXPECT_NEAR((r.p_nozzle_W - goal_of(t)).norm(), r.position_error, 1e-9);
  EXPECT_NE(r.message.find("out of reach: the nearest pose"), std::string::npos) << r.message;
  EXPECT_NEAR(units::rad_to_deg(r.configuration[12].theta), 90.0, 0.1);
  EXPECT_NEAR(units::rad_to_deg(r.configuration[12].phi), 90.0, 3.0);
  EXPECT_NO_THROW(kinematics::joints_from_sections(site().planner->model(), r.configuration));  // within the interlocks
  EXPECT_EQ(r.starts, ReachOptions{}.max_starts);  // every start was tried
}

TEST(ReachPatch, ATargetAcrossTheEngineIsOutOfReachWithItsNearestPoseAndDistance) {
  ReachTarget far;
  far.point_W = Vector3(0, 0, -0.614);  // the bottom of the outer liner
  far.normal_W = Vector3::UnitZ();
  const ReachResult r = site().solver->solve(far);
  EXPECT_EQ(r.status, ReachStatus::OutOfReach);
  EXPECT_GT(r.position_error, 0.5);
  EXPECT_NEAR((r.p_nozzle_W - goal_of(far)).norm(), r.position_error, 1e-9);
  EXPECT_NE(r.message.find(fmt::format("{:.1f} mm from its goal", units::m_to_mm(r.position_error))), std::string::npos)
      << r.message;
}

TEST(ReachPatch, CoverageOfTheDefaultPatchIsWhatTheDocsState) {
  // docs/planning.md: 18 of 25 with the scene file's C offset 25 mm outwards — the three columns
  // 40, 30 and 20 mm of arc back from above the tool in every axial row, the one 10 mm back in the
  // three middle rows; the one above the tool needs a last tip section past its interlock.
  const auto targets = patch(0.040, 5, site().scene.repair_patch.circumferential_offset);
  ASSERT_EQ(targets.size(), 25u);
  std::vector<ReachResult> results;
  int reached = 0;
  for (size_t i = 0; i < targets.size(); ++i) {
    const ReachResult* near = nullptr;  // as the CLI's patch map: the one before in the row, else above
    if (i % 5 != 0 && results[i - 1].is_success()) near = &results[i - 1];
    else if (i >= 5 && results[i - 5].is_success()) near = &results[i - 5];
    results.push_back(site().solver->solve(targets[i], near));
    reached += results.back().is_success();
    const int row = static_cast<int>(i / 5), column = static_cast<int>(i % 5);
    EXPECT_EQ(results.back().is_success(), column <= 2 || (column == 3 && row >= 1 && row <= 3))
        << "axial row " << row << ", column " << column << ": " << results.back().message;
  }
  EXPECT_EQ(reached, 18);
  expect_loaded_pose_on_goal(results[6], targets[6]);
  expect_loaded_pose_on_goal(results[18], targets[18]);
}

TEST(ReachPatch, MoreStartsReachWhatTheFirstAloneDoesNot) {
  // 30 mm back along the liner, 20 mm off-centre axially: the C start finds no loaded pose.
  auto t = patch(0.0, 1, -0.030).front();
  t.point_W -= 0.020 * site().scene.combustor.axis_direction_W;
  ReachOptions one;
  one.max_starts = 1;
  const ReachSolver single(*site().planner, site().full.feed, site().full.configuration, site().scene.tool, one);
  EXPECT_FALSE(single.solve(t).is_success());
  const ReachResult r = site().solver->solve(t);
  ASSERT_TRUE(r.is_success()) << r.message;
  EXPECT_GT(r.starts, 1);
  expect_loaded_pose_on_goal(r, t);
}

TEST(ReachPatch, WithoutItsClearanceTermTheSearchReachesTheBackColumnThroughTheInnerLiner) {
  // With the C on the mid-line, 40 mm back along the liner the tip can face the liner only through
  // an S that dips into the inner liner.
  const Site& m = midline_site();
  const auto t = patch(0.0, 1, -0.040, m).front();
  ReachOptions blind;
  blind.with_clearance = false;
  const ReachSolver solver(*m.planner, m.full.feed, m.full.configuration, m.scene.tool, blind);
  const ReachResult r = solver.solve(t);
  ASSERT_TRUE(r.reached && r.held) << r.message;
  const auto c = m.checker->clearance(m.planner->disk_frames(m.full.feed, r.statics.joint_angles));
  EXPECT_LT(c.distance, 0.0);
  EXPECT_EQ(c.surface, "inner liner");
  // With it (the default), nothing is counted there.
  EXPECT_FALSE(m.solver->solve(t).is_success());
}

TEST(ReachPatch, OnTheMountAndTheCheckerItPlacesTheToolAsOnThePlanner) {
  // The solver needs the arm's mount, the combustor and a clearance checker, not the planner.
  const Site& w = site();
  const ReachSolver apart(w.planner->mount(), w.scene.combustor, *w.checker, w.full.feed, w.full.configuration,
                          w.scene.tool);
  const auto t = patch(0.0, 1, w.scene.repair_patch.circumferential_offset).front();
  const ReachResult a = apart.solve(t), b = w.solver->solve(t);
  ASSERT_TRUE(b.is_success()) << b.message;
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.position_error, b.position_error);
  EXPECT_EQ(a.angle_error, b.angle_error);
  EXPECT_EQ(a.statics.joint_angles, b.statics.joint_angles);
  ASSERT_TRUE(a.clearance.has_value() && b.clearance.has_value());
  EXPECT_EQ(a.clearance->distance, b.clearance->distance);
}

TEST(ReachPatch, TheSolverRejectsBadOptions) {
  ReachOptions o;
  o.max_starts = 0;
  EXPECT_THROW(ReachSolver(*site().planner, site().full.feed, site().full.configuration, site().scene.tool, o),
               InvalidArgument);
  o = {};
  o.position_tolerance = 0;
  EXPECT_THROW(o.validate(), InvalidArgument);
}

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
  const Scene s = io::parse_scene(scene_text_with("circumferential_offset_mm: -20", "circumferential_offset_mm: 12.5"),
                                  "scene.yaml");
  EXPECT_NEAR(s.repair_patch.circumferential_offset, 0.0125, 1e-12);
}

TEST(SceneFile, ABadRepairPatchNamesFileLineAndKey) {
  const std::string wide = scene_error(scene_text_with("circumferential_offset_mm: -20", "circumferential_offset_mm: 5000"));
  EXPECT_EQ(wide.find("scene.yaml:"), 0u) << wide;
  EXPECT_NE(wide.find("key 'repair_patch.circumferential_offset_mm'"), std::string::npos) << wide;
  EXPECT_NE(wide.find("half the outer liner's circumference"), std::string::npos) << wide;
  const std::string word = scene_error(scene_text_with("circumferential_offset_mm: -20", "circumferential_offset_mm: back"));
  EXPECT_NE(word.find("key 'repair_patch.circumferential_offset_mm': expected a number, got 'back'"), std::string::npos) << word;
  const std::string unknown = scene_error(scene_text_with("circumferential_offset_mm: -20", "offset_mm: -20"));
  EXPECT_NE(unknown.find("key 'repair_patch.offset_mm': unknown key 'offset_mm'; repair_patch takes: circumferential_offset_mm"),
            std::string::npos)
      << unknown;
}

}  // namespace
}  // namespace slender::planning
