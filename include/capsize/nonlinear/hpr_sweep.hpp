// Poincare-map continuation of the 3DOF heave-pitch-roll model (models/heave_pitch_roll.hpp) over
// Fr (Sec. 2.6.1, as nonlinear::poincare_sweep does for the 1DOF Eq. 2.49): Fr is stepped up and/or
// down, each run starting from the previous run's end state (heave, trim, roll and their rates),
// which lies on the same Poincare section because every run is a whole number of encounter
// periods long and starts at the same wave phase. A run lasts at least `min_periods` encounter
// periods and then continues two periods at a time until the roll section points two periods
// apart agree (|dphi, dphi'/omega_phi| <= tolerance |phi, phi'/omega_phi| + 1e-10 rad: zone-1
// parametric roll has period 2 T_e; heave and pitch are forced at T_e and damped) or
// `max_periods` is reached. Amplitude: max |phi| over the last two periods; stable = converged
// and not capsized (a converged attractor of the map is stable); a capsized run restarts the
// next Fr from `initial_roll` with heave and pitch at rest.
// Units: angles [rad] inside, amplitude_deg [deg] in the points; Fr [-].
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "capsize/core/progress.hpp"
#include "capsize/models/heave_pitch_roll.hpp"
#include "capsize/nonlinear/roll_response.hpp"

namespace capsize::nonlinear {

struct HprSweepOptions {
  bool up = true, down = true;
  double initial_roll = 0.5236;    ///< first run (and after a capsize) [rad] (INSEAN: 30 deg)
  double perturbation = 1.745e-3;  ///< a run from an (almost) upright state starts from at least this roll [rad]
  int min_periods = 100;
  int max_periods = 400;
  int steps_per_period = 40;       ///< RK4 steps per encounter period
  double tolerance = 1e-4;
  double capsize_angle = 1.2;      ///< [rad]
  ProgressCallback progress;
  std::string validate() const;
};

/// `model_at(fr)` builds the model at each Fr (it must have a wave and omega_e > 0). Returns the
/// points in the order run (the up pass, then the down pass), method "poincare".
std::vector<ResponsePoint> hpr_poincare_sweep(const std::function<models::HeavePitchRollModel(double)>& model_at,
                                              const std::vector<double>& froude_numbers, const HprSweepOptions& options);

}  // namespace capsize::nonlinear
