#include "capsize/models/heave_pitch_roll.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "capsize/core/conventions.hpp"
#include "capsize/core/error.hpp"
#include "capsize/hydrostatics/hydrostatics.hpp"
#include "capsize/hydrostatics/pressure.hpp"

namespace capsize::models {

using hydrostatics::Pose;

VerticalMode parse_vertical_mode(const std::string& name) {
  if (name == "dynamic") return VerticalMode::dynamic;
  if (name == "quasi-static" || name == "quasi_static") return VerticalMode::quasi_static;
  if (name == "frozen") return VerticalMode::frozen;
  throw InputError(fmt::format("unknown heave/pitch mode '{}' (expected dynamic, quasi-static or frozen)", name));
}

std::string to_string(VerticalMode m) {
  switch (m) {
    case VerticalMode::dynamic: return "dynamic";
    case VerticalMode::quasi_static: return "quasi-static";
    case VerticalMode::frozen: return "frozen";
  }
  return "dynamic";
}

std::string HeavePitchRollModel::validate() const {
  if (!mesh || mesh->triangles.empty()) return "no hull mesh";
  if (auto e = load.validate(); !e.empty()) return e;
  if (auto e = wave.validate(); !e.empty()) return e;
  if (!(fluid.density > 0.0) || !(fluid.gravity > 0.0)) return "fluid density and gravity must be > 0";
  if (!(speed >= 0.0) || !std::isfinite(speed)) return fmt::format("speed must be >= 0 m/s (got {})", speed);
  if (!std::isfinite(wave_phase)) return "wave phase must be finite";
  if (!(roll_inertia > 0.0)) return fmt::format("roll inertia I44 must be > 0 kg m^2 (got {})", roll_inertia);
  if (vertical == VerticalMode::dynamic && !(pitch_inertia > 0.0)) {
    return fmt::format("pitch inertia I_yy must be > 0 kg m^2 (got {}): give k_yy", pitch_inertia);
  }
  for (const auto& [name, v] : {std::pair{"heave added mass", heave_added_mass}, std::pair{"pitch added inertia", pitch_added_inertia},
                                std::pair{"heave damping", heave_damping}, std::pair{"pitch damping", pitch_damping}}) {
    if (!(v >= 0.0) || !std::isfinite(v)) return fmt::format("{} must be >= 0 (got {})", name, v);
  }
  for (double v : {heave_pitch_added_mass, pitch_heave_added_mass, heave_pitch_damping, pitch_heave_damping}) {
    if (!std::isfinite(v)) return "heave-pitch coupling coefficients must be finite";
  }
  if (vertical == VerticalMode::dynamic) {
    const double det = (load.mass + heave_added_mass) * (pitch_inertia + pitch_added_inertia) - heave_pitch_added_mass * pitch_heave_added_mass;
    if (!(det > 0.0)) return fmt::format("heave-pitch mass matrix is not positive definite (det {:.4g})", det);
  }
  if (!std::isfinite(alpha) || !std::isfinite(gamma)) return "roll damping alpha and gamma must be finite";
  if (!wave.calm() && !(encounter_frequency() > 0.0)) {
    return fmt::format("encounter frequency omega_e = {:.4g} rad/s <= 0 (the ship overtakes or rides the waves); "
                       "the model needs a positive encounter frequency",
                       encounter_frequency());
  }
  return equilibrium.validate();
}

double HeavePitchRollModel::encounter_frequency() const {
  if (wave.calm()) return 0.0;
  return capsize::encounter_frequency(wave_frequency_from_length(wave.length, fluid.gravity), speed, wave.heading, fluid.gravity);
}

double HeavePitchRollModel::wave_position(double t) const {
  if (wave.calm()) return 0.0;
  const double k = wave.wave_number();
  // k xi_G = k xi_0 - omega_e t: the CG moves along the wave direction at U (d · x) - c.
  return (wave_phase - encounter_frequency() * t) / k;
}

nlohmann::json HeavePitchRollModel::to_json() const {
  nlohmann::json j{{"mass_kg", load.mass},
                   {"cg_m", {load.cg.x(), load.cg.y(), load.cg.z()}},
                   {"speed_m_s", speed},
                   {"heave_added_mass_kg", heave_added_mass},
                   {"pitch_inertia_kg_m2", pitch_inertia},
                   {"pitch_added_inertia_kg_m2", pitch_added_inertia},
                   {"roll_inertia_kg_m2", roll_inertia},
                   {"heave_damping_N_s_per_m", heave_damping},
                   {"pitch_damping_N_m_s", pitch_damping},
                   {"heave_pitch_added_mass_kg_m", heave_pitch_added_mass},
                   {"pitch_heave_added_mass_kg_m", pitch_heave_added_mass},
                   {"heave_pitch_damping_N_s", heave_pitch_damping},
                   {"pitch_heave_damping_N_s", pitch_heave_damping},
                   {"alpha_per_s", alpha},
                   {"gamma_s_per_rad2", gamma},
                   {"vertical_mode", to_string(vertical)},
                   {"mesh_triangles", mesh ? mesh->triangles.size() : 0}};
  if (!wave.calm()) {
    j["wave"] = {{"length_m", wave.length},
                 {"height_m", wave.height},
                 {"heading_deg", rad_to_deg(wave.heading)},
                 {"profile", hydrostatics::to_string(wave.profile)},
                 {"smith_effect", wave.smith},
                 {"phase_deg", rad_to_deg(wave_phase)}};
    j["omega_e_rad_s"] = encounter_frequency();
  }
  return j;
}

namespace {

Pose pose_of(const HeavePitchRollModel& m, double height, double trim, double heel) {
  Pose p;
  p.pivot = m.load.cg;
  p.height = height;
  p.trim = trim;
  p.heel = heel;
  return p;
}

HprForces forces_from(const hydrostatics::Integrals& s, double trim, double weight) {
  HprForces f;
  f.heave = s.force.z() - weight;
  f.pitch = -s.moment.y();
  // Heel axis: the ship's x axis, R_trim e_x = (cos theta, 0, sin theta) in earth axes.
  f.roll = s.moment.x() * std::cos(trim) + s.moment.z() * std::sin(trim);
  return f;
}

}  // namespace

HprForces hull_forces(const HeavePitchRollModel& m, double height, double trim, double heel, double xi) {
  auto w = m.wave;
  w.xi = xi;
  const auto s = hydrostatics::integrate_in_wave(*m.mesh, pose_of(m, height, trim, heel), w, m.fluid.density, m.fluid.gravity, false);
  return forces_from(s, trim, m.load.mass * m.fluid.gravity);
}

FloatingPosition calm_floating_position(const HeavePitchRollModel& m) {
  const auto e = hydrostatics::solve_equilibrium(*m.mesh, m.load, 0.0, m.fluid, m.equilibrium);
  return {e.pose.height, e.pose.trim};
}

std::string HprSimulationOptions::validate() const {
  if (!(duration > 0.0) || !std::isfinite(duration)) return fmt::format("duration must be > 0 s (got {})", duration);
  for (double v : {heave0, trim0, heel0, heel_rate0, heave_rate0, trim_rate0}) {
    if (!std::isfinite(v)) return "initial conditions must be finite";
  }
  if (!(step >= 0.0) || !std::isfinite(step)) return "step must be >= 0 s";
  if (!(output_interval > 0.0)) return "output interval must be > 0 s";
  if (!(capsize_angle > 0.0) || capsize_angle >= 0.5 * kPi) return "capsize angle must lie in (0, 90) deg";
  return {};
}

nlohmann::json LinearPeriods::to_json() const {
  return {{"c33_N_per_m", c33},        {"c35_N", c35},
          {"c55_N_m", c55},            {"gm_m", gm},
          {"gm_l_m", gm_l},            {"heave_period_s", heave_period},
          {"pitch_period_s", pitch_period}, {"heave_mode_trim_per_heave_rad_per_m", heave_mode_trim_per_heave},
          {"pitch_mode_heave_per_trim_m_per_rad", pitch_mode_heave_per_trim}, {"roll_period_s", roll_period}};
}

LinearPeriods linear_periods(const HeavePitchRollModel& m) {
  if (auto e = m.validate(); !e.empty()) throw InputError("3DOF model: " + e);
  const auto fp = calm_floating_position(m);
  const auto h = hydrostatics::hydrostatics_at(*m.mesh, pose_of(m, fp.height, fp.trim, 0.0), m.fluid.density, m.fluid.gravity, m.load.cg.z());
  LinearPeriods p;
  const double rg = m.fluid.density * m.fluid.gravity, w = m.load.mass * m.fluid.gravity;
  const double d = h.lcf - m.load.cg.x();
  p.gm = h.gm.value_or(0.0);
  p.gm_l = h.gm_l.value_or(0.0);
  p.c33 = rg * h.waterplane_area;
  p.c35 = rg * h.waterplane_area * d;
  p.c55 = w * p.gm_l + rg * h.waterplane_area * d * d;
  p.roll_period = p.gm > 0.0 ? 2.0 * kPi * std::sqrt(m.roll_inertia / (w * p.gm)) : 0.0;
  const double m33 = m.load.mass + m.heave_added_mass, m55 = m.pitch_inertia + m.pitch_added_inertia;
  if (!(m55 > 0.0)) return p;
  Eigen::Matrix2d mass, stiffness;
  // The symmetric part of the mass matrix: the antisymmetric forward-speed terms of strip theory
  // (+-U B33 / w^2) do no work and are left out of the undamped periods.
  const double coupling = 0.5 * (m.heave_pitch_added_mass + m.pitch_heave_added_mass);
  mass << m33, coupling, coupling, m55;
  stiffness << p.c33, p.c35, p.c35, p.c55;
  if (!(mass.determinant() > 0.0)) return p;
  const Eigen::Matrix2d a = mass.inverse() * stiffness;
  Eigen::EigenSolver<Eigen::Matrix2d> es(a);
  std::array<double, 2> om2{es.eigenvalues()(0).real(), es.eigenvalues()(1).real()};
  std::array<Eigen::Vector2d, 2> v{es.eigenvectors().col(0).real(), es.eigenvectors().col(1).real()};
  // The heave mode is the one whose eigenvector has the larger heave share (h vs theta L / 2).
  const double half_l = 0.5 * geometry::bounding_box(*m.mesh).extent().x();
  const auto heave_share = [&](const Eigen::Vector2d& e) { return std::abs(e(0)) / (std::abs(e(0)) + half_l * std::abs(e(1))); };
  const int ih = heave_share(v[0]) >= heave_share(v[1]) ? 0 : 1, ip = 1 - ih;
  p.heave_period = om2[ih] > 0.0 ? 2.0 * kPi / std::sqrt(om2[ih]) : 0.0;
  p.pitch_period = om2[ip] > 0.0 ? 2.0 * kPi / std::sqrt(om2[ip]) : 0.0;
  p.heave_mode_trim_per_heave = v[ih](1) / v[ih](0);
  p.pitch_mode_heave_per_trim = v[ip](0) / v[ip](1);
  return p;
}

HprSimulation simulate_heave_pitch_roll(const HeavePitchRollModel& m, const HprSimulationOptions& o) {
  if (auto e = m.validate(); !e.empty()) throw InputError("3DOF model: " + e);
  if (auto e = o.validate(); !e.empty()) throw InputError("3DOF simulation: " + e);
  HprSimulation out;
  out.reference = calm_floating_position(m);
  const double weight = m.load.mass * m.fluid.gravity;
  const double m33 = m.load.mass + m.heave_added_mass, m55 = m.pitch_inertia + m.pitch_added_inertia;
  // Inverse of the heave-pitch mass matrix [[m33, A35], [A53, m55]].
  const double det = m33 * m55 - m.heave_pitch_added_mass * m.pitch_heave_added_mass;
  double i11 = 0.0, i12 = 0.0, i21 = 0.0, i22 = 0.0;
  if (det > 0.0) {
    i11 = m55 / det;
    i12 = -m.heave_pitch_added_mass / det;
    i21 = -m.pitch_heave_added_mass / det;
    i22 = m33 / det;
  }

  // Step: the shortest relevant period over 60, and a whole number of steps per output interval.
  double step = o.step;
  if (!(step > 0.0)) {
    double shortest = std::numeric_limits<double>::infinity();
    const auto lp = linear_periods(m);
    for (double t : {lp.roll_period, m.vertical == VerticalMode::dynamic ? lp.heave_period : 0.0,
                     m.vertical == VerticalMode::dynamic ? lp.pitch_period : 0.0,
                     m.wave.calm() ? 0.0 : 2.0 * kPi / m.encounter_frequency()}) {
      if (t > 0.0) shortest = std::min(shortest, t);
    }
    step = std::isfinite(shortest) ? shortest / 40.0 : 0.01;
  }
  const int per_output = std::max(1, static_cast<int>(std::ceil(o.output_interval / step - 1e-9)));
  step = o.output_interval / per_output;
  out.step = step;

  // Quasi-static: the last balance seeds the next (continuation).
  hydrostatics::Equilibrium last;
  bool have_last = false;
  std::size_t evaluations = 0;
  const auto balance = [&](double t, double heel) {
    auto w = m.wave;
    w.xi = m.wave_position(t);
    last = hydrostatics::solve_equilibrium(*m.mesh, m.load, heel, m.fluid, m.equilibrium, w, have_last ? &last : nullptr);
    have_last = true;
    return last;
  };

  using State = std::array<double, 6>;  // h, theta, phi, h', theta', phi'
  const auto rhs = [&](double t, const State& x) {
    State dx{};
    ++evaluations;
    double roll_moment = 0.0;
    if (m.vertical == VerticalMode::quasi_static) {
      const auto e = balance(t, x[2]);
      roll_moment = forces_from(e.integrals, e.pose.trim, weight).roll;
    } else {
      const auto f = hull_forces(m, x[0], x[1], x[2], m.wave_position(t));
      roll_moment = f.roll;
      if (m.vertical == VerticalMode::dynamic) {
        dx[0] = x[3];
        dx[1] = x[4];
        const double fz = f.heave - m.heave_damping * x[3] - m.heave_pitch_damping * x[4];
        const double my = f.pitch - m.pitch_heave_damping * x[3] - m.pitch_damping * x[4];
        dx[3] = i11 * fz + i12 * my;
        dx[4] = i21 * fz + i22 * my;
      }
    }
    dx[2] = x[5];
    dx[5] = roll_moment / m.roll_inertia - 2.0 * m.alpha * x[5] - m.gamma * x[5] * x[5] * x[5];
    return dx;
  };

  State x{out.reference.height + o.heave0, out.reference.trim + o.trim0, o.heel0, o.heave_rate0, o.trim_rate0, o.heel_rate0};
  if (m.vertical != VerticalMode::dynamic) {
    x[0] = out.reference.height;
    x[1] = out.reference.trim;
    x[3] = x[4] = 0.0;
  }
  const auto record = [&](double t, const State& s) {
    double h = s[0], th = s[1];
    if (m.vertical == VerticalMode::quasi_static) {
      const auto e = balance(t, s[2]);
      h = e.pose.height;
      th = e.pose.trim;
    }
    out.t.push_back(t);
    out.heave.push_back(h - out.reference.height);
    out.trim.push_back(th - out.reference.trim);
    out.heel.push_back(s[2]);
    out.heave_rate.push_back(s[3]);
    out.trim_rate.push_back(s[4]);
    out.heel_rate.push_back(s[5]);
    out.xi.push_back(m.wave_position(t));
  };
  record(0.0, x);
  const auto nsteps = static_cast<long>(std::ceil(o.duration / step - 1e-9));
  for (long i = 0; i < nsteps; ++i) {
    const double t = static_cast<double>(i) * step;
    const State k1 = rhs(t, x);
    State y;
    for (int c = 0; c < 6; ++c) y[c] = x[c] + 0.5 * step * k1[c];
    const State k2 = rhs(t + 0.5 * step, y);
    for (int c = 0; c < 6; ++c) y[c] = x[c] + 0.5 * step * k2[c];
    const State k3 = rhs(t + 0.5 * step, y);
    for (int c = 0; c < 6; ++c) y[c] = x[c] + step * k3[c];
    const State k4 = rhs(t + step, y);
    for (int c = 0; c < 6; ++c) x[c] += step / 6.0 * (k1[c] + 2.0 * k2[c] + 2.0 * k3[c] + k4[c]);
    const double tn = static_cast<double>(i + 1) * step;
    for (int c = 0; c < 6; ++c) {
      if (!std::isfinite(x[c])) {
        throw NumericalError(fmt::format("3DOF simulation: state component {} became non-finite at t = {:.6g} s "
                                         "(step {:.3g} s too large for the hull's stiffness?)",
                                         c, tn, step));
      }
    }
    if (std::abs(x[2]) >= o.capsize_angle) {
      out.capsized = true;
      out.capsize_time = tn;
      record(tn, x);
      break;
    }
    if ((i + 1) % per_output == 0) record(tn, x);
  }
  out.force_evaluations = evaluations;
  return out;
}

nlohmann::json HprSummary::to_json() const {
  return {{"window_s", window},
          {"heave_amplitude_m", heave_amplitude},
          {"trim_amplitude_deg", rad_to_deg(trim_amplitude)},
          {"roll_amplitude_deg", rad_to_deg(roll_amplitude)},
          {"heave_first_harmonic_m", heave_first_harmonic},
          {"trim_first_harmonic_deg", rad_to_deg(trim_first_harmonic)},
          {"roll_half_harmonic_deg", rad_to_deg(roll_half_harmonic)}};
}

namespace {

// Least-squares amplitude of a cos(w t) + b sin(w t) + c over samples.
double harmonic_amplitude(const std::vector<double>& t, const std::vector<double>& y, std::size_t from, double w) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t i = from; i < t.size(); ++i) {
    const Eigen::Vector3d r(std::cos(w * t[i]), std::sin(w * t[i]), 1.0);
    a += r * r.transpose();
    b += r * y[i];
  }
  if (std::abs(a.determinant()) < 1e-300) return 0.0;
  const Eigen::Vector3d c = a.ldlt().solve(b);
  return std::hypot(c(0), c(1));
}

}  // namespace

HprSummary summarize(const HprSimulation& s, double omega_e, int periods) {
  HprSummary r;
  if (s.t.size() < 2) return r;
  const double end = s.t.back();
  r.window = omega_e > 0.0 ? std::min(end, periods * 2.0 * kPi / omega_e) : 0.25 * end;
  std::size_t from = 0;
  while (from < s.t.size() && s.t[from] < end - r.window - 1e-12) ++from;
  const auto half_range = [&](const std::vector<double>& v) {
    const auto [lo, hi] = std::minmax_element(v.begin() + static_cast<long>(from), v.end());
    return 0.5 * (*hi - *lo);
  };
  r.heave_amplitude = half_range(s.heave);
  r.trim_amplitude = half_range(s.trim);
  for (std::size_t i = from; i < s.t.size(); ++i) r.roll_amplitude = std::max(r.roll_amplitude, std::abs(s.heel[i]));
  if (omega_e > 0.0) {
    r.heave_first_harmonic = harmonic_amplitude(s.t, s.heave, from, omega_e);
    r.trim_first_harmonic = harmonic_amplitude(s.t, s.trim, from, omega_e);
    r.roll_half_harmonic = harmonic_amplitude(s.t, s.heel, from, 0.5 * omega_e);
  }
  return r;
}

}  // namespace capsize::models
