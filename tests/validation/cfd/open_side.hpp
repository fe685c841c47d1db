// Shared checks of the calm-water current (current: with walls.x_lower: inlet) and the side
// pressure outlets (walls.x_lower / x_upper: pressure-outlet), used by calm_current_test.cpp and
// open_side_test.cpp; sources and criteria are stated there.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cfd_cases.hpp"
#include "open_top.hpp"

namespace capsize::cfd::testing {

/// The cell-centre velocities (u, v) of a legacy VTK file written by the solver (x fastest).
inline std::vector<std::array<double, 3>> vtk_velocity(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::array<double, 3>> out;
  while (std::getline(in, line)) {
    if (line.rfind("VECTORS velocity", 0) == 0) {
      std::array<double, 3> v{};
      while (in >> v[0] >> v[1] >> v[2]) out.push_back(v);
      break;
    }
  }
  return out;
}

struct StreamResult {
  double worst_u = 0.0;    ///< max |u - U| over the cells at the end, m/s
  double worst_v = 0.0;    ///< max |v| (and |w|) at the end, m/s
  double worst_eta = 0.0;  ///< max |eta - level| over the probes and samples, m
  double drift = 0.0;      ///< water volume drift
};

/// A uniform stream U through the box (inlet at x-, outlet or pressure outlet at x+), from the
/// uniform state, to the case's end time; the field at the end from the VTK file.
inline StreamResult uniform_stream(CaseOptions c, double current) {
  const auto dir = scratch_dir(c.three_d() ? "stream-3d" : "stream-2d");
  c.current = current;
  c.walls[0] = Wall::inlet;
  c.vtk_interval = c.end_time;
  EXPECT_TRUE(c.validate().empty()) << c.validate();
  RunOptions run;
  run.out_dir = dir;
  const auto s = run_case(c, run);
  StreamResult r;
  for (const auto& v : vtk_velocity(dir / "vtk" / "fields_0001.vtk")) {
    r.worst_u = std::max(r.worst_u, std::abs(v[0] - current));
    r.worst_v = std::max({r.worst_v, std::abs(v[1]), std::abs(v[2])});
  }
  const std::size_t cells = static_cast<std::size_t>(c.cells[0]) * static_cast<std::size_t>(c.cells[1]) *
                            static_cast<std::size_t>(c.three_d() ? c.cells_z : 1);
  EXPECT_EQ(vtk_velocity(dir / "vtk" / "fields_0001.vtk").size(), cells);
  for (std::size_t k = 0; k < c.probes.size(); ++k) {
    for (const double eta : s.history.column("eta_" + std::to_string(k + 1))) r.worst_eta = std::max(r.worst_eta, std::abs(eta - c.level));
  }
  r.drift = s.mass_drift;
  EXPECT_NEAR(s.time, c.end_time, 1e-9);
  std::printf("uniform stream U = %.3g m/s (%s, x+ %s, %d x %d%s cells, %.3g flow-through times): max |u - U| = %.3g m/s, "
              "max |v| = %.3g m/s, max |eta - level| = %.3g m, volume drift %.3g %%, %d steps, %.3g s\n",
              current, c.three_d() ? "3D" : "2D", c.walls[1] == Wall::outlet ? "outlet" : "pressure-outlet", c.cells[0],
              c.cells[1], c.three_d() ? (" x " + std::to_string(c.cells_z)).c_str() : "",
              c.end_time * current / (c.upper[0] - c.lower[0]), r.worst_u, r.worst_v, r.worst_eta, 100 * r.drift, s.steps,
              s.wall_seconds);
  std::filesystem::remove_all(dir);
  return r;
}

/// Still water with one side (or both) open: the run's largest speed, the probes and the outflow.
inline void check_still_water_open_side(CaseOptions c, bool x_lower, bool x_upper) {
  if (x_lower) c.walls[0] = Wall::pressure_outlet;
  if (x_upper) c.walls[1] = Wall::pressure_outlet;
  ASSERT_TRUE(c.validate().empty()) << c.validate();
  const auto s = run_case(c);
  const auto speed = s.history.column("max_speed");
  const double worst = *std::max_element(speed.begin(), speed.end());
  EXPECT_LT(worst, 1e-6);
  double worst_eta = 0.0;
  for (const double eta : s.history.column("eta_1")) worst_eta = std::max(worst_eta, std::abs(eta - c.level));
  EXPECT_LT(worst_eta, 1e-6);
  const auto out = s.history.column("outflow_volume");
  const double worst_out = std::abs(out.back());
  EXPECT_LT(worst_out, 1e-9);
  EXPECT_LT(s.mass_drift, 0.005);
  std::printf("still water, open side(s) %s%s: max |u| = %.3g m/s, max |eta - level| = %.3g m, outflow %.3g %s, drift %.3g %%, "
              "%d steps, %.3g s\n", x_lower ? "x- " : "", x_upper ? "x+" : "", worst, worst_eta, worst_out,
              c.three_d() ? "m^3" : "m^2 (per metre)", 100 * s.mass_drift,
              s.steps, s.wall_seconds);
}

struct DamBreakOutResult {
  double front_difference = 0.0;  ///< max |front open - front closed| before the front reaches x+, m
  double reached = 0.0;           ///< time the front reaches the x+ side (last cell), s (NaN: never)
  double reached_closed = 0.0;    ///< the same with a wall at x+
  double out_fraction = 0.0;      ///< water out through x+ at the end / initial volume
  double balance = 0.0;           ///< max over the samples of |V0 - V(t) - outflow(t)| / V0
};

/// The dam break towards an open x+ side (air outside: nothing but air beyond), against the
/// same case with a wall at x+ until the front arrives.
inline DamBreakOutResult dam_break_open_side(CaseOptions c, double t_end, bool mass_correction) {
  c.end_time = t_end;
  c.vtk_interval = 0.0;
  c.mass_correction = mass_correction;
  const auto closed = run_case(c);
  c.walls[1] = Wall::pressure_outlet;
  EXPECT_TRUE(c.validate().empty()) << c.validate();
  const auto open = run_case(c);
  DamBreakOutResult r;
  r.reached = std::nan("");
  r.reached_closed = std::nan("");
  const auto tc = closed.history.column("t"), xc = closed.history.column("front_x");
  const auto to = open.history.column("t"), xo = open.history.column("front_x");
  const auto vol = open.history.column("water_volume"), out = open.history.column("outflow_volume");
  const double length = c.upper[0] - c.lower[0], v0 = vol.front();
  for (std::size_t k = 0; k < tc.size() && std::isnan(r.reached_closed); ++k) {
    if (xc[k] >= length - c.dx()) r.reached_closed = tc[k];
  }
  for (std::size_t k = 0; k < to.size(); ++k) {
    if (std::isnan(r.reached) && xo[k] >= length - c.dx()) r.reached = to[k];
    if (std::isnan(r.reached)) {
      const double x = interpolate(tc, xc, to[k]);
      if (!std::isnan(x)) r.front_difference = std::max(r.front_difference, std::abs(xo[k] - x));
    }
    r.balance = std::max(r.balance, std::abs(v0 - vol[k] - out[k]) / v0);
  }
  r.out_fraction = out.back() / v0;
  const double a = c.width;
  std::printf("dam break a/dx = %.0f towards an open x+ side, mass correction %s, to t = %.3g s: front vs a wall at x+ within "
              "%.3g m = %.2f cells until it reaches x+ at t = %.4g s (T = %.3g; with the wall %.4g s); %.3g %% of the water left; "
              "|V0 - V - outflow| / V0 <= %.3g %% (drift with the wall %.3g %%); %d + %d steps, %.3g + %.3g s\n",
              a / c.dx(), mass_correction ? "on" : "off", t_end, r.front_difference, r.front_difference / c.dx(), r.reached,
              r.reached * std::sqrt(2 * c.gravity / a), r.reached_closed, 100 * r.out_fraction, 100 * r.balance,
              100 * closed.mass_drift, closed.steps, open.steps, closed.wall_seconds, open.wall_seconds);
  return r;
}

}  // namespace capsize::cfd::testing
