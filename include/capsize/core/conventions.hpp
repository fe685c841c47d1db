// The quantities every module shares, defined once (docs/conventions.md).
//
// Units are SI: m, s, kg, N, rad. Degrees appear only at the user interface.
// Wave heading mu: 0 = head seas, pi = following seas (as Eq. 2.47 of the thesis).
// Froude number Fr = U / sqrt(g L).
// Encounter frequency omega_e = omega + (omega^2 / g) U cos(mu)  (Eq. 2.47, 4.1; deep water).
#pragma once

#include <limits>

namespace capsize {

/// Standard gravity used unless a file says otherwise [m/s^2]. The thesis uses 9.81.
inline constexpr double kDefaultGravity = 9.81;
/// Fresh water (towing tanks) density at about 15 C [kg/m^3].
inline constexpr double kFreshWaterDensity = 999.1;
/// Sea water density [kg/m^3].
inline constexpr double kSeaWaterDensity = 1025.0;
/// Kinematic viscosity of fresh water at 15 C [m^2/s].
inline constexpr double kFreshWaterViscosity = 1.14e-6;

inline constexpr double kPi = 3.14159265358979323846;
/// A result that is not defined for the input (written as null in JSON: io/json_number.hpp).
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

/// Fluid and gravity of a case.
struct Environment {
  double gravity = kDefaultGravity;          ///< [m/s^2]
  double water_density = kFreshWaterDensity; ///< [kg/m^3]
  double water_viscosity = kFreshWaterViscosity;  ///< kinematic [m^2/s]
  double air_density = 1.205;                ///< [kg/m^3]
};

/// Fr = U / sqrt(g L). U [m/s], L [m].
double froude_number(double speed, double length, double gravity = kDefaultGravity);

/// U = Fr sqrt(g L) [m/s].
double speed_from_froude(double froude, double length, double gravity = kDefaultGravity);

/// Wave number k [rad/m] of a linear wave of circular frequency omega [rad/s] in water of
/// depth h [m] (h <= 0 or infinite: deep water, k = omega^2/g). Finite depth solves
/// omega^2 = g k tanh(k h) by Newton iteration.
double wave_number(double omega, double gravity = kDefaultGravity, double depth = 0.0);

/// Circular frequency [rad/s] of a linear wave of length lambda [m] (finite depth as above).
double wave_frequency_from_length(double wavelength, double gravity = kDefaultGravity, double depth = 0.0);

/// omega_e = omega + k U cos(mu) with the deep-water k = omega^2/g (Eq. 2.47, 4.1).
/// mu = 0 head seas, mu = pi following seas. Negative in following seas when the ship
/// overtakes the waves; callers that need a period use |omega_e|.
double encounter_frequency(double omega, double speed, double heading, double gravity = kDefaultGravity);

}  // namespace capsize
