// The safety supervisor end to end (docs/safety.md): one rehearsal per fault kind on the quick case,
// `control hold --loop cycle` (C-c, 125 g), each ending in a safe hold that names its reason, exit 1;
// the e-stop; and the refusals of bad faults and motor-limits files (exit 2, naming what and where).
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace slender::test {
namespace {

struct Rehearsal {
  int exit_code = -1;
  nlohmann::json report;
  std::string output;
};

Rehearsal rehearse(const std::string& flags) {
  const CliRun r = run_in_process("control hold --loop cycle --json " + flags);
  Rehearsal out;
  out.exit_code = r.exit_code;
  out.output = r.output;
  out.report = nlohmann::json::parse(r.output, nullptr, false);
  return out;
}

/// The run stopped in the safe hold for `kind`, named in the report and its message, exit 1.
void expect_trip(const std::string& flags, const std::string& kind, const std::string& cable = "") {
  const Rehearsal r = rehearse(flags);
  ASSERT_FALSE(r.report.is_discarded()) << flags << "\n" << r.output;
  EXPECT_EQ(r.exit_code, 1) << flags;
  EXPECT_EQ(r.report.at("status"), "tripped") << flags;
  const nlohmann::json& s = r.report.at("safety");
  EXPECT_EQ(s.at("trip_kind"), kind) << flags << "\n" << r.report.at("message");
  if (!cable.empty()) {
    EXPECT_EQ(s.at("trip_cable"), cable) << flags;
  }
  EXPECT_GT(s.at("hold_cycles").get<int>(), 0) << flags;
  EXPECT_THAT(r.report.at("message").get<std::string>(), ::testing::HasSubstr(kind)) << flags;
}

TEST(SafetyCli, ASupervisedHoldWithoutFaultsHoldsAndExitsZero) {
  const Rehearsal r = rehearse("--safety");
  ASSERT_FALSE(r.report.is_discarded()) << r.output;
  EXPECT_EQ(r.exit_code, 0) << r.report.value("message", "");
  EXPECT_EQ(r.report.at("safety").at("tripped"), false);
}

TEST(SafetyCli, TheEStopHoldsWithinEveryLimit) {
  const Rehearsal r = rehearse("--estop-at-s 0.1");
  ASSERT_FALSE(r.report.is_discarded()) << r.output;
  EXPECT_EQ(r.exit_code, 1);
  const nlohmann::json& s = r.report.at("safety");
  EXPECT_EQ(s.at("trip_kind"), "e-stop");
  EXPECT_EQ(s.at("hold_within_limits"), true) << s.at("hold_message");
}

TEST(SafetyCli, AnEncoderDropoutTripsOnTheJump) { expect_trip("--fault encoder-dropout@0.1:cable=s2+", "encoder jump", "s2+"); }

TEST(SafetyCli, ALoadCellSpikeTripsOverTheRating) {
  expect_trip("--fault load-cell-spike@0.1:cable=s3-,size_n=300", "over rated load", "s3-");
}

TEST(SafetyCli, ALoadCellBiasBeyondTheRatingTrips) {
  expect_trip("--fault load-cell-bias@0.1:cable=s1+,size_n=400", "over rated load", "s1+");
}

TEST(SafetyCli, AStuckMotorTripsOnItsFollowingError) {
  // The hold's first slow correction moves the tip sections' motors; a seized one falls behind.
  expect_trip("--fault stuck-motor@0.0:cable=s11c1", "motor not following", "s11c1");
}

TEST(SafetyCli, ACableGoingSlackTripsBelowItsFloor) { expect_trip("--fault cable-slack@0.1:cable=s1+", "below tension floor", "s1+"); }

TEST(SafetyCli, ACableBreakingTripsAndTheHoldNamesTheExcess) {
  const Rehearsal r = rehearse("--fault cable-break@0.1:cable=s1+");
  ASSERT_FALSE(r.report.is_discarded()) << r.output;
  EXPECT_EQ(r.exit_code, 1);
  const nlohmann::json& s = r.report.at("safety");
  EXPECT_EQ(s.at("trip_kind"), "below tension floor");
  EXPECT_EQ(s.at("trip_cable"), "s1+");
  // No hold keeps a broken cable above its floor: the hold says so and names it.
  EXPECT_EQ(s.at("hold_within_limits"), false);
  EXPECT_EQ(s.at("hold_worst_cable"), "s1+");
  EXPECT_LT(s.at("hold_worst_excess_n").get<double>(), 0.0);
}

TEST(SafetyCli, AMarkerLostLongerThanTheWatchdogTrips) { expect_trip("--fault marker-lost@0.1:cycles=1000", "marker lost"); }

TEST(SafetyCli, AMarkerLostBrieflyIsRiddenThrough) {
  const Rehearsal r = rehearse("--fault marker-lost@0.1:cycles=50");
  ASSERT_FALSE(r.report.is_discarded()) << r.output;
  EXPECT_EQ(r.report.at("safety").at("tripped"), false) << r.report.at("message");
}

TEST(SafetyCli, StaleReadingsTripTheWatchdog) { expect_trip("--fault stale-readings@0.1:cycles=10", "stale reading"); }

TEST(SafetyCli, ReadingsLateByNoMoreThanTheWatchdogAllowsAreRiddenThrough) {
  const Rehearsal r = rehearse("--fault stale-readings@0.1:cycles=3");
  ASSERT_FALSE(r.report.is_discarded()) << r.output;
  EXPECT_EQ(r.report.at("safety").at("tripped"), false) << r.report.at("message");
}

TEST(SafetyCli, BadFaultsAreRefusedNamingTheFlag) {
  expect_refused("control hold --loop cycle --fault spike", "--fault 'spike'");
  expect_refused("control hold --loop cycle --fault bogus@0.1", "unknown fault 'bogus'");
  expect_refused("control hold --loop cycle --fault encoder-dropout@x", "the time [s] must be a number");
  expect_refused("control hold --loop cycle --fault encoder-dropout@0.1:cable=zz", "cable 'zz'");
  expect_refused("control hold --loop cycle --fault encoder-dropout@0.1:size_n=3", "key 'size_n' does not apply");
}

TEST(SafetyCli, AMotorLimitsFileWithANegativeLimitIsRefusedNamingFileAndKey) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "slender-negative-motor-limits.yaml";
  std::ofstream(file) << "format_version: 1\ndefaults:\n  max_speed_mm_s: -30\n";
  expect_refused("control hold --loop cycle --motor-limits '" + file.string() + "'", file.string());
  expect_refused("control hold --loop cycle --motor-limits '" + file.string() + "'", "max_speed_mm_s");
  std::ofstream(file) << "format_version: 1\ncables:\n  s1+: {rated_load_n: -5}\n";
  expect_refused("control hold --loop cycle --motor-limits '" + file.string() + "'", "rated_load_n");
  std::ofstream(file) << "format_version: 1\ncables:\n  nope: {rated_load_n: 5}\n";
  expect_refused("control hold --loop cycle --motor-limits '" + file.string() + "'", "nope");
  std::filesystem::remove(file);
}

TEST(SafetyCli, TheExampleMotorLimitsFileIsRead) {
  const Rehearsal r = rehearse("--motor-limits '" + std::string(SLENDER_SOURCE_DIR) + "/data/aeroengine-16dof-motor-limits.yaml'");
  ASSERT_FALSE(r.report.is_discarded()) << r.output;
  EXPECT_EQ(r.exit_code, 0) << r.report.value("message", "");
}

}  // namespace
}  // namespace slender::test
