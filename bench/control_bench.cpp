// Closed-loop benchmarks: a shape held under the tool, one plant move, a planned insertion in loop.
#include <benchmark/benchmark.h>

#include "bench_fixture.hpp"
#include "slender/control/arm_plant.hpp"
#include "slender/control/closed_loop.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/path.hpp"
#include "slender/statics/solvers.hpp"

namespace {

using namespace slender;

control::ClosedLoopOptions every_section() {
  control::ClosedLoopOptions o;
  for (int s = 0; s < bench::default_robot().section_count(); ++s) o.controller.sections.push_back(s);
  return o;
}

// C-c with the 125 g tool, the tool tracked: the open-loop sag (31 mm) to within 0.5 mm. The
// counter is the time per control cycle (one plant move, the marker Jacobian, the correction).
void BM_ControlHoldCc(benchmark::State& state) {
  const auto& robot = bench::default_robot();
  const auto cc = kinematics::cc_configuration(robot, 0.564);
  statics::Load load;
  load.payload_mass = 0.125;
  const auto directions = statics::uniform_directions(robot, statics::FrictionDirection::Pulling);
  int cycles = 0;
  for (auto _ : state) {
    const auto r = control::hold_shape(robot, cc, load, directions, every_section());
    if (!r.is_met()) state.SkipWithError(r.tracking.message.c_str());
    cycles += r.tracking.cycles;
  }
  state.counters["cycles"] = benchmark::Counter(cycles, benchmark::Counter::kAvgIterations);
  state.counters["s_per_cycle"] = benchmark::Counter(cycles, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ControlHoldCc)->Unit(benchmark::kMillisecond);

// One plant move at C-c with the 125 g tool: s11c1's motor 10 µm in, then back (two moves per
// iteration), on the whole-cable flip plant and on the per-hole stick–slip one (issue 14).
void plant_moves(benchmark::State& state, bool stick_slip) {
  const auto& robot = bench::default_robot();
  statics::Load load;
  load.payload_mass = 0.125;
  const auto directions = statics::uniform_directions(robot, statics::FrictionDirection::Pulling);
  statics::Options o;
  o.stability = statics::StabilityCheck::None;
  const auto inverse = statics::solve_inverse(robot, kinematics::cc_configuration(robot, 0.564), load, directions, o);
  control::PlantOptions options;
  options.stick_slip = stick_slip;
  control::ArmPlant plant(robot, inverse, directions, options);
  const int k = robot.find_cable("s11c1");
  VectorX in = inverse.displacements, out = inverse.displacements;
  in[k] += 10e-6;
  for (auto _ : state) {
    if (plant.move_to(in, load) != control::MoveStatus::Settled || plant.move_to(out, load) != control::MoveStatus::Settled)
      state.SkipWithError(plant.message().c_str());
  }
  state.counters["moves_per_iteration"] = 2;
}
void BM_PlantMove_Flip(benchmark::State& state) { plant_moves(state, false); }
void BM_PlantMove_StickSlip(benchmark::State& state) { plant_moves(state, true); }
BENCHMARK(BM_PlantMove_Flip)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlantMove_StickSlip)->Unit(benchmark::kMillisecond)->Iterations(3);

// The plan to 90 mm (into the c-turn) played in closed loop, planning not timed.
void BM_ClosedLoopInsertion90mm(benchmark::State& state) {
  const auto planned = bench::plan_default_insertion(0.090);
  const planning::InsertionPlanner& planner = *planned->planner;
  const planning::InsertionResult& plan = planned->plan;
  int cycles = 0;
  for (auto _ : state) {
    const auto r = control::run_closed_loop(planner, plan, every_section());
    if (!r.is_complete()) state.SkipWithError(r.message.c_str());
    for (const auto& st : r.steps) cycles += st.tracking.cycles;
  }
  state.counters["s_per_cycle"] = benchmark::Counter(cycles, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ClosedLoopInsertion90mm)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
