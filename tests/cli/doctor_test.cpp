// `slender doctor` (SLENDER_CLI_PATH): what a bug report needs, and a broken data directory named.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace slender {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using test::run_cli;

TEST(Doctor, ReportsTheBuildAndFindsEveryShippedFileValid) {
  const auto r = run_cli("doctor");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr(" build, "));
  EXPECT_THAT(r.output, HasSubstr("data directory:   "));
  EXPECT_THAT(r.output, ::testing::ContainsRegex("robots/aeroengine-16dof.yaml +ok"));
  EXPECT_THAT(r.output, HasSubstr("scenes/combustor.yaml"));
  const auto j = nlohmann::json::parse(run_cli("doctor --json").output);
  EXPECT_EQ(j["schema"], "slender.doctor/1");
  EXPECT_TRUE(j["ok"].get<bool>());
  EXPECT_FALSE(j["build_type"].get<std::string>().empty());
  EXPECT_GE(j["files"].size(), 4u);
}

TEST(Doctor, NamesABrokenFileOfTheDataDirectoryAndExitsOne) {
  const fs::path dir = fs::temp_directory_path() / ("slender-doctor-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "robots");
  std::ofstream(dir / "robots" / "aeroengine-16dof.yaml") << "format_version: 1\nname: broken\n";
  const char* before = std::getenv("SLENDER_DATA_DIR");
  const std::string saved = before ? before : "";
  setenv("SLENDER_DATA_DIR", dir.c_str(), 1);
  const auto r = run_cli("doctor", true);
  if (before) setenv("SLENDER_DATA_DIR", saved.c_str(), 1); else unsetenv("SLENDER_DATA_DIR");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("robots/aeroengine-16dof.yaml  FAIL: "));
  EXPECT_THAT(r.output, HasSubstr("Something is wrong"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace slender
