// The stalls of issue 13 as regression tests, and a two-minute subset of scripts/robustness.sh:
// the runs that stopped with "statics did not converge" before the walls and the pseudo-time
// steps came into the engine. Each must complete, or stop (exit 1) for a physical reason that is
// not the solver's ("did not converge", "stalled", "no equilibrium").
//
// `navigate --step-mm 0.5` passes since the inverse's active set
// frees only a joint its section sum can hold within its interlocks (docs/statics.md); the
// loaded retractions and the port-wall runs since the friction continuation and friction held
// short of sliding (session 8).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "test_support.hpp"

namespace slender::test {
namespace {

void expect_no_solver_failure(const std::string& args) {
  const auto r = run_cli(args + " --table-every-mm 1000", true);
  EXPECT_THAT(r.output, ::testing::Not(::testing::HasSubstr("did not converge"))) << args << "\n" << r.output;
  EXPECT_THAT(r.output, ::testing::Not(::testing::HasSubstr("stalled"))) << args;
  EXPECT_THAT(r.output, ::testing::Not(::testing::HasSubstr("no equilibrium"))) << args;
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << args << "\n" << r.output;
}

TEST(RobustnessLong, HalfMillimetreStepsInsertPast588mm) { expect_no_solver_failure("navigate --step-mm 0.5"); }

// The retraction with a load stopped at 698–712 mm ("stalled": the friction law's kinks where
// cables pass straight through holes); the friction continuation from the frictionless
// equilibrium (statics::Options::friction_continuation) gets through both.
TEST(RobustnessLong, LoadedRetractionsPass712mm) {
  expect_no_solver_failure("navigate --retract --step-mm 2 --payload-g 90.8");
  expect_no_solver_failure("navigate --retract --step-mm 1 --payload-g 45.4");
}

// The retraction with the 125 g tool stopped at 660 mm: the friction continuation's branch ends
// at 96.5 % of μ (a fold of the sliding model); the planner's last attempt keeps the equilibrium
// the holes hold short of sliding (statics::Options::accept_sticking), and the plan goes on.
TEST(RobustnessLong, TheRetractionWithTheToolPasses660mm) {
  expect_no_solver_failure("navigate --retract --step-mm 5 --payload-g 125");
}

// The closed loop stopped at about 141 mm with "stalled at residual 3.8e-2 N·m … a local minimum
// of the residual"; it now stops there for a physical reason its output shows (the backbone of
// section 12 0.6 mm into the port wall: a controller's limit, issue 21), not a solver's.
TEST(RobustnessLong, TheClosedLoopStopsForAPhysicalReason) {
  const auto r = run_cli("control insert --table-every-mm 1000", true);
  EXPECT_THAT(r.output, ::testing::Not(::testing::HasSubstr("did not converge")));
  EXPECT_THAT(r.output, ::testing::Not(::testing::HasSubstr("stalled")));
  EXPECT_TRUE(r.exit_code == 0 || (r.exit_code == 1 && r.output.find("collision") != std::string::npos)) << r.output;
}

// "no choice of spare cables keeps every tension at or above its pretension" at 238 mm: section
// 12's spare choice cycles; the least shortfall's choice (4.95 N against 5 N) is taken and said
// (statics::Options::pretension_shortfall; tests/planning/pretension_long_test.cpp).
TEST(RobustnessLong, TwoMillimetreStepsWithThePortsWallInsertPast238mm) {
  expect_no_solver_failure("navigate --step-mm 2 --port-contact");
}

TEST(RobustnessLong, HalfMillimetreStepsWithThePortsWallInsertPast239mm) {
  expect_no_solver_failure("navigate --step-mm 0.5 --port-contact --to-feed-mm 300");
}

// The quarter-millimetre insertion with the 125 g tool and the port's wall stopped at 200 mm
// ("stalled at residual 2.0 N·m, a section sum 2.4 rad off"): the branch of equilibria its statics
// followed from 199 mm ends there, and a cold solve from the step's planned shape finds the
// equilibrium the arm snaps to (a restart, docs/planning.md). Statics every 1 mm, as the CLI's default.
// With the penalty wall, where it happened (the rim wall is the default since session 13), and
// the rods over the pitch: over their free length (the default since session 15) the branch does
// not end there.
TEST(RobustnessLong, QuarterMillimetreStepsWithTheToolAndThePortsWallPass200mm) {
  const auto r = run_cli("navigate --robot '" + rods_over_the_pitch_robot_file() +
                         "' --step-mm 0.25 --payload-g 125 --port-contact --port-wall penalty --to-feed-mm 201 --json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto plan = nlohmann::json::parse(r.output)["insertion"];
  EXPECT_TRUE(plan["complete"].get<bool>());
  EXPECT_GE(plan["restarted_steps"].get<int>(), 1);
}

// The 1 mm retraction with 150 g and the port's wall stopped at 203 mm (section 10 planned 0.05°
// inside its interlock sum; every warm, walked and pseudo-time attempt and the three cold restarts
// stalled). Cold with the friction state the shape had on the way in it converges: the last
// restart of a retraction step (docs/planning.md). Retracting from 260 mm meets the same step.
// With the penalty wall, where it happened, and the rods over the pitch (as above).
TEST(RobustnessLong, TheHeavyRetractionWithThePortsWallPasses203mm) {
  const auto r = run_cli("navigate --robot '" + rods_over_the_pitch_robot_file() +
                         "' --retract --port-contact --port-wall penalty --payload-g 150 --to-feed-mm 260 --json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto plan = nlohmann::json::parse(r.output)["retraction"];
  EXPECT_TRUE(plan["complete"].get<bool>());
  EXPECT_GE(plan["restarted_steps"].get<int>(), 1);
}

// With the port's rim walls every 150 g retraction stalled at 680–684 mm, where a disk comes back
// into the bore from below: the bore held it with its whole gap as soon as any part of it was
// in, already through the wall. Held on its part inside (statics/walls.hpp) it completes. With the
// rods over the pitch: over their free length this retraction stalls at 620 mm instead (a known
// limit since session 15, docs/statics.md).
TEST(RobustnessLong, TheHeavyRetractionWithTheRimWallPasses680mm) {
  const auto r = run_cli("navigate --robot '" + rods_over_the_pitch_robot_file() +
                         "' --retract --port-contact --port-wall rim --payload-g 150 --step-mm 5 --json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto plan = nlohmann::json::parse(r.output)["retraction"];
  EXPECT_TRUE(plan["complete"].get<bool>());
  EXPECT_GT(plan["port_wall"]["steps_pushed"].get<int>(), 0);
  EXPECT_GE(plan["least_loaded_clearance"]["clearance_m"].get<double>(), 0.0);
}

// The penalty wall's regression (the rim walls' full 1 mm retraction, 2 min here, is in the
// robustness matrix; their heavy retraction above).
TEST(RobustnessLong, TheRetractionWithThePortsWallPasses660mm) {
  expect_no_solver_failure("navigate --retract --port-contact --port-wall penalty");
}

TEST(RobustnessLong, ABareArmAndAHeavyToolInsert) {
  expect_no_solver_failure("navigate --payload-g 0 --step-mm 2");
  expect_no_solver_failure("navigate --payload-g 150 --step-mm 2 --port-contact");
}

}  // namespace
}  // namespace slender::test
