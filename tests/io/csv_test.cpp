#include "slender/io/csv.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/friction_csv.hpp"

namespace slender::io {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

ParseError csv_error(const std::string& text) {
  try {
    (void)parse_csv(text, "t.csv");
  } catch (const ParseError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ParseError";
  return ParseError("", 0, "", "");
}

ParseError friction_error(const std::string& text) {
  try {
    (void)parse_friction_csv(text, "f.csv");
  } catch (const ParseError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ParseError";
  return ParseError("", 0, "", "");
}

TEST(CsvReader, ReadsHeaderRowsAndComments) {
  const std::string text =
      "# first comment\n"
      "\n"
      "  a_mm , \"b_deg\",c\r\n"
      "1, 2.5, -3e-2\n"
      "# between\n"
      "+4,5,6  # trailing comment\n"
      "\n";
  const CsvTable t = parse_csv(text, "t.csv");
  EXPECT_EQ(t.file, "t.csv");
  EXPECT_EQ(t.header_line, 3);
  EXPECT_THAT(t.columns, ElementsAre("a_mm", "b_deg", "c"));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0].line, 4);
  EXPECT_THAT(t.rows[0].values, ElementsAre(1.0, 2.5, -0.03));
  EXPECT_EQ(t.rows[1].line, 6);
  EXPECT_THAT(t.rows[1].values, ElementsAre(4.0, 5.0, 6.0));
  EXPECT_THAT(t.comments, ElementsAre("first comment", "between"));
  EXPECT_EQ(t.column("c"), 2u);
  EXPECT_FALSE(t.find_column("d").has_value());
}

TEST(CsvReader, MissingColumnNamesFileLineAndColumn) {
  const CsvTable t = parse_csv("# c\na,b\n1,2\n", "t.csv");
  try {
    (void)t.column("weight_kg");
    FAIL() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "weight_kg");
    EXPECT_THAT(std::string(e.what()), HasSubstr("t.csv:2: key 'weight_kg': missing column; the header has: a, b"));
  }
}

TEST(CsvReader, NonNumericCellIsAnError) {
  const ParseError e = csv_error("a,b\n1,2\n3,x4\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "b");
  EXPECT_THAT(std::string(e.what()), HasSubstr("t.csv:3: key 'b': 'x4' is not a finite number"));
  EXPECT_THAT(std::string(csv_error("a,b\n1,nan\n").what()), HasSubstr("'nan' is not a finite number"));
  EXPECT_THAT(std::string(csv_error("a,b\n1,inf\n").what()), HasSubstr("'inf' is not a finite number"));
  EXPECT_THAT(std::string(csv_error("a,b\n1,2.0.1\n").what()), HasSubstr("'2.0.1' is not a finite number"));
  const ParseError empty = csv_error("a,b\n,2\n");
  EXPECT_EQ(empty.key(), "a");
  EXPECT_THAT(std::string(empty.what()), HasSubstr("empty cell"));
}

TEST(CsvReader, RaggedRowsAreErrors) {
  const ParseError short_row = csv_error("a,b,c\n1,2,3\n1,2\n");
  EXPECT_EQ(short_row.line(), 3);
  EXPECT_EQ(short_row.key(), "c");
  EXPECT_THAT(std::string(short_row.what()), HasSubstr("ragged row: 2 cells, the header has 3 columns"));
  const ParseError long_row = csv_error("a,b\n1,2,3\n");
  EXPECT_EQ(long_row.line(), 2);
  EXPECT_EQ(long_row.key(), "column 3");
  EXPECT_THAT(std::string(long_row.what()), HasSubstr("ragged row: 3 cells, the header has 2 columns"));
  EXPECT_EQ(csv_error("a,b\n1,2,\n").key(), "column 3");
}

TEST(CsvReader, HeaderErrors) {
  EXPECT_THAT(std::string(csv_error("# only comments\n\n").what()), HasSubstr("no header row"));
  const ParseError dup = csv_error("a,b,a\n");
  EXPECT_EQ(dup.key(), "a");
  EXPECT_THAT(std::string(dup.what()), HasSubstr("duplicate column name"));
  EXPECT_THAT(std::string(csv_error("a,,b\n").what()), HasSubstr("column 2 has no name"));
}

TEST(CsvReader, UnreadableFileIsAParseError) {
  try {
    (void)read_csv("/nonexistent/dir/x.csv");
    FAIL() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("/nonexistent/dir/x.csv: cannot read the file"));
  }
}

TEST(FrictionCsv, ReadsMassesAsWeightsInSi) {
  const FrictionCsv f = parse_friction_csv(
      "# SYNTHETIC test\nload_cell_n,cable_angle_deg,weight_kg,note\n9.9,5,1,0\n20.1,10,2,1\n", "f.csv");
  EXPECT_THAT(f.comments, ElementsAre("SYNTHETIC test"));
  EXPECT_EQ(f.dataset.source, "f.csv");
  ASSERT_EQ(f.dataset.samples.size(), 2u);
  const auto& s = f.dataset.samples[1];
  EXPECT_DOUBLE_EQ(s.cable_angle, units::deg_to_rad(10.0));
  EXPECT_DOUBLE_EQ(s.weight_force, 2.0 * 9.81);
  EXPECT_DOUBLE_EQ(s.load_cell_force, 20.1);
  EXPECT_EQ(s.row, 4);
}

TEST(FrictionCsv, ReadsWeightsInNewtons) {
  const FrictionCsv f = parse_friction_csv("cable_angle_deg,weight_n,load_cell_n\n5,10,11\n", "f.csv");
  ASSERT_EQ(f.dataset.samples.size(), 1u);
  EXPECT_DOUBLE_EQ(f.dataset.samples[0].weight_force, 10.0);
  EXPECT_EQ(f.dataset.samples[0].row, 2);
}

TEST(FrictionCsv, ColumnErrors) {
  const ParseError none = friction_error("cable_angle_deg,load_cell_n\n5,11\n");
  EXPECT_EQ(none.key(), "weight_kg");
  EXPECT_THAT(std::string(none.what()), HasSubstr("weight_kg (mass) or weight_n (force)"));
  const ParseError both = friction_error("cable_angle_deg,weight_kg,weight_n,load_cell_n\n5,1,9.81,11\n");
  EXPECT_EQ(both.key(), "weight_n");
  EXPECT_THAT(std::string(both.what()), HasSubstr("both weight_kg and weight_n"));
  const ParseError angle = friction_error("# x\ncable_angle,weight_kg,load_cell_n\n5,1,11\n");
  EXPECT_EQ(angle.key(), "cable_angle_deg");
  EXPECT_EQ(angle.line(), 2);
  const ParseError cell = friction_error("cable_angle_deg,weight_kg,load_cell_n\n5,1,11\n5,one,11\n");
  EXPECT_EQ(cell.line(), 3);
  EXPECT_EQ(cell.key(), "weight_kg");
}

TEST(FrictionCsv, TheShippedDataSetIsSyntheticAndComplete) {
  const FrictionCsv f = load_friction_csv(std::string(SLENDER_SOURCE_DIR) + "/data/friction-test-i-synthetic.csv");
  ASSERT_FALSE(f.comments.empty());
  EXPECT_THAT(f.comments.front(), HasSubstr("SYNTHETIC"));
  EXPECT_EQ(f.dataset.samples.size(), 75u);  // 5 angles × 5 weights × 3 repeats
}

}  // namespace
}  // namespace slender::io
