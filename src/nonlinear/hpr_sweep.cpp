#include "capsize/nonlinear/hpr_sweep.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "capsize/core/conventions.hpp"
#include "capsize/core/error.hpp"

namespace capsize::nonlinear {

std::string HprSweepOptions::validate() const {
  if (!up && !down) return "no direction (up, down or both)";
  if (!(initial_roll > 0.0) || !(perturbation > 0.0)) return "initial roll and perturbation must be > 0 rad";
  if (min_periods < 2 || max_periods < min_periods) return fmt::format("need 2 <= min periods ({}) <= max periods ({})", min_periods, max_periods);
  if (steps_per_period < 8) return fmt::format("steps per period must be >= 8 (got {})", steps_per_period);
  if (!(tolerance > 0.0)) return "tolerance must be > 0";
  if (!(capsize_angle > initial_roll) || capsize_angle >= 0.5 * kPi) return "capsize angle must lie between the initial roll and 90 deg";
  return {};
}

namespace {

struct State {
  double heave = 0.0, trim = 0.0, heel = 0.0, heave_rate = 0.0, trim_rate = 0.0, heel_rate = 0.0;
};

State end_state(const models::HprSimulation& s) {
  const std::size_t i = s.t.size() - 1;
  return {s.heave[i], s.trim[i], s.heel[i], s.heave_rate[i], s.trim_rate[i], s.heel_rate[i]};
}

}  // namespace

std::vector<ResponsePoint> hpr_poincare_sweep(const std::function<models::HeavePitchRollModel(double)>& model_at,
                                              const std::vector<double>& frs, const HprSweepOptions& o) {
  if (const auto e = o.validate(); !e.empty()) throw InputError("3DOF sweep: " + e);
  if (frs.empty()) throw InputError("3DOF sweep: no Froude number");
  std::vector<ResponsePoint> out;
  const std::size_t total = frs.size() * static_cast<std::size_t>((o.up ? 1 : 0) + (o.down ? 1 : 0));
  constexpr int samples_per_period = 20;
  for (int pass = 0; pass < 2; ++pass) {
    const bool up = pass == 0;
    if ((up && !o.up) || (!up && !o.down)) continue;
    std::vector<double> order = frs;
    if (!up) std::reverse(order.begin(), order.end());
    State x{0.0, 0.0, o.initial_roll, 0.0, 0.0, 0.0};
    for (const double fr : order) {
      const auto m = model_at(fr);
      const double we = m.encounter_frequency();
      if (!(we > 0.0)) throw InputError(fmt::format("3DOF sweep: Fr {} has no positive encounter frequency (calm water?)", fr));
      const auto lp = models::linear_periods(m);
      const double wphi = lp.roll_period > 0.0 ? 2.0 * kPi / lp.roll_period : we / 2.0;
      if (std::abs(x.heel) < o.perturbation && std::abs(x.heel_rate) < o.perturbation * wphi) {
        x.heel = o.perturbation;
        x.heel_rate = 0.0;
      }
      const double period = 2.0 * kPi / we;
      ResponsePoint pt{fr, 0.0, up ? "up" : "down", true, "poincare", false, false, we, 0.0, 0};
      models::HprSimulationOptions so;
      so.step = period / o.steps_per_period;
      so.output_interval = period / samples_per_period;
      so.capsize_angle = o.capsize_angle;
      double amplitude = 0.0;
      int periods = 0, chunk = o.min_periods;
      while (periods < o.max_periods) {
        chunk = std::min(chunk, o.max_periods - periods);
        so.duration = chunk * period;
        so.heave0 = x.heave;
        so.trim0 = x.trim;
        so.heel0 = x.heel;
        so.heave_rate0 = x.heave_rate;
        so.trim_rate0 = x.trim_rate;
        so.heel_rate0 = x.heel_rate;
        const auto sim = models::simulate_heave_pitch_roll(m, so);
        if (sim.capsized) {
          pt.capsized = true;
          periods += static_cast<int>(std::ceil(sim.capsize_time / period));
          break;
        }
        periods += chunk;
        const std::size_t n = sim.t.size(), back = 2 * samples_per_period;
        amplitude = 0.0;
        for (std::size_t i = n > back ? n - 1 - back : 0; i < n; ++i) amplitude = std::max(amplitude, std::abs(sim.heel[i]));
        x = end_state(sim);
        if (n > back) {
          const std::size_t i = n - 1 - back;  // the section point two periods before the end
          const double d = std::hypot(x.heel - sim.heel[i], (x.heel_rate - sim.heel_rate[i]) / wphi);
          if (d <= o.tolerance * std::hypot(x.heel, x.heel_rate / wphi) + 1e-10) {
            pt.converged = true;
            break;
          }
        }
        chunk = 2;
      }
      pt.periods = periods;
      if (pt.capsized) {
        pt.amplitude_deg = rad_to_deg(o.capsize_angle);
        pt.stable = false;
        x = State{0.0, 0.0, o.initial_roll, 0.0, 0.0, 0.0};
      } else {
        pt.amplitude_deg = rad_to_deg(amplitude);
        pt.stable = pt.converged;
      }
      out.push_back(pt);
      report_progress(o.progress, out.size(), total);
    }
  }
  return out;
}

}  // namespace capsize::nonlinear
