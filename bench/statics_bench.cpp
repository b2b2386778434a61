// Statics on the default robot: 110 joints, 29 cables, friction, gravity, 125 g payload, in the
// C-c configuration. Cold: from the even split (inverse) or straight (forward). Warm: from the
// solution of a configuration 1° away, as a control loop would call it.
#include <benchmark/benchmark.h>

#include "bench_fixture.hpp"
#include "slender/core/paper.hpp"
#include "slender/io/robot_file.hpp"
#include "slender/core/units.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/statics/reversal.hpp"
#include "slender/statics/solvers.hpp"
#include "slender/statics/stick_slip.hpp"

namespace slender::bench {
namespace {

struct StaticsCase {
  kinematics::SectionConfiguration target, nearby;
  statics::Load load;
  std::vector<statics::FrictionDirection> directions;
  statics::Options options;
  statics::StaticsResult at_target, at_nearby;
};

const StaticsCase& statics_case() {
  static const StaticsCase c = [] {
    const auto& model = default_robot();
    StaticsCase s;
    s.target = kinematics::cc_configuration(model, paper::kCcRadius);
    s.nearby = s.target;
    for (int i = 1; i < model.section_count(); ++i)
      s.nearby[i].theta += units::deg_to_rad(model.sections()[i].dof == 1 ? -1.0 : 1.0);
    s.load.payload_mass = 0.125;
    s.directions = statics::uniform_directions(model, statics::FrictionDirection::Pulling);
    s.options.stability = statics::StabilityCheck::None;  // as in a control loop
    s.at_target = statics::solve_inverse(model, s.target, s.load, s.directions, s.options);
    s.at_nearby = statics::solve_inverse(model, s.nearby, s.load, s.directions, s.options);
    return s;
  }();
  return c;
}

statics::Workspace& workspace() {
  static statics::Workspace w;
  return w;
}

void report(benchmark::State& state, const statics::StaticsResult& r) {
  state.counters["iterations"] = r.iterations;
  state.counters["converged"] = r.is_converged() ? 1 : 0;
}

void BM_InverseStatics_Cold(benchmark::State& state) {
  const auto& c = statics_case();
  statics::StaticsResult r;
  for (auto _ : state) r = statics::solve_inverse(default_robot(), c.target, c.load, c.directions, c.options, nullptr, &workspace());
  report(state, r);
}
BENCHMARK(BM_InverseStatics_Cold)->Unit(benchmark::kMillisecond);

void BM_InverseStatics_Warm(benchmark::State& state) {
  const auto& c = statics_case();
  statics::StaticsResult r;
  for (auto _ : state) r = statics::solve_inverse(default_robot(), c.target, c.load, c.directions, c.options, &c.at_nearby, &workspace());
  report(state, r);
}
BENCHMARK(BM_InverseStatics_Warm)->Unit(benchmark::kMicrosecond);

// The same with ∂q/∂(section sums) at the solution (what the planner's --follow loaded asks for).
void BM_InverseStatics_WarmWithSensitivity(benchmark::State& state) {
  const auto& c = statics_case();
  statics::Options o = c.options;
  o.sum_sensitivity = true;
  statics::StaticsResult r;
  for (auto _ : state) r = statics::solve_inverse(default_robot(), c.target, c.load, c.directions, o, &c.at_nearby, &workspace());
  report(state, r);
}
BENCHMARK(BM_InverseStatics_WarmWithSensitivity)->Unit(benchmark::kMicrosecond);

// Every cable's friction reversed alone and all at once at C-c: 31 inverse solves, 30 warm.
void BM_FrictionReversals(benchmark::State& state) {
  const auto& c = statics_case();
  statics::ReversalReport r;
  for (auto _ : state) r = statics::friction_reversals(default_robot(), c.target, c.load, c.directions, c.options);
  state.counters["converged"] = r.base.is_converged() && r.all.is_converged() ? 1 : 0;
}
BENCHMARK(BM_FrictionReversals)->Unit(benchmark::kMillisecond);

void BM_ForwardStatics_Tension_Cold(benchmark::State& state) {
  const auto& c = statics_case();
  const VectorX straight = VectorX::Zero(default_robot().coordinate_count());
  statics::StaticsResult r;
  for (auto _ : state)
    r = statics::solve_forward_tension(default_robot(), c.at_target.tensions, c.load, c.directions, straight, c.options, &workspace());
  report(state, r);
}
BENCHMARK(BM_ForwardStatics_Tension_Cold)->Unit(benchmark::kMillisecond);

void BM_ForwardStatics_Tension_Warm(benchmark::State& state) {
  const auto& c = statics_case();
  statics::StaticsResult r;
  for (auto _ : state)
    r = statics::solve_forward_tension(default_robot(), c.at_target.tensions, c.load, c.directions,
                                       c.at_nearby.joint_angles, c.options, &workspace());
  report(state, r);
}
BENCHMARK(BM_ForwardStatics_Tension_Warm)->Unit(benchmark::kMicrosecond);

void BM_ForwardStatics_Displacement_Cold(benchmark::State& state) {
  const auto& c = statics_case();
  const VectorX straight = VectorX::Zero(default_robot().coordinate_count());
  statics::StaticsResult r;
  for (auto _ : state)
    r = statics::solve_forward_displacement(default_robot(), c.at_target.displacements, c.load, c.directions, straight,
                                            c.options, &workspace());
  report(state, r);
}
BENCHMARK(BM_ForwardStatics_Displacement_Cold)->Unit(benchmark::kMillisecond);

void BM_ForwardStatics_Displacement_Warm(benchmark::State& state) {
  const auto& c = statics_case();
  statics::StaticsResult r;
  for (auto _ : state)
    r = statics::solve_forward_displacement(default_robot(), c.at_target.displacements, c.load, c.directions,
                                            c.at_nearby, c.options, &workspace());
  report(state, r);
}
BENCHMARK(BM_ForwardStatics_Displacement_Warm)->Unit(benchmark::kMicrosecond);

// One increment of a hold (issue 14): the C-c arm of the inverse above, its motors fixed, 15.13 g
// more payload (a third of test iv's 45.4 g step). Sliding: the displacement-controlled solve
// warm-started from the inverse. Stick–slip: solve_hold from the inverse's sliding state, every
// hole sticking or slipping.
statics::Load increment_load() {
  statics::Load load = statics_case().load;
  load.payload_mass += 0.0454 / 3;
  return load;
}

void BM_HoldIncrement_Sliding_Warm(benchmark::State& state) {
  const auto& c = statics_case();
  const auto load = increment_load();
  statics::StaticsResult r;
  for (auto _ : state)
    r = statics::solve_forward_displacement(default_robot(), c.at_target.displacements, load, c.directions, c.at_target,
                                            c.options, &workspace());
  report(state, r);
}
BENCHMARK(BM_HoldIncrement_Sliding_Warm)->Unit(benchmark::kMillisecond);

void BM_HoldIncrement_StickSlip_Warm(benchmark::State& state) {
  const auto& c = statics_case();
  const auto load = increment_load();
  const auto friction = statics::stick_all(default_robot(), c.directions);
  statics::StaticsResult r;
  for (auto _ : state)
    r = statics::solve_hold(default_robot(), c.at_target.displacements, load, friction, c.at_target, c.options,
                            &workspace());
  report(state, r);
}
BENCHMARK(BM_HoldIncrement_StickSlip_Warm)->Unit(benchmark::kMillisecond);

// The two-segment TDCR of Rao et al. (robots/tdcr-two-segment.yaml), tension control: its first
// cable 3 N above pretension. Cold from straight; warm from the equilibrium at 0.1 N less.
struct TdcrCase {
  model::RobotModel model;
  VectorX tensions, nearby_tensions;
  std::vector<statics::FrictionDirection> directions;
  statics::Options options;
  statics::StaticsResult at_nearby;
};

const TdcrCase& tdcr_case() {
  static const TdcrCase c = [] {
    TdcrCase t{io::load_robot(std::string(SLENDER_SOURCE_DIR) + "/robots/tdcr-two-segment.yaml"), {}, {}, {}, {}, {}};
    t.tensions.resize(t.model.cable_count());
    for (int k = 0; k < t.model.cable_count(); ++k) t.tensions[k] = t.model.cables()[k].pretension;
    t.tensions[0] += 3.0;
    t.nearby_tensions = t.tensions;
    t.nearby_tensions[0] -= 0.1;
    t.directions = statics::uniform_directions(t.model, statics::FrictionDirection::Pulling);
    t.options.stability = statics::StabilityCheck::None;
    t.at_nearby = statics::solve_forward_tension(t.model, t.nearby_tensions, {}, t.directions,
                                                 VectorX::Zero(t.model.coordinate_count()), t.options);
    return t;
  }();
  return c;
}

void BM_TdcrForward_Cold(benchmark::State& state) {
  const auto& c = tdcr_case();
  const VectorX straight = VectorX::Zero(c.model.coordinate_count());
  statics::Workspace w;
  statics::StaticsResult r;
  for (auto _ : state) r = statics::solve_forward_tension(c.model, c.tensions, {}, c.directions, straight, c.options, &w);
  report(state, r);
}
BENCHMARK(BM_TdcrForward_Cold)->Unit(benchmark::kMicrosecond);

void BM_TdcrForward_Warm(benchmark::State& state) {
  const auto& c = tdcr_case();
  statics::Workspace w;
  statics::StaticsResult r;
  for (auto _ : state)
    r = statics::solve_forward_tension(c.model, c.tensions, {}, c.directions, c.at_nearby.joint_angles, c.options, &w);
  report(state, r);
}
BENCHMARK(BM_TdcrForward_Warm)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace slender::bench
