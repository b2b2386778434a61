// The measurement files of tests ii–iv: parsing, telling them apart, writing them back, bad cells.
#include "slender/io/experiment_csv.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "test_support.hpp"

namespace slender::io {
namespace {

using ::testing::HasSubstr;

template <typename F>
void expect_parse_error(F&& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const ParseError& e) {
    EXPECT_THAT(e.what(), HasSubstr(part));
  }
}

TEST(ExperimentCsv, ParsesATestIiFile) {
  const auto m = section_measurement_from(parse_csv(
      "# SYNTHETIC\nstep,payload_g,disk,y_mm,z_mm,comment_free\n0,0,1,6.75,-0.07,9\n3,90.8,8,51.8,12.7,9\n", "ii.csv"));
  EXPECT_EQ(m.source, "ii.csv");
  ASSERT_EQ(m.comments.size(), 1u);
  ASSERT_EQ(m.samples.size(), 2u);
  EXPECT_EQ(m.samples[1].row, 4);
  EXPECT_EQ(m.samples[1].step, 3);
  EXPECT_EQ(m.samples[1].disk, 8);
  EXPECT_NEAR(m.samples[1].payload_mass, 0.0908, 1e-15);
  EXPECT_NEAR(m.samples[1].position.x(), 0.0518, 1e-15);
  EXPECT_NEAR(m.samples[1].position.y(), 0.0127, 1e-15);
  EXPECT_TRUE(std::isnan(m.samples[0].bend));
}

TEST(ExperimentCsv, ParsesTestIiiAndIvFiles) {
  const auto c = cc_measurement_from(parse_csv("pose,frame,y_mm,z_mm,heading_deg\n1,13,394.5,543.3,22.97\n0,2,110,-8,0\n", "iii.csv"));
  ASSERT_EQ(c.samples.size(), 2u);
  EXPECT_EQ(c.samples[0].shape, calibration::TestShape::Cc);
  EXPECT_EQ(c.samples[1].shape, calibration::TestShape::Straight);
  EXPECT_NEAR(c.samples[0].heading, 22.97 * std::numbers::pi / 180, 1e-15);
  const auto s = stiffness_measurement_from(parse_csv("pose,payload_g,deflection_mm\n0,45.4,7.5\n1,136.2,31\n", "iv.csv"));
  ASSERT_EQ(s.samples.size(), 2u);
  EXPECT_NEAR(s.samples[1].deflection, 0.031, 1e-15);
  EXPECT_EQ(s.samples[1].shape, calibration::TestShape::Cc);
}

TEST(ExperimentCsv, TellsTheTestsApartByTheirColumns) {
  EXPECT_EQ(detect_measurement_kind(parse_csv("step,payload_g,disk,y_mm,z_mm\n", "a")), MeasurementKind::Section);
  EXPECT_EQ(detect_measurement_kind(parse_csv("pose,frame,y_mm,z_mm,heading_deg\n", "a")), MeasurementKind::Cc);
  EXPECT_EQ(detect_measurement_kind(parse_csv("pose,payload_g,deflection_mm\n", "a")), MeasurementKind::Stiffness);
  expect_parse_error([] { detect_measurement_kind(parse_csv("a,b\n1,2\n", "x.csv")); },
                     "x.csv:1: cannot tell which experiment this file is from: expected a 'disk' (test ii), 'frame' "
                     "(test iii) or 'deflection_mm' (test iv) column; the header has: a, b");
}

TEST(ExperimentCsv, BadCellsNameTheLineAndColumn) {
  // Missing column.
  expect_parse_error([] { section_measurement_from(parse_csv("step,payload_g,disk,y_mm\n0,0,1,2\n", "ii.csv")); },
                     "ii.csv:1: key 'z_mm': missing column");
  expect_parse_error([] { cc_measurement_from(parse_csv("pose,frame,y_mm,z_mm\n", "iii.csv")); },
                     "iii.csv:1: key 'heading_deg': missing column");
  // Non-numeric cell, with its row (line) number.
  expect_parse_error(
      [] { section_measurement_from(parse_csv("# c\nstep,payload_g,disk,y_mm,z_mm\n0,0,1,2,3\n1,0,1,abc,3\n", "ii.csv")); },
      "ii.csv:4: key 'y_mm': 'abc' is not a finite number");
  // Whole numbers and ranges.
  expect_parse_error([] { section_measurement_from(parse_csv("step,payload_g,disk,y_mm,z_mm\n1.5,0,1,2,3\n", "ii.csv")); },
                     "ii.csv:2: key 'step': must be a whole number ≥ 0, got 1.5");
  expect_parse_error([] { section_measurement_from(parse_csv("step,payload_g,disk,y_mm,z_mm\n1,-5,1,2,3\n", "ii.csv")); },
                     "ii.csv:2: key 'payload_g': must be ≥ 0, got -5");
  expect_parse_error([] { cc_measurement_from(parse_csv("pose,frame,y_mm,z_mm,heading_deg\n2,1,0,0,0\n", "iii.csv")); },
                     "iii.csv:2: key 'pose': must be a whole number from 0 to 1, got 2");
  expect_parse_error([] { stiffness_measurement_from(parse_csv("pose,payload_g,deflection_mm\n0,45.4,-1\n", "iv.csv")); },
                     "iv.csv:2: key 'deflection_mm': must be ≥ 0, got -1");
  expect_parse_error([] { load_measurement_csv("/nonexistent/file.csv"); }, "cannot read the file");
}

TEST(ExperimentCsv, WritesFilesThatParseBack) {
  calibration::SectionMeasurement ii;
  ii.comments = {"SYNTHETIC test", ""};
  for (int k = 0; k < 3; ++k) {
    calibration::SectionSample s;
    s.step = k;
    s.disk = k + 1;
    s.payload_mass = 0.0908;
    s.bend = k * std::numbers::pi / 18;
    s.position = {0.01 * k, -0.001 * k};
    ii.samples.push_back(s);
  }
  const auto back = section_measurement_from(parse_csv(format_section_csv(ii), "back.csv"));
  ASSERT_EQ(back.samples.size(), 3u);
  EXPECT_EQ(back.comments.front(), "SYNTHETIC test");
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(back.samples[k].step, k);
    EXPECT_NEAR(back.samples[k].bend, ii.samples[k].bend, 1e-8);
    EXPECT_NEAR((back.samples[k].position - ii.samples[k].position).norm(), 0.0, 1e-7);
    EXPECT_NEAR(back.samples[k].payload_mass, 0.0908, 1e-12);
  }
  ii.samples[1].bend = std::numeric_limits<double>::quiet_NaN();  // then no bend_deg column at all
  EXPECT_THAT(format_section_csv(ii), HasSubstr("step,payload_g,disk,y_mm,z_mm\n"));

  calibration::CcMeasurement iii;
  iii.samples.push_back({0, calibration::TestShape::Cc, 3, {0.1, 0.2}, 0.5});
  const auto c = cc_measurement_from(parse_csv(format_cc_csv(iii), "c.csv"));
  EXPECT_EQ(c.samples[0].frame, 3);
  EXPECT_NEAR(c.samples[0].heading, 0.5, 1e-7);
  calibration::StiffnessMeasurement iv;
  iv.samples.push_back({0, calibration::TestShape::Cc, 0.1362, 0.0123});
  const auto s = stiffness_measurement_from(parse_csv(format_stiffness_csv(iv), "s.csv"));
  EXPECT_NEAR(s.samples[0].deflection, 0.0123, 1e-9);
}

TEST(ExperimentCsv, TheShippedDataSetsAreSyntheticAndLoad) {
  for (const char* name : {"data/section-test-ii-synthetic.csv", "data/cc-test-iii-synthetic.csv", "data/stiffness-test-iv-synthetic.csv"}) {
    const auto any = load_measurement_csv(test::source_path(name));
    std::vector<std::string> comments = any.kind == MeasurementKind::Section ? any.section.comments
                                        : any.kind == MeasurementKind::Cc    ? any.cc.comments
                                                                             : any.stiffness.comments;
    ASSERT_FALSE(comments.empty()) << name;
    EXPECT_THAT(comments.front(), HasSubstr("SYNTHETIC")) << name;
  }
  EXPECT_EQ(load_measurement_csv(test::source_path("data/cc-test-iii-synthetic.csv")).kind, MeasurementKind::Cc);
}

}  // namespace
}  // namespace slender::io
