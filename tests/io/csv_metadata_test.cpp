#include "slender/io/csv_metadata.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "slender/io/csv.hpp"

namespace slender::io {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("slender-csv-metadata-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CsvMetadata, TheLeadingCommentLinesMoveOutOfTheCsv) {
  std::string csv = "# slender insertion plan, status: complete\n#\n# second\nstep,feed_mm\n0,0.000\n";
  EXPECT_THAT(take_comment_lines(csv), ElementsAre("slender insertion plan, status: complete", "", "second"));
  EXPECT_EQ(csv, "step,feed_mm\n0,0.000\n");
  std::string plain = "a,b\n1,2\n";
  EXPECT_TRUE(take_comment_lines(plain).empty());
  EXPECT_EQ(plain, "a,b\n1,2\n");
}

TEST(CsvMetadata, TheSidecarNamesTheCsvItsColumnsAndWhatItIs) {
  EXPECT_EQ(csv_sidecar_name("insertion-steps.csv"), "insertion-steps-metadata.json");
  EXPECT_EQ(csv_sidecar_name("table"), "table-metadata.json");
  const CsvMetadata m{"slender insertion plan", true, false, {"stopped at 238 mm"}};
  const auto files = csv_with_sidecar("plan.csv", "step,feed_mm\n0,0.0\n", m);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].first, "plan.csv");
  EXPECT_EQ(files[0].second, "step,feed_mm\n0,0.0\n");  // no '#' lines: any CSV reader reads it
  EXPECT_EQ(files[1].first, "plan-metadata.json");
  const auto j = nlohmann::json::parse(files[1].second);
  EXPECT_EQ(j["schema"], "slender.csv-metadata/1");
  EXPECT_EQ(j["csv"], "plan.csv");
  EXPECT_EQ(j["columns"], nlohmann::json({"step", "feed_mm"}));
  EXPECT_EQ(j["partial"], true);
  EXPECT_EQ(j["synthetic"], false);
  EXPECT_EQ(j["comments"], nlohmann::json({"stopped at 238 mm"}));
  // A formatter's '#' lines go into the sidecar, before the metadata's own comments.
  const auto moved = csv_with_sidecar("plan.csv", "# slender insertion plan, status: collision\nstep,feed_mm\n0,0.0\n", m);
  EXPECT_EQ(moved[0].second, "step,feed_mm\n0,0.0\n");
  EXPECT_EQ(nlohmann::json::parse(moved[1].second)["comments"],
            nlohmann::json({"slender insertion plan, status: collision", "stopped at 238 mm"}));
}

TEST(CsvMetadata, AReadCsvTakesItsCommentsFromItsSidecar) {
  const fs::path csv = scratch("measured.csv");
  const CsvMetadata m{"test ii measurement", false, true, {"SYNTHETIC test-ii data set", "seed 1"}};
  write_csv_with_sidecar(csv, "step,y_mm\n0,1.5\n", m);
  EXPECT_EQ(read(csv), "step,y_mm\n0,1.5\n");
  const CsvTable t = read_csv(csv.string());
  EXPECT_THAT(t.comments, ElementsAre("SYNTHETIC test-ii data set", "seed 1"));
  const auto back = read_csv_metadata(csv);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->title, "test ii measurement");
  EXPECT_TRUE(back->synthetic);
  EXPECT_FALSE(back->partial);
  EXPECT_FALSE(read_csv_metadata(scratch("no-sidecar.csv")).has_value());
}

TEST(CsvMetadata, AMalformedSidecarNamesItselfAndTheKey) {
  const fs::path csv = scratch("bad.csv");
  std::ofstream(csv) << "a\n1\n";
  const fs::path sidecar = scratch("bad-metadata.json");
  auto error_of = [&](const std::string& text) -> std::string {
    std::ofstream(sidecar, std::ios::trunc) << text;
    try {
      (void)read_csv(csv.string());
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), sidecar.string());
      return e.key() + ": " + e.what();
    }
    ADD_FAILURE() << "expected a ParseError for " << text;
    return "";
  };
  EXPECT_THAT(error_of("{not json"), HasSubstr("not JSON"));
  EXPECT_THAT(error_of("[1]"), HasSubstr("expected a JSON object"));
  EXPECT_THAT(error_of(R"({"synthetic": "yes"})"), HasSubstr("synthetic: "));
  EXPECT_THAT(error_of(R"({"comments": [1]})"), HasSubstr("must be a list of strings"));
  EXPECT_THAT(error_of(R"({"schema": "slender.plan/1"})"), HasSubstr("is not slender.csv-metadata/1"));
}

}  // namespace
}  // namespace slender::io
