// Forced heave of a half-immersed circular cylinder (issue 9), slow variant: r/dx = 20 (240 x 100
// cells), the CI test's tank (walls 0.5 m from the body), 1 ramp period and 2 fitted periods at
// K r = 1.
// Source and method: forced_heave.hpp, forced_heave_test.cpp (Ursell 1949 theory, as compared
// with experiment by Vugts 1968: C_a = 0.6050, B_bar = 0.3964). Criterion: the 20 % for
// both C_a and B_bar, the mean force within 2 % of the weight. Measured: C_a +13.0 %, B_bar -1.6 %,
// mean -0.16 % (r/dx = 5: +55.6 % and +25.7 %; r/dx = 10: +33.7 % and +7.1 %: the damping
// converges at first order, the added mass more slowly, docs/validation/cfd.md).
// Far field, independent of the force: the radiated wave amplitude / heave amplitude at the probes
// (2.5 r from the body's side) against Ursell's within 10 % (the damping goes as the square of the
// far-field amplitude, so 10 % here is the 20 % on B_bar). Measured 0.787 (Ursell 0.789).
#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>

#include "forced_heave.hpp"

namespace test_validation_cfd_forced_heave_slow_test {

namespace {

using namespace capsize::cfd::testing;

TEST(CfdForcedHeaveSlow, AddedMassAndDampingFine) {
  ForcedHeave f;
  f.cells_x = 240;
  const auto r = run_forced_heave(f);
  EXPECT_NEAR(r.mean_force, 1.0, 0.02);
  EXPECT_NEAR(r.added_mass / r.theory.added_mass, 1.0, 0.20);
  EXPECT_NEAR(r.damping / r.theory.damping, 1.0, 0.20);
  EXPECT_NEAR(r.wave_ratio / r.theory.wave_ratio, 1.0, 0.10);
}

// The sharp-interface forcing on the smooth cylinder (a control for the forced roll's: no bilge
// to separate from at a = 0.2 r, so its damping should stay the radiation's: the forcing adds no
// spurious dissipation). Criteria: the 20 % on C_a and B_bar against Ursell; the mean force
// within 5 % of the buoyancy (the staircase volume of the inside faces: measured +3.2 %).
// Measured at r/dx = 20: C_a = 0.6520 (+7.8 %), B_bar = 0.4063 (+2.5 %), mean 1.0322, wave ratio
// 0.836 (theory 0.789). Environment CAPSIZE_SHARP_CELLS: cells_x (default 240).
TEST(CfdForcedHeaveSlow, SharpForcingCylinder) {
  ForcedHeave f;
  f.sharp = true;
  if (const char* e = std::getenv("CAPSIZE_SHARP_CELLS")) f.cells_x = std::atoi(e);
  else f.cells_x = 240;
  const auto r = run_forced_heave(f);
  std::printf("sharp forcing, forced heave r/dx = %.3g: C_a = %.4f (theory %.4f), B_bar = %.4f (theory %.4f), mean %.4f, wave ratio %.3f (theory %.3f), %d steps, %.1f s\n",
              r.r_over_dx, r.added_mass, r.theory.added_mass, r.damping, r.theory.damping, r.mean_force, r.wave_ratio, r.theory.wave_ratio, r.steps, r.wall_seconds);
  EXPECT_NEAR(r.mean_force, 1.0, 0.05);
  EXPECT_NEAR(r.added_mass / r.theory.added_mass, 1.0, 0.20);
  EXPECT_NEAR(r.damping / r.theory.damping, 1.0, 0.20);
}

}  // namespace

}  // namespace test_validation_cfd_forced_heave_slow_test
