// The CLI's text forms of the static solves' and the experiments' inputs, read directly.
#include "slender/io/statics_input.hpp"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "slender/io/configuration_input.hpp"
#include "slender/io/text_table.hpp"
#include "test_support.hpp"

namespace slender::io {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Every value of a cable list: the same text n times.
std::string every_cable(const model::RobotModel& model, const std::string& value) {
  std::string text;
  for (int k = 0; k < model.cable_count(); ++k) text += (k ? "," : "") + value;
  return text;
}

TEST(MixedHold, TheDefaultIsTheKindOfValueGivenAndTheValuesAreInSi) {
  const auto& model = test::default_robot();
  const std::string first = model.cables()[0].name;
  // Only the first cable named: the rest on the kind of value given.
  const auto on_displacement = parse_mixed_hold(model, first + "=tension", every_cable(model, "2"), "");
  ASSERT_EQ(on_displacement.cables.size(), static_cast<size_t>(model.cable_count()));
  EXPECT_EQ(on_displacement.cables[0], statics::CableHold::Tension);
  EXPECT_EQ(on_displacement.cables[1], statics::CableHold::Displacement);
  EXPECT_DOUBLE_EQ(on_displacement.displacements[0], 0.002);
  EXPECT_EQ(on_displacement.tensions.size(), 0);
  const auto on_tension = parse_mixed_hold(model, first + "=displacement", "", every_cable(model, "3"));
  EXPECT_EQ(on_tension.cables[0], statics::CableHold::Displacement);
  EXPECT_EQ(on_tension.cables[1], statics::CableHold::Tension);
  EXPECT_DOUBLE_EQ(on_tension.tensions[0], 3.0);
  // A bare word sets the rest whatever is given.
  const auto mixed = parse_mixed_hold(model, "tension," + first + "=displacement", every_cable(model, "1"),
                                      every_cable(model, "4"));
  EXPECT_EQ(mixed.cables[0], statics::CableHold::Displacement);
  EXPECT_EQ(mixed.cables[1], statics::CableHold::Tension);
}

TEST(MixedHold, ABadValueNamesItsFlag) {
  const auto& model = test::default_robot();
  try {
    (void)parse_mixed_hold(model, "displacement", "1,2", "");
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("--displacements-mm"));
  }
}

TEST(PayloadList, GramsBecomeKilogramsAndTheTestIvListIsThePapers) {
  EXPECT_EQ(stiffness_test_payloads_text(), "0,45.4,90.8,136.2");
  EXPECT_THAT(parse_payloads_g("0,500"), ElementsAre(0.0, 0.5));
  try {
    (void)parse_payloads_g("1,-2");
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("--payloads-g: payload -2 g is negative"));
  }
}

TEST(ReadableNumber, ShortExactTextOrFourDigits) {
  EXPECT_EQ(readable_number(0.05), "0.05");
  EXPECT_EQ(readable_number(1.0), "1");
  EXPECT_EQ(readable_number(1e-6), "1e-06");
  EXPECT_EQ(readable_number(1000000.0), "1000000");
  EXPECT_EQ(readable_number(1.7976931348623157e308), "1.798e+308");
}

}  // namespace
}  // namespace slender::io
