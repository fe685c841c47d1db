// Ikeda's roll damping for a broaching model's ship (models/broaching_roll_damping.hpp).
#include "capsize/models/broaching_roll_damping.hpp"

#include <cmath>
#include <vector>

#include "capsize/core/conventions.hpp"
#include "capsize/hydrostatics/hydrostatics.hpp"
#include "capsize/hydrostatics/ship_hull.hpp"

namespace capsize::models {

IkedaDampingReport ikeda_broaching_damping(const BroachingModel& m, const ship::Ship& ship, const std::string& loading,
                                           const IkedaDampingOptions& a) {
  const auto& p = ship.particulars;
  IkedaDampingReport r;
  auto& h = r.hull;
  h.length = p.length;
  h.beam = p.beam;
  h.draft = p.draft;
  h.block_coefficient = p.block_coefficient;
  h.rho = m.rho;
  h.gravity = m.gravity;
  h.viscosity = ship.environment.water_viscosity;
  h.bilge_keel_length = a.bilge_keel_length;
  h.bilge_keel_breadth = a.bilge_keel_breadth;
  const auto& lc = ship.loading(loading);
  double kg = lc.kg;
  r.kg_source = "loading condition";
  if (a.midship_coefficient > 0.0) {
    h.midship_coefficient = a.midship_coefficient;
    r.midship_source = "given";
  }
  if (h.midship_coefficient <= 0.0 || kg <= 0.0) {
    const auto sh = hydrostatics::ship_hull(ship, loading);  // InputError when the ship has no hull
    const auto eq = hydrostatics::solve_equilibrium(sh.mesh, sh.load, 0.0, sh.fluid);
    if (h.midship_coefficient <= 0.0) {
      h.midship_coefficient = hydrostatics::sectional_area(sh.mesh, eq.pose, 0.0) / (p.beam * eq.keel_depth_midship());
      r.midship_source = "hull mesh midship section";
    }
    if (kg <= 0.0) {
      kg = sh.load.cg.z();
      r.kg_source = "KM of the hull mesh - GM";
    }
  }
  h.og = p.draft - kg;
  const double inertia = m.ixx + m.jxx;
  const double omega = std::sqrt(m.mass * m.gravity * m.restoring.gm / inertia);
  const double speed = m.speed(a.froude);
  r.at_amplitude = hydro::ikeda_roll_damping(h, omega, deg_to_rad(a.roll_amplitude_deg), speed);
  std::vector<double> amps;
  for (double d = 5.0; d <= 25.0 + 1e-9; d += 5.0) amps.push_back(deg_to_rad(d));
  r.fit = hydro::fit_roll_damping(h, omega, speed, inertia, amps);
  return r;
}

}  // namespace capsize::models
