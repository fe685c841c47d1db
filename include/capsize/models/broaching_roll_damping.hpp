// Ikeda's roll damping (hydro/roll_damping.hpp) for a broaching model's ship: at the natural roll
// frequency omega_phi = sqrt(m g GM / (I_xx + J_xx)) and the speed of a nominal Fr, fitted to the
// model's alpha, gamma (phi'' + 2 alpha phi' + gamma phi'^3 + ...) over 5..25 deg. C_m (midship
// section area / (B d)) and KG come from the hull mesh unless given. Used by `capsize broaching
// estimate` and by a model file's `roll.damping_estimate` (the damping source instead of
// damping_alpha / damping_gamma).
// Units: m, rad, s; options in degrees where named _deg.
#pragma once

#include <string>

#include "capsize/hydro/roll_damping.hpp"
#include "capsize/models/broaching4dof.hpp"
#include "capsize/ship/ship.hpp"

namespace capsize::models {

struct IkedaDampingOptions {
  double froude = 0.3;               ///< nominal Fr of the speed the damping is estimated at
  double roll_amplitude_deg = 10.0;  ///< amplitude of the component table (at_amplitude)
  double midship_coefficient = 0.0;  ///< C_m; 0: from the hull mesh
  double bilge_keel_length = 0.0;    ///< each side [m]; 0: none
  double bilge_keel_breadth = 0.0;   ///< [m]
};

struct IkedaDampingReport {
  hydro::RollDampingHull hull;
  hydro::RollDampingEstimate at_amplitude;
  hydro::RollDampingFit fit;  ///< alpha, gamma and warnings (parameters outside the method's range)
  std::string midship_source, kg_source;
};

/// `model` needs mass, I_xx, J_xx, GM, rho, g and the length for the speed; the ship file gives
/// the particulars (and the hull when C_m or KG must be measured: InputError without one).
IkedaDampingReport ikeda_broaching_damping(const BroachingModel& model, const ship::Ship& ship, const std::string& loading,
                                           const IkedaDampingOptions& options);

}  // namespace capsize::models
