// The simulated motor pack: its drives' limits, its sensors' quantisation and seeded noise, and the
// per-cycle controller holding the C-c shape on it in lock-step, also under a step in payload.
#include <gtest/gtest.h>

#include <cmath>

#include "slender/control/cycle_controller.hpp"
#include "slender/control/reference.hpp"
#include "slender/control/shape_controller.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/planning/setup.hpp"
#include "slender/sim/lockstep.hpp"
#include "slender/sim/simulated_pack.hpp"
#include "slender/statics/solvers.hpp"
#include "test_support.hpp"

namespace slender::sim {
namespace {

const model::RobotModel& robot() { return test::default_robot(); }

statics::Load payload(double mass) {
  statics::Load load;
  load.payload_mass = mass;
  return load;
}

const statics::StaticsResult& cc_inverse() {
  static const statics::StaticsResult r = [] {
    statics::Options o;
    o.stability = statics::StabilityCheck::None;
    return statics::solve_inverse(robot(), kinematics::cc_configuration(robot(), 0.564), payload(0.125),
                                  statics::uniform_directions(robot(), statics::FrictionDirection::Pulling), o);
  }();
  return r;
}

SimulatedPack cc_pack(PackOptions options = {}) {
  return SimulatedPack(robot(), cc_inverse(), statics::uniform_directions(robot(), statics::FrictionDirection::Pulling),
                       control::tool_markers(robot()), payload(0.125), options);
}

PackOptions without_solves() {
  PackOptions o;
  o.solve_every = 1 << 30;
  o.solve_threshold = 1.0;
  return o;
}

TEST(SimulatedPack, ADriveSaturatesItsSpeedAndAcceleration) {
  SimulatedPack pack = cc_pack(without_solves());
  const DriveOptions d;
  SimulatedUnit& u = pack.unit(0);
  u.enable(true);
  control::MotorCommand c;
  c.velocity = 1.0;  // far above the drive's limit
  c.max_speed = 1.0;
  c.max_tension = 1e6;
  u.command(c);
  const double dt = 1e-3;
  double last = 0.0;
  for (int i = 0; i < 200; ++i) {
    ASSERT_EQ(pack.step(dt, [] { return payload(0.125); }), PackStep::Moved);
    EXPECT_LE(u.velocity() - last, d.max_acceleration * dt + 1e-15);
    EXPECT_LE(u.velocity(), d.max_speed + 1e-15);
    EXPECT_EQ(u.status(), control::MotorStatus::Saturated);
    last = u.velocity();
  }
  EXPECT_NEAR(u.velocity(), d.max_speed, 1e-12);
  // A disabled drive stands.
  pack.unit(1).enable(false);
  EXPECT_EQ(pack.unit(1).velocity(), 0.0);
}

TEST(SimulatedPack, EncodersAreQuantisedAndLoadCellsNoisyWithAnOffsetAndASeed) {
  SimulatedPack a = cc_pack(without_solves()), b = cc_pack(without_solves());
  PackOptions other = without_solves();
  other.seed = 2;
  SimulatedPack c = cc_pack(other);
  const double resolution = DriveOptions{}.encoder_resolution, sigma = DriveOptions{}.load_cell_noise;
  const int samples = 2000;
  double sum = 0.0, sum2 = 0.0;
  bool differs = false;
  for (int i = 0; i < samples; ++i) {
    for (SimulatedPack* p : {&a, &b, &c}) (void)p->step(1e-3, [] { return payload(0.125); });
    const control::MotorReading ra = a.unit(5).read(), rb = b.unit(5).read(), rc = c.unit(5).read();
    ASSERT_EQ(ra.load_cell, rb.load_cell);  // the same seed, the same noise
    differs |= ra.load_cell != rc.load_cell;
    EXPECT_NEAR(std::remainder(ra.encoder, resolution), 0.0, 1e-15);
    EXPECT_EQ(ra.sequence, static_cast<std::uint64_t>(i + 1));
    const double e = ra.load_cell - cc_inverse().tensions[5];
    sum += e;
    sum2 += e * e;
  }
  EXPECT_TRUE(differs);
  const double mean = sum / samples, sd = std::sqrt(sum2 / samples - mean * mean);
  EXPECT_NEAR(sd, sigma, 0.1 * sigma);
  EXPECT_LE(std::abs(mean), DriveOptions{}.load_cell_offset + 4 * sigma / std::sqrt(samples));
  EXPECT_GT(std::abs(mean), 4 * sigma / std::sqrt(samples));  // an offset, not zero
}

/// The hold's reference with its payload stepped at a cycle.
class PayloadStep final : public control::ReferenceSource {
 public:
  PayloadStep(const control::HoldReference& hold, std::int64_t at, double before, double after)
      : hold_(hold), at_(at), before_(before), after_(after) {}
  std::int64_t cycles() const override { return hold_.cycles(); }
  void reference(std::int64_t c, control::ControlReference& r) const override { hold_.reference(c, r); }
  statics::Load load(std::int64_t c) const override { return payload(c < at_ ? before_ : after_); }
  const char* stretch(std::int64_t c) const override { return c < at_ ? "before" : "after"; }
  bool is_judged(std::int64_t) const override { return true; }
  Vector3 tool_target(std::int64_t c) const override { return hold_.tool_target(c); }

 private:
  const control::HoldReference& hold_;
  std::int64_t at_;
  double before_, after_;
};

control::CycleControllerOptions every_section() {
  control::CycleControllerOptions o;
  o.shape.sections = control::every_section(robot());
  return o;
}

/// The default scene planned to `feed` [m] with statics at every 1 mm step.
std::unique_ptr<planning::PlanningSetup> plan_to(double feed) {
  planning::InsertionOptions o;
  o.final_feed = feed;
  return planning::make_planning(robot(), planning::default_scene(robot().sections()[0].length), std::nullopt, o);
}

// A plan played with its loaded arm as the target: every step's markers and tool are where the
// plan's statics put them (the arm it checked for clearance), in between interpolated; with the
// even split, the reference gives no targets of its own and the tool is the shape's.
TEST(PlanReference, TheLoadedTargetsAreThoseOfThePlansStaticsArm) {
  const auto setup = plan_to(0.030);
  const planning::InsertionResult plan = setup->planner->insert();
  ASSERT_TRUE(plan.is_complete()) << plan.message;
  const model::RobotModel& model = setup->planner->model();  // the arm on its mount
  const control::ShapeController shape(model, control::ControllerOptions{});
  const control::PlanReference loaded(*setup->planner, plan, control::PlayDirection::Insert, 40, 0, 0.0, shape);
  const control::PlanReference even(*setup->planner, plan, control::PlayDirection::Insert, 40, 0, 0.0, shape,
                                    control::TargetShape::EvenSplit);
  control::CycleController controller(model);
  control::ControlInput in = controller.make_input();
  for (const int step : {0, 12, 29}) {
    const planning::InsertionStep& st = plan.steps[step];
    loaded.reference(40 * step, in.reference);
    ASSERT_TRUE(in.reference.has_targets);
    const std::vector<Vector3> p = shape.measure(st.statics_joint_angles);
    for (size_t i = 0; i < p.size(); ++i) EXPECT_LE((in.reference.targets[i] - p[i]).norm(), 1e-15) << step;
    EXPECT_LE((loaded.tool_target(40 * step) - control::tool_point(model, st.statics_joint_angles)).norm(), 1e-15);
    even.reference(40 * step, in.reference);
    EXPECT_FALSE(in.reference.has_targets);
    EXPECT_LE((even.tool_target(40 * step) - control::tool_point(model, shape.split().joints(st.numbers))).norm(), 1e-15);
  }
  // Half-way between two steps: half-way between their targets.
  loaded.reference(40 * 12 + 20, in.reference);
  const Vector3 mid = 0.5 * (shape.measure(plan.steps[12].statics_joint_angles)[0] +
                             shape.measure(plan.steps[13].statics_joint_angles)[0]);
  EXPECT_LE((in.reference.targets[0] - mid).norm(), 1e-15);
}

// A retraction plan is played in its own order, from its deepest feed out to the start feed, with
// its own feedforward (the friction of retraction), and the stretches are named on the way out.
TEST(PlanReference, ARetractionPlanIsPlayedInItsOwnOrder) {
  const auto setup = plan_to(0.090);
  const planning::InsertionResult plan = setup->planner->insert();
  ASSERT_TRUE(plan.is_complete()) << plan.message;
  const planning::InsertionResult retraction = setup->planner->retract(plan);
  ASSERT_TRUE(retraction.is_complete()) << retraction.message;
  const control::ShapeController shape(setup->planner->model(), control::ControllerOptions{});
  const control::PlanReference out(*setup->planner, retraction, control::PlayDirection::Retract, 10, 5, 0.020, shape);
  EXPECT_DOUBLE_EQ(out.first_step().feed, retraction.steps.front().feed);
  EXPECT_NEAR(out.feed(0), 0.090, 1e-12);
  EXPECT_NEAR(out.feed(out.cycles() - 1), 0.020, 1e-9);
  control::CycleController controller(setup->planner->model());
  control::ControlInput in = controller.make_input();
  out.reference(10, in.reference);
  const planning::InsertionStep& second = retraction.steps[1];
  EXPECT_LE((in.reference.displacements - second.displacements).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_STREQ(out.stretch(0), "c-turn");
  EXPECT_STREQ(out.stretch(out.cycles() - 1), "out");
  // The default scene's offset C is still the C.
  const auto deeper = plan_to(0.200);
  const planning::InsertionResult to200 = deeper->planner->insert();
  ASSERT_TRUE(to200.is_complete()) << to200.message;
  const control::ShapeController deeper_shape(deeper->planner->model(), control::ControllerOptions{});
  const control::PlanReference in200(*deeper->planner, to200, control::PlayDirection::Insert, 1, 0, 0.0, deeper_shape);
  EXPECT_STREQ(in200.stretch(in200.cycles() - 1 - 0), "C");
}

// C-c under the 125 g tool: the open loop's 31 mm sag corrected in lock-step at 1 kHz, then the
// payload doubled: the loop brings the tool back.
TEST(LockstepHold, TheLoopHoldsTheToolAndTakesAPayloadStep) {
  const VectorX x = kinematics::configuration_numbers(robot(), kinematics::cc_configuration(robot(), 0.564));
  const std::int64_t step_at = 3000, cycles = 6000;
  const control::HoldReference hold(robot(), x, cc_inverse().displacements, cc_inverse().tensions, payload(0.125), cycles);
  const PayloadStep source(hold, step_at, 0.125, 0.250);
  control::CycleController controller(robot(), every_section());
  SimulatedPack pack = cc_pack();
  const LockstepResult r = run_lockstep(controller, pack, source);
  ASSERT_TRUE(r.is_complete()) << r.message;
  ASSERT_EQ(r.stretches.size(), 2u);
  double before_end = 0, after_first = 0, after_end = 0;
  for (const TruthSample& s : r.samples) {
    if (s.cycle < step_at) before_end = s.tool_error;
    if (s.cycle >= step_at && after_first == 0) after_first = s.tool_error;
    after_end = s.tool_error;
  }
  EXPECT_GT(r.samples.front().tool_error, 0.015);  // the open loop's sag (19.6 mm)
  EXPECT_LT(before_end, 0.5e-3);
  EXPECT_GT(r.stretches[1].worst_tool_error, 2 * before_end);  // the step is felt
  EXPECT_LT(after_end, 0.5e-3);                               // and taken back
  EXPECT_EQ(r.over_rated_solves, 0);
  EXPECT_EQ(r.diagnostics.invalid_inputs, 0);
  (void)after_first;
}

// The same run twice: the same commands at every cycle (the simulated noise is seeded).
TEST(LockstepHold, ARunIsAFunctionOfItsSeed) {
  const VectorX x = kinematics::configuration_numbers(robot(), kinematics::cc_configuration(robot(), 0.564));
  const control::HoldReference hold(robot(), x, cc_inverse().displacements, cc_inverse().tensions, payload(0.125), 400);
  auto run = [&] {
    std::vector<double> v;
    control::CycleController controller(robot(), every_section());
    SimulatedPack pack = cc_pack();
    LockstepOptions o;
    o.on_cycle = [&v](const CycleRecord& r) {
      for (const control::MotorCommand& c : r.output.commands) v.push_back(c.velocity);
    };
    (void)run_lockstep(controller, pack, hold, o);
    return v;
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace slender::sim
