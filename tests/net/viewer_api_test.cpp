// The viewer's JSON API without a socket (net::ViewerApi, docs/viewer.md): its statics are the
// library's, a malformed request is a 400 naming the field, a shape beyond an interlock gets the
// CLI's message, and a bounded fuzz of requests never gets anything but 200 or 400.
#include "slender/net/viewer_api.hpp"

#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "slender/control/closed_loop.hpp"
#include "slender/io/configuration_input.hpp"
#include "slender/io/control_output.hpp"
#include "slender/io/planning_output.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/path.hpp"
#include "slender/planning/work_site.hpp"
#include "slender/statics/solvers.hpp"
#include "test_support.hpp"

namespace slender::net {
namespace {

using ::testing::HasSubstr;
using nlohmann::json;

const ViewerApi& api() {
  static const ViewerApi a(test::default_robot(), planning::default_scene());
  return a;
}

ApiResponse post_inverse(const std::string& body) { return api().handle("POST", "/api/statics/inverse", "", body); }

void expect_400(const ApiResponse& r, const std::string& field) {
  EXPECT_EQ(r.status, 400) << r.body.dump();
  ASSERT_TRUE(r.body.contains("error") && r.body["error"].is_string()) << r.body.dump();
  EXPECT_EQ(r.body.value("field", std::string()), field) << r.body.dump();
}

TEST(ViewerApi, RobotListsEverySectionWithItsSliderBoundsAndEveryCable) {
  const auto r = api().handle("GET", "/api/robot", "", "");
  ASSERT_EQ(r.status, 200);
  const auto& model = test::default_robot();
  ASSERT_EQ(r.body["sections"].size(), static_cast<size_t>(model.section_count()));
  EXPECT_EQ(r.body["cables"].size(), static_cast<size_t>(model.cable_count()));
  EXPECT_EQ(r.body["straight"]["disks"].size(), model.joints().size() + 1);
  // Section 1: its 8 joints each at its interlock, 8 × 11.25° — the C-c's 90°.
  EXPECT_NEAR(r.body["sections"][0]["theta_max_deg"].get<double>(), 90.0, 1e-9);
  EXPECT_TRUE(r.body.contains("cc_sections_deg"));
  EXPECT_EQ(api().handle("GET", "/api/scene", "", "").status, 200);
}

TEST(ViewerApi, InverseStaticsAreTheLibrarysForTheSameShapeAndPayload) {
  const auto& model = test::default_robot();
  const std::string text = "30,10,0,0,0,0,0,0,0,0,20:90,0:0,15:45";
  const auto r = post_inverse(json{{"sections_deg", text}, {"payload_g", 50}}.dump());
  ASSERT_EQ(r.status, 200) << r.body.dump();
  // What `slender statics inverse --sections-deg … --payload-g 50` computes.
  const VectorX q = kinematics::joints_from_sections(model, io::parse_sections_deg(model, text));
  statics::Load load;
  load.payload_mass = 0.050;
  const auto expected = statics::solve_inverse(model, kinematics::sections_from_joints(model, q), load,
                                               std::vector<statics::FrictionDirection>(model.cable_count(),
                                                                                       statics::FrictionDirection::Pulling));
  ASSERT_TRUE(expected.is_converged());
  const auto& cables = r.body["statics"]["cables"];
  ASSERT_EQ(cables.size(), static_cast<size_t>(model.cable_count()));
  for (int k = 0; k < model.cable_count(); ++k) EXPECT_EQ(cables[k]["tension_n"].get<double>(), expected.tensions[k]) << k;
  // The same request as a list of angles.
  const auto list = post_inverse(R"({"sections_deg": [30,10,0,0,0,0,0,0,0,0,[20,90],[0,0],[15,45]], "payload_g": 50})");
  ASSERT_EQ(list.status, 200);
  EXPECT_EQ(list.body["statics"]["cables"], cables);
  EXPECT_TRUE(list.body["ok"].get<bool>());
}

TEST(ViewerApi, AShapeBeyondAnInterlockGetsTheCLIsMessage) {
  const auto& model = test::default_robot();
  const std::string text = "170,0,0,0,0,0,0,0,0,0,0:0,0:0,0:0";
  std::string cli_message;
  try {
    kinematics::joints_from_sections(model, io::parse_sections_deg(model, text, "sections_deg"));
  } catch (const Error& e) {
    cli_message = e.what();
  }
  ASSERT_THAT(cli_message, HasSubstr("interlock"));
  const auto r = post_inverse(json{{"sections_deg", text}}.dump());
  expect_400(r, "sections_deg");
  EXPECT_EQ(r.body["error"].get<std::string>(), cli_message);
}

TEST(ViewerApi, MalformedRequestsAre400sNamingTheField) {
  expect_400(post_inverse("not json"), "body");
  expect_400(post_inverse("[1,2]"), "body");
  expect_400(post_inverse("{}"), "sections_deg");
  expect_400(post_inverse(R"({"sections_deg": 5})"), "sections_deg");
  expect_400(post_inverse(R"({"sections_deg": [1,2]})"), "sections_deg");
  expect_400(post_inverse(R"({"sections_deg": [0,0,0,0,0,0,0,0,0,0,"x",0,0]})"), "sections_deg[10]");
  expect_400(post_inverse(R"({"sections_deg": "0,0", "payload_g": -1})"), "payload_g");
  expect_400(post_inverse(R"({"sections_deg": "0,0", "payload_g": "heavy"})"), "payload_g");
  expect_400(post_inverse(R"({"sections_deg": "0,0,0,0,0,0,0,0,0,0,0:0,0:0,0:0", "friction": "sideways"})"), "friction");
  expect_400(post_inverse(R"({"sections_deg": "0,0,0,0,0,0,0,0,0,0,0:0,0:0,0:0", "friction": 3})"), "friction");
  expect_400(post_inverse(R"({"sections_deg": "0,0,0,0,0,0,0,0,0,0,0:0,0:0,0:0", "speed": 3})"), "speed");
  expect_400(api().handle("POST", "/api/plan", "", R"({"step_details": 3})"), "plan");
  expect_400(api().handle("POST", "/api/plan", "", R"({"step_details": [{"step": 0, "joint_angles_rad": [1]}]})"), "plan");
  EXPECT_EQ(api().handle("GET", "/api/statics/inverse", "", "").status, 405);
  EXPECT_EQ(api().handle("GET", "/api/nothing", "", "").status, 404);
  // Without a plan given, GET /api/plan has no steps.
  EXPECT_TRUE(api().handle("GET", "/api/plan", "", "").body["steps"].empty());
}

TEST(ViewerApi, PlanPlaybackHasEveryStepsPlannedShapeAndTheLoadedOneWhereSolved) {
  const auto& robot = test::default_robot();
  const planning::Scene scene = planning::default_scene();
  const planning::SceneDistanceChecker checker{scene, robot};
  planning::InsertionOptions o;
  o.final_feed = 0.008;
  o.statics_every = 2;
  const planning::InsertionPlanner planner(robot, scene, planning::path_from_scene(scene, robot.total_length()), checker, o);
  const auto plan = planner.insert();
  ASSERT_TRUE(plan.is_complete()) << plan.message;
  const json doc = io::plan_to_json(planner.model(), plan, planning::summarize(planner.model(), plan));
  const auto r = api().handle("POST", "/api/plan", "", doc.dump());
  ASSERT_EQ(r.status, 200) << r.body.dump().substr(0, 400);
  ASSERT_EQ(r.body["steps"].size(), plan.steps.size());
  int loaded = 0;
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    const auto& s = r.body["steps"][i];
    EXPECT_EQ(s["planned"]["disks"].size(), robot.joints().size() + 1);
    EXPECT_TRUE(s.contains("clearance"));
    EXPECT_EQ(s.contains("loaded"), plan.steps[i].has_statics) << i;
    loaded += s.contains("loaded");
  }
  EXPECT_GT(loaded, 0);
}

TEST(ViewerApi, TheScenesRepairPatchPointsAreTheLibrarysPatchTargets) {
  const auto& robot = test::default_robot();
  planning::Scene scene = planning::default_scene();
  // Without a work site the patch is not placed: its offset alone.
  const json unplaced = api().handle("GET", "/api/scene", "", "").body["repair_patch"];
  EXPECT_FALSE(unplaced["placed"].get<bool>());
  EXPECT_EQ(unplaced["circumferential_offset_m"].get<double>(), scene.repair_patch.circumferential_offset);
  EXPECT_FALSE(unplaced.contains("centre_m"));
  // A work site from a short insertion (the patch lies radially outward of its tool).
  const planning::SceneDistanceChecker checker{scene, robot};
  planning::InsertionOptions o;
  o.final_feed = 0.004;
  o.with_statics = false;
  const planning::InsertionPlanner planner(robot, scene, planning::path_from_scene(scene, robot.total_length()), checker, o);
  const auto site = planning::work_site(planner, planner.insert());
  planning::PatchOptions options;
  options.size = 0.030;
  options.points = 4;
  options.offset = 0.012;
  ViewerApi placed(robot, scene);
  placed.set_work_site(site, options);
  const auto r = placed.handle("GET", "/api/scene", "", "");
  ASSERT_EQ(r.status, 200);
  const json& p = r.body["repair_patch"];
  ASSERT_TRUE(p["placed"].get<bool>()) << p.dump();
  EXPECT_EQ(p["size_m"].get<double>(), 0.030);
  EXPECT_EQ(p["circumferential_offset_m"].get<double>(), 0.012);
  // Every point served equals planning::patch_targets' (bit for bit: JSON keeps the doubles).
  const auto expect_points = [&](const json& served, int n) {
    planning::PatchOptions at = options;
    at.points = n;
    const auto targets = planning::patch_targets(scene, site, at);
    ASSERT_EQ(served.size(), targets.size()) << n;
    for (size_t k = 0; k < targets.size(); ++k)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(served[k][c].get<double>(), targets[k].point_W[c]) << n << " " << k;
  };
  expect_points(json::array({p["centre_m"]}), 1);
  expect_points(p["corners_m"], 2);
  expect_points(p["points_m"], 4);
  expect_points(p["surface_m"], p["surface_points_per_side"].get<int>());
  // On the outer liner.
  const Vector3 centre(p["centre_m"][0].get<double>(), p["centre_m"][1].get<double>(), p["centre_m"][2].get<double>());
  const Vector3 w = centre - scene.combustor.axis_point_W;
  EXPECT_NEAR((w - scene.combustor.axis_direction_W.dot(w) * scene.combustor.axis_direction_W).norm(),
              scene.combustor.outer_radius(), 1e-12);
}

TEST(ViewerApi, TheScenesObstaclesCarryTheirKindAndGeometry) {
  planning::Scene scene = planning::default_scene();
  planning::Obstacle box;
  box.name = "bracket";
  box.kind = planning::ObstacleKind::Box;
  box.point_W = Vector3(0.01, 0.02, 0.03);
  box.half_extents = Vector3(0.001, 0.002, 0.003);
  planning::Obstacle plane;
  plane.name = "shield";
  plane.kind = planning::ObstacleKind::Plane;
  plane.normal_W = Vector3::UnitY();
  scene.obstacles = {box, plane};
  const ViewerApi a(test::default_robot(), scene);
  const json obstacles = a.handle("GET", "/api/scene", "", "").body["obstacles"];
  ASSERT_EQ(obstacles.size(), 2u);
  EXPECT_EQ(obstacles[0]["kind"], "box");
  EXPECT_EQ(obstacles[0]["half_extents_m"][2].get<double>(), 0.003);
  EXPECT_EQ(obstacles[0]["rotation"][1][1].get<double>(), 1.0);
  EXPECT_EQ(obstacles[1]["kind"], "plane");
  EXPECT_EQ(obstacles[1]["normal"][1].get<double>(), 1.0);
}

TEST(ViewerApi, AClosedLoopLogPlaysAsAPlanWithTheArmsShapeAtEveryStep) {
  // `control insert --out DIR`'s closed-loop-steps.json, of a short closed loop.
  const auto& robot = test::default_robot();
  const planning::Scene scene = planning::default_scene();
  const planning::SceneDistanceChecker checker{scene, robot};
  planning::InsertionOptions o;
  o.final_feed = 0.003;
  const planning::InsertionPlanner planner(robot, scene, planning::path_from_scene(scene, robot.total_length()), checker, o);
  const auto plan = planner.insert();
  ASSERT_TRUE(plan.is_complete()) << plan.message;
  const auto loop = control::run_closed_loop(planner, plan, control::ClosedLoopOptions{});
  ASSERT_TRUE(loop.is_complete()) << loop.message;
  ASSERT_FALSE(loop.steps.empty());
  const json doc = io::closed_loop_steps_to_json(planner.model(), plan, loop);
  EXPECT_EQ(doc["schema"], "slender.closed-loop-steps/1");
  const auto r = api().handle("POST", "/api/plan", "", doc.dump());
  ASSERT_EQ(r.status, 200) << r.body.dump().substr(0, 400);
  EXPECT_EQ(r.body["motion"], "closed-loop insertion");
  ASSERT_EQ(r.body["steps"].size(), loop.steps.size());
  for (size_t i = 0; i < loop.steps.size(); ++i) {
    const auto& st = loop.steps[i];
    const json& s = r.body["steps"][i];
    EXPECT_EQ(s["step"].get<int>(), st.index);
    EXPECT_EQ(s["feed_m"].get<double>(), st.feed);
    EXPECT_FALSE(s.contains("loaded"));  // the arm's shape is the one drawn
    ASSERT_EQ(s["cables"].size(), static_cast<size_t>(robot.cable_count()));
    EXPECT_EQ(s["cables"][0]["tension_n"].get<double>(), st.tensions[0]);
    EXPECT_EQ(s["clearance"]["clearance_m"].get<double>(), st.clearance.distance);
    // The disks drawn are the loop's arm at the step's feed (the planner's frames, to the µm of display).
    const auto frames = planner.disk_frames(st.feed, st.joint_angles);
    ASSERT_EQ(s["planned"]["disks"].size(), frames.size());
    for (size_t d = 0; d < frames.size(); ++d)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(s["planned"]["disks"][d]["position_m"][c].get<double>(), frames[d].translation()[c], 1e-6)
            << "step " << i << " disk " << d;
  }
}

// Random edits of good requests (seeded): every answer is a 200 or a 400 with its field, and
// nothing throws out of handle(). Bounded: 150 requests, most refused before any solve.
TEST(ViewerApi, ABoundedRequestFuzzGetsOnly200sAnd400s) {
  std::mt19937 rng(24);
  const std::vector<std::string> seeds = {
      R"({"sections_deg": [30,10,0,0,0,0,0,0,0,0,[20,90],[0,0],[15,45]], "payload_g": 50})",
      R"({"sections_deg": "90,-5,-5,-5,-5,-5,-5,-5,-5,-5,5:270,5:270,5:270", "friction": "release,s1+=pull"})",
      R"({"step_details": [{"step": 0, "feed_m": 0, "joint_angles_rad": [0], "X_WB": {"position_m": [0,0,0]}}]})"};
  const std::string alphabet = "{}[]\",:0123456789.-eE truefalsn\\x";
  int ok = 0;
  for (int n = 0; n < 150; ++n) {
    std::string body = seeds[n % seeds.size()];
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !body.empty(); ++e) {
      const size_t at = rng() % body.size();
      switch (rng() % 3) {
        case 0: body.erase(at, 1 + rng() % 3); break;
        case 1: body.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
        default: body[at] = alphabet[rng() % alphabet.size()]; break;
      }
    }
    const char* path = n % seeds.size() == 2 ? "/api/plan" : "/api/statics/inverse";
    const auto r = api().handle("POST", path, "", body);
    ASSERT_TRUE(r.status == 200 || r.status == 400) << r.status << " for " << body;
    if (r.status == 400) {
      EXPECT_TRUE(r.body["error"].is_string()) << body;
      EXPECT_TRUE(r.body["field"].is_string()) << body;
    } else {
      ++ok;
    }
  }
  EXPECT_LT(ok, 150);
  EXPECT_GT(ok, 0);  // some edits still make a request that is solved (a digit changed)
}

}  // namespace
}  // namespace slender::net
