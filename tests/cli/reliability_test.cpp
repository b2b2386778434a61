// Issue 27: outputs that cannot mislead. Each test runs the built `slender` (SLENDER_CLI_PATH) on
// a case that once answered wrongly: "complete" with failed checks, a non-physical robot file
// written, nan accepted, a silent clamp, a flag that changes nothing, `nan` in a CSV.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "test_support.hpp"

namespace slender {
namespace {

namespace fs = std::filesystem;
using test::read_file;
using test::write_file;
using ::testing::HasSubstr;
using ::testing::Not;
using test::expect_refused;
using test::run_cli;
using test::run_in_process;

fs::path scratch(const std::string& name) { return test::scratch_directory("reliability-" + name); }

std::string default_robot_text() { return read_file(fs::path(SLENDER_SOURCE_DIR) / "robots/aeroengine-16dof.yaml"); }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Item 1: the default navigate (no port contact) reports the loaded arm through the port wall on
// a few steps of both insertion and retraction: neither is "complete", and the exit is 1.
TEST(Reliability, NavigateWithTheLoadedArmInCollisionIsNotComplete) {
  const fs::path root = scratch("navigate");
  const auto r = run_cli("navigate --step-mm 5 --to-feed-mm 400 --retract --out '" + (root / "run").string() + "'", true);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("Insertion: FAILED its checks"));
  EXPECT_THAT(r.output, HasSubstr("Retraction: FAILED its checks"));
  EXPECT_THAT(r.output, Not(HasSubstr("Retraction: complete")));
  EXPECT_THAT(r.output, HasSubstr("slender: retraction: the loaded arm is in collision on"));
  EXPECT_THAT(r.output, HasSubstr("mm inside the port wall"));
  EXPECT_THAT(r.output, HasSubstr("first at step"));
  // Its outputs are marked partial: DIR.partial, not DIR.
  EXPECT_THAT(r.output, HasSubstr("the partial outputs are in " + (root / "run.partial").string()));
  EXPECT_FALSE(fs::exists(root / "run"));
  EXPECT_TRUE(fs::exists(root / "run.partial" / "retraction-steps.csv"));
  fs::remove_all(root);
  const auto j = run_in_process("navigate --step-mm 5 --to-feed-mm 400 --json");
  EXPECT_EQ(j.exit_code, 1);
  const auto doc = nlohmann::json::parse(j.output);
  EXPECT_FALSE(doc["insertion"]["complete"].get<bool>());
  EXPECT_FALSE(doc["insertion"]["partial"].get<bool>());  // every step was planned
  EXPECT_THAT(doc["insertion"]["message"].get<std::string>(), HasSubstr("loaded arm is in collision"));
}

// Item 2: readings below their weights fit a negative μ: no robot file is written, exit 1.
TEST(Reliability, FrictionFitBelowZeroWritesNoRobot) {
  const fs::path dir = scratch("friction");
  const std::string csv = write_file(dir / "low.csv",
                                     "cable_angle_deg,weight_kg,load_cell_n\n"
                                     "5,1,9.5\n5,2,19.0\n10,1,9.4\n10,2,18.9\n15,1,9.3\n15,2,18.7\n20,1,9.2\n20,2,18.5\n");
  const fs::path robot = dir / "robot.yaml";
  const auto r = run_cli("experiment friction --data '" + csv + "' --out '" + dir.string() + "' --write-robot '" +
                             robot.string() + "'",
                         true);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("not writing " + robot.string() + ": the fit gives μ = -"));
  EXPECT_THAT(r.output, HasSubstr("below their weights"));
  EXPECT_THAT(r.output, HasSubstr("must be ≥ 0"));
  EXPECT_FALSE(fs::exists(robot));
  fs::remove_all(dir);
}

// Item 3: a non-finite value of any numeric flag is refused at the flag; ranges print compactly.
TEST(Reliability, NonFiniteFlagValuesAreRefusedAtTheFlag) {
  for (const std::string v : {"nan", "inf", "-inf", "1e999", "NaN"}) {
    expect_refused("statics inverse --payload-g " + v, "--payload-g: " + v + " is not a finite number");
    expect_refused("fk --cc-radius-mm " + v + " --shape cc", "--cc-radius-mm: " + v + " is not a finite number");
    expect_refused("reach --patch-offset-mm " + v, "--patch-offset-mm: " + v + " is not a finite number");
  }
  const auto r = run_cli("statics inverse --payload-g -1", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("--payload-g: -1 is out of range (must be ≥ 0) [g]"));
  EXPECT_THAT(r.output, Not(HasSubstr("179769")));
  const auto help = run_in_process("navigate --help");
  EXPECT_THAT(help.output, Not(HasSubstr("179769")));
  EXPECT_THAT(help.output, HasSubstr("FLOAT:> 0"));
}

// Item 4: an unknown subcommand names itself and the valid ones; the hint names the full path.
TEST(Reliability, UnknownSubcommandIsNamed) {
  expect_refused("statics invers", "'invers' is not a subcommand of 'slender statics'; it takes one of: inverse, forward, "
                                   "reversal");
  expect_refused("statics", "'slender statics' needs a subcommand: one of inverse, forward, reversal");
  expect_refused("bogus", "'bogus' is not a subcommand of 'slender'");
  expect_refused("statics inverse --bogus", "Run 'slender statics inverse --help' for usage.");
  expect_refused("experiment frction", "it takes one of: friction, section, cc, stiffness, all");
}

// Unexpected arguments are listed in the order they were typed (CLI11 lists them last first), and
// --help writes ranges in ASCII (CLI11 aligns its columns by bytes; "≥" is three).
TEST(Reliability, UnexpectedArgumentsInTheirOrderAndHelpColumnsAligned) {
  expect_refused("fk --sections-deg 0 foo bar baz", "these arguments were not expected: foo bar baz");
  expect_refused("fk --sections-deg 0 foo", "an argument was not expected: foo");
  const auto help = run_in_process("navigate --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.output, HasSubstr("--step-mm FLOAT:>= 0.05"));
  EXPECT_THAT(help.output, Not(HasSubstr("≥")));
}

// Item 5: reach offers no flag it does not use, and a target off the liners is a malformed request.
TEST(Reliability, ReachOffersOnlyTheFlagsItUses) {
  for (const std::string flag : {"--rate-hz 100", "--no-statics", "--step-mm 2", "--feed-speed-mm-s 3",
                                 "--statics-every-mm 5", "--max-cable-speed-mm-s 3", "--follow loaded", "--port-contact"})
    expect_refused("reach " + flag, "not expected: " + flag.substr(0, flag.find(' ')));
  expect_refused("reach --out /tmp/x", "--out requires --patch");
  expect_refused("reach --target-mm 0,0,0", "--target-mm 0,0,0: not a point on a liner: it is 0.0 mm from the engine axis");
  expect_refused("reach --target-mm 0,35,653", "not a point on a liner");
  expect_refused("reach --target-mm 0,0,nan", "--target-mm");
}

// Item 6: the feed step has a physical lower bound; a weightless payload is said to be so.
TEST(Reliability, StepHasALowerBoundAndAWeightlessPayloadIsNamed) {
  expect_refused("navigate --step-mm 0.001", "--step-mm: 0.001 is out of range (must be ≥ 0.05) [mm]");
  expect_refused("mission --step-mm 0.01", "--step-mm: 0.01 is out of range (must be ≥ 0.05) [mm]");
  EXPECT_THAT(run_in_process("navigate --help").output, HasSubstr("at least 0.05 mm"));
  const std::string robot = (fs::path(SLENDER_SOURCE_DIR) / "robots/tdcr-two-segment.yaml").string();
  const auto r = run_cli("statics inverse --robot '" + robot + "' --payload-g 100", true);
  EXPECT_THAT(r.output, HasSubstr("warning: --payload-g 100 has no effect: the robot file's gravity_m_s2 is zero"));
  // The planning commands carry the scene's tool: its mass weighs nothing there either.
  const auto n = run_cli("navigate --robot '" + robot + "' --to-feed-mm 5 --no-statics", true);
  EXPECT_THAT(n.output, HasSubstr("warning: the scene's tool mass (125 g) has no effect")) << n.output;
  const auto p = run_cli("navigate --robot '" + robot + "' --to-feed-mm 5 --payload-g 0 --no-statics", true);
  EXPECT_THAT(p.output, Not(HasSubstr("has no effect"))) << p.output;
}

// Item 7: progress on stderr with --progress, none with --quiet, none by default off a terminal.
TEST(Reliability, NavigateShowsProgressOnRequest) {
  const auto on = run_cli("navigate --no-statics --step-mm 10 --to-feed-mm 200 --progress 2>&1 >/dev/null | cat");
  EXPECT_THAT(on.output, HasSubstr("slender: insertion 21/21 steps, "));
  const auto quiet = run_cli("navigate --no-statics --step-mm 10 --to-feed-mm 200 --quiet 2>&1 >/dev/null | cat");
  EXPECT_THAT(quiet.output, Not(HasSubstr("steps, ")));
  const auto off = run_cli("navigate --no-statics --step-mm 10 --to-feed-mm 200 2>&1 >/dev/null | cat");
  EXPECT_THAT(off.output, Not(HasSubstr("steps, ")));
  expect_refused("navigate --progress --quiet", "excludes");
}

// Item 8: steps without statics have empty tension fields in the steps CSV, never `nan`.
TEST(Reliability, StepsCsvHasEmptyFieldsWithoutStatics) {
  const fs::path dir = scratch("steps-csv");
  const auto r = run_in_process("navigate --no-statics --step-mm 10 --to-feed-mm 100 --out '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = read_file(dir / "insertion-steps.csv");
  EXPECT_THAT(csv, HasSubstr(",0,,"));
  EXPECT_THAT(csv, Not(HasSubstr("nan")));
  fs::remove_all(dir);
}

// Item 8: a failed mission over an earlier run leaves that run as it was and its own outputs in
// DIR.partial; nothing of the staging folder is left behind. (Success renames into place: the
// long mission test.) A mission whose patch has no reachable point is not done either.
TEST(Reliability, FailedMissionKeepsItsOutputsMarkedPartial) {
  const fs::path root = scratch("mission");
  const fs::path dir = root / "run";
  fs::create_directories(dir);
  write_file(dir / "earlier.txt", "an earlier run\n");
  write_file(dir / "summary.json", "{\"complete\": true}\n");
  const std::string args = "mission --to-feed-mm 50 --no-statics --no-port-contact --patch-points 1 --out '" +
                           dir.string() + "/'";
  for (int attempt = 0; attempt < 2; ++attempt) {
    const auto r = run_cli(args, true);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_THAT(r.output, HasSubstr("no point of the repair patch is reachable"));
    EXPECT_THAT(r.output, HasSubstr("the partial outputs are in " + dir.string() + ".partial/"));
    EXPECT_THAT(r.output, HasSubstr("holds an earlier run, left as it was"));
    EXPECT_TRUE(fs::exists(dir / "earlier.txt"));
    EXPECT_EQ(read_file(dir / "summary.json"), "{\"complete\": true}\n");  // the earlier run's
    EXPECT_TRUE(fs::exists(root / "run.partial" / "summary.json"));
    EXPECT_TRUE(fs::exists(root / "run.partial" / "insertion-steps.csv"));
    EXPECT_FALSE(nlohmann::json::parse(read_file(root / "run.partial" / "summary.json"))["complete"].get<bool>());
    // Without the statics there is no trajectory: the "Wrote" line names only what was written.
    EXPECT_FALSE(fs::exists(root / "run.partial" / "trajectory.csv"));
    EXPECT_THAT(r.output, Not(HasSubstr("trajectory.csv"))) << r.output;
    EXPECT_THAT(r.output, HasSubstr("insertion-steps.csv"));
  }
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(root)) ++entries;
  EXPECT_EQ(entries, 2);  // run/ and run.partial/: no staging folder left
  // A directory of something else is never replaced: refused before anything runs.
  const fs::path other = root / "other";
  fs::create_directories(other);
  write_file(other / "notes.txt", "mine\n");
  const auto r = run_cli("mission --out '" + other.string() + "'", true);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("holds files of something else (no summary.json)"));
  EXPECT_TRUE(fs::exists(other / "notes.txt"));
  fs::remove_all(root);
}

// Item 9: a robot whose section 1 cannot bend 90° does not pass "held in the C-c shape" on a
// clamped shape, and --shape cc refuses it; Table I names the robot file's material.
TEST(Reliability, SwappedInterlocksFailTheCcShapeInsteadOfClamping) {
  const fs::path dir = scratch("swapped");
  const std::string robot = write_file(dir / "swapped.yaml",
                                       replaced(default_robot_text(), "interlock_deg: {positive: 11.25, negative: 1.25}",
                                                "interlock_deg: {positive: 1.25, negative: 11.25}"));
  const auto r = run_cli("check --robot '" + robot + "'", true);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("the C-c shape needs section 1 bent 90°, but its interlocks stop it at 10.00°"));
  expect_refused("fk --shape cc --robot '" + robot + "'", "interlocks stop it at 10.00°");
  const std::string steel = write_file(dir / "steel.yaml", replaced(default_robot_text(), "material: NiTi}", "material: steel}"));
  const auto t = run_cli("check --robot '" + steel + "'");
  EXPECT_THAT(t.output, HasSubstr("2× steel ø0.60 mm"));
  EXPECT_THAT(t.output, HasSubstr("2× NiTi ø0.60 mm"));  // the tip stage keeps its own
  const std::string none = write_file(dir / "none.yaml", replaced(replaced(default_robot_text(), ", material: NiTi}", "}"),
                                                                   ", material: NiTi}", "}"));
  EXPECT_THAT(run_cli("check --robot '" + none + "'").output, Not(HasSubstr("NiTi")));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace slender
