#include "slender/io/staged_directory.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"

namespace slender::io {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("slender-staged-" + std::to_string(getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(StagedDirectory, CommitRenamesIntoPlaceAndReplacesAnEarlierRun) {
  const fs::path root = scratch("commit");
  for (const std::string text : {"first\n", "second\n"}) {
    StagedDirectory staged(root / "run", "summary.json");
    write_text_file(staged.path() / "summary.json", text);
    EXPECT_FALSE(fs::exists(root / "run" / "summary.json") && read(root / "run" / "summary.json") == text);
    staged.commit();
    EXPECT_EQ(read(root / "run" / "summary.json"), text);
  }
  fs::remove_all(root);
}

TEST(StagedDirectory, KeepPartialLeavesAnEarlierRunAsItWas) {
  const fs::path root = scratch("partial");
  write_text_file(root / "run" / "summary.json", "earlier\n");
  StagedDirectory staged(root / "run/", "summary.json");
  write_text_file(staged.path() / "summary.json", "failed\n");
  EXPECT_EQ(staged.keep_partial(), root / "run.partial");
  EXPECT_EQ(read(root / "run.partial" / "summary.json"), "failed\n");
  EXPECT_EQ(read(root / "run" / "summary.json"), "earlier\n");
  EXPECT_THAT(staged.partial_message(), HasSubstr("holds an earlier run, left as it was"));
  fs::remove_all(root);
}

TEST(StagedDirectory, RefusesADirectoryOfSomethingElseAndLeavesNothingBehind) {
  const fs::path root = scratch("refused");
  write_text_file(root / "other" / "notes.txt", "mine\n");
  EXPECT_THROW(StagedDirectory(root / "other", "summary.json"), InvalidArgument);
  { StagedDirectory unused(root / "fresh", "summary.json"); }  // neither committed nor kept
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(root)) ++entries;
  EXPECT_EQ(entries, 1);  // other/ alone
  fs::remove_all(root);
}

}  // namespace
}  // namespace slender::io
