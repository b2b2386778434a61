// The per-cycle controller against fake packs with known linear dynamics: the designed decay
// rates, no allocation inside update(), the same outputs from the same inputs.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "slender/control/cycle_controller.hpp"
#include "slender/control/safety.hpp"
#include "slender/control/shape_controller.hpp"
#include "slender/core/error.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/statics/solvers.hpp"
#include "test_support.hpp"

// GCC pairs the replaced operators' malloc and free across inlining and warns; they do match.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

// Every allocation of this test binary is counted (the controller's update() must make none).
namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace slender::control {
namespace {

const model::RobotModel& robot() { return test::default_robot(); }

/// The reference of a shape with every cable at `tension` and at displacement `u`.
void fill_reference(ControlInput& in, double u, double tension) {
  in.reference.numbers = kinematics::configuration_numbers(robot(), kinematics::cc_configuration(robot(), 0.564));
  in.reference.displacements.setConstant(u);
  in.reference.tensions.setConstant(tension);
}

CycleControllerOptions position_only() {
  CycleControllerOptions o;
  o.spare_margin = 0.0;  // every cable on position
  o.position_deadband = 0.0;  // the loop's law alone, down to round-off
  return o;
}

// An ideal drive (the commanded speed at once, u' = v) under v = k_p·(u_ref − u): the error falls
// by (1 − k_p·T) per cycle.
TEST(CycleController, APositionErrorDecaysAtTheDesignedRateOnAnIntegratingDrive) {
  CycleController controller(robot(), position_only());
  ControlInput in = controller.make_input();
  ControlOutput out = controller.make_output();
  const double e0 = 50e-6;  // within the speed limit: k_p·e0 = 10 mm/s
  fill_reference(in, 0.010, 20.0);
  in.encoders.setConstant(0.010 - e0);
  in.load_cells.setConstant(20.0);
  controller.reset(in);
  const double T = controller.options().period, rate = 1.0 - controller.options().position_gain * T;
  for (int cycle = 0; cycle < 40; ++cycle) {
    ASSERT_EQ(controller.update(in, out), StepStatus::Working);
    for (int k = 0; k < robot().cable_count(); ++k) {
      ASSERT_EQ(out.commands[k].mode, CommandMode::Position);
      in.encoders[k] += T * out.commands[k].velocity;
    }
    const double expected = e0 * std::pow(rate, cycle + 1);
    for (int k = 0; k < robot().cable_count(); ++k) ASSERT_NEAR(0.010 - in.encoders[k], expected, 1e-12) << cycle;
  }
}

// A spare cable on tension against a cable of stiffness EA/L (T = T0 + EA/L·(u − u0)): the tension
// error falls by (1 − T/τ_T) per cycle.
TEST(CycleController, ASpareCablesTensionErrorDecaysAtTheDesignedRate) {
  CycleControllerOptions o;
  o.spare_margin = 1.02;     // spares on tension
  o.tension_deadband = 0.0;  // the loop's law alone
  CycleController controller(robot(), o);
  ControlInput in = controller.make_input();
  ControlOutput out = controller.make_output();
  fill_reference(in, 0.0, 30.0);
  // Per section, its first cable held at its pretension: the spare.
  std::vector<int> spares;
  for (int s = 0; s < robot().section_count(); ++s)
    for (int k = 0; k < robot().cable_count(); ++k)
      if (robot().cables()[k].section == s) {
        in.reference.tensions[k] = robot().cables()[k].pretension;
        spares.push_back(k);
        break;
      }
  in.encoders.setZero();
  in.load_cells = in.reference.tensions;
  for (const int k : spares) in.load_cells[k] -= 1.0;  // each spare 1 N low
  controller.reset(in);
  const VectorX stiffness = cable_compliances(robot()).cwiseInverse();
  const double T = controller.options().period, rate = 1.0 - T / controller.options().tension_time_constant;
  for (int cycle = 0; cycle < 60; ++cycle) {
    ASSERT_EQ(controller.update(in, out), StepStatus::Working);
    for (const int k : spares) {
      ASSERT_EQ(out.commands[k].mode, CommandMode::Tension);
      in.load_cells[k] += stiffness[k] * T * out.commands[k].velocity;
      ASSERT_NEAR(in.reference.tensions[k] - in.load_cells[k], std::pow(rate, cycle + 1), 1e-9) << cycle;
    }
  }
  EXPECT_EQ(static_cast<int>(spares.size()), robot().section_count());
}

TEST(CycleController, UpdateMakesNoAllocation) {
  CycleController controller(robot(), CycleControllerOptions{});
  ControlInput in = controller.make_input();
  ControlOutput out = controller.make_output();
  fill_reference(in, 0.001, 5.0);
  in.load_cells.setConstant(5.0);
  controller.reset(in);
  // A slow step between (it may allocate): its δu is then blended in by update().
  in.markers.valid = true;
  for (size_t i = 0; i < in.markers.p_BM.size(); ++i) in.markers.p_BM[i] = controller.targets()[i] + Vector3(0, 0, -2e-3);
  (void)controller.slow_step(in);
  const long before = g_allocations.load();
  for (int cycle = 0; cycle < 1000; ++cycle) {
    in.encoders.array() += 1e-7;
    in.reference.displacements.array() += 1e-7;
    (void)controller.update(in, out);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  // The counter does count: a vector's allocation is seen.
  const long counted = g_allocations.load();
  std::vector<double>* probe = new std::vector<double>(100);
  EXPECT_GE(g_allocations.load() - counted, 2);
  delete probe;
  EXPECT_TRUE(controller.correction().cwiseAbs().maxCoeff() > 0.0);
}

// The safety supervisor's check sits on the same cycle (docs/safety.md): running, and latched in
// its hold, it allocates nothing either.
TEST(CycleController, UpdateAndTheSafetyCheckMakeNoAllocation) {
  CycleController controller(robot(), CycleControllerOptions{});
  SafetySupervisor safety(robot(), MotorLimits::from_model(robot()));
  ControlInput in = controller.make_input();
  ControlOutput out = controller.make_output();
  fill_reference(in, 0.001, 5.0);
  in.encoders.setConstant(0.001);
  in.load_cells.setConstant(5.0);
  controller.reset(in);
  std::vector<MotorReading> readings(robot().cable_count(), MotorReading{0.001, 5.0, 0, 0.0});
  safety.reset(readings);
  const long before = g_allocations.load();
  for (int cycle = 0; cycle < 1000; ++cycle) {
    for (MotorReading& r : readings) ++r.sequence;
    in.markers.valid = true;
    ++in.markers.sequence;
    if (cycle == 500) safety.estop();
    (void)controller.update(in, out);
    (void)safety.check(in, readings, out);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(safety.holding());
  EXPECT_EQ(safety.trip().kind, TripKind::EStop);
}

// The same inputs, slow steps at the same cycles: the same commands, bit for bit.
TEST(CycleController, TheSameInputsGiveTheSameCommands) {
  auto run = [](std::vector<std::vector<double>>& velocities) {
    CycleController controller(robot(), CycleControllerOptions{});
    ControlInput in = controller.make_input();
    ControlOutput out = controller.make_output();
    fill_reference(in, 0.0, 10.0);
    in.load_cells.setConstant(10.0);
    controller.reset(in);
    in.markers.valid = true;
    for (int cycle = 0; cycle < 300; ++cycle) {
      // A fake arm: the markers sag by less as the correction grows.
      const double sag = 3e-3 * std::exp(-cycle / 100.0);
      for (size_t i = 0; i < in.markers.p_BM.size(); ++i) in.markers.p_BM[i] = controller.targets()[i] + Vector3(0, 0, -sag);
      if (controller.is_slow_cycle(cycle)) (void)controller.slow_step(in);
      (void)controller.update(in, out);
      std::vector<double> v;
      for (const MotorCommand& c : out.commands) {
        v.push_back(c.velocity);
        in.encoders[&c - out.commands.data()] += 1e-3 * c.velocity;
      }
      velocities.push_back(v);
    }
  };
  std::vector<std::vector<double>> a, b;
  run(a);
  run(b);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a, b);
  double moved = 0;
  for (const auto& row : a)
    for (const double v : row) moved = std::max(moved, std::abs(v));
  EXPECT_GT(moved, 0.0);  // the slow loop did act
}

TEST(CycleController, BadInputIsAStatusNotAThrow) {
  CycleController controller(robot(), CycleControllerOptions{});
  ControlInput in = controller.make_input();
  ControlOutput out = controller.make_output();
  fill_reference(in, 0.0, 10.0);
  controller.reset(in);
  in.encoders[3] = std::nan("");
  EXPECT_EQ(controller.update(in, out), StepStatus::InvalidInput);
  for (const MotorCommand& c : out.commands) EXPECT_EQ(c.velocity, 0.0);
  in.encoders[3] = 0.0;
  in.reference.numbers[0] = 10.0;  // beyond its interlock
  EXPECT_EQ(controller.update(in, out), StepStatus::InvalidInput);
  EXPECT_EQ(controller.diagnostics().invalid_inputs, 2);
  EXPECT_THROW(controller.reset(in), InvalidArgument);
}

// A large error is commanded at the speed limit and said; a cable over its rated load pays out,
// whatever its position loop asks, and that is said too.
TEST(CycleController, LimitsAreSaidNotSilent) {
  CycleController controller(robot(), position_only());
  ControlInput in = controller.make_input();
  ControlOutput out = controller.make_output();
  fill_reference(in, 0.010, 20.0);
  in.encoders.setConstant(0.0);  // 10 mm short: far above the speed limit
  in.load_cells.setConstant(20.0);
  controller.reset(in);
  EXPECT_EQ(controller.update(in, out), StepStatus::SpeedLimited);
  for (const MotorCommand& c : out.commands) EXPECT_DOUBLE_EQ(c.velocity, controller.options().max_speed);
  in.load_cells[4] = robot().cables()[4].rated_load + 10.0;
  EXPECT_EQ(controller.update(in, out), StepStatus::OverRatedLoad);
  EXPECT_LT(out.commands[4].velocity, 0.0);  // paying out though 10 mm short
  EXPECT_EQ(controller.diagnostics().speed_limited_cycles, 2);
  EXPECT_EQ(controller.diagnostics().over_rated_cycles, 1);
}

// A cable whose load cell reads under its floor is pulled in on it, though its position loop is
// on target; the others stand still, and it is said.
TEST(CycleController, ACableUnderItsFloorIsPulledInWhateverItsPositionLoopAsks) {
  CycleControllerOptions o = position_only();
  o.load_cell_floor = 0.3;
  CycleController controller(robot(), o);
  ControlInput in = controller.make_input();
  ControlOutput out = controller.make_output();
  fill_reference(in, 0.0, 10.0);
  in.encoders.setZero();
  in.load_cells.setConstant(10.0);
  controller.reset(in);
  EXPECT_EQ(controller.update(in, out), StepStatus::Working);
  const int k = 7;
  const model::Cable& cable = robot().cables()[k];
  in.load_cells[k] = 0.5;
  EXPECT_EQ(controller.update(in, out), StepStatus::BelowFloor);
  const double stiffness = 1.0 / cable_compliances(robot())[k];
  const double expected = (0.3 * cable.pretension - 0.5) / (o.tension_time_constant * stiffness);
  EXPECT_NEAR(out.commands[k].velocity, expected, 1e-15);
  for (int j = 0; j < robot().cable_count(); ++j)
    if (j != k) EXPECT_EQ(out.commands[j].velocity, 0.0) << robot().cables()[j].name;
  EXPECT_EQ(controller.diagnostics().below_floor_cycles, 1);
  o.load_cell_floor = 1.0;  // a floor at the pretension would hold every spare on it
  EXPECT_THROW(CycleController(robot(), o), InvalidArgument);
}

/// The markers `drop` [m] below the controller's targets (towards −z of the model's frame).
void markers_off_by(const CycleController& controller, ControlInput& in, double drop) {
  in.markers.valid = true;
  for (size_t i = 0; i < in.markers.p_BM.size(); ++i) in.markers.p_BM[i] = controller.targets()[i] - Vector3(0, 0, drop);
}

// The step control: a correction after which the error grew is taken back by half, and the next
// correction is half as long as the full step would be.
TEST(CycleController, ACorrectionThatMadeTheErrorWorseIsTakenBackByHalf) {
  CycleControllerOptions o;
  o.shape.sections = every_section(robot());
  o.shape.posture_gain = 0.0;  // the step is the least squares' alone
  CycleController controller(robot(), o);
  ControlInput in = controller.make_input();
  fill_reference(in, 0.0, 10.0);
  in.load_cells.setConstant(10.0);
  controller.reset(in);
  markers_off_by(controller, in, 4e-3);
  const SlowStepResult first = controller.slow_step(in);
  ASSERT_TRUE(first.corrected);
  const VectorX c1 = controller.correction();
  ASSERT_GT(c1.norm(), 0.0);
  markers_off_by(controller, in, 8e-3);  // worse after it: the arm went the other way
  const SlowStepResult second = controller.slow_step(in);
  EXPECT_TRUE(second.backed_off);
  EXPECT_FALSE(second.corrected);
  EXPECT_LE((controller.correction() - 0.5 * c1).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(controller.diagnostics().backoffs, 1);
  // The next correction, for the first error again, is half of what a fresh controller makes.
  markers_off_by(controller, in, 4e-3);
  const VectorX before = controller.correction();
  ASSERT_TRUE(controller.slow_step(in).corrected);
  const VectorX step = controller.correction() - before;
  CycleController fresh(robot(), o);
  ControlInput same = in;
  fresh.reset(same);
  ASSERT_TRUE(fresh.slow_step(same).corrected);
  // Same error, different starting correction: compare the sizes of the steps, not their values.
  EXPECT_NEAR(step.norm(), 0.5 * fresh.correction().norm(), 0.05 * fresh.correction().norm());
  // Off: the worse error is corrected as any other.
  o.backoff_growth = 0.0;
  CycleController plain(robot(), o);
  ControlInput again = plain.make_input();
  fill_reference(again, 0.0, 10.0);
  plain.reset(again);
  markers_off_by(plain, again, 4e-3);
  ASSERT_TRUE(plain.slow_step(again).corrected);
  markers_off_by(plain, again, 8e-3);
  const SlowStepResult unguarded = plain.slow_step(again);
  EXPECT_FALSE(unguarded.backed_off);
  EXPECT_TRUE(unguarded.corrected);
}

// CorrectionMap::Statics: the correction's displacements are the inverse statics of the
// corrected shape less that of the reference shape, under the controller's payload.
TEST(CycleController, TheStaticsCorrectionIsTheDifferenceOfTwoInverseSolves) {
  CycleControllerOptions o;
  o.shape.sections = every_section(robot());
  o.correction_map = CorrectionMap::Statics;
  o.payload_mass = 0.125;
  CycleController controller(robot(), o);
  ControlInput in = controller.make_input();
  ControlOutput out = controller.make_output();
  fill_reference(in, 0.0, 10.0);
  in.load_cells.setConstant(10.0);
  controller.reset(in);
  markers_off_by(controller, in, 3e-3);
  const SlowStepResult r = controller.slow_step(in);
  ASSERT_TRUE(r.corrected);
  ASSERT_FALSE(r.statics_failed);
  while (controller.cycle() <= r.starts_at) (void)controller.update(in, out);
  statics::Load load;
  load.payload_mass = 0.125;
  const std::vector<statics::FrictionDirection> none(robot().cable_count(), statics::FrictionDirection::None);
  const statics::Options options = CycleControllerOptions::default_statics();
  const VectorX& x = in.reference.numbers;
  const auto reference = statics::solve_inverse(robot(), kinematics::configuration_from_numbers(robot(), x), load, none, options);
  const auto corrected = statics::solve_inverse(
      robot(), kinematics::configuration_from_numbers(robot(), x + controller.correction()), load, none, options);
  ASSERT_TRUE(reference.is_converged() && corrected.is_converged());
  const VectorX expected = corrected.displacements - reference.displacements;
  EXPECT_LE((controller.correction_displacements() - expected).cwiseAbs().maxCoeff(), 1e-9);
  // Not the kinematic map's: the statics adds what the cables stretch.
  CycleControllerOptions k = o;
  k.correction_map = CorrectionMap::Kinematic;
  CycleController kinematic(robot(), k);
  ControlInput kin = in;
  kinematic.reset(kin);
  markers_off_by(kinematic, kin, 3e-3);
  const SlowStepResult rk = kinematic.slow_step(kin);
  while (kinematic.cycle() <= rk.starts_at) (void)kinematic.update(kin, out);
  EXPECT_GT((kinematic.correction_displacements() - controller.correction_displacements()).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(CycleController, RefusesAPeriodBelowFiftyMicroseconds) {
  CycleControllerOptions o;
  o.period = 0.0;
  EXPECT_THROW(CycleController(robot(), o), InvalidArgument);
  o.period = 49e-6;
  EXPECT_THROW(CycleController(robot(), o), InvalidArgument);
  o.period = 50e-6;
  EXPECT_NO_THROW(CycleController(robot(), o));
}

}  // namespace
}  // namespace slender::control
