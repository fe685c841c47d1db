// Speed target of issue 4: a 200-point bidirectional Poincare sweep of the 1DOF parametric
// roll model (Eq. 2.49), at least 100 encounter periods per point, in under 0.2 s on one core.
// Here: 200 Fr values traced up and down (400 runs), exactly 100 encounter periods each
// (min = max = 100), RK4 at 40 steps per period, plus the 2-period amplitude pass.
#include <benchmark/benchmark.h>

#include "capsize/nonlinear/roll_response.hpp"
#include "../tests/validation/parametric_roll/onrt_roll_case.hpp"

using namespace capsize::nonlinear;

namespace {

// The validation tests' case (tests/validation/parametric_roll/onrt_roll_case.hpp) with
// damping that varies over Fr.
NonlinearRollCase onrt_like() {
  auto c = capsize::nonlinear::testing::onrt_gm038_roll_case();
  c.alpha = {{0.05, 0.2, 0.35}, {0.19, 0.31, 0.34}};
  c.gamma = {{0.05, 0.2, 0.35}, {0.04, 0.08, 0.18}};
  return c;
}

void BM_PoincareSweep200Bidirectional(benchmark::State& state) {
  const auto c = onrt_like();
  SweepOptions o;
  o.fr_start = 0.0;
  o.fr_end = 0.5;
  o.fr_step = 0.5 / 199.0;
  o.min_periods = o.max_periods = 100;
  std::size_t points = 0;
  for (auto _ : state) {
    const auto r = poincare_sweep(c, o);
    points += r.size();
    benchmark::DoNotOptimize(r.back().amplitude_deg);
  }
  state.counters["runs"] = static_cast<double>(points) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_PoincareSweep200Bidirectional)->Unit(benchmark::kMillisecond);

void BM_AveragingResponse200(benchmark::State& state) {
  const auto c = onrt_like();
  SweepOptions o;
  o.fr_start = 0.0;
  o.fr_end = 0.5;
  o.fr_step = 0.5 / 199.0;
  for (auto _ : state) benchmark::DoNotOptimize(averaging_response(c, o).size());
}
BENCHMARK(BM_AveragingResponse200)->Unit(benchmark::kMillisecond);

}  // namespace
