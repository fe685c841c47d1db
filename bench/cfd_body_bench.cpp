// CFD with a floating body (issue 9): the 2D roll decay of examples/cfd/roll-decay-box-2d.yaml
// (160 x 80 = 12 800 cells, a box released from 10 deg), one roll period (0.8 s), one rank.
// Prints the wall and CPU time, cell updates per second and the projected wall time of the
// issue's target run, 10 roll periods (goal: under 10 minutes on 2 cores).
#include <benchmark/benchmark.h>

#ifdef CAPSIZE_HAS_CFD
#include "cfd_bench_common.hpp"

namespace {

void BM_RollDecayBox(benchmark::State& state) {
  const double period = 0.8;  // s, measured roll period of this case
  const auto c = capsize::bench::example_cfd_case("roll-decay-box-2d.yaml", period);
  const auto t = capsize::bench::time_cfd_runs(state, c);
  state.counters["wall_s_per_period"] = t.wall;
  state.counters["cell_updates_per_wall_s"] = t.updates / t.wall;
  state.counters["cell_updates_per_cpu_s"] = t.updates / t.cpu;
  state.counters["projected_wall_s_10_periods"] = 10.0 * t.wall;
}
BENCHMARK(BM_RollDecayBox)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
#endif
