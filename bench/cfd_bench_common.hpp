// Shared set-up of the CFD benchmarks (cfd_bench.cpp, cfd_body_bench.cpp): a bundled example
// case cut to a given end time, run once per benchmark iteration with its wall and CPU time
// and cell updates (cells x time steps) summed.
#pragma once

#ifdef CAPSIZE_HAS_CFD
#include <chrono>
#include <ctime>
#include <string>

#include <benchmark/benchmark.h>

#include "capsize/cfd/case.hpp"
#include "capsize/cfd/solver.hpp"

namespace capsize::bench {

/// examples/cfd/<file> with its end time set to `end_time` [s].
inline cfd::CaseOptions example_cfd_case(const std::string& file, double end_time) {
  auto c = cfd::load_case(std::string(CAPSIZE_BENCH_SOURCE_DIR) + "/examples/cfd/" + file);
  c.end_time = end_time;
  return c;
}

struct CfdTiming {
  double updates = 0.0;  ///< cells x steps, summed over the iterations
  double wall = 0.0;     ///< s
  double cpu = 0.0;      ///< s of this process
};

/// Runs `c` once per iteration of `state`.
inline CfdTiming time_cfd_runs(benchmark::State& state, const cfd::CaseOptions& c) {
  CfdTiming t;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const auto s = cfd::run_case(c);
    t.cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    t.wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t.updates += static_cast<double>(s.cells) * s.steps;
  }
  return t;
}

}  // namespace capsize::bench
#endif
