// A hold's friction state through JSON and back (statics forward --friction stick --state FILE).
#include "slender/io/friction_state.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "slender/io/statics_output.hpp"
#include "slender/kinematics/configuration.hpp"
#include "test_support.hpp"

namespace slender::io {
namespace {

using ::testing::HasSubstr;

struct Held {
  statics::StaticsResult result;
  std::vector<statics::FrictionDirection> directions;
};

const Held& held() {
  static const Held h = [] {
    const auto& model = test::default_robot();
    Held out;
    out.directions = statics::uniform_directions(model, statics::FrictionDirection::Pulling);
    const auto inverse =
        statics::solve_inverse(model, kinematics::SectionConfiguration(model.section_count()), {}, out.directions);
    statics::Load load;
    load.payload_mass = 0.0454;
    out.result = statics::solve_hold(model, inverse.displacements, load, statics::stick_all(model, out.directions), inverse);
    return out;
  }();
  return h;
}

TEST(FrictionStateJson, TheStateComesBackExactly) {
  const auto& model = test::default_robot();
  const auto& h = held();
  ASSERT_TRUE(h.result.is_converged()) << h.result.brief_report();
  const std::vector<bool> stick(model.cable_count(), true);
  // Through text, as a file would be.
  const auto j = nlohmann::json::parse(statics_to_json(model, h.result, h.directions, &stick).dump(2));
  const HoldStart back = hold_start_from_json(model, j, "state.json");
  ASSERT_EQ(back.start.friction_state.size(), h.result.friction_state.size());
  for (int k = 0; k < model.cable_count(); ++k) {
    EXPECT_EQ(back.start.friction_state[k].rest_lengths, h.result.friction_state[k].rest_lengths) << k;
    EXPECT_EQ(back.start.friction_state[k].slips, h.result.friction_state[k].slips) << k;
  }
  EXPECT_EQ(back.start.joint_angles, h.result.joint_angles);
  EXPECT_EQ(back.start.displacements, h.result.displacements);
  // The piece tensions it reports are the state's at the result's joint angles.
  const auto& c0 = j["friction_state"]["cables"][0];
  EXPECT_EQ(c0["name"], model.cables()[0].name);
  EXPECT_NEAR(c0["piece_tensions_n"][0].get<double>(), h.result.tensions[0], 1e-9);
}

TEST(FrictionStateJson, AStateOfAnotherRobotOrSizeNamesTheFileAndField) {
  const auto& model = test::default_robot();
  const auto& h = held();
  auto j = statics_to_json(model, h.result, h.directions);
  auto refused = [&](const nlohmann::json& text, const std::string& field) {
    try {
      (void)hold_start_from_json(model, text, "state.json");
      ADD_FAILURE() << "expected a ParseError for " << field;
    } catch (const ParseError& e) {
      EXPECT_THAT(e.what(), HasSubstr("state.json")) << field;
      EXPECT_THAT(e.what(), HasSubstr(field)) << e.what();
    }
  };
  auto other = j;
  other["robot"] = "tdcr-two-segment";
  refused(other, "robot");
  auto fewer = j;
  fewer["friction_state"]["cables"].erase(fewer["friction_state"]["cables"].size() - 1);
  refused(fewer, "friction_state.cables");
  auto renamed = j;
  renamed["friction_state"]["cables"][3]["name"] = "c7";
  refused(renamed, "friction_state.cables[3].name");
  auto short_list = j;
  short_list["friction_state"]["cables"][0]["slips_m"].erase(0);
  refused(short_list, "friction_state.cables[0].slips_m");
  auto negative = j;
  negative["friction_state"]["cables"][1]["rest_lengths_m"][2] = -1.0;
  refused(negative, "friction_state.cables[1].rest_lengths_m[2]");
}

}  // namespace
}  // namespace slender::io
