// Heave decay of a half-immersed circular cylinder at r/dx = 16 (slow; the CI variant is in
// floating_body_test.cpp, which cites the sources). Linear potential theory (Ursell 1949, see
// ursell_heave.hpp) for the period and the decay of the first overshoot. Criterion (the issue's):
// period within 5 %, first overshoot / release offset within 20 % of theory. The domain is
// 1.6 m x 0.8 m (walls 0.7 m from the body), water 0.4 m deep, 0.8 s: the crossings used lie before
// the radiated waves come back from the walls.
#include <cmath>

#include <gtest/gtest.h>

#include "bodies.hpp"
#include "body_grid_study.hpp"
#include "box_roll_theory.hpp"
#include "ursell_heave.hpp"

namespace test_validation_cfd_floating_body_slow_test {

namespace {

using namespace capsize::cfd;
using namespace capsize::cfd::testing;

TEST(CfdFloatingBodySlow, HeaveDecayCylinderFine) {
  auto c = example_case("heave-decay-cylinder-2d.yaml");
  c.upper = {1.6, 0.8};
  c.level = 0.4;
  c.bodies[0].centre = {0.8, 0.4};
  c.cells = {256, 128};
  c.end_time = 0.8;
  c.probes.clear();
  const auto s = run_case(c);
  const auto t = s.motions[0].column("t"), y = s.motions[0].column("z");
  UrsellHeave coef;
  const double ka = ursell_natural_ka(&coef);
  const double r = c.bodies[0].radius;
  const double zeta = coef.damping / (2.0 * (1.0 + coef.added_mass));
  const double period = 2 * M_PI / std::sqrt(ka * c.gravity / r) / std::sqrt(1 - zeta * zeta);
  const double ratio = std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta));
  const auto d = measure_decay(t, y, c.bodies[0].centre[1]);
  ASSERT_GE(d.peaks.size(), 2u);
  const double measured_ratio = d.peaks[1] / std::abs(c.bodies[0].heave0);
  std::printf("heave decay r/dx = %.3g: period %.4f s (theory %.4f, %+.1f %%), first overshoot / offset %.3f (theory %.3f, %+.1f %%), %.0f s\n",
              r / c.dx(), d.period, period, 100 * (d.period / period - 1), measured_ratio, ratio,
              100 * (measured_ratio / ratio - 1), s.wall_seconds);
  EXPECT_NEAR(d.period / period, 1.0, 0.05);
  EXPECT_NEAR(measured_ratio / ratio, 1.0, 0.20);
}

// Roll decay of a floating box section (B = 0.3 m, d = 0.1 m, from 10 deg) with sway fixed, as the
// CFD fixes it: at the body origin, the centroid O on the waterline (the CG then moves sideways,
// 0.05 sin(roll) in the example). Reference: linear potential theory about O (box_roll_theory.hpp:
// Frank's close-fit a44(omega), b44(omega) about the roll centre; omega^2 (I_O + a44) = m g GM),
// deep water without walls. Runs in a tank with 0.5 m of water (kh = 2.7).
//
// RollDecayUniformBoxAgainstTheory: the box with its mass spread like a uniform region (CG at
// the centroid, I = m (B^2 + H^2) / 12, GM = KB + BM - KG = 0.025 m; T about 1.55 s). Tank 6 m
// wide (walls 2.85 m away: the radiated group, g / 2 omega = 1.2 m/s, returns after about 4.7 s),
// 4 s, crossings before 3.9 s. Criterion, the issue's: the period at B/dx = 24 within 5 % of the
// theory (B/dx = 12 printed beside it).
//
// RollDecayExampleBox: the example's box (KG 0.05 m, k = 0.1 m about the CG: its CG 0.05 m below
// and its inertia about O 15 % above a uniform region's), which the coupling moves through the
// load of BodyMotion::region_load (without it: 12-15 % short of the theory, docs/validation/cfd.md,
// "Roll period of the box"). Criteria: the tank walls' share (2 m and 3 m tanks within 2.5 % at
// B/dx = 12) and the period criterion, within 5 % of the theory about O, at B/dx = 24 and
// 36 (the no-added-inertia period 2 pi sqrt(I_O / (m g GM)) printed beside it).
struct RollRun {
  double period = 0.0, zeta = 0.0;
};

RollRun roll_run(CaseOptions c, double t_max, double reference, const char* what) {
  const auto s = run_case(c);
  const auto t = s.motions[0].column("t"), roll = s.motions[0].column("roll");
  const auto d = measure_decay(t, roll, 0.0, t_max);
  EXPECT_GE(d.peaks.size(), 3u);
  RollRun r;
  r.period = d.period;
  if (d.peaks.size() >= 3) {
    const double delta = std::log(d.peaks[1] / d.peaks.back()) / static_cast<double>(d.peaks.size() - 2);
    r.zeta = delta / std::sqrt(M_PI * M_PI + delta * delta);
  }
  std::printf("roll decay (%s) B/dx = %.3g, tank %.1f m: period %.4f s, theory about O %.4f s (damped): %+.1f %%; zeta %.4f; peaks",
              what, 0.3 / c.dx(), c.upper[0] - c.lower[0], d.period, reference, 100 * (d.period / reference - 1), r.zeta);
  for (const double p : d.peaks) std::printf(" %.2f", p);
  std::printf(" deg, %.0f s\n", s.wall_seconds);
  return r;
}

// Theory about the centroid O (on the waterline) for the body of c; returns the damped period.
double roll_theory_about_o(const CaseOptions& c, double gm, double* undamped_no_added = nullptr) {
  const auto& b = c.bodies[0];
  const double d = b.cg[1];  // CG height above O (negative: below)
  const double inertia_o = b.roll_inertia() + b.mass * (b.cg[0] * b.cg[0] + d * d);
  const auto th = box_roll_theory(0.3, 0.1, 0.0, inertia_o, b.mass * c.gravity * gm, c.water.density, c.gravity);
  if (undamped_no_added != nullptr) *undamped_no_added = 2 * M_PI * std::sqrt(inertia_o / (b.mass * c.gravity * gm));
  std::printf("theory about O: I_O = %.4f kg m, a44 = %.4f kg m (%.3f I_O), T = %.4f s, zeta_wave = %.4f\n", inertia_o, th.a44,
              th.a44 / inertia_o, th.period, th.zeta_wave);
  return th.period / std::sqrt(1 - th.zeta_wave * th.zeta_wave);
}

TEST(CfdFloatingBodySlow, RollDecayUniformBoxAgainstTheory) {
  auto uniform = [](double n) {
    auto c = roll_grid_case(n, 3.0, 0.5, 4.0);
    auto& b = c.bodies[0];
    b.cg = {0.0, 0.0};
    b.inertia *= b.mass * (b.width * b.width + b.height * b.height) / 12.0 / b.roll_inertia();  // the region's
    return c;
  };
  const double gm = 0.1 / 2 + 0.3 * 0.3 / (12 * 0.1) - 0.1;  // KB + BM - KG, KG = 0.1 m
  const double damped = roll_theory_about_o(uniform(12), gm);
  roll_run(uniform(12), 3.9, damped, "uniform box");
  const auto fine = roll_run(uniform(24), 3.9, damped, "uniform box");
  EXPECT_NEAR(fine.period / damped, 1.0, 0.05);
}

TEST(CfdFloatingBodySlow, RollDecayExampleBox) {
  const auto c = example_case("roll-decay-box-2d.yaml");
  const double gm = 0.1 / 2 + 0.3 * 0.3 / (12 * 0.1) - 0.05;
  double no_added = 0.0;
  const double damped = roll_theory_about_o(c, gm, &no_added);
  std::printf("no added inertia about O: %.4f s\n", no_added);
  const auto narrow = roll_run(roll_grid_case(12, 1.0, 0.5, 1.6), 1.55, damped, "example box");
  const auto wide = roll_run(roll_grid_case(12, 1.5, 0.5, 1.6), 1.55, damped, "example box");
  EXPECT_NEAR(narrow.period / wide.period, 1.0, 0.025);
  for (const double n : {24.0, 36.0}) {
    const auto fine = roll_run(roll_grid_case(n, 1.5, 0.5, 1.6), 1.55, damped, "example box");
    EXPECT_NEAR(fine.period / damped, 1.0, 0.05) << "B/dx = " << n;
  }
}

}  // namespace

}  // namespace test_validation_cfd_floating_body_slow_test
