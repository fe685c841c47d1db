/** Shared by continuation_test.cpp and continuation_slow_test.cpp. Validation of the 3DOF Poincare continuation (nonlinear/hpr_sweep.hpp) against the 1DOF
 * Poincare sweep of Eq. 2.49 (nonlinear::poincare_sweep, `parametric-roll sweep --method poincare`)
 * on a case where the 3DOF model reduces to the 1DOF one: frozen heave and pitch (the limit of
 * frozen_box_test.cpp) of a wall-sided box barge (L 4, B 2 = 2b, D 1, T 0.5 m, KG 0.1 m) in regular
 * head waves of length lambda = 2L without the Smith effect (hydrostatic head under the profile).
 *
 * Independent reference (derived here, not from the code): the roll moment per unit length of a
 * wall-sided section heeled by phi about the CG, with the water e above the CG, is
 * rho g sin(phi) [(2b^3/3)(1 + tan^2(phi)/2) + b (e^2 / cos^2(phi) - KG^2)]; with
 * e = e0 + a cos(k x - psi) over a half wavelength (k L = pi) the integral of e^2 is
 * L (e0^2 + a^2/2) + (4 e0 a L / pi) cos(psi). So GZ = GZ_mean(phi) + (2 e0 a / (pi T)) cos(psi)
 * sin(phi) / cos^2(phi): the 1DOF case has GM = GZ_mean'(0), l'_3..l'_9 fitted to GZ_mean / GM
 * (odd polynomial, least squares on 0..26 deg, residual < 1e-6), GM_m = GM and
 * GM_a = 2 e0 a / (pi T). The one departure: the 1DOF excitation is linear in phi, the box's is
 * sin(phi)/cos^2(phi) = phi (1 + 5 phi^2 / 6 + ...): 3 % stronger at 11 deg.
 * Short variant: Fr 0.21, 0.24, 0.27 upward, 60..160 periods; the slow variant
 * (continuation_slow_test.cpp) sweeps Fr 0.22..0.28 up and down, 100..600 periods (its comment
 * says why the fold at Fr 0.30 is left out).
 * Criterion: at every converged Fr the 3DOF and 1DOF steady amplitudes agree within 5 % + 0.2 deg (the
 * excitation departure above, and the mesh's piecewise-linear waterline: 24 stations over half a
 * wave, ~0.2 % in the wave integral), both stable, the same capsize verdicts; the sweep shape
 * (non-zero roll inside the zone, decayed outside) is the same.
 */
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>

#include <Eigen/Dense>

#include "capsize/geometry/generators.hpp"
#include "capsize/nonlinear/hpr_sweep.hpp"
#include "capsize/nonlinear/roll_response.hpp"

namespace capsize::hpr_test {

constexpr double L = 4.0, B = 2.0, D = 1.6, T = 0.8, KG = 0.1, rho = 1000.0, g = 9.81;
constexpr double b = 0.5 * B, e0 = T - KG, lambda = 2.0 * L;

inline double gz_mean(double phi, double a) {
  const double c = std::cos(phi), t = std::tan(phi);
  return std::sin(phi) / (2.0 * b * T) * ((2.0 * b * b * b / 3.0) * (1.0 + 0.5 * t * t) + b * ((e0 * e0 + 0.5 * a * a) / (c * c) - KG * KG));
}

struct Case {
  double wave_amplitude, kxx, alpha, gamma;
  std::vector<double> frs;
};

inline void compare_continuation(const Case& cs, bool both, int min_periods, int max_periods) {
  const double a = cs.wave_amplitude;
  const double gm = (2.0 * b * b * b / 3.0 + b * (e0 * e0 + 0.5 * a * a - KG * KG)) / (2.0 * b * T);
  // l'_3 .. l'_9 by least squares on 0..0.45 rad
  Eigen::MatrixXd m(60, 4);
  Eigen::VectorXd r(60);
  for (int i = 0; i < 60; ++i) {
    const double p = 0.45 * (i + 1) / 60.0;
    for (int k = 0; k < 4; ++k) m(i, k) = std::pow(p, 2 * k + 3);
    r(i) = gz_mean(p, a) / gm - p;
  }
  const Eigen::VectorXd l = m.colPivHouseholderQr().solve(r);
  EXPECT_LT((m * l - r).cwiseAbs().maxCoeff(), 1e-6);
  nonlinear::NonlinearRollCase c;
  c.length = L;
  c.wavelength = lambda;
  c.gravity = g;
  c.gm = gm;
  c.kxx = cs.kxx;
  c.gz_normalized = {l(0), l(1), l(2), l(3)};
  c.gm_mean = nonlinear::FroudeTable::constant(gm);
  c.gm_amp = nonlinear::FroudeTable::constant(2.0 * e0 * a / (kPi * T));
  c.alpha = nonlinear::FroudeTable::constant(cs.alpha);
  c.gamma = nonlinear::FroudeTable::constant(cs.gamma);
  nonlinear::SweepOptions so;
  so.fr_start = cs.frs.front();
  so.fr_end = cs.frs.back();
  so.fr_step = cs.frs.size() > 1 ? cs.frs[1] - cs.frs[0] : 0.01;
  so.up = true;
  so.down = both;
  so.initial_roll = 0.2;
  so.min_periods = min_periods;
  so.max_periods = max_periods;
  so.capsize_angle = 0.45;
  so.steps_per_period = 40;
  const auto ref = nonlinear::poincare_sweep(c, so);

  const auto mesh = std::make_shared<const geometry::Mesh>(geometry::box(L, B, D, 24, 1, 1));
  const auto model_at = [&](double fr) {
    models::HeavePitchRollModel hm;
    hm.mesh = mesh;
    hm.load.mass = rho * L * B * T;
    hm.load.cg = geometry::Vec3(0.0, 0.0, KG);
    hm.fluid.density = rho;
    hm.fluid.gravity = g;
    hm.roll_inertia = hm.load.mass * cs.kxx * cs.kxx;
    hm.alpha = cs.alpha;
    hm.gamma = cs.gamma;
    hm.vertical = models::VerticalMode::frozen;
    hm.wave.length = lambda;
    hm.wave.height = 2.0 * a;
    hm.wave.smith = false;
    hm.speed = fr * std::sqrt(g * L);
    return hm;
  };
  nonlinear::HprSweepOptions ho;
  ho.up = true;
  ho.down = both;
  ho.initial_roll = 0.2;
  ho.min_periods = min_periods;
  ho.max_periods = max_periods;
  ho.capsize_angle = 0.45;
  ho.steps_per_period = 40;
  const auto got = nonlinear::hpr_poincare_sweep(model_at, cs.frs, ho);
  ASSERT_EQ(got.size(), ref.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    std::cout << got[i].direction << " Fr " << got[i].fr << ": 3DOF " << got[i].amplitude_deg << " deg (" << (got[i].stable ? "stable" : "unstable")
              << ", " << got[i].periods << " periods), 1DOF " << ref[i].amplitude_deg << " deg (" << (ref[i].stable ? "stable" : "unstable") << ", "
              << ref[i].periods << " periods)\n";
    EXPECT_NEAR(got[i].fr, ref[i].fr, 1e-12);
    EXPECT_EQ(got[i].direction, ref[i].direction);
    EXPECT_EQ(got[i].capsized, ref[i].capsized);
    EXPECT_EQ(got[i].stable, ref[i].stable) << "Fr " << got[i].fr;
    // Amplitudes of converged (steady) points; unconverged ones are transients (decaying from a
    // perturbation, or a slow drift near the hysteresis edge) whose verdict must agree.
    if (ref[i].converged) {
      EXPECT_NEAR(got[i].amplitude_deg, ref[i].amplitude_deg, 0.05 * ref[i].amplitude_deg + 0.2) << got[i].direction << " Fr " << got[i].fr;
    }
  }
}

}  // namespace capsize::hpr_test
