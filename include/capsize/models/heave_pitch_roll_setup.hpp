// The 3DOF heave-pitch-roll model (heave_pitch_roll.hpp) of a ship file with a hull: mass, CG
// and radii of gyration from a loading condition, the wave from lambda and H (or Ak), speed from
// Fr, roll damping alpha, gamma as in the 1DOF model (e.g. Table 6-5) and I44 = m k_xx^2 (added
// inertia neglected, Sec. 6.3.2.1) or m g GM / omega_phi^2 when omega_phi is given.
// Heave and pitch added mass and damping (the thesis gives neither), two choices:
//  - strip (default): frequency-dependent strip theory (models/strip_radiation.hpp: Frank close-
//    fit sections, STF integrals with the couplings), all at the encounter frequency in waves; in
//    calm water the heave row (A33, A35, B33, B35) at the heave natural frequency and the pitch row
//    at the pitch natural frequency, found by fixed-point iteration on the linear eigenproblem;
//    or every row at `radiation_frequency` when given.
//  - assumed: Lewis infinite-frequency added masses, no couplings, damping as fractions of
//    critical damping of the uncoupled linear modes (default 0.2, an assumption).
// A given heave_added_mass / pitch_added_inertia replaces A33 / A55 in either.
// Units: SI; heading [rad].
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "capsize/models/heave_pitch_roll.hpp"
#include "capsize/models/strip_radiation.hpp"
#include "capsize/ship/ship.hpp"

namespace capsize::models {

enum class VerticalCoefficients { strip, assumed };
VerticalCoefficients parse_vertical_coefficients(const std::string& name);  ///< strip | assumed
std::string to_string(VerticalCoefficients c);

struct HprShipOptions {
  std::string loading;                ///< loading condition (default: the first)
  double froude = 0.0;                ///< Fr = U / sqrt(g L)
  double wave_length = 0.0;           ///< lambda [m]; 0: L (calm water when wave_height = 0)
  double wave_height = 0.0;           ///< H [m]
  double heading = 0.0;               ///< [rad], 0 head seas, pi following seas
  double wave_phase = 0.0;            ///< k xi_G at t = 0 [rad]
  bool smith = true;                  ///< incident-wave dynamic pressure (Froude-Krylov); false: hydrostatic head only
  hydrostatics::WaveProfile profile = hydrostatics::WaveProfile::airy;
  std::optional<double> kxx, kyy;     ///< override the loading condition [m]
  std::optional<double> omega_phi;    ///< natural roll frequency [rad/s]: I44 = m g GM / omega_phi^2
  std::optional<double> heave_added_mass, pitch_added_inertia;  ///< override the Lewis estimate [kg], [kg m^2]
  double heave_damping_ratio = 0.2;   ///< B33 = 2 zeta sqrt(C33 (m + A33))
  double pitch_damping_ratio = 0.2;   ///< B55 = 2 zeta sqrt(C55 (I_yy + A55))
  double alpha = 0.0, gamma = 0.0;    ///< roll damping [1/s], [s/rad^2]
  VerticalMode vertical = VerticalMode::dynamic;
  int strip_stations = 60;            ///< Lewis added mass (assumed coefficients)
  VerticalCoefficients coefficients = VerticalCoefficients::strip;
  std::optional<double> radiation_frequency;  ///< [rad/s]; default: omega_e in waves, natural in calm
  int radiation_stations = 30;        ///< strip-theory stations
  int radiation_points = 25;          ///< offsets per half section (panels + 1); 13 rounds a hard chine (B33 +11 %)
  int hull_stations = 0, hull_waterlines = 0;  ///< > 0: rebuild a generator hull at this resolution (speed)
  std::string validate() const;
};

struct HprSetup {
  HeavePitchRollModel model;
  StripAddedMass strip;     ///< the Lewis estimate (computed even when overridden, for the record)
  VerticalCoefficients coefficients = VerticalCoefficients::strip;
  StripRadiation heave_row, pitch_row;  ///< strip theory (coefficients == strip): rows 3 and 5 from these
  LinearPeriods periods;    ///< with the model's added masses
  double length = 0.0;      ///< L [m]
  std::string loading;
  nlohmann::json to_json() const;
};

/// Throws InputError when the ship has no hull, no k_xx (and no omega_phi) or no k_yy in the
/// dynamic mode.
HprSetup hpr_model_from_ship(const ship::Ship& ship, const HprShipOptions& options);

}  // namespace capsize::models
