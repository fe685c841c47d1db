#include "capsize/models/heave_pitch_roll_setup.hpp"

#include <cmath>

#include <fmt/format.h>

#include "capsize/core/conventions.hpp"
#include "capsize/core/error.hpp"
#include "capsize/geometry/hull_spec.hpp"
#include "capsize/hydrostatics/ship_hull.hpp"

namespace capsize::models {

VerticalCoefficients parse_vertical_coefficients(const std::string& name) {
  if (name == "strip") return VerticalCoefficients::strip;
  if (name == "assumed") return VerticalCoefficients::assumed;
  throw InputError(fmt::format("unknown heave/pitch coefficients '{}' (expected strip or assumed)", name));
}

std::string to_string(VerticalCoefficients c) { return c == VerticalCoefficients::strip ? "strip" : "assumed"; }

std::string HprShipOptions::validate() const {
  if (!(froude >= 0.0) || !std::isfinite(froude)) return fmt::format("Fr must be >= 0 (got {})", froude);
  if (!(wave_length >= 0.0) || !(wave_height >= 0.0)) return "wave length and height must be >= 0 m";
  if (!(heave_damping_ratio >= 0.0) || !(pitch_damping_ratio >= 0.0)) return "damping ratios must be >= 0";
  if (kxx && !(*kxx > 0.0)) return "k_xx must be > 0 m";
  if (kyy && !(*kyy > 0.0)) return "k_yy must be > 0 m";
  if (omega_phi && !(*omega_phi > 0.0)) return "omega_phi must be > 0 rad/s";
  if (heave_added_mass && !(*heave_added_mass >= 0.0)) return "heave added mass must be >= 0 kg";
  if (pitch_added_inertia && !(*pitch_added_inertia >= 0.0)) return "pitch added inertia must be >= 0 kg m^2";
  if (strip_stations < 4 || radiation_stations < 4) return "strip stations must be >= 4";
  if (radiation_points < 4) return "radiation offsets per section must be >= 4";
  if (radiation_frequency && !(*radiation_frequency > 0.0)) return "radiation frequency must be > 0 rad/s";
  if (hull_stations < 0 || hull_waterlines < 0) return "hull stations and waterlines must be >= 0";
  return {};
}

HprSetup hpr_model_from_ship(const ship::Ship& s, const HprShipOptions& o) {
  if (auto e = o.validate(); !e.empty()) throw InputError("3DOF model: " + e);
  auto hull = hydrostatics::ship_hull(s, o.loading);
  const auto& lc = s.loading(o.loading);
  if (o.hull_stations > 0 || o.hull_waterlines > 0) {
    auto spec = geometry::read_hull_spec(s.document["hull"], s.file);
    if (spec.generator.empty()) throw InputError(fmt::format("{}: the hull resolution can only be changed for a generator hull", s.file));
    if (o.hull_stations > 0) spec.stations = o.hull_stations;
    if (o.hull_waterlines > 0) spec.waterlines = o.hull_waterlines;
    const auto& p = s.particulars;
    hull.mesh = geometry::build_hull(spec, p.length, p.beam, p.depth, p.draft);
    if (hull.kg_from_gm) hull.load.cg.z() = hydrostatics::kg_for_gm(hull.mesh, hull.load.mass, hull.load.cg.x(), lc.gm, hull.fluid);
  }
  HprSetup r;
  r.loading = hull.loading;
  r.length = s.particulars.length;
  auto& m = r.model;
  m.mesh = std::make_shared<const geometry::Mesh>(hull.mesh);
  m.load = hull.load;
  m.fluid = hull.fluid;
  m.vertical = o.vertical;
  m.speed = speed_from_froude(o.froude, s.particulars.length, m.fluid.gravity);
  if (o.wave_height > 0.0) {
    m.wave.length = o.wave_length > 0.0 ? o.wave_length : s.particulars.length;
    m.wave.height = o.wave_height;
    m.wave.heading = o.heading;
    m.wave.smith = o.smith;
    m.wave.profile = o.profile;
  }
  m.wave_phase = o.wave_phase;
  const double kxx = o.kxx.value_or(lc.kxx), kyy = o.kyy.value_or(lc.kyy);
  const double mass = m.load.mass;
  if (o.omega_phi) {
    if (!(lc.gm > 0.0)) throw InputError(fmt::format("{}: --omega-phi needs the loading condition's GM", s.file));
    m.roll_inertia = mass * m.fluid.gravity * lc.gm / (*o.omega_phi * *o.omega_phi);
  } else {
    if (!(kxx > 0.0)) throw InputError(fmt::format("{}: loading condition '{}' has no kxx; give k_xx or omega_phi", s.file, lc.name));
    m.roll_inertia = mass * kxx * kxx;
  }
  if (kyy > 0.0) {
    m.pitch_inertia = mass * kyy * kyy;
  } else if (o.vertical == VerticalMode::dynamic) {
    throw InputError(fmt::format("{}: loading condition '{}' has no kyy; the dynamic heave-pitch model needs k_yy", s.file, lc.name));
  }
  r.strip = lewis_added_mass(*m.mesh, m.load, m.fluid, o.strip_stations);
  m.heave_added_mass = o.heave_added_mass.value_or(r.strip.heave);
  m.pitch_added_inertia = o.pitch_added_inertia.value_or(r.strip.pitch);
  m.alpha = o.alpha;
  m.gamma = o.gamma;
  r.periods = linear_periods(m);
  // Heave and pitch coefficients matter only in the dynamic mode; the others keep the simple ones.
  r.coefficients = o.vertical == VerticalMode::dynamic ? o.coefficients : VerticalCoefficients::assumed;
  if (auto e = m.validate(); !e.empty()) throw InputError("3DOF model: " + e);
  if (r.coefficients == VerticalCoefficients::assumed) {
    m.heave_damping = 2.0 * o.heave_damping_ratio * std::sqrt(r.periods.c33 * (mass + m.heave_added_mass));
    m.pitch_damping = 2.0 * o.pitch_damping_ratio * std::sqrt(std::max(r.periods.c55, 0.0) * (m.pitch_inertia + m.pitch_added_inertia));
  } else {
    const auto sections = strip_sections(*m.mesh, m.load, m.fluid, o.radiation_stations, o.radiation_points);
    const auto apply = [&] {
      m.heave_added_mass = o.heave_added_mass.value_or(r.heave_row.a33);
      m.heave_pitch_added_mass = r.heave_row.a35;
      m.heave_damping = r.heave_row.b33;
      m.heave_pitch_damping = r.heave_row.b35;
      m.pitch_heave_added_mass = r.pitch_row.a53;
      m.pitch_added_inertia = o.pitch_added_inertia.value_or(r.pitch_row.a55);
      m.pitch_heave_damping = r.pitch_row.b53;
      m.pitch_damping = r.pitch_row.b55;
    };
    const double fixed = o.radiation_frequency.value_or(m.wave.calm() ? 0.0 : m.encounter_frequency());
    if (fixed > 0.0) {
      r.heave_row = r.pitch_row = strip_radiation(sections, fixed, m.speed);
      apply();
    } else {
      // Calm water: each row at its own natural frequency (fixed point of the linear eigenproblem).
      if (!(r.periods.heave_period > 0.0) || !(r.periods.pitch_period > 0.0)) {
        throw InputError(fmt::format("{}: no heave/pitch natural period to evaluate the strip theory at; give a radiation frequency", s.file));
      }
      double wz = 2.0 * kPi / r.periods.heave_period, wt = 2.0 * kPi / r.periods.pitch_period;
      for (int it = 0; it < 30; ++it) {
        r.heave_row = strip_radiation(sections, wz, m.speed);
        r.pitch_row = strip_radiation(sections, wt, m.speed);
        apply();
        r.periods = linear_periods(m);
        if (!(r.periods.heave_period > 0.0) || !(r.periods.pitch_period > 0.0)) {
          throw NumericalError("3DOF model: the strip-theory natural-frequency iteration lost the heave or pitch mode");
        }
        const double nz = 2.0 * kPi / r.periods.heave_period, nt = 2.0 * kPi / r.periods.pitch_period;
        const bool done = std::abs(nz - wz) < 1e-4 * wz && std::abs(nt - wt) < 1e-4 * wt;
        wz = nz;
        wt = nt;
        if (done) break;
      }
    }
  }
  r.periods = linear_periods(m);
  if (auto e = m.validate(); !e.empty()) throw InputError("3DOF model: " + e);
  return r;
}

nlohmann::json HprSetup::to_json() const {
  nlohmann::json j{{"model", model.to_json()}, {"strip_added_mass", strip.to_json()}, {"linear_periods", periods.to_json()},
                   {"length_m", length}, {"loading", loading}, {"vertical_coefficients", to_string(coefficients)}};
  if (coefficients == VerticalCoefficients::strip) j["strip_radiation"] = {{"heave_row", heave_row.to_json()}, {"pitch_row", pitch_row.to_json()}};
  return j;
}

}  // namespace capsize::models
