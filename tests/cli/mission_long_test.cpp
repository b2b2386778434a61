// The main job end to end (`slender mission`, about 15-20 s in Release): a `long` test, run by
// `make test-long` and in CI's Release stage, not under the sanitizers (docs/testing.md).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace slender {
namespace {

using test::run_cli;

TEST(Cli, MissionJsonIsTheSummaryOnStdout) {
  // The main job with --json: the summary as JSON on stdout (no table), the files still written.
  const auto dir = std::filesystem::temp_directory_path() / ("slender-mission-" + std::to_string(::getpid()));
  const auto r = run_cli("mission --json --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["schema"], "slender.mission/1");
  EXPECT_EQ(j["insertion"]["complete"], true);
  EXPECT_EQ(j["insertion"]["steps"], 770);
  EXPECT_EQ(j["insertion"]["followed_shape"], "even split");
  EXPECT_TRUE(j.contains("reach"));
  EXPECT_TRUE(std::filesystem::exists(dir / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "trajectory.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace slender
