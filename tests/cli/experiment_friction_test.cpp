// Runs the built `slender experiment friction` (SLENDER_CLI_PATH) on the shipped data set and on bad files.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "test_support.hpp"
#include "slender/io/robot_file.hpp"

namespace slender {
namespace {

namespace fs = std::filesystem;
using test::read_file;
using test::write_file;
using ::testing::HasSubstr;
using ::testing::Not;

using test::CliRun;
using test::run_cli;
using test::run_in_process;

fs::path scratch(const std::string& name) { return test::scratch_directory("experiment-friction-" + name); }

const std::string kHeader = "cable_angle_deg,weight_kg,load_cell_n\n";

TEST(ExperimentFriction, FitsTheDefaultDataSetAsJson) {
  ASSERT_STRNE(SLENDER_CLI_PATH, "") << "the slender CLI was not built";
  const fs::path out = scratch("json");
  const CliRun run = run_in_process("experiment friction --json --out '" + out.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto j = nlohmann::json::parse(run.output);
  EXPECT_EQ(j["schema"], "slender.experiment.friction/1");
  EXPECT_THAT(j["data"].get<std::string>(), HasSubstr("data/friction-test-i-synthetic.csv"));
  EXPECT_THAT(j["data_comments"][0].get<std::string>(), HasSubstr("SYNTHETIC"));
  EXPECT_EQ(j["sample_count"], 75);
  ASSERT_EQ(j["angles"].size(), 5u);
  EXPECT_NEAR(j["angles"][0]["cable_angle_deg"].get<double>(), 1.25, 1e-9);
  EXPECT_NEAR(j["angles"][4]["cable_angle_deg"].get<double>(), 20.0, 1e-9);
  EXPECT_EQ(j["angles"][2]["samples"], 15);
  const auto& q = j["quadratic"];
  EXPECT_FALSE(q["is_exact_fit"].get<bool>());
  EXPECT_EQ(q["degrees_of_freedom"], 2);
  // The data set's stated true law (ψ in degrees), recovered within 3σ.
  const double truth[] = {0.12, 0.004, 0.0002};
  for (int i = 0; i < 3; ++i) {
    const double c = q["psi_deg"]["coefficients"][i].get<double>();
    const double se = q["psi_deg"]["standard_errors"][i].get<double>();
    EXPECT_LT(std::abs(c - truth[i]), 3.0 * se) << "c" << i << " = " << c << " ± " << se;
  }
  // The per-degree and per-rad coefficients are one law.
  const double k = std::numbers::pi / 180.0;
  EXPECT_NEAR(q["psi_deg"]["coefficients"][2].get<double>(), q["psi_rad"]["coefficients"][2].get<double>() * k * k,
              1e-15);
  ASSERT_EQ(j["plots"].size(), 2u);
  const std::string svg = read_file(out / "friction.svg");
  EXPECT_THAT(svg, HasSubstr("<svg"));
  EXPECT_THAT(svg, HasSubstr("cable angle θ (= ψ) [°]"));
  EXPECT_THAT(svg, HasSubstr("friction coefficient μ [–]"));
  EXPECT_EQ(j["plots"][0], (out / "friction.svg").string());
  EXPECT_TRUE(fs::exists(out / "friction-forces.svg"));
  EXPECT_TRUE(j["robot_written"].is_null());
  fs::remove_all(out);
}

TEST(ExperimentFriction, PrintsATable) {
  const fs::path out = scratch("table");
  const CliRun run = run_in_process("experiment friction --out '" + out.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("SYNTHETIC"));
  EXPECT_THAT(run.output, HasSubstr("angle θ [°]"));
  EXPECT_THAT(run.output, HasSubstr("10.25"));
  EXPECT_THAT(run.output, HasSubstr("ψ in degrees"));
  EXPECT_THAT(run.output, HasSubstr("ψ in rad"));
  EXPECT_THAT(run.output, HasSubstr("psi_unit: deg, mu_coefficients: ["));
  EXPECT_THAT(run.output, Not(HasSubstr("slender: wrote")));  // that goes to stderr
  fs::remove_all(out);
}

TEST(ExperimentFriction, WritesTheRobotWithTheFittedFriction) {
  const fs::path out = scratch("robot");
  const fs::path robot = out / "fitted" / "robot.yaml";
  const CliRun run = run_in_process("experiment friction --json --out '" + out.string() + "' --write-robot '" + robot.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto j = nlohmann::json::parse(run.output);
  EXPECT_EQ(j["robot_written"], robot.string());
  const auto d = io::load_robot_description(robot.string());
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(d.friction.coefficients[i], j["quadratic"]["psi_rad"]["coefficients"][i].get<double>(),
                1e-9 * std::abs(d.friction.coefficients[i]));
  const auto original = io::load_robot_description(io::default_robot_path());
  EXPECT_EQ(d.cables.size(), original.cables.size());
  EXPECT_EQ(d.sections.size(), original.sections.size());
  fs::remove_all(out);
}

TEST(ExperimentFriction, BadValueExitsTwoNamingTheRow) {
  const fs::path out = scratch("bad-value");
  const std::string csv = write_file(out / "bad.csv",
                                     "# a comment\n" + kHeader +
                                         "5,1,9.9\n"
                                         "5,2,-19.9\n"   // line 4
                                         "10,1,10.1\n10,2,20.2\n15,1,10.3\n15,2,20.6\n");
  const CliRun run = run_cli("experiment friction --data '" + csv + "' --out '" + out.string() + "'", true);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("bad.csv: row 4: load-cell force must be positive, got -19.9 N"));
  fs::remove_all(out);
}

TEST(ExperimentFriction, TooFewAnglesExitsTwo) {
  const fs::path out = scratch("few-angles");
  const std::string csv = write_file(out / "few.csv", kHeader + "5,1,9.9\n5,2,19.9\n10,1,10.1\n10,2,20.2\n");
  const CliRun run = run_cli("experiment friction --data '" + csv + "' --out '" + out.string() + "'", true);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("2 distinct cable angles"));
  EXPECT_THAT(run.output, HasSubstr("rows 2–3"));
  fs::remove_all(out);
}

TEST(ExperimentFriction, MalformedFileExitsTwoNamingLineAndColumn) {
  const fs::path out = scratch("malformed");
  const std::string csv = write_file(out / "bad.csv", kHeader + "5,1,9.9\n5,2,abc\n");
  CliRun run = run_cli("experiment friction --data '" + csv + "' --out '" + out.string() + "'", true);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("bad.csv:3: key 'load_cell_n': 'abc' is not a finite number"));

  run = run_cli("experiment friction --data '" + (out / "missing.csv").string() + "'", true);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("cannot read the file"));
  fs::remove_all(out);
}

TEST(ExperimentFriction, NeedsASubcommand) {
  const CliRun run = run_cli("experiment", true);
  EXPECT_EQ(run.exit_code, 2) << run.output;
}

}  // namespace
}  // namespace slender
