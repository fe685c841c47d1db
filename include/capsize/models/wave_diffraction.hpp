// Diffraction part of the wave sway force, yaw and roll moments of the 4DOF broaching model
// (Y_W, N_W, K_W of Eq. 2.61-2.63; the FK & D term of Eq. 2.21-2.22, §2.2.3) by slender-body
// theory at low encounter frequency: the hull held in the wave feels, on each section, the
// rate of change of the cross-flow momentum of the wave's lateral particle velocity v_w.
//
// With D/Dt = d/dt - U d/dx in ship axes (x forward, the water passing aft at U), the
// sectional force of the disturbance flow is f_D = D/Dt (m22(x) v_w); since the section's
// time derivative minus the convective one is the earth-fixed one,
//   f_D(x) = m22(x) a_w(x) - U m22'(x) v_w(x),
// a_w the wave's lateral particle acceleration. Integrated over the hull (the m22' term over
// the hull and its bow, not behind the stern: the flow leaves the stern smoothly, which gives
// the slender-body lift U m22(AP) v_w(AP); Newman 1977, Marine Hydrodynamics ch. 7, the same
// term that gives Y_v = -U m22(AP) for a drifting hull):
//   Y_D = ∫ m22 a_w dx - U ∫ m22' v_w dx,  N_D = ∫ x f_D dx,  K_D = -∫ l(x) f_D dx.
// This is the low-encounter-frequency diffraction of Umeda's broaching model (Umeda 1999,
// JMST 4:16-26; Umeda, Hashimoto & Matsuda 2003, JMST 7:145-155, whose Eq. 2.60-2.63 the
// thesis's NDA uses, §8.7): Y_D = zeta_a omega omega_e sin psi ∫ m22 e^{-kd/2} sin k(xi_G + x
// cos psi) dx plus the stern term, the same integral before the integration by parts.
// The thesis itself does not state the sway/yaw/roll wave-force model of its NDA (§8.7: "wave
// induced forces are estimated from CFD, potential theory and EFD captive model"; Fig. 8-25…8-27
// vary only the surge force); see docs/validation/broaching.md.
//
// Wave: zeta = -a cos(k xi), deep water, omega^2 = g k; heading psi from the wave direction,
// so the wave direction in body axes is (cos psi, -sin psi) and a section at x (from the CG)
// sits at xi = xi_G + x cos psi. Lateral particle velocity and acceleration, attenuated at the
// section's mean depth d/2 as Umeda's e^{-k d/2}:
//   v_w = a omega e^{-kd/2} sin psi cos(k xi),  a_w = a omega^2 e^{-kd/2} sin psi sin(k xi).
// m22(x): the Lewis-form sway added mass of the section at zero frequency (rigid free
// surface: the double body moving sideways), m22 = rho pi/2 M^2 ((1 - a1)^2 + 3 a3^2),
// M = B / (2 (1 + a1 + a3)) (Lewis 1929; Landweber & Macagno 1957); sections outside the
// Lewis family take the ellipse/plate value rho pi d^2 / 2. Roll lever l(x): the depth below
// the CG of the centre of the section's lateral added-mass pressure, taken at 4 d / (3 pi)
// below the waterline (the centroid of a plate's sqrt(d^2 - z^2) cross-flow pressure).
// Surge is unchanged (X_D = 0: no longitudinal cross-flow term in slender-body theory).
// Units: m, kg, N, N m, rad.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "capsize/hydro/wave_force.hpp"
#include "capsize/ship/ship.hpp"

namespace capsize::models {

/// Lewis-form 2D sway added mass at zero frequency (double body) [kg/m]; `fallback` set when
/// the section is outside the Lewis family and rho pi draft^2 / 2 is returned.
double lewis_section_sway_added_mass(double beam, double draft, double area, double density, bool* fallback = nullptr);

/// One strip of the hull at its upright calm-water position.
struct SwayStrip {
  double x = 0.0;       ///< station from the CG, + forward [m]
  double length = 0.0;  ///< strip length [m]
  double beam = 0.0;    ///< waterline breadth [m]
  double draft = 0.0;   ///< [m]
  double area = 0.0;    ///< immersed sectional area [m^2]
  double m22 = 0.0;     ///< sway added mass per length [kg/m]
  double lever = 0.0;   ///< depth of the lateral force below the CG [m]
};

struct SwayStrips {
  std::vector<SwayStrip> strips;  ///< aft to forward, equal lengths, only immersed ones
  double x_aft = 0.0;             ///< aft end of the first strip from the CG [m]
  double x_fwd = 0.0;             ///< forward end of the last strip [m]
  double density = 0.0;
  int fallbacks = 0;
  double total_m22() const;       ///< ∫ m22 dx [kg]
};

/// Strips of the ship file's hull (loading condition `loading`), `stations` equal strips.
SwayStrips hull_sway_strips(const ship::Ship& ship, const std::string& loading, int stations = 60);

/// Diffraction forces at (xi [m], psi [rad]) for the wave (lambda, H) [m]: the part that does not
/// depend on the speed (∫ m22 a_w) and the part per unit surge speed (-∫ m22' v_w) [N, N m per m/s].
struct DiffractionParts {
  hydro::WaveLoad at_rest, per_speed;
};
DiffractionParts slender_body_diffraction(const SwayStrips& s, double wavelength, double height, double gravity,
                                          double xi, double psi);

/// `base` (e.g. the hull Froude-Krylov table) plus the diffraction tabulated on xi_points over
/// the wave x headings every heading_step_deg (must divide 180) over [-180, 180].
std::shared_ptr<const hydro::WaveForce> with_slender_body_diffraction(std::shared_ptr<const hydro::WaveForce> base,
                                                                      const SwayStrips& strips, double gravity,
                                                                      int xi_points, double heading_step_deg);

}  // namespace capsize::models
