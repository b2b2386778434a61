// Planning benchmarks: the whole default insertion and one tool placement.
#include <benchmark/benchmark.h>

#include "bench_fixture.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/reach.hpp"

namespace {

using namespace slender;

struct PlanningFixture {
  planning::Scene scene;
  planning::Path path;
  std::unique_ptr<planning::SceneDistanceChecker> checker;
  PlanningFixture() {
    const auto& robot = bench::default_robot();
    scene = planning::default_scene(robot.sections()[0].length);
    planning::validate_scene(scene);
    path = planning::path_from_scene(scene, robot.total_length());
    checker = std::make_unique<planning::SceneDistanceChecker>(scene, robot);
  }
};

const PlanningFixture& fixture() {
  static const PlanningFixture f;
  return f;
}

// The whole default insertion at 1 mm steps: configurations and clearances at every step, the
// statics every `statics_every` steps (argument; 1 = the CLI's default, 0 = no statics).
void BM_PlanInsertion(benchmark::State& state) {
  const auto& f = fixture();
  planning::InsertionOptions o;
  o.statics_every = static_cast<int>(state.range(0));
  o.with_statics = state.range(0) > 0;
  if (!o.with_statics) o.statics_every = 1;
  const planning::InsertionPlanner planner(bench::default_robot(), f.scene, f.path, *f.checker, o);
  for (auto _ : state) {
    auto plan = planner.insert();
    benchmark::DoNotOptimize(plan);
    if (!plan.is_complete()) state.SkipWithError(plan.message.c_str());
  }
}
BENCHMARK(BM_PlanInsertion)->Arg(0)->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(1);

// Following the loaded shape (statics every step) into the c-turn, feed 0–110 mm: as far as the
// test PlanningStatics.FollowingTheLoadedShape… goes (it stops at 181 mm; docs/planning.md).
void BM_PlanInsertionLoaded110mm(benchmark::State& state) {
  const auto& f = fixture();
  planning::InsertionOptions o;
  o.follow_loaded_shape = true;
  o.final_feed = 0.110;
  const planning::InsertionPlanner planner(bench::default_robot(), f.scene, f.path, *f.checker, o);
  for (auto _ : state) {
    auto plan = planner.insert();
    benchmark::DoNotOptimize(plan);
    if (!plan.is_complete()) state.SkipWithError(plan.message.c_str());
    state.counters["extra_rounds"] = planning::summarize(planner.model(), plan).shape_rounds;
  }
}
BENCHMARK(BM_PlanInsertionLoaded110mm)->Unit(benchmark::kMillisecond)->Iterations(3);

// The insertion with the port's wall in the statics (--port-contact), statics every step, feed
// 0–230 mm (through the steps that need the walk from the step before): against the same without
// the wall, the cost of the contact. (On this scene, built in code, the whole insertion stops at
// 234 mm; from scenes/combustor.yaml it completes: docs/planning.md.)
void BM_PlanInsertionPortContact230mm(benchmark::State& state) {
  const auto& f = fixture();
  planning::InsertionOptions o;
  o.port_contact = state.range(0) == 1;
  o.final_feed = 0.230;
  const planning::InsertionPlanner planner(bench::default_robot(), f.scene, f.path, *f.checker, o);
  for (auto _ : state) {
    auto plan = planner.insert();
    benchmark::DoNotOptimize(plan);
    if (!plan.is_complete()) state.SkipWithError(plan.message.c_str());
    state.counters["wall_steps"] = planning::summarize(planner.model(), plan).wall_steps;
  }
}
BENCHMARK(BM_PlanInsertionPortContact230mm)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

const planning::InsertionPlanner& kinematic_planner() {
  const auto& f = fixture();
  planning::InsertionOptions o;
  o.with_statics = false;
  static const planning::InsertionPlanner planner(bench::default_robot(), f.scene, f.path, *f.checker, o);
  return planner;
}

const planning::InsertionStep& full_insertion() {
  static const auto plan = kinematic_planner().insert();
  return plan.steps.back();
}

std::vector<planning::ReachTarget> default_patch(double size, int n) {
  const auto& f = fixture();
  return planning::liner_patch(f.scene, full_insertion().p_WT, size, n, f.scene.repair_patch.circumferential_offset,
                               f.path.tangent(f.path.length()));
}

// One tool placement at the centre of the default repair patch, the body fixed at full insertion:
// multi-start search, the inverse statics of the loaded arm and its goal correction, clearance.
// The solver (with the work site's own statics) is built once per work site, outside the loop.
void BM_Reach(benchmark::State& state) {
  const auto& f = fixture();
  const auto& last = full_insertion();
  const planning::ReachSolver solver(kinematic_planner(), last.feed, last.configuration, f.scene.tool);
  const auto target = default_patch(0.0, 1).front();
  for (auto _ : state) {
    auto r = solver.solve(target);
    benchmark::DoNotOptimize(r);
    if (!r.is_success()) state.SkipWithError(r.message.c_str());
  }
}
BENCHMARK(BM_Reach)->Unit(benchmark::kMillisecond);

// Setting up a work site: the loaded body's inverse statics (cold), once per work site.
void BM_ReachSite(benchmark::State& state) {
  const auto& f = fixture();
  const auto& last = full_insertion();
  for (auto _ : state) {
    const planning::ReachSolver solver(kinematic_planner(), last.feed, last.configuration, f.scene.tool);
    benchmark::DoNotOptimize(solver.site_statics());
  }
}
BENCHMARK(BM_ReachSite)->Unit(benchmark::kMillisecond);

// The default 40 mm patch, 5 × 5 targets, each started from the last solved one (as `slender
// reach --patch` does); the time is per patch, items are placements.
void BM_ReachPatch(benchmark::State& state) {
  const auto& f = fixture();
  const auto& last = full_insertion();
  const planning::ReachSolver solver(kinematic_planner(), last.feed, last.configuration, f.scene.tool);
  const auto targets = default_patch(0.040, 5);
  for (auto _ : state) {
    planning::ReachResult previous;
    int reached = 0;
    for (const auto& t : targets) {
      auto r = solver.solve(t, previous.is_success() ? &previous : nullptr);
      reached += r.is_success();
      if (r.is_success()) previous = std::move(r);
    }
    benchmark::DoNotOptimize(reached);
    state.counters["reached"] = reached;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(targets.size()));
}
BENCHMARK(BM_ReachPatch)->Unit(benchmark::kMillisecond);

}  // namespace
