// The viewer's API latency (docs/viewer.md): one POST /api/statics/inverse through
// net::ViewerApi::handle — the request parsed, the inverse statics solved, the answer (the statics'
// JSON, the loaded and the even-split shapes) built and serialised, as `slender view` answers a
// slider — without the socket. Set beside BM_InverseStatics_Cold for what the API adds to a solve.
#include <benchmark/benchmark.h>

#include "bench_fixture.hpp"
#include "slender/net/viewer_api.hpp"

namespace {

void BM_ViewerApi_InverseStatics(benchmark::State& state) {
  static const slender::net::ViewerApi api(slender::bench::default_robot(), slender::planning::default_scene());
  const std::string body = R"({"sections_deg": [30,10,0,0,0,0,0,0,0,0,[20,90],[0,0],[15,45]], "payload_g": 50})";
  for (auto _ : state) {
    const auto r = api.handle("POST", "/api/statics/inverse", "", body);
    std::string out = r.body.dump();
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_ViewerApi_InverseStatics)->Unit(benchmark::kMillisecond);

}  // namespace
