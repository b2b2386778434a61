// The simulated arm in closed loop: the plant's friction state, the controller, the loops.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "slender/control/arm_plant.hpp"
#include "slender/control/closed_loop.hpp"
#include "slender/control/shape_controller.hpp"
#include "slender/core/error.hpp"
#include "slender/kinematics/cable_kinematics.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/path.hpp"
#include "slender/planning/scene.hpp"
#include "slender/statics/friction.hpp"
#include "slender/statics/reversal.hpp"
#include "slender/statics/solvers.hpp"
#include "slender/statics/stick_slip.hpp"
#include "test_support.hpp"

namespace slender::control {
namespace {

using statics::FrictionDirection;

const model::RobotModel& robot() { return test::default_robot(); }

kinematics::SectionConfiguration cc() { return kinematics::cc_configuration(robot(), 0.564); }

statics::Load tool_load() {
  statics::Load load;
  load.payload_mass = 0.125;
  return load;
}

statics::StaticsResult cc_inverse(const std::vector<FrictionDirection>& directions) {
  statics::Options o;
  o.stability = statics::StabilityCheck::None;
  const auto r = statics::solve_inverse(robot(), cc(), tool_load(), directions, o);
  EXPECT_TRUE(r.is_converged()) << r.message;
  return r;
}

std::vector<FrictionDirection> pulling() { return statics::uniform_directions(robot(), FrictionDirection::Pulling); }

int cable_index(const std::string& name) {
  for (int k = 0; k < robot().cable_count(); ++k)
    if (robot().cables()[k].name == name) return k;
  ADD_FAILURE() << "no cable " << name;
  return 0;
}

// What `control --measure tip` and `--correct all` ask for.
TEST(ControllerMarkers, TheTipIsTheLastDiskAndEverySectionIsEachOnce) {
  const auto tip = tip_markers(robot());
  ASSERT_EQ(tip.size(), 1u);
  EXPECT_EQ(tip[0].disk, robot().joint_count());
  EXPECT_EQ(tip[0].ahead, 0.0);
  const auto sections = every_section(robot());
  ASSERT_EQ(static_cast<int>(sections.size()), robot().section_count());
  for (int s = 0; s < robot().section_count(); ++s) EXPECT_EQ(sections[s], s);
}

TEST(ArmPlant, TheInversesOwnDisplacementsLeaveTheArmWhereTheInversePutIt) {
  // inverse ∘ forward = identity: the motors at the inverse's displacements hold its equilibrium.
  const auto inverse = cc_inverse(pulling());
  ArmPlant plant(robot(), inverse, pulling());
  ASSERT_EQ(plant.move_to(inverse.displacements, tool_load()), MoveStatus::Settled) << plant.message();
  EXPECT_LT((plant.state().joint_angles - inverse.joint_angles).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((plant.state().tensions - inverse.tensions).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_EQ(plant.reversals(), 0);
}

TEST(ArmPlant, AMotorCreepingBackIsATurnOnceItHasCreptPastTheThreshold) {
  const auto inverse = cc_inverse(pulling());
  ArmPlant plant(robot(), inverse, pulling());
  const int k = cable_index("s11c1");
  VectorX u = inverse.displacements;
  for (int i = 1; i <= 3; ++i) {  // back by 0.6 µm a move: each below the 1 µm threshold
    u[k] -= 0.6e-6;
    ASSERT_EQ(plant.move_to(u, tool_load()), MoveStatus::Settled) << plant.message();
  }
  EXPECT_EQ(plant.stuck_cables(), 1);  // 1.8 µm back from the furthest it went
}

TEST(ArmPlant, AMotorTurnedBackLessThanItsStickTravelDoesNotMoveTheArm) {
  const auto inverse = cc_inverse(pulling());
  ArmPlant plant(robot(), inverse, pulling());
  const int k = cable_index("s11c1");
  const double travel = statics::reversal_travel(robot(), inverse.joint_angles, inverse.tensions, k, FrictionDirection::Pulling);
  ASSERT_GT(travel, 10e-6);
  VectorX u = inverse.displacements;
  u[k] -= 0.5 * travel;  // paid out, within the stick phase
  ASSERT_EQ(plant.move_to(u, tool_load()), MoveStatus::Settled) << plant.message();
  EXPECT_EQ(plant.stuck_cables(), 1);
  EXPECT_EQ(plant.directions()[k], FrictionDirection::Pulling);
  EXPECT_LT((plant.state().joint_angles - inverse.joint_angles).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_DOUBLE_EQ(plant.motors()[k], u[k]);
  // Back to the turn point and on: it slides the old way again, no reversal.
  u[k] = inverse.displacements[k] + 1e-5;
  ASSERT_EQ(plant.move_to(u, tool_load()), MoveStatus::Settled) << plant.message();
  EXPECT_EQ(plant.stuck_cables(), 0);
  EXPECT_EQ(plant.reversals(), 0);
}

TEST(ArmPlant, PastItsStickTravelACableSlidesTheOtherWayFromWhereTheArmWas) {
  const auto inverse = cc_inverse(pulling());
  const int k = cable_index("s11c1");
  const double travel = statics::reversal_travel(robot(), inverse.joint_angles, inverse.tensions, k, FrictionDirection::Pulling);
  VectorX u = inverse.displacements;
  u[k] -= 1.05 * travel;
  ArmPlant plant(robot(), inverse, pulling());
  ASSERT_EQ(plant.move_to(u, tool_load()), MoveStatus::Settled) << plant.message();
  EXPECT_EQ(plant.directions()[k], FrictionDirection::Releasing);
  EXPECT_EQ(plant.reversals(), 1);
  // The same motor position with the friction flipped at once (no stick phase): the arm would be
  // off by much more than where it ends after the stick phase, which is near where it was.
  auto instant = pulling();
  instant[k] = FrictionDirection::Releasing;
  statics::Options o;
  o.stability = statics::StabilityCheck::None;
  const auto at_turn = statics::solve_forward_displacement(robot(), inverse.displacements, tool_load(), instant, inverse, o);
  ASSERT_TRUE(at_turn.is_converged()) << at_turn.message;
  const auto tool = [](const VectorX& q) -> Vector3 { return kinematics::forward(robot(), q).X_WT.translation(); };
  const double after_stick = (tool(plant.state().joint_angles) - tool(inverse.joint_angles)).norm();
  const double instant_jump = (tool(at_turn.joint_angles) - tool(inverse.joint_angles)).norm();
  // The switch at the end of the stick phase still moves the tool (the cable's profile inside its
  // own section turns, 1.0 mm here; docs/control.md), by about as much as an instant flip at the
  // turn would (0.5 mm) — not by the centimetres of a flip with the section sums held.
  EXPECT_LT(after_stick, 2e-3);
  EXPECT_LT(after_stick, 3.0 * instant_jump);
  EXPECT_GT(plant.state().tensions[k], 0.0);
  EXPECT_LT(plant.state().tensions[k], inverse.tensions[k]);  // paid out: friction now holds against the motor
}

// The per-hole plant (issue 14): the same turn of s11c1's motor as above, past the old stick
// travel. No whole-cable flip: the holes give one by one, each slipping back from the way it
// last slipped (friction events), and the arm moves with the motor, little and without a jump.
TEST(ArmPlant, WithStickSlipAMotorTurningBackReleasesItsHolesOneByOne) {
  const auto inverse = cc_inverse(pulling());
  const int k = cable_index("s11c1");
  const double travel = statics::reversal_travel(robot(), inverse.joint_angles, inverse.tensions, k, FrictionDirection::Pulling);
  PlantOptions options;
  options.stick_slip = true;
  ArmPlant plant(robot(), inverse, pulling(), options);
  const auto tool = [&] { return plant.state().X_WT.translation(); };
  const Vector3 start = inverse.X_WT.translation();
  VectorX u = inverse.displacements;
  u[k] -= 0.5 * travel;
  ASSERT_EQ(plant.move_to(u, tool_load()), MoveStatus::Settled) << plant.message();
  const double half = (tool() - start).norm();
  const int events_half = plant.reversals();
  u[k] = inverse.displacements[k] - 1.05 * travel;
  ASSERT_EQ(plant.move_to(u, tool_load()), MoveStatus::Settled) << plant.message();
  const double past = (tool() - start).norm();
  EXPECT_GT(events_half, 0);
  EXPECT_GT(plant.reversals(), events_half);
  EXPECT_LT(past, 1e-3);
  EXPECT_LT(half, past);
  EXPECT_EQ(plant.directions()[k], FrictionDirection::Pulling);  // no flip: the holes hold the state
  // No hole holds more than its limit.
  for (const auto& h : statics::hole_friction(robot(), plant.state().joint_angles, plant.state().friction_state, k))
    EXPECT_LE(std::abs(h.force), h.limit + 1e-9);
  std::cout << fmt::format("[ plant ] s11c1 paid out 0.5 and 1.05 × its stick travel ({:.1f} µm): tool {:.3f} / {:.3f} mm, "
                           "{} / {} friction events\n",
                           1e6 * travel, 1e3 * half, 1e3 * past, events_half, plant.reversals());
}

TEST(ArmPlant, TheStickTravelIsTheStretchBetweenTheTwoTensionProfilesWithTheSameAnchorTension) {
  // An independent integration of the tension profile, hole by hole (paper eq. 13).
  const auto inverse = cc_inverse(pulling());
  const VectorX& q = inverse.joint_angles;
  for (const std::string name : {"s11c1", "s8+", "s13c0"}) {
    const int k = cable_index(name);
    const model::Cable& cable = robot().cables()[k];
    auto stretch_per_tension = [&](FrictionDirection d, double& anchor_factor) {
      double factor = 1.0, sum = cable.outside_length;
      for (const auto& piece : cable.pieces) {
        const int i = piece.joint;  // the hole at disk i feeds the piece across joint i
        const Eigen::Vector2d beta_in =
            i == 0 ? Eigen::Vector2d::Zero() : kinematics::bend_vector(robot().joints()[i - 1], q);
        factor *= statics::tension_ratio(robot().friction(), beta_in, kinematics::bend_vector(robot().joints()[i], q), d);
        sum += factor * (piece.rest_length + kinematics::piece_length(robot(), piece, q).delta);
      }
      anchor_factor = factor;
      return sum / cable.axial_stiffness;
    };
    double f_pull = 0, f_release = 0;
    const double c_pull = stretch_per_tension(FrictionDirection::Pulling, f_pull);
    const double c_release = stretch_per_tension(FrictionDirection::Releasing, f_release);
    const double T = inverse.tensions[k], T_released = T * f_pull / f_release;
    EXPECT_NEAR(statics::reversal_travel(robot(), q, inverse.tensions, k, FrictionDirection::Pulling),
                T * c_pull - T_released * c_release, 1e-12)
        << name;
  }
  EXPECT_EQ(statics::reversal_travel(robot(), q, inverse.tensions, 0, FrictionDirection::None), 0.0);
  EXPECT_THROW(statics::reversal_travel(robot(), q, inverse.tensions, 99, FrictionDirection::Pulling), InvalidArgument);
}

TEST(ShapeController, TheMarkerJacobianIsTheDerivativeOfTheEvenSplitsMarkers) {
  ControllerOptions o;
  for (int s = 0; s < robot().section_count(); ++s) o.sections.push_back(s);
  o.markers = tool_markers(robot());
  o.markers.push_back({90, 0.0});
  const ShapeController controller(robot(), o);
  const VectorX x = kinematics::configuration_numbers(robot(), cc());
  const auto split = kinematics::even_split_map(robot());
  const MatrixX J = controller.marker_jacobian(split.joints(x));
  ASSERT_EQ(J.rows(), 9);
  ASSERT_EQ(J.cols(), robot().dof());
  const double h = 1e-6;
  for (int a = 0; a < J.cols(); ++a) {
    VectorX xp = x, xm = x;
    xp[a] += h, xm[a] -= h;
    const auto pp = controller.targets_of(xp), pm = controller.targets_of(xm);
    for (int i = 0; i < 3; ++i) {
      const Vector3 fd = (pp[i] - pm[i]) / (2 * h);
      EXPECT_LT((J.block<3, 1>(3 * i, a) - fd).norm(), 1e-7 * (1 + fd.norm())) << "number " << a << ", marker " << i;
    }
  }
}

TEST(ShapeController, BadOptionsAreRefusedByName) {
  auto refused = [](ControllerOptions o, const std::string& word) {
    try {
      ShapeController c(robot(), o);
      ADD_FAILURE() << "accepted: " << word;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  ControllerOptions o;
  o.gain = 0.0;
  refused(o, "gain");
  o = {};
  o.gain = 1.5;
  refused(o, "gain");
  o = {};
  o.tolerance = -1;
  refused(o, "tolerance");
  o = {};
  o.max_cycles = 0;
  refused(o, "cycles");
  o = {};
  o.sections = {13};
  refused(o, "section 14");
  o = {};
  o.markers = {{0, 0.0}};
  refused(o, "disk 0");
  o = {};
  o.markers = {{110, std::nan("")}};
  refused(o, "finite");
  o = {};
  o.posture_gain = 2;
  refused(o, "posture");
  PlantOptions p;
  p.reversal_threshold = -1;
  EXPECT_THROW(ArmPlant(robot(), cc_inverse(pulling()), pulling(), p), InvalidArgument);
}

ClosedLoopOptions all_sections() {
  ClosedLoopOptions o;
  for (int s = 0; s < robot().section_count(); ++s) o.controller.sections.push_back(s);
  o.controller.max_cycles = 12;
  return o;
}

TEST(HoldShape, WithoutFrictionTheLoopBringsTheSaggingToolBackOntoTheShape) {
  const auto none = statics::uniform_directions(robot(), FrictionDirection::None);
  const HoldResult r = hold_shape(robot(), cc(), tool_load(), none, all_sections());
  ASSERT_FALSE(r.tracking.is_plant_failed()) << r.tracking.message;
  EXPECT_GT(r.tracking.first_error, 0.020);  // the open-loop arm sags by centimetres (paper test iv: < 32 mm)
  EXPECT_TRUE(r.is_met()) << r.tracking.message;
  EXPECT_LE(r.tracking.error, 0.5e-3);
  ASSERT_GE(r.tracking.errors.size(), 4u);
  for (int i = 1; i < 4; ++i) EXPECT_LT(r.tracking.errors[i], 0.5 * r.tracking.errors[i - 1]) << "cycle " << i;
}

TEST(HoldShape, WithFrictionEveryMarkerSetConvergesAndNoCorrectedCableGoesSlack) {
  for (const std::string measure : {"tool", "tip", "section-ends"}) {
    ClosedLoopOptions o = all_sections();
    if (measure == "tool") o.controller.markers = tool_markers(robot());
    if (measure == "tip") o.controller.markers = {{robot().joint_count(), 0.0}};
    if (measure == "section-ends") o.controller.markers = {{90, 0.0}, {100, 0.0}, {110, 0.0}};
    const HoldResult r = hold_shape(robot(), cc(), tool_load(), pulling(), o);
    EXPECT_TRUE(r.is_met()) << measure << ": " << r.tracking.message;
    EXPECT_LE(r.tracking.cycles, 10) << measure;
    for (int k = 0; k < robot().cable_count(); ++k)
      EXPECT_GE(r.arm.tensions[k], 0.98 * 0.5 * robot().cables()[k].pretension) << measure << ", " << robot().cables()[k].name;
    // The errors fall: the loop's last is a small fraction of the open loop's.
    EXPECT_LT(r.tracking.error, 0.05 * r.tracking.first_error) << measure;
  }
}

class ClosedLoopInsertion : public ::testing::Test {
 protected:
  planning::Scene scene = planning::default_scene();
  planning::SceneDistanceChecker checker{scene, robot()};
  std::unique_ptr<planning::InsertionPlanner> planner(double final_feed, int statics_every = 1) {
    planning::InsertionOptions o;
    o.final_feed = final_feed;
    o.statics_every = statics_every;
    return std::make_unique<planning::InsertionPlanner>(robot(), scene, planning::path_from_scene(scene, robot().total_length()),
                                                        checker, o);
  }
};

TEST_F(ClosedLoopInsertion, TheLoopBringsTheToolCloserToThePlanThanTheFeedforwardAlone) {
  // Into the c-turn: the tool leaves the port at about 55 mm of feed and sags below the plan; the
  // sections still in the port are not corrected, and the last section soon rests on its
  // interlock, so the loop has little to work with there (docs/control.md) — but what it does
  // must help, and it must not put the arm into the port wall. To 120 mm: with the rods over their
  // free length the tool sags less than the loop's tolerance before 90 mm.
  const auto p = planner(0.120);
  const auto plan = p->insert();
  ASSERT_TRUE(plan.is_complete()) << plan.message;
  ClosedLoopOptions feedforward = all_sections();
  feedforward.controller.max_cycles = 1;  // the same arm, open loop: the feedforward alone
  const ClosedLoopResult r0 = run_closed_loop(*p, plan, feedforward);
  const ClosedLoopResult r = run_closed_loop(*p, plan, all_sections());
  ASSERT_TRUE(r0.is_complete()) << r0.message;
  ASSERT_TRUE(r.is_complete()) << r.message;
  ASSERT_EQ(r.steps.size(), plan.steps.size());
  const auto s = summarize(robot(), r);
  ASSERT_TRUE(s.least_clearance.has_value());
  EXPECT_GT(s.least_clearance->value.distance, 0.0);
  EXPECT_LE(s.worst_deviation.value, planning::summarize(p->model(), plan).worst_loaded_deviation.value + 1e-4);
  double open = 0, closed = 0, open_worst = 0;
  for (size_t i = 0; i < r.steps.size(); ++i) {
    open += r0.steps[i].tracking.error;
    closed += r.steps[i].tracking.error;
    open_worst = std::max(open_worst, r0.steps[i].tracking.error);
  }
  EXPECT_GT(open_worst, 1e-3);
  EXPECT_LT(closed, 0.8 * open);
  EXPECT_LT(s.worst_tracking_error, 0.8 * open_worst);
}

TEST_F(ClosedLoopInsertion, ALoopStartedPartWayBeginsAtRestInThatStepsOpenLoopArm) {
  const auto p = planner(0.090);
  const auto plan = p->insert();
  ASSERT_TRUE(plan.is_complete()) << plan.message;
  ClosedLoopOptions o = all_sections();
  o.from_feed = 0.080;
  const ClosedLoopResult r = run_closed_loop(*p, plan, o);
  ASSERT_TRUE(r.is_complete()) << r.message;
  ASSERT_EQ(r.steps.size(), 11u);
  EXPECT_EQ(r.steps.front().index, 80);
  EXPECT_NEAR(r.steps.front().feed, 0.080, 1e-12);
  // At rest in the plan's open-loop equilibrium: the first move, the same feedforward, moves nothing.
  ClosedLoopOptions open = o;
  open.controller.max_cycles = 1;
  const ClosedLoopResult r1 = run_closed_loop(*p, plan, open);
  ASSERT_FALSE(r1.steps.empty());
  EXPECT_LT((r1.steps.front().joint_angles - plan.steps[80].statics_joint_angles).cwiseAbs().maxCoeff(), 1e-5);
  o.from_feed = 0.200;
  try {
    run_closed_loop(*p, plan, o);
    FAIL() << "accepted a start past the plan";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("not within the plan"), std::string::npos) << e.what();
  }
}

TEST_F(ClosedLoopInsertion, APlanWithoutTheStaticsAtEveryStepIsRefused) {
  const auto p = planner(0.020, 5);
  const auto plan = p->insert();
  ASSERT_TRUE(plan.is_complete());
  try {
    run_closed_loop(*p, plan);
    FAIL() << "accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("has no statics"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace slender::control
