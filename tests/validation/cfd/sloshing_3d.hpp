// The 3D sloshing check shared by the CI and the slow variant (see sloshing_3d_test.cpp).
#pragma once

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "cfd_cases.hpp"

namespace capsize::cfd::testing {

/// Mode (m, n) of a closed rectangular two-layer tank, linear theory (Lamb 1932, §231 and §257):
/// omega^2 = g k (rho_w - rho_a) / (rho_w coth(k h_w) + rho_a coth(k h_a)),
/// k = pi sqrt((m / Lx)^2 + (n / Lz)^2); without air this is omega^2 = g k tanh(k h).
inline double sloshing_period_3d(const CaseOptions& c) {
  const double kx = c.mode * M_PI / (c.upper[0] - c.lower[0]), kz = c.mode_z * M_PI / (c.z_upper - c.z_lower);
  const double k = std::hypot(kx, kz);
  const double hw = c.level - c.lower[1], ha = c.upper[1] - c.level;
  const double w2 = c.gravity * k * (c.water.density - c.air.density) /
                    (c.water.density / std::tanh(k * hw) + c.air.density / std::tanh(k * ha));
  return 2 * M_PI / std::sqrt(w2);
}

/// Runs c and checks the period at probe 1 against linear theory (relative error < tolerance)
/// and the water volume drift (< 0.5 %); returns the relative period error.
inline double check_sloshing_3d(const CaseOptions& c, double tolerance) {
  const auto s = run_case(c);
  const auto t = s.history.column("t");
  const auto eta = s.history.column("eta_1");
  const auto z = zero_crossings(t, eta, c.level);
  EXPECT_GE(z.size(), 3u) << "fewer than three zero crossings: the surface did not oscillate";
  if (z.size() < 3) return 1.0;
  const double period = 2.0 * (z.back() - z.front()) / static_cast<double>(z.size() - 1);
  const double theory = sloshing_period_3d(c);
  const double err = (period - theory) / theory;
  EXPECT_LT(std::abs(err), tolerance);
  EXPECT_LT(s.mass_drift, 0.005);
  // probe 2 sits at the corner (x+, z-): the (1,1) mode moves it against probe 1 at (x-, z-)
  if (s.history.has_column("eta_2")) {
    const auto eta2 = s.history.column("eta_2");
    double dot = 0.0;
    for (std::size_t k = 0; k < eta.size(); ++k) dot += (eta[k] - c.level) * (eta2[k] - c.level);
    EXPECT_LT(dot, 0.0) << "the corners did not move in opposition";
  }
  double peak = 0.0;
  for (const double e : eta) peak = std::max(peak, std::abs(e - c.level));
  std::printf("sloshing 3D (%d,%d) mode, %dx%dx%d: period %.5f s, linear theory %.5f s (%+.2f %%), peak |eta| %.4f m "
              "(initial %.4f m), volume drift %.3g %%, %d steps, %.3g s\n",
              c.mode, c.mode_z, c.cells[0], c.cells[1], c.cells_z, period, theory, 100 * err, peak, c.amplitude,
              100 * s.mass_drift, s.steps, s.wall_seconds);
  return err;
}

}  // namespace capsize::cfd::testing
