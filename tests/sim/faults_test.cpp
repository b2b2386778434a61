// Faults in the simulated pack (sim/faults.hpp): the text of --fault, and each kind's effect on
// what the pack's sensors read and its motors do.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "slender/control/shape_controller.hpp"
#include "slender/core/error.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/control/reference.hpp"
#include "slender/control/safety.hpp"
#include "slender/sim/faults.hpp"
#include "slender/sim/lockstep.hpp"
#include "slender/sim/simulated_pack.hpp"
#include "slender/statics/solvers.hpp"
#include "test_support.hpp"

namespace slender::sim {
namespace {

const model::RobotModel& robot() { return test::default_robot(); }

TEST(Faults, TheTextNamesKindTimeAndParameters) {
  const Fault f = parse_fault("load-cell-spike@0.25:cable=s2-,size_n=150,cycles=3", robot());
  EXPECT_EQ(f.kind, FaultKind::LoadCellSpike);
  EXPECT_DOUBLE_EQ(f.time, 0.25);
  EXPECT_EQ(robot().cables()[f.unit].name, "s2-");
  EXPECT_DOUBLE_EQ(f.size, 150.0);
  EXPECT_EQ(f.cycles, 3);
  const Fault g = parse_fault("cable-slack@1:cable=3,slack_mm=2", robot());
  EXPECT_EQ(g.unit, 2);
  EXPECT_DOUBLE_EQ(g.size, 2e-3);
  // Defaults: a spike is one sample, a lost marker 100 cycles.
  EXPECT_EQ(parse_fault("load-cell-spike@0", robot()).cycles, 1);
  EXPECT_EQ(parse_fault("marker-lost@0", robot()).cycles, 100);
}

TEST(Faults, BadTextIsRefusedNamingTheFlag) {
  for (const char* text : {"spike", "nope@1", "stuck-motor@-1", "stuck-motor@1:cable=99", "stuck-motor@1:size_n=3",
                           "cable-slack@1:slack_mm=-2", "marker-lost@1:cycles=1.5", "stuck-motor@1:cable"}) {
    try {
      (void)parse_fault(text, robot(), "--fault");
      ADD_FAILURE() << text;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("--fault"), std::string::npos) << e.what();
    }
  }
}

/// The 125 g tool's load, and the C-c shape's inverse under it with every cable pulled in: the
/// start of the faulty packs and holds below.
statics::Load tool_load() {
  statics::Load load;
  load.payload_mass = 0.125;
  return load;
}
std::vector<statics::FrictionDirection> pulled() {
  return statics::uniform_directions(robot(), statics::FrictionDirection::Pulling);
}
const statics::StaticsResult& cc_inverse() {
  static const statics::StaticsResult r = [] {
    statics::Options o;
    o.stability = statics::StabilityCheck::None;
    return statics::solve_inverse(robot(), kinematics::cc_configuration(robot(), 0.564), tool_load(), pulled(), o);
  }();
  return r;
}

/// The pack on the robot's C-c hold, its readings and motors after some steps with `faults`.
struct FaultyPack {
  std::unique_ptr<SimulatedPack> pack;
  statics::Load load = tool_load();
  explicit FaultyPack(std::vector<Fault> faults) {
    const auto directions = pulled();
    const statics::StaticsResult& start = cc_inverse();
    pack = std::make_unique<SimulatedPack>(robot(), start, directions, control::tool_markers(robot()), load);
    pack->set_faults(std::move(faults));
    for (int k = 0; k < pack->size(); ++k) pack->unit(k).enable(true);
  }
  void steps(int n, double velocity = 0.0) {
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < pack->size(); ++k) {
        control::MotorCommand c;
        c.position = pack->unit(k).position();
        c.velocity = velocity;
        c.max_speed = 0.03;
        c.max_tension = robot().cables()[k].rated_load;
        pack->unit(k).command(c);
      }
      pack->step(1e-3, [this] { return load; });
    }
  }
};

TEST(Faults, AnEncoderDropoutReadsZeroFromItsTime) {
  FaultyPack r({parse_fault("encoder-dropout@0.005:cable=2", robot())});
  r.steps(3);
  EXPECT_NE(r.pack->unit(1).read().encoder, 0.0);
  r.steps(5);
  EXPECT_EQ(r.pack->unit(1).read().encoder, 0.0);
  EXPECT_NE(r.pack->unit(0).read().encoder, 0.0);
}

TEST(Faults, ALoadCellSpikeIsOneSampleAndABiasStays) {
  FaultyPack r({parse_fault("load-cell-spike@0.003:cable=1,size_n=500", robot()),
         parse_fault("load-cell-bias@0.003:cable=2,size_n=500", robot())});
  r.steps(3);
  EXPECT_LT(r.pack->unit(0).read().load_cell, 400.0);
  r.steps(1);
  EXPECT_GT(r.pack->unit(0).read().load_cell, 400.0);
  EXPECT_GT(r.pack->unit(1).read().load_cell, 400.0);
  r.steps(1);
  EXPECT_LT(r.pack->unit(0).read().load_cell, 400.0);
  EXPECT_GT(r.pack->unit(1).read().load_cell, 400.0);
}

TEST(Faults, AStuckMotorDoesNotMoveWhateverItIsCommanded) {
  FaultyPack r({parse_fault("stuck-motor@0:cable=4", robot())});
  const double stuck = r.pack->unit(3).position(), free = r.pack->unit(0).position();
  r.steps(20, 1e-3);
  EXPECT_EQ(r.pack->unit(3).position(), stuck);
  EXPECT_GT(r.pack->unit(0).position(), free);
}

TEST(Faults, ASlackOrBrokenCableLosesItsTension) {
  FaultyPack r({parse_fault("cable-slack@0:cable=1,slack_mm=20", robot()), parse_fault("cable-break@0:cable=2", robot())});
  const double before = r.pack->tensions()[0];
  ASSERT_GT(before, 1.0);
  r.steps(12);
  EXPECT_LT(r.pack->tensions()[0], 0.2 * robot().cables()[0].pretension);
  EXPECT_LT(std::abs(r.pack->unit(1).read().load_cell), 1.0);  // the cell's offset and noise alone
}

TEST(Faults, AMarkerLostGivesNoFixForItsCycles) {
  FaultyPack r({parse_fault("marker-lost@0:cycles=30", robot())});
  r.steps(20);
  control::MarkerReading m;
  r.pack->markers().read(m);
  EXPECT_FALSE(m.valid);
  r.steps(30);
  r.pack->markers().read(m);
  EXPECT_TRUE(m.valid);
}

TEST(Faults, StaleReadingsStopTheSequence) {
  FaultyPack r({parse_fault("stale-readings@0.002:cycles=5", robot())});
  r.steps(2);
  const std::uint64_t seq = r.pack->unit(0).read().sequence;
  r.steps(5);
  EXPECT_EQ(r.pack->unit(0).read().sequence, seq);
  r.steps(1);
  EXPECT_GT(r.pack->unit(0).read().sequence, seq);
}

}  // namespace
}  // namespace slender::sim

namespace slender::sim {
namespace {

// A supervised lock-step run on the C-c hold: a fault ends in the safe hold, the run stops after
// hold_after_trip with LockstepStatus::Tripped naming the trip; without one, it completes.
LockstepResult supervised_hold(std::vector<Fault> faults, double estop_time = -1.0) {
  const statics::Load load = tool_load();
  const auto directions = pulled();
  const statics::StaticsResult& start = cc_inverse();
  const VectorX x = kinematics::configuration_numbers(robot(), kinematics::cc_configuration(robot(), 0.564));
  const control::HoldReference hold(robot(), x, start.displacements, start.tensions, load, 600);
  control::CycleController controller(robot(), control::CycleControllerOptions{});
  SimulatedPack pack(robot(), start, directions, controller.shape().markers(), load);
  pack.set_faults(std::move(faults));
  control::SafetySupervisor safety(robot(), control::MotorLimits::from_model(robot()));
  LockstepOptions options;
  options.safety = &safety;
  options.hold_after_trip = 0.1;
  options.estop_time = estop_time;
  return run_lockstep(controller, pack, hold, options);
}

TEST(FaultsLockstep, WithoutAFaultTheSupervisedRunCompletes) {
  const LockstepResult r = supervised_hold({});
  EXPECT_TRUE(r.is_complete()) << r.message;
  EXPECT_EQ(r.trip.kind, control::TripKind::None);
  EXPECT_EQ(r.cycles, 600);
}

TEST(FaultsLockstep, AFaultEndsInTheSafeHoldAndTheRunNamesIt) {
  const LockstepResult r = supervised_hold({parse_fault("load-cell-spike@0.05:cable=s3-,size_n=300", robot())});
  ASSERT_EQ(r.status, LockstepStatus::Tripped) << r.message;
  EXPECT_EQ(r.trip.kind, control::TripKind::OverRatedLoad);
  EXPECT_EQ(robot().cables()[r.trip.unit].name, "s3-");
  EXPECT_EQ(r.cycles, r.trip.cycle + 101);  // the trip's cycle, then 0.1 s of hold
  EXPECT_NE(r.message.find("over rated load: s3-"), std::string::npos) << r.message;
  EXPECT_TRUE(r.safety.hold_within_limits) << r.hold_message;
}

TEST(FaultsLockstep, TheEStopHoldsWithinEveryLimit) {
  const LockstepResult r = supervised_hold({}, 0.2);
  ASSERT_EQ(r.status, LockstepStatus::Tripped) << r.message;
  EXPECT_EQ(r.trip.kind, control::TripKind::EStop);
  EXPECT_EQ(r.trip.cycle, 200);
  EXPECT_TRUE(r.safety.hold_within_limits) << r.hold_message;
}

}  // namespace
}  // namespace slender::sim
