// Planning: scene, path, distance, tip-following insertion, statics along it, trajectory, reach.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/robot_file.hpp"
#include "slender/io/scene_file.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/path.hpp"
#include "slender/planning/reach.hpp"
#include "slender/planning/scene.hpp"
#include "slender/planning/trajectory.hpp"
#include "slender/statics/solvers.hpp"
#include "planning_test_support.hpp"

namespace slender::planning {
namespace {

const model::RobotModel& robot() { return test::default_robot(); }
Scene scene() { return test::default_robot_scene(); }

/// A checker that sees no obstacles: the planner knows nothing of how distances are computed.
class FreeSpace final : public DistanceChecker {
 public:
  Clearance clearance(const std::vector<Isometry3>&) const override { return {1.0, "nothing", 0, false, 0}; }
};

InsertionOptions kinematic_options() {
  InsertionOptions o;
  o.with_statics = false;
  return o;
}

TEST(PlanningPath, SceneDefaultsFollowModelNotes) {
  const Scene s = scene();
  EXPECT_NEAR(port_offset(s), 0.055 / (std::numbers::pi / 2), 1e-9);
  const Path p = path_from_scene(s, robot().total_length());
  ASSERT_EQ(p.pieces().size(), 3u);
  const double full = p.length() - robot().total_length();
  // The base at full insertion sits at Z = R_m + r_c; the c-turn ends at the top of the mid-line heading −Y.
  EXPECT_NEAR(p.point(full).z(), 0.564 + port_offset(s), 1e-9);
  const double c_end = full + p.pieces()[1].length;
  EXPECT_NEAR(p.point(c_end).z(), 0.564, 1e-9);
  EXPECT_NEAR(p.point(c_end).y(), 0.0, 1e-9);
  EXPECT_NEAR(p.tangent(c_end).y(), -1.0, 1e-9);
  EXPECT_NEAR(p.curvature(c_end + 0.01), 1.0 / 0.564, 1e-9);
  EXPECT_NEAR(p.point(p.length()).norm(), 0.564, 1e-9);  // the C lies on the mid-line
}

TEST(PlanningInsertion, EvenSplitMatchesKinematics) {
  const Scene s = scene();
  FreeSpace free;
  const InsertionPlanner planner(robot(), s, path_from_scene(s, robot().total_length()), free, kinematic_options());
  VectorX x(robot().dof());
  for (int k = 0; k < x.size(); ++k) x[k] = 0.01 * ((k * 7) % 11 - 5);
  const VectorX q = planner.joints_of(x);
  const VectorX q_ref = kinematics::joints_from_sections(robot(), planner.configuration_of(x));
  EXPECT_LT((q - q_ref).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(PlanningInsertion, StraightPathGivesStraightRobot) {
  const Scene s = scene();
  const Path straight = path_from_waypoints({Vector3(0, 0.035, 1.5), Vector3(0, 0.035, 1.5 - robot().total_length() - 0.05)});
  FreeSpace free;
  const InsertionPlanner planner(robot(), s, straight, free, kinematic_options());
  const auto plan = planner.insert();
  ASSERT_TRUE(plan.is_complete()) << plan.message;
  EXPECT_EQ(plan.steps.size(), 51u);
  for (const auto& st : plan.steps) {
    EXPECT_LT(st.max_deviation, 1e-9) << "step " << st.index;
    for (const auto& b : st.configuration) EXPECT_LT(std::abs(b.theta), 1e-9);
  }
}

TEST(PlanningInsertion, ConstantCurvatureASectionCanHoldIsFollowedToATenthOfAMillimetre) {
  // Straight for the feed, then an arc bending 10° per 55 mm section towards the first turn.
  // The arm starts straight on the line (tip-following needs the path ahead of the tip).
  const double theta = units::deg_to_rad(10.0), R = 0.055 / theta, feed = robot().total_length() + 0.02;
  PathPiece line;
  line.origin_W = Vector3(0, 0, 2);
  line.tangent_W = -Vector3::UnitZ();
  line.length = feed;
  PathPiece arc;
  arc.origin_W = line.origin_W + feed * line.tangent_W;
  arc.tangent_W = line.tangent_W;
  arc.normal_W = -Vector3::UnitY();
  arc.radius = R;
  arc.length = robot().total_length();
  const Path path({line, arc});
  FreeSpace free;
  InsertionOptions o = kinematic_options();
  o.step = 0.005;
  o.max_iterations = 400;
  const InsertionPlanner planner(robot(), scene(), path, free, o);
  const auto plan = planner.insert();
  ASSERT_TRUE(plan.is_complete()) << plan.message;
  const auto& last = plan.steps.back();
  EXPECT_NEAR(last.feed, feed, 1e-12);
  // A body section holds the arc exactly; a tip section bends on its x-joints only (its y-joints stay
  // straight in the plane), so it is not quite an arc, and the least-squares fit shares that small
  // misfit (below 0.1 mm) with the body: every section within 0.6° of the arc's 10° (docs/planning.md).
  EXPECT_LT(last.max_deviation, 1e-4);
  for (int s = 0; s < robot().section_count(); ++s) {
    EXPECT_NEAR(last.configuration[s].theta, theta, 1e-2) << "section " << s + 1;
    if (robot().sections()[s].dof == 2) {
      EXPECT_NEAR(last.configuration[s].phi, std::numbers::pi / 2, 1e-5);
    }
  }
}

TEST(PlanningInsertion, DefaultInsertionHasNoCollisionAndEndsInTheCcShape) {
  const Scene s = scene();
  const SceneDistanceChecker checker(s, robot());
  const InsertionPlanner planner(robot(), s, path_from_scene(s, robot().total_length()), checker, kinematic_options());
  const auto plan = planner.insert();
  ASSERT_TRUE(plan.is_complete()) << plan.message;
  const auto summary = summarize(planner.model(), plan);
  ASSERT_TRUE(summary.least_clearance.has_value());
  EXPECT_GT(summary.least_clearance->value.distance, 0.0);
  EXPECT_NEAR(summary.feed_travel, plan.full_feed, 1e-12);
  // The deviations it states: the path changes curvature inside sections, so they leave it there.
  EXPECT_GT(summary.worst_deviation.value, 1e-3);
  EXPECT_LT(summary.worst_deviation.value, 0.03);
  // Full insertion: section 1 on its +90° interlock, the others along the C (model-notes §5).
  const auto& last = plan.steps.back();
  EXPECT_NEAR(units::rad_to_deg(last.configuration[0].theta), 90.0, 1e-6);
  for (int k = 1; k < robot().section_count(); ++k)
    EXPECT_NEAR(units::rad_to_deg(last.configuration[k].theta) * (k < 10 ? -1 : 1), 5.586, 0.25) << "section " << k + 1;
  EXPECT_LT(last.max_deviation, 1e-3);
}

TEST(PlanningScene, PortNarrowerThanTheArmIsRefused) {
  Scene s = scene();
  s.port.diameter = robot().outer_diameter() - 0.0005;
  s.feed.tube_diameter = s.port.diameter - 0.001;
  EXPECT_NO_THROW(validate_scene(s));
  try {
    check_robot_fits(s, robot());
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("not wider than the arm"), std::string::npos) << e.what();
  }
  FreeSpace free;
  EXPECT_THROW(InsertionPlanner(robot(), s, path_from_scene(s, robot().total_length()), free), InvalidArgument);
}

TEST(PlanningDistance, StraightArmInThePortHasItsRadialClearance) {
  const Scene s = scene();
  const SceneDistanceChecker checker(s, robot());
  FreeSpace free;
  const InsertionPlanner planner(robot(), s, path_from_scene(s, robot().total_length()), free, kinematic_options());
  const auto X = planner.disk_frames(0.03, VectorX::Zero(robot().coordinate_count()));
  const Clearance c = checker.clearance(X);
  EXPECT_NEAR(c.distance, 0.5 * (0.016 - 0.0127), 1e-6);
  EXPECT_EQ(c.surface, "port wall");
}

/// The kinematic insertion through free space that the reach tests start from, planned once per
/// process (ctest runs the PlanningReach suite in one: tests/CMakeLists.txt).
struct FreeInsertion {
  Scene scene;
  FreeSpace free;
  Path path;
  InsertionPlanner planner;
  InsertionResult plan;
  FreeInsertion()
      : scene(planning::scene()),
        path(path_from_scene(scene, robot().total_length())),
        planner(robot(), scene, path, free, kinematic_options()),
        plan(planner.insert()) {}
};

const FreeInsertion& free_insertion() {
  static const FreeInsertion f;
  return f;
}

TEST(PlanningReach, TargetOutsideTheTipsReachIsReported) {
  const Scene& s = free_insertion().scene;
  const InsertionPlanner& planner = free_insertion().planner;
  const auto& plan = free_insertion().plan;
  ASSERT_TRUE(plan.is_complete()) << plan.message;
  ReachTarget far;
  far.point_W = Vector3(0, 0, -0.614);  // the bottom of the outer liner, across the engine
  far.normal_W = Vector3::UnitZ();
  const auto r = reach(planner, plan.steps.back().feed, plan.steps.back().configuration, far, s.tool);
  EXPECT_FALSE(r.reached);
  EXPECT_GT(r.position_error, 0.5);
  EXPECT_NE(r.message.find("out of reach"), std::string::npos);
}

TEST(PlanningReach, ATargetTheTipSectionsCanReachIsReachedAndHeld) {
  const Scene& s = free_insertion().scene;
  const InsertionPlanner& planner = free_insertion().planner;
  const auto& plan = free_insertion().plan;
  ASSERT_TRUE(plan.is_complete()) << plan.message;
  const auto& last = plan.steps.back();
  // Put the target where a known tip pose puts the nozzle *under the tool's load* (the inverse
  // statics' joint split, which is where the reach judges the nozzle): reachable by construction.
  auto config = last.configuration;
  // An S in the bending plane that stays inside the annulus (the search keeps the tip off the
  // liners whatever the checker; the verdict is the checker's, here free space).
  config[10] = {units::deg_to_rad(20), units::deg_to_rad(270)};
  config[11] = {units::deg_to_rad(20), units::deg_to_rad(90)};
  config[12] = {units::deg_to_rad(40), units::deg_to_rad(90)};
  statics::Load load;
  load.payload_mass = s.tool.mass;
  const auto st = statics::solve_inverse(planner.model(), config, load,
                                         statics::uniform_directions(planner.model(), statics::FrictionDirection::Pulling));
  ASSERT_TRUE(st.is_converged()) << st.message;
  const auto X = planner.disk_frames(last.feed, st.joint_angles);
  ASSERT_GT(SceneDistanceChecker(s, robot()).clearance(X).distance, 1e-3);
  const Isometry3 X_WT = X.back() * planner.model().X_LT();
  ReachTarget t;
  t.normal_W = -X_WT.linear().col(2);
  t.point_W = X_WT.translation() + (s.tool.nozzle_offset + s.tool.stand_off) * X_WT.linear().col(2);
  const auto r = reach(planner, last.feed, last.configuration, t, s.tool);
  EXPECT_TRUE(r.reached) << r.message;
  EXPECT_TRUE(r.held) << r.message;
  EXPECT_LT(r.position_error, 0.5e-3);
}

TEST(PlanningStatics, InsertionAndRetractionTensionsDifferAsFrictionSays) {
  const Scene s = scene();
  FreeSpace free;
  InsertionOptions o;
  o.final_feed = 0.100;
  o.statics_every = 5;
  const InsertionPlanner planner(robot(), s, path_from_scene(s, robot().total_length()), free, o);
  const auto in = planner.insert();
  ASSERT_TRUE(in.is_complete()) << in.message;
  const auto out = planner.retract(in);
  ASSERT_TRUE(out.is_complete()) << out.message;
  ASSERT_EQ(in.steps.size(), out.steps.size());
  int checked = 0;
  for (size_t k = 1; k + 1 < in.steps.size(); ++k) {
    const auto& a = in.steps[k];
    const auto& b = out.steps[in.steps.size() - 1 - k];
    if (!a.has_statics || !b.has_statics) continue;
    ASSERT_NEAR(a.feed, b.feed, 1e-12);
    for (int c = 0; c < robot().cable_count(); ++c) {
      const double pre = robot().cables()[c].pretension;
      // Spare cables sit at pretension; within 2 N of it the two ways' friction is a few mN, below
      // what the cable's share of the redistributed load moves it by.
      if (a.tensions[c] < pre + 2.0 || b.tensions[c] < pre + 2.0) continue;
      if (a.directions[c] == statics::FrictionDirection::Pulling && b.directions[c] == statics::FrictionDirection::Releasing) {
        // Pulled in, friction takes tension off on the way to the anchor: the motor pulls harder.
        EXPECT_GT(a.tensions[c], b.tensions[c]) << robot().cables()[c].name << " at feed " << a.feed;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 0);
}

TEST(PlanningStatics, TheLoadedArmsClearanceAndDeviationAreReportedAtEveryStaticsStep) {
  // While the arm is still straight in the port its loaded shape is the planned one to within the
  // tip's sag, so the two clearances agree there; the summary keeps the least over the plan.
  const Scene s = scene();
  const SceneDistanceChecker checker(s, robot());
  InsertionOptions o;
  o.final_feed = 0.060;
  const InsertionPlanner planner(robot(), s, path_from_scene(s, robot().total_length()), checker, o);
  const auto plan = planner.insert();
  ASSERT_TRUE(plan.is_complete()) << plan.message;
  const auto summary = summarize(planner.model(), plan);
  double least = 1e9, worst = 0.0;
  for (const auto& st : plan.steps) {
    ASSERT_TRUE(st.has_statics);
    EXPECT_LT(st.loaded_clearance.distance, 1.0);
    EXPECT_NEAR(st.loaded_clearance.distance, st.clearance.distance, 0.2e-3) << "feed " << st.feed;
    least = std::min(least, st.loaded_clearance.distance);
    // Straight in the port the loaded arm lies on the path to within the tip's sag.
    EXPECT_NEAR(st.loaded_deviation, st.max_deviation, 0.2e-3) << "feed " << st.feed;
    worst = std::max(worst, st.loaded_deviation);
  }
  ASSERT_TRUE(summary.least_loaded_clearance.has_value());
  EXPECT_DOUBLE_EQ(summary.least_loaded_clearance->value.distance, least);
  EXPECT_DOUBLE_EQ(summary.worst_loaded_deviation.value, worst);
  EXPECT_EQ(summary.loaded_collision_steps, 0);
}

TEST(PlanningStatics, FollowingTheLoadedShapeBringsTheLoadedArmCloserToThePath) {
  // Into the c-turn: the plan that follows the statics' shape measures itself on that shape, and
  // its loaded arm follows the path better than the even-split plan's. While the tip section
  // straddles the port's mouth (feed 60–90 mm) the port's clearance, not the split, limits both;
  // from 95 mm on (the tip in the turn) the loaded plan's cost is less than half.
  const Scene s = scene();
  const SceneDistanceChecker checker(s, robot());
  InsertionOptions o;
  o.final_feed = 0.110;
  const Path path = path_from_scene(s, robot().total_length());
  const InsertionPlanner even(robot(), s, path, checker, o);
  o.follow_loaded_shape = true;
  const InsertionPlanner loaded(robot(), s, path, checker, o);
  const auto a = even.insert(), b = loaded.insert();
  ASSERT_TRUE(a.is_complete()) << a.message;
  ASSERT_TRUE(b.is_complete()) << b.message;
  ASSERT_EQ(a.steps.size(), b.steps.size());
  double cost_even = 0, cost_loaded = 0, turn_even = 0, turn_loaded = 0;
  for (size_t k = 0; k < a.steps.size(); ++k) {
    ASSERT_EQ(b.steps[k].shape, InsertionStep::Shape::Loaded);
    ASSERT_EQ(a.steps[k].shape, InsertionStep::Shape::EvenSplit);
    EXPECT_DOUBLE_EQ(b.steps[k].clearance.distance, b.steps[k].loaded_clearance.distance);
    cost_even += even.shape_cost(a.steps[k].feed, a.steps[k].statics_joint_angles);
    cost_loaded += loaded.shape_cost(b.steps[k].feed, b.steps[k].statics_joint_angles);
    if (a.steps[k].feed < 0.095) continue;
    turn_even += even.shape_cost(a.steps[k].feed, a.steps[k].statics_joint_angles);
    turn_loaded += loaded.shape_cost(b.steps[k].feed, b.steps[k].statics_joint_angles);
  }
  EXPECT_LT(cost_loaded, cost_even);
  EXPECT_LT(turn_loaded, 0.5 * turn_even);
  const auto summary = summarize(loaded.model(), b);
  EXPECT_EQ(summary.loaded_steps, static_cast<int>(b.steps.size()));
  EXPECT_EQ(summary.loaded_collision_steps, 0);
}

TEST(PlanningStatics, FollowingTheLoadedShapeNeedsTheStatics) {
  const Scene s = scene();
  FreeSpace free;
  InsertionOptions o;
  o.with_statics = false;
  o.follow_loaded_shape = true;
  try {
    InsertionPlanner(robot(), s, path_from_scene(s, robot().total_length()), free, o);
    ADD_FAILURE() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("following the loaded shape needs the statics"), std::string::npos) << e.what();
  }
}

TEST(PlanningTrajectory, RespectsTheCableSpeedLimit) {
  const Scene s = scene();
  FreeSpace free;
  InsertionOptions o;
  o.final_feed = 0.100;
  o.statics_every = 5;
  const InsertionPlanner planner(robot(), s, path_from_scene(s, robot().total_length()), free, o);
  const auto plan = planner.insert();
  ASSERT_TRUE(plan.is_complete()) << plan.message;
  TrajectoryOptions t;
  t.feed_speed = 0.010;
  t.max_cable_speed = 0.0005;
  const auto traj = time_parametrise(plan, t);
  EXPECT_GT(traj.slowed_stretches, 0);
  EXPECT_LE(traj.peak_cable_speed, t.max_cable_speed * (1 + 1e-9));
  for (double v : traj.feed_speed) EXPECT_LE(std::abs(v), t.feed_speed * (1 + 1e-9));
  EXPECT_NEAR(traj.feed.back(), 0.100, 1e-12);
  EXPECT_NEAR(traj.time[1] - traj.time[0], 1e-3, 1e-12);
}

// Scene files: every bad input with its message.
std::string default_text() {
  return R"(format_version: 1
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
}

std::string parse_error(const std::string& text) {
  try {
    io::parse_scene(text, "scene.yaml");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SceneFile, DefaultFileHoldsModelNotesDefaults) {
  const Scene s = io::load_scene(std::string(SLENDER_SOURCE_DIR) + "/scenes/combustor.yaml");
  const Scene d = scene();
  EXPECT_NEAR(s.combustor.midline_radius, 0.564, 1e-12);
  EXPECT_NEAR(s.combustor.outer_radius(), 0.614, 1e-12);
  EXPECT_NEAR((s.port.entry_W - d.port.entry_W).norm(), 0.0, 1e-6);
  EXPECT_NEAR(s.tool.mass, 0.125, 1e-12);
  EXPECT_NEAR(s.tool.nozzle_offset, 0.030, 1e-12);
  EXPECT_NO_THROW(io::parse_scene(default_text(), "scene.yaml"));
}

TEST(SceneFile, BadInputsNameFileLineAndKey) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string t = default_text();
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  EXPECT_EQ(parse_error(with("  diameter_mm: 16", "  diameter_in: 16")).find("scene.yaml:10: key 'port.diameter_in': unknown key"), 0u)
      << parse_error(with("  diameter_mm: 16", "  diameter_in: 16"));
  EXPECT_NE(parse_error(with("  length_mm: 40\n", "")).find("missing key 'length_mm'"), std::string::npos);
  EXPECT_NE(parse_error(with("diameter_mm: 16", "diameter_mm: -16")).find("scene.yaml:10: key 'port.diameter_mm': must be greater than zero"),
            std::string::npos);
  EXPECT_NE(parse_error(with("diameter_mm: 16", "diameter_mm: wide")).find("expected a number, got 'wide'"), std::string::npos);
  EXPECT_NE(parse_error(with("direction: [0, 0, -1]", "direction: [0, -1]")).find("key 'port.direction': expected a list of 3"),
            std::string::npos);
  EXPECT_NE(parse_error(with("diameter_mm: 16", "diameter_mm: 12")).find("feed tube"), std::string::npos);
  EXPECT_NE(parse_error(with("653.0008", "700")).find("must pierce the outer liner"), std::string::npos);
  EXPECT_NE(parse_error(with("direction: [0, 0, -1]", "direction: [1, 0, 0]")).find("perpendicular to the engine axis"),
            std::string::npos);
  EXPECT_NE(parse_error("format_version: 2\n").find("scene format 1 only"), std::string::npos);
  EXPECT_NE(parse_error(default_text() + "obstacles:\n  - {name: a}\n").find("exactly one of cylinder, plane or box"),
            std::string::npos);
  EXPECT_NE(parse_error(default_text() + "port: {}\n").find("duplicate key"), std::string::npos);
}

}  // namespace
}  // namespace slender::planning
