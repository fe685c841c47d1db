// Light floating bodies (issue 9: the predictor-corrector coupling of thesis §3.4.1 stable down
// to a body density of about 0.3 of the water's), CI variants (the 3D light box runs are in
// docs/validation/cfd.md). The coupling is Patankar's fictitious domain (immersed_body.hpp): the
// body's own density is in the flow solve, so the added mass is implicit in the pressure and the
// light body stays stable without sub-iterations (these tests); it is less accurate than at
// density 0.5 and more sensitive to dt (criterion 2). Sources and criteria:
//
// 1. At rest (Archimedes): the box of examples/cfd/roll-decay-box-2d.yaml (B = 0.3 m, H = 0.2 m,
//    KG = 0.05 m, k = 0.1 m) at density 0.3, draft d = 0.3 H = 0.06 m, in a tank 1.0 m x 0.6 m
//    with 3.84 cells across the draft, heave and roll free, for 0.5 s. Criterion: the CG within
//    3.5 % of d (2.1 mm) of its hydrostatic height, roll < 0.1 deg. Why that tolerance, looser
//    than the 1 %: the at-rest error of this method is 1-2 mm on these grids whatever the
//    body's density (the heave oscillation the discrete start excites, docs/validation/cfd.md:
//    1.0 mm for the density-0.5 box with 6.4 cells across its 0.1 m draft, 1.1 mm with 3.2), a
//    larger part of a smaller draft. Measured 1.72 mm (2.87 % of d).
// 2. Heave decay of a circular cylinder (r = 0.1 m) at density 0.3 (draft 0.680 r from Archimedes),
//    released 0.2 d below its equilibrium, r/dx = 5 (the grid of CfdFloatingBody.HeaveDecayCylinder).
//    Reference: linear potential theory of the floating section (Frank's close-fit method,
//    light_body.hpp; at density 0.5 it gives Ursell's natural period to 0.2 %, checked here to 1 %).
//    Criterion: the damped period (twice the spacing of the first two crossings of the Archimedes
//    height) within 30 %, the first overshoot / release offset within 30 % of
//    exp(-pi zeta / sqrt(1 - zeta^2)), and no later excursion as large as the overshoot (bounded
//    and decaying: an unstable coupling grows). Measured +22.2 % and +20.9 % (T = 0.775 s against
//    0.635 s, ratio 0.571 against 0.472). Why 30 % and not the 20 % of the half-immersed
//    cylinder (+7.9 %, -2.0 % on this grid): the light section's draft is only 3.4 cells (the
//    smoothed surface adds relatively more added mass), and the coupling error grows as the body
//    gets lighter: dt 0.01 s -> 0.0025 s moves the overshoot ratio by +22 % at density 0.3 against
//    +4.5 % at density 0.5 (docs/validation/cfd.md, "Light bodies"); at r/dx = 10 the ratio is
//    0.490 (+3.9 %) and the period +10.9 %.
// 3. The same light cylinder on the 3D solver, a prism through both z walls of a tank 2 cells
//    deep, 0.25 s: CG heave within 1e-7 m of the 2D run at every sample (as
//    CfdBodies3D.SectionAs3DReproduces2D, which says why), so the 3D code couples a light body as
//    the 2D code does.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "bodies.hpp"
#include "compare_2d_3d.hpp"
#include "light_body.hpp"
#include "ursell_heave.hpp"

namespace test_validation_cfd_light_body_test {

namespace {

using namespace capsize::cfd;
using namespace capsize::cfd::testing;

constexpr double kRatio = 0.3;  // body density / water density

CaseOptions light_cylinder(int cells_x, double end) {
  auto c = body_case("heave-decay-cylinder-2d.yaml", cells_x, end);
  auto& b = c.bodies[0];
  const double r = b.radius, draft = circle_draft(r, kRatio);
  b.mass = kRatio * c.water.density * M_PI * r * r;
  b.centre[1] = c.level - draft + r;  // the equilibrium
  b.heave0 = -0.2 * draft;
  return c;
}

TEST(CfdLightBody, BoxStaysAtDraft) {
  auto c = at_rest_case("roll-decay-box-2d.yaml", {.upper = {1.0, 0.6}, .cells = {64, 38}, .level = 0.35}, 0.5, 0.0025);
  auto& b = c.bodies[0];
  const double draft = kRatio * b.height;
  b.mass = c.water.density * b.width * draft;
  b.centre = {0.5, c.level - draft + 0.5 * b.height};
  AtRest r;
  ASSERT_NO_FATAL_FAILURE(run_at_rest(c, b.centre[1] + b.cg[1], {"roll"}, &r));
  std::printf("light box (density %.2g) at rest, d/dx = %.3g: max |dz| = %.3g mm (%.2f %% of d), max |roll| = %.2g deg, %d steps\n",
              kRatio, draft / c.dx(), 1e3 * r.worst_heave, 100 * r.worst_heave / draft, r.worst_angle, r.run.steps);
  EXPECT_LT(r.worst_heave, 0.035 * draft);
  EXPECT_LT(r.worst_angle, 0.1);
}

TEST(CfdLightBody, HeaveDecayCylinder) {
  const auto c = light_cylinder(100, 1.6);
  const auto& b = c.bodies[0];
  const double r = b.radius, rho = c.water.density, g = c.gravity, draft = circle_draft(r, kRatio);
  // the estimate's check at density 0.5 against Ursell (ursell_heave.hpp)
  {
    UrsellHeave u;
    const double ka = ursell_natural_ka(&u), zeta = u.damping / (2.0 * (1.0 + u.added_mass));
    const double ursell = 2 * M_PI / std::sqrt(ka * g / r) / std::sqrt(1 - zeta * zeta);
    const auto half = linear_heave(circle_half_offsets(r, r, 41), rho * M_PI * r * r / 2, 2 * r, rho, g);
    std::printf("linear heave, half-immersed circle: Frank %.4f s, Ursell %.4f s\n", half.period, ursell);
    EXPECT_NEAR(half.period / ursell, 1.0, 0.01);
  }
  const double beam = 2.0 * std::sqrt(2.0 * r * draft - draft * draft);
  const auto lin = linear_heave(circle_half_offsets(r, draft, 41), b.mass, beam, rho, g);
  const auto s = run_case(c);
  const auto t = s.motions[0].column("t"), y = s.motions[0].column("z");
  const auto d = measure_decay(t, y, b.centre[1], 1.0);  // before the walls' echo
  ASSERT_GE(d.peaks.size(), 2u);
  const double ratio = d.peaks[1] / std::abs(b.heave0);
  // bounded and decaying: after the first overshoot (its half-cycle ends at the second crossing)
  // no excursion from the equilibrium reaches the overshoot again
  const auto cross = zero_crossings(t, y, b.centre[1]);
  double later = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] > cross[1]) later = std::max(later, std::abs(y[k] - b.centre[1]));
  }
  std::printf("light cylinder (density %.2g, draft %.4f m) heave decay r/dx = %.3g: period %.4f s (linear %.4f, %+.1f %%; without added mass %.4f), "
              "first overshoot / offset %.3f (linear %.3f, %+.1f %%), largest later excursion %.3g mm (overshoot %.3g mm)\n",
              kRatio, draft, r / c.dx(), d.period, lin.period, 100 * (d.period / lin.period - 1), 2 * M_PI * std::sqrt(b.mass / (rho * g * beam)),
              ratio, lin.peak_ratio, 100 * (ratio / lin.peak_ratio - 1), 1e3 * later, 1e3 * d.peaks[1]);
  EXPECT_NEAR(d.period / lin.period, 1.0, 0.30);
  EXPECT_NEAR(ratio / lin.peak_ratio, 1.0, 0.30);
  EXPECT_LT(later, d.peaks[1]);
}

// 4. Coupling sub-iterations (bodies[].coupling): the light cylinder in the box test's smaller tank
//    (1.0 x 0.6 m, r/dx = 5, 0.7 s: the first overshoot, before the walls' echo), the overshoot
//    ratio at max_dt = 0.01 s and 0.005 s with 3 sub-iterations. Criterion: the two
//    within 3 % of each other. Why: the one-pass coupling's first overshoot depends on dt through
//    the splitting of the projection and the rigid constraint (docs/validation/cfd.md, "Light
//    bodies": in this tank 0.454 at 0.01 s and 0.541 at 0.005 s, +19 %); iterated, the constraint
//    and the divergence-free field agree within each stage and the ratio no longer depends on dt
//    (measured 0.6741 and 0.6755, +0.21 %); 3 % is ten times that and a sixth of the one-pass change.
//    The iterated ratio is further from Frank's 0.472, not closer: the time-converged error of this
//    grid (docs/validation/cfd.md), which the one-pass splitting's damping at 0.01 s had hidden.
TEST(CfdLightBody, CouplingSubIterationsDtInsensitive) {
  auto ratio_at = [](double max_dt, int iterations) {
    auto c = light_cylinder(100, 0.7);
    c.upper = {1.0, 0.6};
    c.level = 0.35;
    c.cells = {50, 30};
    c.max_dt = max_dt;
    c.sample_interval = 0.0;  // every step
    auto& b = c.bodies[0];
    const double draft = circle_draft(b.radius, kRatio);
    b.centre = {0.5, c.level - draft + b.radius};
    b.coupling_iterations = iterations;
    EXPECT_TRUE(c.validate().empty()) << c.validate();
    const auto s = run_case(c);
    const auto d = measure_decay(s.motions[0].column("t"), s.motions[0].column("z"), b.centre[1]);
    EXPECT_GE(d.peaks.size(), 2u);
    return d.peaks.size() >= 2 ? d.peaks[1] / std::abs(b.heave0) : std::nan("");
  };
  const double coarse = ratio_at(0.01, 3), fine = ratio_at(0.005, 3);
  std::printf("light cylinder, 3 coupling sub-iterations: first overshoot / offset %.4f (max_dt 0.01 s), %.4f (0.005 s), %+.2f %%\n",
              coarse, fine, 100 * (fine / coarse - 1));
  EXPECT_NEAR(fine / coarse, 1.0, 0.03);
}

TEST(CfdLightBody, CylinderAs3DReproduces2D) {
  auto c2 = light_cylinder(100, 0.25);
  c2.max_dt = 0.005;  // binds in both runs
  const auto c3 = section_as_3d(c2);
  ASSERT_TRUE(c3.validate().empty()) << c3.validate();
  const auto a = run_case(c2), r = run_case(c3);
  ASSERT_EQ(a.steps, r.steps);
  expect_records_agree(a.motions[0], r.motions[0], {"z"}, 1e-7, "light cylinder section");
}

}  // namespace

}  // namespace test_validation_cfd_light_body_test
