// The CLI: help, tables, JSON (in process) and the exit codes 0 (done), 1 (answer is no), 2 (malformed), end to end.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "test_support.hpp"

namespace slender {
namespace {

using ::testing::HasSubstr;
using test::expect_refused;
using test::run_cli;
using test::run_in_process;

const std::string kCcSections = "90,-5.586,-5.586,-5.586,-5.586,-5.586,-5.586,-5.586,-5.586,-5.586,5.586:270,5.586:270,5.586:270";

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
  std::ofstream(path) << text;
  return path.string();
}

TEST(Cli, HelpExplainsEveryCommand) {
  const auto r = run_in_process("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* cmd : {"robot", "check", "fk", "cables", "statics", "stiffness"}) EXPECT_THAT(r.output, HasSubstr(cmd));
  const auto sub = run_in_process("statics inverse --help");
  EXPECT_EQ(sub.exit_code, 0);
  EXPECT_THAT(sub.output, HasSubstr("--payload-g"));
  EXPECT_THAT(sub.output, HasSubstr("--friction"));
}

TEST(Cli, CheckPassesOnTheDefaultRobotAndEvaluatesThePayload) {
  const auto r = run_cli("check");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("tip payload"));
  EXPECT_THAT(r.output, HasSubstr("worst cable"));
  const auto j = nlohmann::json::parse(run_cli("check --json").output);
  EXPECT_TRUE(j["passed"].get<bool>());
  EXPECT_EQ(j["dof"], 16);
}

TEST(Cli, CheckFailsWithExitOneForAShortRobot) {
  std::ifstream in(test::source_path("robots/aeroengine-16dof.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string from = "    length_mm: 55\n    joints: 8";
  text.replace(text.find(from), from.size(), "    length_mm: 45\n    joints: 8");
  const auto path = write_temp("short-robot.yaml", text);
  const auto r = run_cli("check --robot " + path);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("FAIL"));
}

TEST(Cli, MalformedRequestsExitTwoWithAMessage) {
  expect_refused("fk --sections-deg 95,0,0,0,0,0,0,0,0,0,0:0,0:0,0:0", "section 1, joint 1");
  expect_refused("fk --sections-deg 1,2,x", "expected 13 values");
  expect_refused("cables --joints-deg 1,2,3", "expected 110 joint angles");
  EXPECT_EQ(run_cli("fk --no-such-flag", true).exit_code, 2);
  expect_refused("check --robot /no/such/robot.yaml", "/no/such/robot.yaml");
  expect_refused("statics forward", "exactly one of --tensions-n or --displacements-mm");
  expect_refused("statics inverse --shape cc --friction s99=pull", "no cable 's99'");
  expect_refused("statics inverse --shape cc --tool-force-n 1,2", "--tool-force-n");
  expect_refused("navigate --follow loaded --no-statics", "--follow loaded needs the statics");
  expect_refused("navigate --follow sideways", "--follow");
  expect_refused("navigate --port-contact --no-statics", "--port-contact needs the statics");
  expect_refused("navigate --port-wall rim", "--port-wall rim needs --port-contact");
  expect_refused("navigate --port-contact --port-wall soft", "--port-wall");
  const auto bad_config = write_temp("bad-config.yaml", "sections_deg: [1, 2]\n");
  expect_refused("fk --config " + bad_config, ":1");
}

TEST(Cli, StaticsReversalReportsEveryCableAndWritesItsPlot) {
  const auto svg = std::filesystem::temp_directory_path() / ("slender-reversal-" + std::to_string(::getpid()) + ".svg");
  const auto r = run_in_process("statics reversal --shape cc --payload-g 125 --json --plot '" + svg.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["schema"], "slender.statics-reversal/1");
  EXPECT_EQ(j["reversals"].size(), 29u);
  EXPECT_TRUE(j["all_reversed"]["converged"].get<bool>());
  EXPECT_EQ(j["largest"].get<std::string>().rfind("s1", 0), 0u) << "a tip cable (s11–s13)";
  std::ifstream plot(svg);
  const std::string text((std::istreambuf_iterator<char>(plot)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find(j["largest"].get<std::string>()), std::string::npos) << "the largest stem is named";
  std::filesystem::remove(svg);
  expect_refused("statics reversal --shape cc --friction sideways", "sideways");
}

TEST(Cli, FkAndCablesAgreeWithTheLibrary) {
  const auto j = nlohmann::json::parse(run_in_process("fk --shape cc --json").output);
  ASSERT_EQ(j["X_WD"].size(), 111u);
  const auto p = j["X_WT"]["position_m"];
  EXPECT_NEAR(p[1].get<double>(), -0.555112352948, 1e-9);  // base R_X(180°): y_B → −Y_W
  const auto c = nlohmann::json::parse(run_in_process("cables --sections-deg " + kCcSections + " --json").output);
  ASSERT_EQ(c["cables"].size(), 29u);
  EXPECT_LT(c["cables"][0]["length_change_m"].get<double>(), 0.0);  // s1+ shortens in the c-turn
}

TEST(Cli, StaticsInverseThenForwardDisplacementReturnsTheShape) {
  const auto inv = nlohmann::json::parse(run_in_process("statics inverse --shape cc --payload-g 125 --json").output);
  ASSERT_TRUE(inv["converged"].get<bool>()) << inv["message"];
  std::string u;
  for (const auto& cable : inv["cables"]) u += (u.empty() ? "" : ",") + std::to_string(cable["displacement_m"].get<double>() * 1e3);
  const auto fwd = nlohmann::json::parse(run_in_process("statics forward --payload-g 125 --json --displacements-mm " + u).output);
  ASSERT_TRUE(fwd["converged"].get<bool>()) << fwd["message"];
  // The displacements were printed to 6 decimals in mm: agreement to about a micrometre of cable.
  EXPECT_NEAR(fwd["X_WT"]["position_m"][1].get<double>(), inv["X_WT"]["position_m"][1].get<double>(), 2e-4);
}

// A hold from the straight arm's inverse answer: a sideways force on the tool, then taken off,
// starting from the loaded result's state. Each result carries the state the next starts from.
// (The straight arm's holes turn the cable by nothing at the start, so they hold no friction and
// the tool comes back; the C-c arm's hysteresis is StickSlipHold's, a long test.)
TEST(Cli, AStickHoldStartsFromAResultsState) {
  const auto dir = test::scratch_directory("stick-hold");
  const std::string inverse = (dir / "inverse.json").string(), loaded = (dir / "loaded.json").string();
  ASSERT_EQ(run_cli("statics inverse --json > '" + inverse + "'").exit_code, 0);
  ASSERT_EQ(run_cli("statics forward --friction stick --state '" + inverse + "' --tool-force-n 0,0.2,0 --json > '" +
                    loaded + "'").exit_code, 0);
  const auto inv = nlohmann::json::parse(test::read_file(inverse));
  const auto load = nlohmann::json::parse(test::read_file(loaded));
  ASSERT_TRUE(load["converged"].get<bool>()) << load["message"];
  ASSERT_TRUE(load.contains("friction_state"));
  EXPECT_EQ(load["robot"], "aeroengine-16dof");
  EXPECT_EQ(load["friction_state"]["cables"].size(), 29u);
  EXPECT_EQ(load["cables"][0]["friction"], "stick");
  EXPECT_EQ(load["stability"]["control"], "hold");
  EXPECT_GT(load["X_WT"]["position_m"][1].get<double>(), 0.01);  // pushed along +Y by > 10 mm
  EXPECT_LE(load["friction_state"]["largest_friction_excess_n"].get<double>(), 1e-9);
  const auto back = run_in_process("statics forward --friction stick --state '" + loaded + "' --json");
  ASSERT_EQ(back.exit_code, 0) << back.output;
  const auto b = nlohmann::json::parse(back.output);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(b["X_WT"]["position_m"][i].get<double>(), inv["X_WT"]["position_m"][i].get<double>(), 1e-6);
  // Without --state: the inverse of the configuration, pulled: the same start as the file's.
  const auto fresh = nlohmann::json::parse(run_in_process("statics forward --friction stick --tool-force-n 0,0.2,0 --json").output);
  EXPECT_NEAR(fresh["X_WT"]["position_m"][1].get<double>(), load["X_WT"]["position_m"][1].get<double>(), 1e-9);
  // The table says what the state holds.
  EXPECT_THAT(run_in_process("statics forward --friction stick --state '" + loaded + "'").output,
              ::testing::HasSubstr("Friction state: 1780 holes"));
}

// A solve that converges sliding reports friction at its whole sliding limit, with or without
// --accept-sticking (which changes only what a fold of the sliding model answers).
TEST(Cli, StaticsReportsItsFrictionFraction) {
  for (const std::string flag : {"", " --accept-sticking"}) {
    const auto r = run_in_process("statics inverse --shape cc --payload-g 125 --json" + flag);
    ASSERT_EQ(r.exit_code, 0) << flag;
    const auto j = nlohmann::json::parse(r.output);
    EXPECT_EQ(j["friction_fraction"].get<double>(), 1.0) << flag;
  }
}

TEST(Cli, InfeasibleShapeExitsOneAndSaysWhy) {
  const auto r = run_cli("statics inverse --sections-deg 0,0,0,0,0,0,0,0,0,0,80:90,80:90,80:90 --payload-g 3000", true);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("rated load"));
}

TEST(Cli, StiffnessReportsADeflectionPerPayload) {
  const auto j = nlohmann::json::parse(run_in_process("stiffness --shape straight --payloads-g 0,45.4 --json").output);
  ASSERT_TRUE(j["ok"].get<bool>()) << j["message"];
  ASSERT_EQ(j["points"].size(), 2u);
  EXPECT_NEAR(j["points"][0]["deflection_m"].get<double>(), 0.0, 1e-9);
  EXPECT_GT(j["points"][1]["deflection_m"].get<double>(), 1e-5);
}

TEST(Cli, StiffnessMarksAnUnstableEquilibriumUnstable) {
  // Under a tension hold the C-c shape is an unstable equilibrium (its stiffness is not positive
  // definite): the sweep reports it, marked, never as plain "converged".
  const auto table = run_in_process("stiffness --shape cc --hold tension --payloads-g 0,45.4");
  EXPECT_THAT(table.output, HasSubstr("converged, unstable")) << table.output;
  EXPECT_THAT(table.output, HasSubstr("Unstable:"));
  const auto j = nlohmann::json::parse(run_in_process("stiffness --shape cc --hold tension --payloads-g 0,45.4 --json").output);
  EXPECT_FALSE(j["all_stable"].get<bool>());
  EXPECT_FALSE(j["points"][0]["stable"].get<bool>());
  const auto held = nlohmann::json::parse(run_in_process("stiffness --shape straight --payloads-g 0,45.4 --json").output);
  EXPECT_TRUE(held["all_stable"].get<bool>()) << held.dump();
}

TEST(Cli, StiffnessAndExperimentStiffnessGiveTheSameCurve) {
  // One restart policy (statics::stiffness_sweep) for both: the C-c shape under tension hold,
  // where the unloaded start finds unstable equilibria and the sweep solves again.
  const auto mine = nlohmann::json::parse(run_in_process("stiffness --shape cc --hold tension --json").output);
  const auto out = test::scratch_directory("stiffness").string();
  const auto experiment = nlohmann::json::parse(run_in_process("experiment stiffness --json --out '" + out + "'").output);
  std::filesystem::remove_all(out);
  const nlohmann::json* curve = nullptr;
  for (const auto& c : experiment["curves"])
    if (c["shape"] == "cc" && c["hold"] == "tension") curve = &c;
  ASSERT_NE(curve, nullptr) << experiment.dump();
  ASSERT_EQ(mine["points"].size(), (*curve)["points"].size());
  for (std::size_t i = 0; i < mine["points"].size(); ++i) {
    EXPECT_NEAR(mine["points"][i]["deflection_m"].get<double>() * 1e3, (*curve)["points"][i]["deflection_mm"].get<double>(),
                1e-6) << "payload " << i;
    EXPECT_EQ(mine["points"][i]["start"], (*curve)["points"][i]["start"]) << "payload " << i;
  }
}

TEST(Cli, RobotShowJsonHasTheStableSchema) {
  const auto j = nlohmann::json::parse(run_in_process("robot show --json").output);
  EXPECT_EQ(j["schema"], "slender.robot/1");
  EXPECT_EQ(j["joints"].size(), 110u);
  EXPECT_EQ(j["cables"].size(), 29u);
  EXPECT_EQ(j["cables"][28]["pieces"].size(), 110u);
  EXPECT_TRUE(j["cables"][0]["pieces"][0].contains("hole_xy_m"));
  // The hole layout's figure of merit (model-notes §7): section 9's pair at ±162° is the weakest.
  const auto& layout = j["layout_stiffness"];
  EXPECT_EQ(layout["sections"].size(), 16u);
  EXPECT_EQ(layout["weakest"]["section"], 9);
  EXPECT_EQ(layout["weakest"]["axis"], "x");
  EXPECT_EQ(layout["weakest"]["direction"], "both");
  EXPECT_NEAR(layout["weakest"]["min_own_lever_m"].get<double>(), 1.7614e-3, 1e-7);
}

TEST(Cli, RobotShowComparesTheCompactLayout) {
  const auto table = run_in_process("robot show");
  EXPECT_THAT(table.output, HasSubstr("Hole layout"));
  EXPECT_THAT(table.output, HasSubstr("Weakest: section 9 about x, bending either way"));
  const auto compact = nlohmann::json::parse(
      run_in_process("robot show --json --robot " + test::source_path("robots/aeroengine-16dof-compact.yaml")).output);
  const auto paper = nlohmann::json::parse(run_in_process("robot show --json").output);
  EXPECT_GT(compact["layout_stiffness"]["weakest"]["stiffness_nm_per_rad"].get<double>(),
            2.0 * paper["layout_stiffness"]["weakest"]["stiffness_nm_per_rad"].get<double>());
  EXPECT_EQ(run_in_process("check --robot " + test::source_path("robots/aeroengine-16dof-compact.yaml")).exit_code, 0);
}

// --rig (issue 16): the horizontal rig turns the bending plane to the horizontal, so gravity is across
// it; the vertical rig is the default.
TEST(Cli, StiffnessTakesTheRigPose) {
  const auto vertical = nlohmann::json::parse(run_in_process("stiffness --payloads-g 0,45.4 --json").output);
  const auto same = nlohmann::json::parse(run_in_process("stiffness --rig vertical --payloads-g 0,45.4 --json").output);
  EXPECT_EQ(vertical["rig"], "vertical");
  EXPECT_EQ(vertical["points"][1]["deflection_m"], same["points"][1]["deflection_m"]);
  const auto horizontal = nlohmann::json::parse(run_in_process("stiffness --rig horizontal --payloads-g 0,45.4 --json").output);
  ASSERT_TRUE(horizontal["ok"].get<bool>()) << horizontal["message"];
  EXPECT_EQ(horizontal["rig"], "horizontal");
  // The payload pulls along world −Z, across the horizontal bending plane: the tool moves down.
  const auto& d = horizontal["points"][1]["displacement_W_m"];
  EXPECT_LT(d[2].get<double>(), 0.0);
  EXPECT_GT(std::abs(d[2].get<double>()), 10.0 * std::abs(d[0].get<double>()));
  const auto file = nlohmann::json::parse(run_in_process("stiffness --rig file --payloads-g 0,45.4 --json").output);
  EXPECT_EQ(file["base"], "robot file");
}

}  // namespace
}  // namespace slender

namespace slender {
namespace {

TEST(Cli, EmptyListItemsAreRefusedByPositionNotACrash) {
  // An empty last item once crashed every command taking --sections-deg (issue 27).
  test::expect_refused("fk --sections-deg \"0,0,0,0,0,0,0,0,0,0,0:0,0:0,\"", "item 13 '' is not a number");
  test::expect_refused("fk --sections-deg \"0,0,0,0,0,0,0,0,0,0,0:0,,0:0\"", "item 12 '' is not a number");
  test::expect_refused("cables --sections-deg \"0,0,0,0,0,0,0,0,0,0,0:0,0:0,0:\"", "item 13 '' is not a number");
  test::expect_refused("fk --sections-deg \",\"", "expected 13 values");
  test::expect_refused("fk --joints-deg \"0,\"", "item 2 '' is not a number");
  test::expect_refused("statics forward --tensions-n \"1,,2\"", "item 2 '' is not a number");
}

}  // namespace
}  // namespace slender
