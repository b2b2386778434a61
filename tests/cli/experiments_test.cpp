// Runs the built `slender experiment section|cc|stiffness|all` and `slender fit` (SLENDER_CLI_PATH):
// the shipped SYNTHETIC data sets, the synthetic generator, the index page, and bad requests.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "slender/io/robot_file.hpp"
#include "test_support.hpp"

namespace slender {
namespace {

namespace fs = std::filesystem;
using test::read_file;
using test::write_file;
using ::testing::HasSubstr;
using test::CliRun;
using test::run_cli;
using test::run_in_process;

fs::path scratch(const std::string& name) { return test::scratch_directory("experiments-" + name); }

/// A test-ii row: disk d of step k, somewhere near the section.
std::string fmt_row(int step, int disk) {
  return std::to_string(step) + ",0," + std::to_string(disk) + "," + std::to_string(6.75 * disk) + ",0.1\n";
}

std::string data(const std::string& name) { return "'" + test::source_path("data/" + name) + "'"; }

TEST(ExperimentSection, PredictsAndComparesWithTheShippedData) {
  ASSERT_STRNE(SLENDER_CLI_PATH, "") << "the slender CLI was not built";
  const fs::path out = scratch("section");
  CliRun run = run_in_process("experiment section --json --out '" + out.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  auto j = nlohmann::json::parse(run.output);
  EXPECT_EQ(j["schema"], "slender.experiment.section/1");
  EXPECT_EQ(j["disks"], 9);
  EXPECT_NEAR(j["section_length_mm"].get<double>(), 54.0, 1e-9);
  ASSERT_EQ(j["runs"].size(), 2u);
  ASSERT_EQ(j["runs"][0]["steps"].size(), 10u);
  const auto& last = j["runs"][0]["steps"][9];
  EXPECT_NEAR(last["bend_deg"].get<double>(), 90.0, 1e-9);
  EXPECT_NEAR(last["disks_mm"][8][0].get<double>(), 54.0 / (std::numbers::pi / 2), 1e-6);
  EXPECT_TRUE(j["measured"].is_null());
  EXPECT_TRUE(fs::exists(out / "section-0g.svg"));
  EXPECT_TRUE(fs::exists(out / "section-90.8g.svg"));
  EXPECT_THAT(read_file(out / "section-0g.svg"), HasSubstr("y, along the base axis [mm]"));

  run = run_in_process("experiment section --measured " + data("section-test-ii-synthetic.csv") + " --out '" + out.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("SYNTHETIC"));
  EXPECT_THAT(run.output, HasSubstr("mean [% of 54 mm]"));
  fs::remove_all(out);
}

TEST(ExperimentSection, BadMeasurementsExitTwoNamingTheProblem) {
  const fs::path out = scratch("section-bad");
  const std::string header = "step,payload_g,disk,y_mm,z_mm\n";
  std::string csv = write_file(out / "missing.csv", "step,payload_g,disk,y_mm\n0,0,1,6.75\n");
  CliRun run = run_cli("experiment section --measured '" + csv + "' --out '" + out.string() + "'", true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("missing.csv:1: key 'z_mm': missing column"));

  csv = write_file(out / "cell.csv", header + "0,0,1,6.75,0\n0,0,2,x,0\n");
  run = run_cli("experiment section --measured '" + csv + "' --out '" + out.string() + "'", true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("cell.csv:3: key 'y_mm': 'x' is not a finite number"));

  // The wrong step count. A file of steps 0–2 (every disk, no payload, no bend column):
  std::string rows = header;
  for (int step = 0; step <= 2; ++step)
    for (int disk = 1; disk <= 8; ++disk) rows += fmt_row(step, disk);
  csv = write_file(out / "three.csv", rows);
  run = run_cli("experiment section --measured '" + csv + "' --out '" + out.string() + "'", true);
  EXPECT_EQ(run.exit_code, 0) << run.output;  // the step count is taken from the file
  EXPECT_THAT(run.output, HasSubstr("in 2 steps"));
  run = run_cli("experiment section --steps 3 --measured '" + csv + "' --out '" + out.string() + "'", true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("three.csv: payload 0 g: 3 of the experiment's 4 steps (0–3) measured; missing step 3"));
  run = run_cli("experiment section --steps 1 --measured '" + csv + "' --out '" + out.string() + "'", true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("three.csv: row 18: step 2 is outside the experiment's steps 0–1"));
  // With a bend column, a step count that does not match shows as the wrong bend.
  run = run_cli("experiment section --steps 5 --measured " + data("section-test-ii-synthetic.csv") + " --out '" + out.string() + "'",
                true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("bend 10° is not step 1's commanded bend 18°"));
  fs::remove_all(out);
}

TEST(ExperimentCc, PredictsTheRadiusAndComparesWithTheShippedData) {
  const fs::path out = scratch("cc");
  CliRun run = run_in_process("experiment cc --json --measured " + data("cc-test-iii-synthetic.csv") + " --out '" + out.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto j = nlohmann::json::parse(run.output);
  EXPECT_EQ(j["schema"], "slender.experiment.cc/1");
  ASSERT_EQ(j["model"]["cc_frames"].size(), 14u);
  EXPECT_NEAR(j["model"]["circle"]["radius_mm"].get<double>(), 564.14, 5.0);
  EXPECT_NEAR(j["measured"]["radius_mm"].get<double>(), 564.14, 10.0);
  EXPECT_TRUE(j["measured"]["straight_error"].is_object());
  EXPECT_THAT(read_file(out / "cc.svg"), HasSubstr("shape-circle"));
  fs::remove_all(out);
}

TEST(ExperimentStiffness, FourCurvesAndTheComparison) {
  const fs::path out = scratch("stiffness");
  CliRun run =
      run_in_process("experiment stiffness --json --measured " + data("stiffness-test-iv-synthetic.csv") + " --out '" + out.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto j = nlohmann::json::parse(run.output);
  EXPECT_EQ(j["schema"], "slender.experiment.stiffness/1");
  ASSERT_EQ(j["curves"].size(), 4u);
  for (const auto& c : j["curves"]) {
    ASSERT_EQ(c["points"].size(), 4u);
    EXPECT_NEAR(c["points"][0]["deflection_mm"].get<double>(), 0.0, 1e-6);
    EXPECT_GT(c["points"][3]["deflection_mm"].get<double>(), c["points"][1]["deflection_mm"].get<double>());
  }
  EXPECT_EQ(j["measured"]["rows"].size(), 6u);
  EXPECT_TRUE(fs::exists(out / "stiffness.svg"));
  EXPECT_TRUE(fs::exists(out / "stiffness-displacement.svg"));
  const std::string csv = write_file(out / "bad.csv", "pose,payload_g,deflection_mm\n0,50,3\n");
  run = run_cli("experiment stiffness --measured '" + csv + "' --out '" + out.string() + "'", true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("bad.csv: row 2: payload 50 g is not one of the experiment's payloads"));
  fs::remove_all(out);
}

TEST(ExperimentAll, WritesEveryTableAndPlotAndAnIndex) {
  const fs::path out = scratch("all");
  const CliRun run = run_in_process("experiment all --json --out '" + out.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto j = nlohmann::json::parse(run.output);
  EXPECT_TRUE(j["ok"].get<bool>());
  ASSERT_EQ(j["experiments"].size(), 4u);
  for (const char* name : {"friction", "section", "cc", "stiffness"}) {
    EXPECT_TRUE(fs::exists(out / (std::string(name) + ".txt"))) << name;
    const auto e = nlohmann::json::parse(read_file(out / (std::string(name) + ".json")));
    EXPECT_TRUE(e["ok"].get<bool>()) << name;
  }
  const std::string index = read_file(out / "index.html");
  for (const char* link : {"friction.svg", "section-0g.svg", "cc.svg", "stiffness.svg", "cc.txt", "stiffness.json"})
    EXPECT_THAT(index, HasSubstr(std::string("href=\"") + link + "\"")) << link;
  for (const char* plot : {"friction.svg", "friction-forces.svg", "section-90.8g.svg", "cc.svg", "stiffness-displacement.svg"})
    EXPECT_TRUE(fs::exists(out / plot)) << plot;
  fs::remove_all(out);
}

TEST(ExperimentSynthetic, TheGeneratorIsReproducibleAndMarksItsFiles) {
  const fs::path out = scratch("synthetic");
  const std::string a = (out / "a-synthetic.csv").string(), b = (out / "b-synthetic.csv").string();
  for (const auto& f : {a, b}) {
    const CliRun run = run_in_process("experiment section --write-synthetic '" + f +
                               "' --noise-mm 0.05 --seed 1 --perturb cable_EA=0.8,mu=1.3");
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  // The CSV is a header and rows (any CSV reader reads it); what it is, is in its sidecar.
  const std::string text = read_file(a), other = read_file(b);
  EXPECT_EQ(text, other);
  EXPECT_EQ(text.rfind("step,payload_g,bend_deg,disk,y_mm,z_mm\n", 0), 0u);
  const auto sidecar = nlohmann::json::parse(read_file(out / "a-synthetic-metadata.json"));
  EXPECT_EQ(sidecar["schema"], "slender.csv-metadata/1");
  EXPECT_TRUE(sidecar["synthetic"].get<bool>());
  EXPECT_EQ(sidecar["comments"][0], "SYNTHETIC test-ii data set: NOT a measurement. Made by the model, for trying the comparison and `slender fit`.");
  EXPECT_THAT(sidecar["comments"][1].get<std::string>(), HasSubstr("cable_EA x 0.8, mu x 1.3"));
  // The shipped file was made by this generator: the same header, rows and comments before its
  // command line (its numbers follow the model, so they are remade by
  // scripts/generate-experiment-data.sh when the statics change).
  const std::string shipped = read_file(test::source_path("data/section-test-ii-synthetic.csv"));
  EXPECT_EQ(shipped.substr(0, shipped.find('\n')), text.substr(0, text.find('\n')));
  EXPECT_EQ(std::count(shipped.begin(), shipped.end(), '\n'), std::count(text.begin(), text.end(), '\n'));
  const auto shipped_sidecar =
      nlohmann::json::parse(read_file(test::source_path("data/section-test-ii-synthetic-metadata.json")));
  EXPECT_EQ(shipped_sidecar["comments"][0], sidecar["comments"][0]);
  EXPECT_EQ(shipped_sidecar["title"], sidecar["title"]);
  // A synthetic file says so in its name.
  const CliRun unnamed = run_cli("experiment section --write-synthetic '" + (out / "measured.csv").string() + "'", true);
  EXPECT_EQ(unnamed.exit_code, 2);
  EXPECT_THAT(unnamed.output, HasSubstr("the file's name must say that it is synthetic, e.g. '"));
  EXPECT_FALSE(fs::exists(out / "measured.csv"));
  const CliRun bad = run_cli("experiment section --write-synthetic '" + a + "' --perturb cable_EA=-1", true);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("--perturb: the scale of cable_EA must be positive"));
  fs::remove_all(out);
}

TEST(Fit, RecoversTheShippedDataSetsTruthAndWritesTheRobot) {
  const fs::path out = scratch("fit");
  const fs::path robot = out / "fitted.yaml";
  // Test ii alone: its shape is set by the inverse statics, so it sees friction but not the cables' EA.
  const CliRun run = run_in_process("fit --json --measured " + data("section-test-ii-synthetic.csv") +
                             " --params mu,cable_EA --write-robot '" + robot.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto j = nlohmann::json::parse(run.output);
  EXPECT_EQ(j["schema"], "slender.fit/1");
  EXPECT_EQ(j["residual_count"], 320);
  ASSERT_EQ(j["parameters"].size(), 2u);
  const auto& mu = j["parameters"][0];
  EXPECT_EQ(mu["name"], "mu");
  EXPECT_TRUE(mu["identifiable"].get<bool>());
  EXPECT_LT(std::abs(mu["scale"].get<double>() - 1.3), 4.0 * mu["standard_error"].get<double>());
  const auto& ea = j["parameters"][1];
  EXPECT_FALSE(ea["identifiable"].get<bool>());
  EXPECT_TRUE(ea["scale"].is_null());
  EXPECT_LT(j["rms_after_mm"].get<double>(), j["rms_before_mm"].get<double>());
  const auto fitted = io::load_robot_description(robot.string());
  const auto original = io::load_robot_description(io::default_robot_path());
  EXPECT_DOUBLE_EQ(fitted.cables.front().axial_stiffness, original.cables.front().axial_stiffness);  // not written
  EXPECT_NEAR(fitted.friction.coefficients[0], original.friction.coefficients[0] * mu["scale"].get<double>(), 1e-6);

  const CliRun text = run_in_process("fit --measured " + data("section-test-ii-synthetic.csv") + " --params mu,cable_EA");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_THAT(text.output, HasSubstr("NOT IDENTIFIABLE"));
  fs::remove_all(out);
}

TEST(Fit, BadRequestsExitTwo) {
  CliRun run = run_cli("fit --measured " + data("section-test-ii-synthetic.csv") + " --params mu,stiffness", true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("unknown parameter 'stiffness'"));
  run = run_cli("fit --measured " + data("friction-test-i-synthetic.csv"), true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("cannot tell which experiment this file is from"));
  run = run_cli("fit --params mu", true);
  EXPECT_EQ(run.exit_code, 2);
}

}  // namespace
}  // namespace slender
