// Tool placement over the default repair patch (docs/planning.md, "Tool placement"): the body fixed
// at full insertion, the three tip sections place the 125 g flame-spray tool; a target counts only
// when the loaded nozzle (inverse statics) is within tolerance, held within the rated loads, clear.
// Below them, the same solver on tips of other numbers and kinds of sections.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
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
  // The statics' joint split moves the nozzle millimetres from the even split of the same
  // configuration (3.5 mm; 5–18 mm over the patch): judging the even split would be judging another arm.
  EXPECT_GT(r.statics_offset, 2e-3);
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
  // docs/planning.md: 16 of 25 with the scene file's C offset 25 mm outwards — the three columns
  // 40, 30 and 20 mm of arc back from above the tool in every axial row, the one 10 mm back in the
  // middle row; the one above the tool needs a last tip section past its interlock.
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
    EXPECT_EQ(results.back().is_success(), column <= 2 || (column == 3 && row == 2))
        << "axial row " << row << ", column " << column << ": " << results.back().message;
  }
  EXPECT_EQ(reached, 16);
  expect_loaded_pose_on_goal(results[6], targets[6]);
  expect_loaded_pose_on_goal(results[13], targets[13]);
}

TEST(ReachPatch, MoreStartsReachWhatTheFirstAloneDoesNot) {
  // Somewhere on the default patch the C start alone finds no loaded pose where more starts do (it
  // moved with the model: 30 mm back and 20 mm off-centre axially with the rods over the pitch).
  ReachOptions one;
  one.max_starts = 1;
  const ReachSolver single(*site().planner, site().full.feed, site().full.configuration, site().scene.tool, one);
  bool found = false;
  for (const auto& t : patch(0.040, 5, site().scene.repair_patch.circumferential_offset)) {
    if (single.solve(t).is_success()) continue;
    const ReachResult r = site().solver->solve(t);
    if (!r.is_success()) continue;
    EXPECT_GT(r.starts, 1);
    expect_loaded_pose_on_goal(r, t);
    found = true;
    break;
  }
  EXPECT_TRUE(found) << "no patch target the first start misses and the others reach";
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

/// The default robot with its tip changed by `change` (sections and cables of its description).
model::RobotModel default_robot_with(const std::function<void(model::RobotDescription&)>& change) {
  auto d = io::load_robot_description(std::string(SLENDER_SOURCE_DIR) + "/robots/aeroengine-16dof.yaml");
  change(d);
  return model::RobotModel::compile(d);
}

/// The arm's joint angles in a configuration: with the options' statics the inverse statics' split
/// under the tool's mass (cold, friction pulling), else the even split (what the solver judges).
VectorX judged_joints(const model::RobotModel& model, const kinematics::SectionConfiguration& c,
                      const ReachOptions& options) {
  if (!options.with_statics) return kinematics::joints_from_sections(model, c);
  statics::Load load;
  load.payload_mass = site().scene.tool.mass;
  const auto st = statics::solve_inverse(model, c, load,
                                         statics::uniform_directions(model, statics::FrictionDirection::Pulling));
  EXPECT_EQ(st.status, statics::Status::Converged) << st.message;
  for (int k = 0; k < st.tensions.size(); ++k)
    EXPECT_LE(st.tensions[k], model.cables()[k].rated_load) << model.cables()[k].name;
  return st.joint_angles;
}

/// Places the tool, on a robot whose tip differs from the default's, where the tip configuration
/// `pose` (the site's body kept) puts the nozzle — under the tool's load with the options' statics,
/// else on the even split — reachable by construction, starting from the site's body `body`; then
/// checks the placement physically, apart from the solver: the judged arm of its configuration
/// (a cold inverse statics, every cable within its rated load; or the even split) with the nozzle
/// within both tolerances of its goal, every joint within its limits, the arm clear of the scene,
/// and the body (the sections before `first_tip`) where it was.
void expect_placed_on_another_tip(const model::RobotModel& robot, const kinematics::SectionConfiguration& pose,
                                  const kinematics::SectionConfiguration& body, int first_tip,
                                  const ReachOptions& options = {}) {
  const Site& s = site();
  const FeedMount mount(robot, s.path);
  const SceneDistanceChecker checker(s.scene, robot);
  const auto X_made = mount.disk_frames(s.full.feed, judged_joints(mount.model(), pose, options));
  ASSERT_GT(checker.clearance(X_made).distance, 1e-3) << "the target's pose must be clear";
  const Isometry3 X_WT_made = X_made.back() * mount.model().X_LT();
  ReachTarget t;
  t.normal_W = -X_WT_made.linear().col(2);
  t.point_W = X_WT_made.translation() + (s.scene.tool.nozzle_offset + s.scene.tool.stand_off) * X_WT_made.linear().col(2);

  const ReachSolver solver(mount, s.scene.combustor, checker, s.full.feed, body, s.scene.tool, options);
  const ReachResult r = solver.solve(t);
  ASSERT_TRUE(r.is_success()) << r.message;
  const VectorX q = judged_joints(mount.model(), r.configuration, options);
  const auto X = mount.disk_frames(s.full.feed, q);
  const Isometry3 X_WT = X.back() * mount.model().X_LT();
  const Vector3 z = X_WT.linear().col(2);
  const Vector3 goal = t.point_W + s.scene.tool.stand_off * t.normal_W;
  EXPECT_LT((X_WT.translation() + s.scene.tool.nozzle_offset * z - goal).norm(), 0.5e-3);
  EXPECT_LT(std::acos(std::clamp(-z.dot(t.normal_W), -1.0, 1.0)), units::deg_to_rad(1.0));
  const auto beyond = kinematics::first_beyond_limit(mount.model(), q);
  EXPECT_FALSE(beyond.has_value()) << beyond->message;
  EXPECT_GE(checker.clearance(X).distance, 0.0);
  for (int i = 0; i < first_tip; ++i) EXPECT_EQ(r.configuration[i].theta, body[i].theta) << "section " << i + 1;
}

/// The site's full-insertion configuration on `robot`: its body sections (1–10) as planned, a tip
/// of 2-DoF sections as planned, a 1-DoF tip section the planned bend towards y.
kinematics::SectionConfiguration site_body_on(const model::RobotModel& robot) {
  const auto& planned = site().full.configuration;
  kinematics::SectionConfiguration c(robot.section_count());
  for (int i = 0; i < robot.section_count(); ++i) {
    c[i] = planned[i];
    if (i >= 10 && robot.sections()[i].dof == 1) c[i] = {planned[i].theta * std::sin(planned[i].phi), 0.0};
  }
  return c;
}

/// The default robot without section 13 and its three cables: a tip of two 2-DoF sections.
model::RobotModel two_tip_sections() {
  return default_robot_with([](model::RobotDescription& d) {
    d.sections.pop_back();
    std::erase_if(d.cables, [](const model::CableDescription& c) { return c.section == 12; });
  });
}

/// The default robot with section 13 on bevelled (1-DoF) joints, on the tip's interlocks, and an
/// antagonistic pair of cables instead of three.
model::RobotModel last_tip_section_in_one_plane() {
  return default_robot_with([](model::RobotDescription& d) {
    d.sections.back().joint_kind = model::JointKind::Bevelled;
    std::erase_if(d.cables, [](const model::CableDescription& c) { return c.section == 12 && c.name != "s13c0"; });
    model::CableDescription& plus = d.cables.back();
    plus.name = "s13+";
    model::CableDescription minus = plus;
    minus.name = "s13-";
    minus.hole.phase = units::deg_to_rad(240);  // a free place among the other cables' holes
    d.cables.push_back(minus);
  });
}

TEST(ReachPatch, TwoTipSectionsPlaceTheToolOnATargetTheyCanReach) {
  // 4 numbers for the 5 of a nozzle position and direction: only a target made from a pose of the
  // two is in reach, and only in the kinematics the search runs on (with the statics' split, the
  // loaded nozzle of another configuration is where no even split of these four numbers puts it).
  const auto robot = two_tip_sections();
  ASSERT_EQ(robot.dof(), 14);
  auto pose = site_body_on(robot);
  pose[10] = {units::deg_to_rad(25), units::deg_to_rad(270)};
  pose[11] = {units::deg_to_rad(45), units::deg_to_rad(90)};
  ReachOptions o;
  o.with_statics = false;
  expect_placed_on_another_tip(robot, pose, site_body_on(robot), 10, o);
}

TEST(ReachPatch, ATipWhoseLastSectionBendsInOnePlanePlacesTheTool) {
  // 2 + 2 + 1 numbers, exactly the five of a placement: on the even split.
  const auto robot = last_tip_section_in_one_plane();
  ASSERT_EQ(robot.sections().back().dof, 1);
  ASSERT_EQ(robot.dof(), 15);
  auto pose = site_body_on(robot);
  pose[10] = {units::deg_to_rad(25), units::deg_to_rad(270)};
  pose[11] = {units::deg_to_rad(20), units::deg_to_rad(90)};
  pose[12] = {units::deg_to_rad(20), 0.0};
  ReachOptions o;
  o.with_statics = false;
  expect_placed_on_another_tip(robot, pose, site_body_on(robot), 10, o);
}

TEST(ReachPatch, TheLastBodySectionJoiningTheTipPlacesTheToolUnderLoad) {
  // Four sections place the tool, with the statics: the 1-DoF section 10 and the three 2-DoF tip
  // sections (7 numbers).
  const model::RobotModel& robot = site().robot;
  auto pose = site_body_on(robot);
  pose[9].theta += units::deg_to_rad(4);
  pose[10] = {units::deg_to_rad(20), units::deg_to_rad(270)};
  pose[11] = {units::deg_to_rad(20), units::deg_to_rad(90)};
  pose[12] = {units::deg_to_rad(40), units::deg_to_rad(90)};
  ReachOptions o;
  o.tip_sections = 4;
  expect_placed_on_another_tip(robot, pose, site_body_on(robot), 9, o);
}

TEST(ReachPatch, TheTwoSegmentBenchmarkPlacesItsToolWithBothSegmentsUnderLoad) {
  // The Rao et al. benchmark: two 2-DoF sections of a continuous backbone, no body (both sections
  // of its one stage place the tool), no joint limits, no gravity — so the statics' split under the
  // tool is the even one and a target made from a pose of its 4 numbers is in reach under load too.
  // It does not pass the scene's port (24 mm disks): mounted on the site's feed, its clearance to
  // the scene neither searched for nor checked.
  const auto robot = io::load_robot(std::string(SLENDER_SOURCE_DIR) + "/robots/tdcr-two-segment.yaml");
  const FeedMount mount(robot, site().path);
  const SceneDistanceChecker unasked(site().scene, robot);
  kinematics::SectionConfiguration pose(2);
  pose[0] = {units::deg_to_rad(30), units::deg_to_rad(20)};
  pose[1] = {units::deg_to_rad(50), units::deg_to_rad(110)};
  ReachOptions o;
  o.with_clearance = false;
  statics::Load load;
  load.payload_mass = site().scene.tool.mass;
  const auto directions = statics::uniform_directions(mount.model(), statics::FrictionDirection::Pulling);
  const auto nozzle = [&](const kinematics::SectionConfiguration& c, Vector3& z) {
    const auto st = statics::solve_inverse(mount.model(), c, load, directions);
    EXPECT_EQ(st.status, statics::Status::Converged) << st.message;
    for (int k = 0; k < st.tensions.size(); ++k)
      EXPECT_LE(st.tensions[k], mount.model().cables()[k].rated_load) << mount.model().cables()[k].name;
    const Isometry3 X_WT = mount.disk_frames(site().full.feed, st.joint_angles).back() * mount.model().X_LT();
    z = X_WT.linear().col(2);
    return Vector3(X_WT.translation() + site().scene.tool.nozzle_offset * z);
  };
  Vector3 z_made;
  const Vector3 p_made = nozzle(pose, z_made);
  ReachTarget t;
  t.normal_W = -z_made;
  t.point_W = p_made + site().scene.tool.stand_off * z_made;
  const ReachSolver solver(mount, site().scene.combustor, unasked, site().full.feed,
                           kinematics::straight_configuration(robot), site().scene.tool, o);
  const ReachResult r = solver.solve(t);
  ASSERT_TRUE(r.is_success()) << r.message;
  Vector3 z;
  EXPECT_LT((nozzle(r.configuration, z) - p_made).norm(), 0.5e-3);
  EXPECT_LT(std::acos(std::clamp(z.dot(z_made), -1.0, 1.0)), units::deg_to_rad(1.0));
}

TEST(ReachPatch, MoreTipSectionsThanTheRobotHasAreRejectedByName) {
  ReachOptions o;
  o.tip_sections = 14;
  try {
    ReachSolver(*site().planner, site().full.feed, site().full.configuration, site().scene.tool, o);
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "reach: 14 tip sections asked for, but the robot has 13 sections");
  }
  o.tip_sections = -1;
  EXPECT_THROW(o.validate(), InvalidArgument);
}

TEST(ReachPatch, ATipSectionThatCannotBendIsRejectedByName) {
  // Section 13's interlocks closed (a hair apart, as a file must give them): no tool placement by it.
  const auto robot = default_robot_with([](model::RobotDescription& d) {
    d.sections.back().interlock_positive = 1e-12;
    d.sections.back().interlock_negative = 1e-12;
  });
  const FeedMount mount(robot, site().path);
  const SceneDistanceChecker checker(site().scene, robot);
  try {
    ReachSolver(mount, site().scene.combustor, checker, site().full.feed, site_body_on(robot), site().scene.tool);
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("reach: tip section 13 cannot bend"), std::string::npos) << e.what();
  }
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
