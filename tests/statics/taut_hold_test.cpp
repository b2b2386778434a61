// The displacement hold whose motors keep every cable taut (issue 16, model-notes §7): a cable
// that would drop below half its pretension is held there on tension; test iv's default hold.
#include <algorithm>

#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/model/mounting.hpp"
#include "slender/statics/solvers.hpp"
#include "slender/statics/stiffness.hpp"
#include "test_support.hpp"

namespace slender::statics {
namespace {

const model::RobotModel& rig_robot() {
  static const model::RobotModel m = model::remount(test::default_robot(), model::test_rig_base());
  return m;
}

struct Held {
  StaticsResult unloaded, plain, taut;
  std::vector<std::string> floored;
};

/// The straight arm set unloaded, then `payload` hung on it: the plain displacement hold and the taut one.
Held hang(double payload) {
  const auto& model = rig_robot();
  const auto pulling = uniform_directions(model, FrictionDirection::Pulling);
  Options o;
  o.stability = StabilityCheck::None;
  Held h;
  h.unloaded = solve_inverse(model, kinematics::straight_configuration(model), Load{}, pulling, o);
  EXPECT_TRUE(h.unloaded.is_converged()) << h.unloaded.brief_report();
  Load load;
  load.payload_mass = payload;
  h.plain = solve_forward_displacement(model, h.unloaded.displacements, load, pulling, h.unloaded, o);
  h.taut = solve_forward_taut(model, h.unloaded.displacements, load, pulling, h.unloaded, kDefaultTensionFloor, o,
                              &h.floored);
  return h;
}

TEST(TautHold, TheCablesThatWouldGoSlackUnderTheToolAreHeldAtTheirFloor) {
  const auto& model = rig_robot();
  const Held h = hang(0.1362);
  ASSERT_TRUE(h.plain.is_converged()) << h.plain.brief_report();
  ASSERT_TRUE(h.taut.is_converged()) << h.taut.brief_report();
  ASSERT_FALSE(h.plain.slack_cables.empty()) << "the test needs cables that go slack without the floor";
  EXPECT_TRUE(h.taut.slack_cables.empty());
  EXPECT_EQ(h.taut.control_mode, "mixed");
  for (const auto& name : h.plain.slack_cables) {
    EXPECT_NE(std::find(h.floored.begin(), h.floored.end(), name), h.floored.end()) << name << " slack, not floored";
  }
  for (int k = 0; k < model.cable_count(); ++k) {
    const double floor = kDefaultTensionFloor * model.cables()[k].pretension;
    const auto& name = model.cables()[k].name;
    const bool on_floor = std::find(h.floored.begin(), h.floored.end(), name) != h.floored.end();
    if (on_floor) {
      EXPECT_DOUBLE_EQ(h.taut.tensions[k], floor) << model.cables()[k].name;
    } else {
      EXPECT_GE(h.taut.tensions[k], floor - 1e-6) << model.cables()[k].name;
      // The motors still hold the others: their displacements are the unloaded ones.
      EXPECT_NEAR(h.taut.displacements[k], h.unloaded.displacements[k], 1e-12) << model.cables()[k].name;
    }
  }
}

TEST(TautHold, AFloorOfZeroIsThePlainDisplacementHoldAndAShareAboveOneIsRefused) {
  const auto& model = rig_robot();
  const Held h = hang(0.1362);
  const auto pulling = uniform_directions(model, FrictionDirection::Pulling);
  Load load;
  load.payload_mass = 0.1362;
  std::vector<std::string> floored{"s7+"};
  const auto zero = solve_forward_taut(model, h.unloaded.displacements, load, pulling, h.unloaded, 0.0, {}, &floored);
  EXPECT_TRUE(floored.empty());
  EXPECT_EQ(zero.joint_angles, solve_forward_displacement(model, h.unloaded.displacements, load, pulling, h.unloaded).joint_angles);
  EXPECT_THROW((void)solve_forward_taut(model, h.unloaded.displacements, load, pulling, h.unloaded, 1.5), InvalidArgument);
}

TEST(TautHold, WhereNoCableDropsBelowItsPretensionItIsThePlainDisplacementHold) {
  const Held h = hang(0.0);
  ASSERT_TRUE(h.taut.is_converged()) << h.taut.brief_report();
  EXPECT_TRUE(h.floored.empty());
  EXPECT_EQ(h.taut.joint_angles, h.plain.joint_angles);
  EXPECT_EQ(h.taut.tensions, h.plain.tensions);
}

TEST(TautHold, NoCableIsSlackInTheTestIvPosesAtTheDefault) {
  // Both shapes, the paper's three payloads, the default displacement hold of test iv.
  const auto& model = rig_robot();
  const auto pulling = uniform_directions(model, FrictionDirection::Pulling);
  for (const auto& shape : {kinematics::straight_configuration(model), kinematics::cc_configuration(model, 0.56414)}) {
    const auto sweep = stiffness_sweep(model, shape, {0.0, 0.0454, 0.0908, 0.1362}, Hold::Displacement, pulling);
    ASSERT_TRUE(sweep.is_complete()) << sweep.message;
    for (const auto& p : sweep.points) {
      EXPECT_TRUE(p.result.slack_cables.empty()) << p.payload_mass << " kg: " << p.result.slack_cables.size() << " slack";
      EXPECT_LE(p.max_tension, 130.0) << "within the tip cables' rating";
    }
  }
}

}  // namespace
}  // namespace slender::statics
