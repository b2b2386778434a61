// `slender export urdf | frames` and `slender --version` end to end.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace slender {
namespace {

using ::testing::HasSubstr;
using test::expect_refused;
using test::run_cli;
using test::run_in_process;

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
}

TEST(CliExport, CheckUrdfAcceptsTheExportOfEveryShippedRobot) {
  for (const std::string& robot : {std::string(), "--robot '" + std::string(SLENDER_SOURCE_DIR) + "/robots/tdcr-two-segment.yaml'"}) {
    const auto path = temp_path("slender.urdf");
    const auto r = run_in_process("export urdf " + robot + " --out '" + path.string() + "'", true);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // check_urdf (Debian's liburdfdom-tools) exits 0 on a valid URDF.
    const std::string cmd = "check_urdf '" + path.string() + "' > /dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << "check_urdf refused " << robot;
    std::filesystem::remove(path);
  }
  const auto urdf = run_in_process("export urdf");
  EXPECT_EQ(urdf.exit_code, 0);
  EXPECT_THAT(urdf.output, HasSubstr("<robot name=\"aeroengine-16dof\">"));
  EXPECT_THAT(urdf.output, HasSubstr("<joint name=\"s13_j05\" type=\"revolute\">"));
}

TEST(CliExport, TheReportGivesTheHingeChainsDistanceFromTheArcChain) {
  const auto r = run_in_process("export urdf --report --samples 200 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["schema"], "slender.export-urdf-report/1");
  EXPECT_EQ(j["samples"], 200);
  EXPECT_GT(j["worst_tool_distance_m"].get<double>(), 0.0);
  EXPECT_LT(j["worst_tool_distance_m"].get<double>(), 2e-3);
  const auto table = run_in_process("export urdf --report --samples 20");
  EXPECT_EQ(table.exit_code, 0);
  EXPECT_THAT(table.output, HasSubstr("worst tool position difference [mm]"));
}

TEST(CliExport, FramesAreFksFramesColumnByColumn) {
  const auto fk = nlohmann::json::parse(run_in_process("fk --shape cc --json").output);
  const auto r = run_in_process("export frames --shape cc --with-tool");
  ASSERT_EQ(r.exit_code, 0);
  std::istringstream lines(r.output);
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header.substr(0, 16), "g11,g21,g31,g41,");
  std::vector<std::vector<double>> rows;
  while (std::getline(lines, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    ASSERT_EQ(row.size(), 16u);
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), fk["X_WD"].size() + 1) << "every disk and the tool";
  auto expect_frame = [](const std::vector<double>& row, const nlohmann::json& X) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(row[12 + i], X["position_m"][i].get<double>(), 1e-12);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(row[4 * c + i], X["rotation"][i][c].get<double>(), 1e-12);
    }
    EXPECT_EQ(row[3], 0.0);
    EXPECT_EQ(row[15], 1.0);
  };
  for (size_t i = 0; i < fk["X_WD"].size(); ++i) expect_frame(rows[i], fk["X_WD"][i]);
  expect_frame(rows.back(), fk["X_WT"]);
}

TEST(CliExport, FramesOfAStaticsResultAreItsShape) {
  const auto result = temp_path("slender-statics.json");
  std::ofstream(result) << run_in_process("statics inverse --shape cc --payload-g 125 --json").output;
  const auto j = nlohmann::json::parse(run_in_process("export frames --json --with-tool --statics '" + result.string() + "'").output);
  const auto s = nlohmann::json::parse(std::ifstream(result));
  EXPECT_EQ(j["schema"], "slender.export-frames/1");
  const auto& tool = j["frames"].back();
  for (int r = 0; r < 3; ++r) EXPECT_NEAR(tool[12 + r].get<double>(), s["X_WT"]["position_m"][r].get<double>(), 1e-12);
  std::filesystem::remove(result);
}

TEST(CliExport, BadRequestsAreRefusedNamingWhat) {
  const auto other = temp_path("slender-other.json");
  std::ofstream(other) << R"({"robot": "tdcr-two-segment", "joint_angles_rad": [0, 0]})";
  expect_refused("export frames --statics '" + other.string() + "'", "robot");
  std::ofstream(other) << R"({"joint_angles_rad": [0, 0]})";
  expect_refused("export frames --statics '" + other.string() + "'", "joint_angles_rad");
  std::filesystem::remove(other);
  expect_refused("export frames --statics /nonexistent.json", "/nonexistent.json");
  expect_refused("export frames --statics x.json --shape cc", "excludes");
  expect_refused("export urdf --json", "--report");
  expect_refused("export urdf --report --samples 0", "--samples");
  expect_refused("export", "subcommand");
}

TEST(CliVersion, NamesTheVersionAndTheRevision) {
  const auto r = run_in_process("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, ::testing::MatchesRegex("slender [0-9]+\\.[0-9]+\\.[0-9]+ \\((git [0-9a-f]+.*|not built from a git checkout)\\)\n"));
}

}  // namespace
}  // namespace slender
