// Kinematics on the default robot (110 joints, 29 cables) in the C-c configuration.
#include <benchmark/benchmark.h>

#include "bench_fixture.hpp"
#include "slender/core/paper.hpp"
#include "slender/kinematics/cable_kinematics.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/kinematics/forward_kinematics.hpp"

namespace slender::bench {
namespace {

VectorX cc_joints() {
  const auto& model = default_robot();
  return kinematics::joints_from_sections(model, kinematics::cc_configuration(model, paper::kCcRadius));
}

void BM_ForwardKinematics(benchmark::State& state) {
  const auto& model = default_robot();
  const VectorX q = cc_joints();
  kinematics::KinematicsResult result;
  for (auto _ : state) {
    kinematics::forward(model, q, result);
    benchmark::DoNotOptimize(result.X_WT);
  }
}
BENCHMARK(BM_ForwardKinematics);

void BM_CableLengths(benchmark::State& state) {
  const auto& model = default_robot();
  const VectorX q = cc_joints();
  VectorX dL;
  for (auto _ : state) {
    kinematics::cable_length_changes(model, q, dL);
    benchmark::DoNotOptimize(dL.data());
  }
}
BENCHMARK(BM_CableLengths);

void BM_Jacobians(benchmark::State& state) {
  const auto& model = default_robot();
  const VectorX q = cc_joints();
  kinematics::KinematicsResult result;
  MatrixX J_L;
  for (auto _ : state) {
    kinematics::forward(model, q, result, /*with_jacobian=*/true);
    kinematics::cable_jacobian(model, q, J_L);
    benchmark::DoNotOptimize(result.J_T_q.data());
    benchmark::DoNotOptimize(J_L.data());
  }
}
BENCHMARK(BM_Jacobians);

}  // namespace
}  // namespace slender::bench

BENCHMARK_MAIN();
