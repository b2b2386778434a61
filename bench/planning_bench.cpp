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
// statics every `statics_every` steps (argument; 10 = the CLI's default --statics-every-mm 10).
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
BENCHMARK(BM_PlanInsertion)->Arg(0)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(1);

// One tool placement at the work site (DLS on the tip sections; statics only when reached).
void BM_Reach(benchmark::State& state) {
  const auto& f = fixture();
  planning::InsertionOptions o;
  o.with_statics = false;
  const planning::InsertionPlanner planner(bench::default_robot(), f.scene, f.path, *f.checker, o);
  static const auto plan = planner.insert();
  const auto& last = plan.steps.back();
  const auto target = planning::liner_patch(f.scene, last.p_WT, 0.0, 1).front();
  for (auto _ : state) {
    auto r = planning::reach(planner, last.feed, last.configuration, target, f.scene.tool);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Reach)->Unit(benchmark::kMillisecond);

}  // namespace
