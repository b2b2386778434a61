// The safety supervisor on synthetic readings and commands: the envelope refuses a command that
// would exceed a rating, the watchdog trips on a stale or out-of-sequence reading, the safe hold
// stops every motor within its acceleration and pays a cable over its rating out.
#include <gtest/gtest.h>

#include <vector>

#include "slender/control/safety.hpp"
#include "slender/core/error.hpp"
#include "test_support.hpp"

namespace slender::control {
namespace {

const model::RobotModel& robot() { return test::default_robot(); }

/// A supervisor, the controller-shaped input and output, and one reading per unit at 20 N.
struct Bench {
  SafetySupervisor safety{robot(), MotorLimits::from_model(robot())};
  ControlInput input;
  ControlOutput output;
  std::vector<MotorReading> readings;
  Bench() {
    const int n = robot().cable_count();
    input.encoders = VectorX::Zero(n);
    input.load_cells = VectorX::Constant(n, 20.0);
    output.commands.resize(n);
    readings.assign(n, MotorReading{0.0, 20.0, 0, 0.0});
    safety.reset(readings);
  }
  /// The next cycle: every reading advanced, every unit commanded `velocity`.
  SafetyState cycle(double velocity) {
    for (MotorReading& r : readings) {
      ++r.sequence;
      r.time += 1e-3;
    }
    input.time += 1e-3;
    input.markers.valid = true;
    ++input.markers.sequence;
    for (MotorCommand& c : output.commands) c = MotorCommand{CommandMode::Position, 0.0, 0.0, velocity, 0.02, 0.0};
    return safety.check(input, readings, output);
  }
};

TEST(Safety, CommandsWithinTheEnvelopeGoOutUnchanged) {
  Bench b;
  for (int c = 0; c < 10; ++c) ASSERT_EQ(b.cycle(0.0), SafetyState::Running);
  EXPECT_FALSE(b.safety.holding());
  EXPECT_EQ(b.output.commands[0].max_tension, robot().cables()[0].rated_load);
}

TEST(Safety, TheEnvelopeRejectsACommandThatWouldExceedARating) {
  Bench b;
  ASSERT_EQ(b.cycle(0.0), SafetyState::Running);
  const int k = 4;
  const double rated = robot().cables()[k].rated_load;
  b.readings[k].load_cell = rated - 0.01;  // within its rating, but a pull takes it past
  for (MotorReading& r : b.readings) {
    ++r.sequence;
  }
  for (MotorCommand& c : b.output.commands) c = MotorCommand{CommandMode::Position, 0.0, 0.0, 0.0, 0.02, 0.0};
  b.output.commands[k].velocity = 1e-3;  // within its acceleration from rest: 2 m/s² · 1 ms = 2 mm/s
  ASSERT_EQ(b.safety.check(b.input, b.readings, b.output), SafetyState::Holding);
  EXPECT_EQ(b.safety.trip().kind, TripKind::CommandOverRated);
  EXPECT_EQ(b.safety.trip().unit, k);
  EXPECT_GT(b.safety.trip().value, rated);
  // The refused pull does not go out: the unit stands still.
  EXPECT_LE(b.output.commands[k].velocity, 0.0);
}

TEST(Safety, ACommandAboveItsMotorsSpeedTrips) {
  Bench b;
  for (MotorReading& r : b.readings) ++r.sequence;
  for (MotorCommand& c : b.output.commands) c = MotorCommand{};
  b.output.commands[2].velocity = -0.05;  // 50 mm/s against 30 mm/s
  ASSERT_EQ(b.safety.check(b.input, b.readings, b.output), SafetyState::Holding);
  EXPECT_EQ(b.safety.trip().kind, TripKind::CommandOverSpeed);
  EXPECT_EQ(b.safety.trip().unit, 2);
}

TEST(Safety, AnAccelerationAboveTheMotorsIsSlewedAndCountedNotTripped) {
  Bench b;
  ASSERT_EQ(b.cycle(0.02), SafetyState::Running);  // 0 → 20 mm/s in one cycle: 20 m/s²
  const double step = b.safety.limits().units[0].max_acceleration * 1e-3;
  EXPECT_DOUBLE_EQ(b.output.commands[0].velocity, step);
  EXPECT_EQ(b.safety.diagnostics().slewed_cycles, 1);
}

TEST(Safety, TheWatchdogTripsOnAStaleReading) {
  const int k = 7;
  // Unit k's reading stops advancing: three cycles are tolerated (a late sample), the fourth trips.
  Bench s;
  ASSERT_EQ(s.cycle(0.0), SafetyState::Running);
  const std::uint64_t frozen = s.readings[k].sequence;
  for (int c = 1; c <= 3; ++c) {
    for (MotorReading& r : s.readings) ++r.sequence;
    s.readings[k].sequence = frozen;
    ASSERT_EQ(s.safety.check(s.input, s.readings, s.output), SafetyState::Running) << c;
  }
  for (MotorReading& r : s.readings) ++r.sequence;
  s.readings[k].sequence = frozen;
  ASSERT_EQ(s.safety.check(s.input, s.readings, s.output), SafetyState::Holding);
  EXPECT_EQ(s.safety.trip().kind, TripKind::StaleReading);
  EXPECT_EQ(s.safety.trip().unit, k);
  EXPECT_EQ(s.safety.trip().cycle, 4);
}

TEST(Safety, AReadingOutOfSequenceTrips) {
  Bench b;
  ASSERT_EQ(b.cycle(0.0), SafetyState::Running);
  ASSERT_EQ(b.cycle(0.0), SafetyState::Running);
  b.readings[3].sequence -= 2;
  ASSERT_EQ(b.safety.check(b.input, b.readings, b.output), SafetyState::Holding);
  EXPECT_EQ(b.safety.trip().kind, TripKind::OutOfSequence);
  EXPECT_EQ(b.safety.trip().unit, 3);
}

TEST(Safety, TheHoldPaysACableOverItsRatingOutAndStopsTheOthersWithinTheirAcceleration) {
  Bench b;
  for (int c = 0; c < 3; ++c) ASSERT_EQ(b.cycle(0.01), SafetyState::Running);  // slewed up to 6 mm/s
  const double moving = b.output.commands[0].velocity;
  ASSERT_GT(moving, 0.0);
  const int k = 5;
  const double rated = robot().cables()[k].rated_load;
  for (MotorReading& r : b.readings) ++r.sequence;
  b.readings[k].load_cell = rated + 10.0;
  ASSERT_EQ(b.safety.check(b.input, b.readings, b.output), SafetyState::Holding);
  EXPECT_EQ(b.safety.trip().kind, TripKind::OverRatedLoad);
  const double step = b.safety.limits().units[0].max_acceleration * 1e-3;
  for (int u = 0; u < robot().cable_count(); ++u) {
    EXPECT_EQ(b.output.commands[u].mode, CommandMode::Position);
    if (u != k) {
      EXPECT_NEAR(b.output.commands[u].velocity, moving - step, 1e-15) << u;
    }
  }
  EXPECT_LT(b.output.commands[k].velocity, moving);
  // A few cycles on, every other unit stands still and the over-rated one pays out.
  for (int c = 0; c < 10; ++c) {
    for (MotorReading& r : b.readings) ++r.sequence;
    b.safety.check(b.input, b.readings, b.output);
  }
  EXPECT_LT(b.output.commands[k].velocity, 0.0);
  EXPECT_EQ(b.output.commands[0].velocity, 0.0);
  EXPECT_FALSE(b.safety.diagnostics().hold_within_limits);
  EXPECT_EQ(b.safety.diagnostics().worst_unit, k);
  EXPECT_NEAR(b.safety.diagnostics().worst_excess, 10.0, 1e-12);
}

TEST(Safety, TheEStopLatchesTheHoldWithinEveryLimit) {
  Bench b;
  ASSERT_EQ(b.cycle(0.0), SafetyState::Running);
  b.safety.estop();
  ASSERT_EQ(b.cycle(0.0), SafetyState::Holding);
  EXPECT_EQ(b.safety.trip().kind, TripKind::EStop);
  EXPECT_TRUE(b.safety.diagnostics().hold_within_limits);
  // Latched: good readings do not release it.
  ASSERT_EQ(b.cycle(0.0), SafetyState::Holding);
  EXPECT_EQ(b.safety.trip().cycle, 1);
}

TEST(Safety, ANegativeOrInvertedLimitIsRefused) {
  MotorLimits limits = MotorLimits::from_model(robot());
  limits.units[3].max_speed = -0.01;
  EXPECT_THROW(SafetySupervisor(robot(), limits), InvalidArgument);
  limits = MotorLimits::from_model(robot());
  limits.units[3].tension_floor = limits.units[3].rated_load + 1.0;
  EXPECT_THROW(SafetySupervisor(robot(), limits), InvalidArgument);
  limits.units.pop_back();
  EXPECT_THROW(SafetySupervisor(robot(), limits), InvalidArgument);
}

}  // namespace
}  // namespace slender::control
