// CFD throughput: cell updates per second (cells x time steps / wall time) for the bundled
// Martin & Moyce dam break (examples/cfd/dambreak-2d.yaml, a/dx = 20, 120 x 50 cells), first
// 0.05 s, one rank. Issue 8's goal is interFoam 1912's 2.8e5 cell updates/s per core at equal
// accuracy; the interFoam side of the comparison (Debian's openfoam in the same run) is not yet
// here, so this prints only capsize's rate and the ratio to that quoted figure.
#include <benchmark/benchmark.h>

#ifdef CAPSIZE_HAS_CFD
#include "cfd_bench_common.hpp"

namespace {

void BM_DamBreakCellUpdates(benchmark::State& state) {
  auto c = capsize::bench::example_cfd_case("dambreak-2d.yaml", 0.05);
  c.front = false;
  const auto t = capsize::bench::time_cfd_runs(state, c);
  // On a shared machine the CPU-time rate is the fair per-core figure; both are printed.
  state.counters["cell_updates_per_wall_s"] = t.updates / t.wall;
  state.counters["cell_updates_per_cpu_s"] = t.updates / t.cpu;
  state.counters["cpu_rate_over_interFoam_2.8e5"] = t.updates / t.cpu / 2.8e5;
}
BENCHMARK(BM_DamBreakCellUpdates)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
#endif
