// The per-cycle controller's costs: one fast update (29 cables, no slow step), one slow-loop step,
// one step of the simulated pack, and a run in lock-step (a hold at C-c, and a planned stretch).
#include <benchmark/benchmark.h>

#include <limits>

#include "bench_fixture.hpp"
#include "slender/control/cycle_controller.hpp"
#include "slender/control/reference.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/path.hpp"
#include "slender/planning/scene.hpp"
#include "slender/sim/lockstep.hpp"
#include "slender/sim/simulated_pack.hpp"
#include "slender/statics/solvers.hpp"

namespace {

using namespace slender;

statics::Load tool_load() {
  statics::Load load;
  load.payload_mass = 0.125;
  return load;
}

const statics::StaticsResult& cc_inverse() {
  static const statics::StaticsResult r = [] {
    statics::Options o;
    o.stability = statics::StabilityCheck::None;
    const auto& robot = bench::default_robot();
    return statics::solve_inverse(robot, kinematics::cc_configuration(robot, 0.564), tool_load(),
                                  statics::uniform_directions(robot, statics::FrictionDirection::Pulling), o);
  }();
  return r;
}

control::CycleControllerOptions every_section() {
  control::CycleControllerOptions o;
  o.shape.sections = control::every_section(bench::default_robot());
  return o;
}

/// The controller's input at C-c: the inverse's displacements and tensions, the markers 2 mm low.
control::ControlInput cc_input(const control::CycleController& controller) {
  const auto& robot = bench::default_robot();
  control::ControlInput in = controller.make_input();
  in.reference.numbers = kinematics::configuration_numbers(robot, kinematics::cc_configuration(robot, 0.564));
  in.reference.displacements = cc_inverse().displacements;
  in.reference.tensions = cc_inverse().tensions;
  in.encoders = cc_inverse().displacements;
  in.load_cells = cc_inverse().tensions;
  in.markers.valid = true;
  const auto targets = controller.shape().targets_of(in.reference.numbers);
  for (size_t i = 0; i < targets.size(); ++i) in.markers.p_BM[i] = targets[i] + Vector3(0, 0, -2e-3);
  return in;
}

void BM_CycleController_Update(benchmark::State& state) {
  control::CycleController controller(bench::default_robot(), every_section());
  control::ControlInput in = cc_input(controller);
  control::ControlOutput out = controller.make_output();
  controller.reset(in);
  (void)controller.slow_step(in);  // a correction being blended in
  for (auto _ : state) {
    in.encoders[0] += 1e-9;
    benchmark::DoNotOptimize(controller.update(in, out));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_CycleController_Update)->Unit(benchmark::kMicrosecond);

void slow_steps(benchmark::State& state, control::CorrectionMap map) {
  control::CycleControllerOptions o = every_section();
  o.correction_map = map;
  o.payload_mass = 0.125;
  o.backoff_growth = 0.0;  // every step a correction, none taken back
  control::CycleController controller(bench::default_robot(), o);
  control::ControlInput in = cc_input(controller);
  controller.reset(in);
  for (auto _ : state) benchmark::DoNotOptimize(controller.slow_step(in));
}
// The even split's ΔL (the default).
void BM_CycleController_SlowStep(benchmark::State& state) { slow_steps(state, control::CorrectionMap::Kinematic); }
BENCHMARK(BM_CycleController_SlowStep)->Unit(benchmark::kMicrosecond);
// Through the inverse statics: two warm solves a step.
void BM_CycleController_SlowStep_Statics(benchmark::State& state) { slow_steps(state, control::CorrectionMap::Statics); }
BENCHMARK(BM_CycleController_SlowStep_Statics)->Unit(benchmark::kMicrosecond);

/// One pack step at C-c with every motor creeping in: `solve` steps re-solve the arm, the others
/// only move the drives.
void pack_steps(benchmark::State& state, bool solve) {
  const auto& robot = bench::default_robot();
  sim::PackOptions o;
  o.solve_every = solve ? 1 : 1 << 30;
  o.solve_threshold = solve ? 1e-9 : 1.0;
  sim::SimulatedPack pack(robot, cc_inverse(), statics::uniform_directions(robot, statics::FrictionDirection::Pulling),
                          control::tool_markers(robot), tool_load(), o);
  for (int k = 0; k < pack.size(); ++k) {
    pack.unit(k).enable(true);
    control::MotorCommand c;
    c.velocity = 1e-4;  // 0.1 mm/s in: 0.1 µm a step
    c.max_speed = 0.03;
    c.max_tension = robot.cables()[k].rated_load;
    pack.unit(k).command(c);
  }
  const statics::Load load = tool_load();
  for (auto _ : state)
    if (pack.step(1e-3, [&] { return load; }) == sim::PackStep::NoEquilibrium) state.SkipWithError(pack.message().c_str());
}
void BM_SimulatedPack_Step(benchmark::State& state) { pack_steps(state, false); }
void BM_SimulatedPack_StepWithSolve(benchmark::State& state) { pack_steps(state, true); }
BENCHMARK(BM_SimulatedPack_Step)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SimulatedPack_StepWithSolve)->Unit(benchmark::kMillisecond);

// C-c held 1 s of simulated time (1,000 cycles, 20 slow updates, the arm solved every 10 cycles).
void BM_Lockstep_HoldCc1s(benchmark::State& state) {
  const auto& robot = bench::default_robot();
  const VectorX x = kinematics::configuration_numbers(robot, kinematics::cc_configuration(robot, 0.564));
  const control::HoldReference hold(robot, x, cc_inverse().displacements, cc_inverse().tensions, tool_load(), 1000);
  for (auto _ : state) {
    control::CycleController controller(robot, every_section());
    sim::SimulatedPack pack(robot, cc_inverse(), statics::uniform_directions(robot, statics::FrictionDirection::Pulling),
                            controller.shape().markers(), tool_load());
    const auto r = sim::run_lockstep(controller, pack, hold);
    if (!r.is_complete()) state.SkipWithError(r.message.c_str());
  }
}
BENCHMARK(BM_Lockstep_HoldCc1s)->Unit(benchmark::kMillisecond)->Iterations(3);

/// The default plan to `final_feed` [m] (NaN: full insertion) played in lock-step, 8 slow updates
/// per 1 mm step (400 cycles per mm), steered to the plan's loaded arm; planning not timed.
void play_plan(benchmark::State& state, double final_feed) {
  const auto planned = bench::plan_default_insertion(final_feed);
  const planning::InsertionPlanner& planner = *planned->planner;
  const planning::InsertionResult& plan = planned->plan;
  const model::RobotModel& robot = planner.model();
  const control::ShapeController shape(robot, every_section().shape);
  const control::PlanReference source(planner, plan, control::PlayDirection::Insert, 400, 0, 0.0, shape);
  for (auto _ : state) {
    control::CycleController controller(robot, every_section());
    const auto& first = source.first_step();
    sim::SimulatedPack pack(robot, control::at_rest(planner, first, control::PlantOptions{}.statics), first.directions,
                            controller.shape().markers(), planner.step_load(first.feed));
    const auto r = sim::run_lockstep(controller, pack, source);
    if (!r.is_complete()) state.SkipWithError(r.message.c_str());
    state.counters["simulated_s"] = r.time;
  }
}
// The mission's simulated run per millimetre of the port.
void BM_Lockstep_Insert30mm(benchmark::State& state) { play_plan(state, 0.030); }
BENCHMARK(BM_Lockstep_Insert30mm)->Unit(benchmark::kMillisecond)->Iterations(1);
// The whole default insertion (769 mm, 310 s simulated).
void BM_Lockstep_Mission(benchmark::State& state) { play_plan(state, std::numeric_limits<double>::quiet_NaN()); }
BENCHMARK(BM_Lockstep_Mission)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
