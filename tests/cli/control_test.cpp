// slender control hold | insert | retract | replay from the command line: exit codes, JSON, files, refusals.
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

TEST(CliControl, HoldBringsTheSaggingToolBackAndSaysSoInJson) {
  const auto svg = std::filesystem::temp_directory_path() / ("slender-hold-" + std::to_string(::getpid()) + ".svg");
  const auto r = run_in_process("control hold --json --plot '" + svg.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["schema"], "slender.control-hold/1");
  EXPECT_TRUE(j["met"].get<bool>());
  EXPECT_EQ(j["markers"].size(), 2u);  // the tracked tool: its disk and a point ahead on its axis
  EXPECT_GT(j["tracking"]["open_loop_error_m"].get<double>(), 0.02);
  EXPECT_LE(j["tracking"]["error_m"].get<double>(), 0.5e-3);
  EXPECT_EQ(j["arm"]["tensions_n"].size(), 29u);
  EXPECT_TRUE(std::filesystem::exists(svg));
  std::filesystem::remove(svg);
  const auto text = run_in_process("control hold --measure section-ends");
  EXPECT_EQ(text.exit_code, 0) << text.output;
  EXPECT_THAT(text.output, HasSubstr("Closed-loop hold: met"));
  EXPECT_THAT(text.output, HasSubstr("disk 90, disk 100, disk 110"));
}

TEST(CliControl, AHoldTheLoopCannotMeetIsAnAnswerNo) {
  // One cycle is the open loop alone: the tool sags by centimetres.
  const auto r = run_cli("control hold --cycles 1", true);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("did not hold the shape"));
}

TEST(CliControl, InsertWritesItsStepsAndComparesWithThePlan) {
  const auto dir = std::filesystem::temp_directory_path() / ("slender-control-" + std::to_string(::getpid()));
  const auto r = run_in_process("control insert --to-feed-mm 60 --json --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["schema"], "slender.control-insert/1");
  EXPECT_EQ(j["status"], "complete");
  EXPECT_FALSE(j["partial"].get<bool>());
  EXPECT_EQ(j["closed_loop"]["steps"], 61);
  EXPECT_NEAR(j["closed_loop"]["feed_reached_m"].get<double>(), 0.060, 1e-9);
  for (const char* f : {"closed-loop-steps.csv", "closed-loop.json", "closed-loop-steps.json", "closed-loop-deviation.svg",
                        "closed-loop-clearance.svg"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  // The steps as a plan's, for `slender view --plan` (tests/net has it played).
  const auto steps = nlohmann::json::parse(std::ifstream(dir / "closed-loop-steps.json"));
  EXPECT_EQ(steps["schema"], "slender.closed-loop-steps/1");
  EXPECT_EQ(steps["step_details"].size(), 61u);
  std::ifstream csv(dir / "closed-loop-steps.csv");
  std::string header;
  std::getline(csv, header);  // a plain CSV: its status is in its sidecar
  const auto sidecar = nlohmann::json::parse(std::ifstream(dir / "closed-loop-steps-metadata.json"));
  EXPECT_THAT(sidecar["comments"][0].get<std::string>(), HasSubstr("status: complete"));
  EXPECT_FALSE(sidecar["partial"].get<bool>());
  EXPECT_THAT(header, HasSubstr("step,feed_mm,first_move_error_mm,error_mm"));
  EXPECT_THAT(header, HasSubstr("s13c2_n"));
  std::filesystem::remove_all(dir);
}

TEST(CliControl, BadRequestsAreRefusedWithExitTwo) {
  expect_refused("control hold --gain 2", "--gain");
  expect_refused("control hold --measure elbow", "--measure");
  expect_refused("control hold --shape cc --payload-g -5", "payload");
  // The loop solves the statics at every step: the flags that would change that are not offered.
  expect_refused("control insert --no-statics", "--no-statics");
  expect_refused("control insert --statics-every-mm 5", "--statics-every-mm");
  expect_refused("control insert --to-feed-mm 5000", "beyond the full insertion");
  expect_refused("control insert --to-feed-mm 20 --from-feed-mm 30", "not within the plan");
  expect_refused("control", "'slender control' needs a subcommand: one of hold, insert");
}

// The per-cycle controller: the hold's run and its log, the log replayed bit for bit, a changed
// command found, a malformed log refused naming its file.
TEST(CliControl, ACycleHoldLogsEveryCycleAndItsReplayGivesTheSameCommands) {
  const auto dir = std::filesystem::temp_directory_path() / ("slender-cycle-" + std::to_string(::getpid()));
  const auto r = run_in_process("control hold --loop cycle --json --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["schema"], "slender.control-cycle/1");
  EXPECT_EQ(j["status"], "complete");
  EXPECT_EQ(j["cycles"], 1500);  // 30 slow-loop updates of 50 cycles
  EXPECT_LE(j["final_tool_error_m"].get<double>(), 0.5e-3);
  EXPECT_EQ(j["diagnostics"]["invalid_inputs"], 0);
  for (const char* f : {"cycle-log.csv", "cycle-log.json", "control-cycle.json", "tool-error.svg"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  const std::string log = (dir / "cycle-log.csv").string();
  const auto replay = run_in_process("control replay '" + log + "' --json");
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  const auto k = nlohmann::json::parse(replay.output);
  EXPECT_TRUE(k["identical"].get<bool>());
  EXPECT_EQ(k["cycles"], 1500);

  // One command changed in the log: the replay finds it (exit 1).
  std::string text = test::read_file(log);
  const size_t row = text.find("\n100,");
  ASSERT_NE(row, std::string::npos);
  // The last cable's commanded speed: its column found by name in the header.
  const std::string header = text.substr(0, text.find('\n'));
  int column = -1, index = 0;
  for (size_t at = 0; at <= header.size(); ++index) {
    const size_t comma = std::min(header.find(',', at), header.size());
    if (header.compare(at, 2, "v_") == 0) column = index;
    at = comma + 1;
  }
  ASSERT_GT(column, 0);
  size_t cell = row + 1;
  for (int i = 0; i < column; ++i) cell = text.find(',', cell) + 1;
  const size_t cell_end = text.find(',', cell), end = text.find('\n', row + 1);
  text.replace(cell, cell_end - cell, "0.125");
  test::write_file(log, text);
  const auto changed = run_in_process("control replay '" + log + "'", true);
  EXPECT_EQ(changed.exit_code, 1) << changed.output;
  EXPECT_THAT(changed.output, HasSubstr("the first at cycle 100"));

  // A row cut short: a malformed log, named.
  test::write_file(log, text.substr(0, end - 40) + "\n");
  expect_refused("control replay '" + log + "'", "cycle-log.csv");
  std::filesystem::remove_all(dir);
}

TEST(CliControl, ACyclePeriodBelowFiftyMicrosecondsIsRefused) {
  expect_refused("control hold --loop cycle --period-us 0", "--period-us");
  expect_refused("control hold --loop cycle --period-us 49", "--period-us");
  expect_refused("control insert --loop cycle --period-us -5", "--period-us");
  expect_refused("control retract --loop settled", "--loop settled");
  expect_refused("control insert --place-at-patch", "--place-at-patch");
  expect_refused("control insert --loop cycle --load-cell-floor 1", "--load-cell-floor");
  expect_refused("control insert --loop cycle --target upright", "--target");
  expect_refused("control replay /nonexistent/cycle-log.csv", "cycle-log");
}

// Into the port and the c-turn's start in lock-step: complete, the tool judged once past the port.
TEST(CliControl, ACycleInsertionIntoThePortKeepsTheToolOnThePlan) {
  const auto r = run_in_process("control insert --loop cycle --to-feed-mm 60 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["command"], "insert");
  EXPECT_TRUE(j["meets"].get<bool>());
  EXPECT_LE(j["worst_tool_error_m"].get<double>(), 2e-3);
  EXPECT_EQ(j["over_rated_solves"], 0);
  EXPECT_EQ(j["slack_solves"], 0);
  ASSERT_GE(j["stretches"].size(), 2u);
  EXPECT_EQ(j["stretches"][0]["name"], "port");
  EXPECT_EQ(j["stretches"].back()["name"], "work site");
}

// A played plan's log carries the targets it was steered to (the plan's loaded arm), and its
// replay gives every command again.
TEST(CliControl, ACycleInsertionsLogCarriesItsTargetsAndReplaysBitForBit) {
  const auto dir = std::filesystem::temp_directory_path() / ("slender-cycle-insert-" + std::to_string(::getpid()));
  const auto r = run_in_process("control insert --loop cycle --to-feed-mm 20 --hold-s 0.1 --json --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(r.output)["target"], "loaded");
  const std::string log = (dir / "cycle-log.csv").string();
  const std::string text = test::read_file(log);
  EXPECT_THAT(text.substr(0, text.find('\n')), HasSubstr("targets_given,target1_x_m"));
  const auto replay = run_in_process("control replay '" + log + "' --json");
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  EXPECT_TRUE(nlohmann::json::parse(replay.output)["identical"].get<bool>());
  std::filesystem::remove_all(dir);
}

// The retraction is played on its own plan (the friction of retraction) from the plan's end out
// of the port: complete, within the bound, and judged while the tool is out of the port.
TEST(CliControl, ACycleRetractionFromTheCTurnKeepsTheToolOnThePlan) {
  const auto r = run_in_process("control retract --to-feed-mm 90 --hold-s 0.1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["command"], "retract");
  EXPECT_TRUE(j["meets"].get<bool>());
  EXPECT_EQ(j["slack_solves"], 0);
  ASSERT_GE(j["stretches"].size(), 3u);
  EXPECT_EQ(j["stretches"][0]["name"], "c-turn");
  EXPECT_EQ(j["stretches"].back()["name"], "out");
}

}  // namespace
}  // namespace slender
