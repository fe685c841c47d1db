// SCRATCH (not committed): one Jung run, B/dx = JUNG_N, half width JUNG_HW, end JUNG_END, analysed to JUNG_TMAX.
#include <cstdlib>
#include <gtest/gtest.h>
#include "roll_experiment.hpp"
namespace test_validation_cfd_scratch_edge_slow_test {
namespace {
using namespace capsize::cfd;
using namespace capsize::cfd::testing;
double env(const char* k, double d) { const char* e = std::getenv(k); return e ? std::atof(e) : d; }
TEST(ScratchEdge, Jung) {
  auto c = jung_case(env("JUNG_N", 12), env("JUNG_HW", 0.75), env("JUNG_END", 1.6));
  c.max_dt *= env("JUNG_DT", 1.0);
  if (env("JUNG_UNIFORM", 0) > 0) {  // the region's own inertia and CG: no region load
    auto& b = c.bodies[0];
    b.cg = {0.0, 0.0};
    b.inertia = b.mass * (b.width * b.width + b.height * b.height) / 12.0 * Eigen::Matrix3d::Identity();
    std::printf("uniform: I %.4f\n", b.roll_inertia());
  }
  std::printf("max_dt %.4g s\n", c.max_dt);
  c.bodies[0].coupling_iterations = static_cast<int>(env("JUNG_SUB", c.bodies[0].coupling_iterations));
  std::printf("sub_iterations %d edge %s\n", c.bodies[0].coupling_iterations, std::getenv("CAPSIZE_SCRATCH_EDGE") ? std::getenv("CAPSIZE_SCRATCH_EDGE") : "default");
  run_jung_decay(c, env("JUNG_TMAX", 1.5));
}
}  // namespace
}  // namespace test_validation_cfd_scratch_edge_slow_test
