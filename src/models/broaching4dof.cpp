#include "capsize/models/broaching4dof.hpp"

#include <algorithm>
#include <cmath>

#include <boost/math/tools/roots.hpp>
#include <fmt/format.h>

#include "capsize/core/conventions.hpp"
#include "capsize/core/error.hpp"

namespace capsize::models {

double wrap_angle(double a) {
  if (a >= -kPi && a < kPi) return a;
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a - kPi;
}

double Resistance::force(double u, double length, double rho, double gravity) const {
  return force_at(u, 1.0 / std::sqrt(gravity * length), rho);
}

double Resistance::force_at(double u, double inv_sqrt_gl, double rho) const {
  if (kind == Kind::polynomial) return (polynomial[0] + (polynomial[1] + polynomial[2] * u) * u) * u;
  const double au = std::abs(u);
  const double fr = au * inv_sqrt_gl;
  double c;
  if (fr <= froude.front()) {
    c = ct.front();
  } else if (fr >= froude.back()) {
    c = ct.back();
  } else {
    const auto it = std::upper_bound(froude.begin(), froude.end(), fr);
    const auto i = static_cast<std::size_t>(it - froude.begin());
    const double w = (fr - froude[i - 1]) / (froude[i] - froude[i - 1]);
    c = (1.0 - w) * ct[i - 1] + w * ct[i];
  }
  return 0.5 * rho * wetted_area * c * u * au;
}

double Resistance::derivative(double u, double length, double rho, double gravity) const {
  const double h = 1e-5 * std::max(1.0, std::abs(u));
  return (force(u + h, length, rho, gravity) - force(u - h, length, rho, gravity)) / (2.0 * h);
}

double Restoring::arm(double phi) const {
  if (angle.empty()) return gm * std::sin(phi);
  const double a = std::abs(phi), s = phi < 0.0 ? -1.0 : 1.0;
  if (a >= angle.back()) return s * gz.back();
  const auto it = std::upper_bound(angle.begin(), angle.end(), a);
  const auto i = static_cast<std::size_t>(it - angle.begin());
  if (i == 0) return s * gz.front() * (angle.front() > 0.0 ? a / angle.front() : 1.0);
  const double w = (a - angle[i - 1]) / (angle[i] - angle[i - 1]);
  return s * ((1.0 - w) * gz[i - 1] + w * gz[i]);
}

std::string BroachingModel::validate() const {
  std::vector<std::string> p;
  auto need = [&](bool ok, const std::string& what) { if (!ok) p.push_back(what); };
  need(length > 0.0, fmt::format("length must be > 0 m (got {})", length));
  need(draft > 0.0, fmt::format("draft must be > 0 m (got {})", draft));
  need(mass > 0.0, fmt::format("mass must be > 0 kg (got {})", mass));
  need(ixx > 0.0, fmt::format("roll inertia I_xx must be > 0 kg m^2 (got {}): give kxx", ixx));
  need(izz > 0.0, fmt::format("yaw inertia I_zz must be > 0 kg m^2 (got {}): give kzz", izz));
  need(mx >= 0.0 && my >= 0.0, fmt::format("added masses must be >= 0 kg (m_x = {}, m_y = {})", mx, my));
  need(jxx >= 0.0 && jzz >= 0.0, fmt::format("added inertias must be >= 0 (J_xx = {}, J_zz = {})", jxx, jzz));
  need(restoring.gm > 0.0 || !restoring.angle.empty(), "GM must be > 0 m or a GZ table given");
  need(roll_alpha >= 0.0 && roll_gamma >= 0.0, "roll damping alpha, gamma must be >= 0");
  need(min_speed > 0.0, "min_speed must be > 0 m/s");
  if (resistance.kind == Resistance::Kind::ct_table) {
    need(resistance.wetted_area > 0.0, "resistance: wetted_area must be > 0 m^2");
    need(!resistance.froude.empty() && resistance.froude.size() == resistance.ct.size(),
         "resistance: fr and ct must have the same, non-zero length");
    for (std::size_t i = 1; i < resistance.froude.size(); ++i) {
      need(resistance.froude[i] > resistance.froude[i - 1], "resistance: fr must be strictly ascending");
    }
  }
  if (auto e = propellers.validate(); !e.empty()) p.push_back("propellers: " + e);
  if (auto e = rudders.validate(); !e.empty()) p.push_back("rudders: " + e);
  if (auto e = autopilot.validate(); !e.empty()) p.push_back("autopilot: " + e);
  std::string out;
  for (const auto& s : p) out += (out.empty() ? "" : "\n") + s;
  return out;
}

double BroachingModel::froude(double u) const { return froude_number(u, length, gravity); }
double BroachingModel::speed(double fr) const { return speed_from_froude(fr, length, gravity); }

double BroachingModel::self_propulsion_rate(double u) const {
  return propellers.rate_for_thrust(u, resistance.force(u, length, rho, gravity), rho);
}

double BroachingModel::nominal_speed(double n) const {
  auto f = [&](double u) { return propellers.thrust(u, n, rho) - resistance.force(u, length, rho, gravity); };
  double hi = speed_from_froude(1.0, length, gravity);
  double lo = 0.0;
  int grow = 0;
  while (f(hi) > 0.0 && grow++ < 40) hi *= 1.5;
  if (!(f(lo) >= 0.0) || f(hi) > 0.0) {
    throw NumericalError(fmt::format("no calm-water self-propulsion speed found at n = {} rev/s", n));
  }
  boost::math::tools::eps_tolerance<double> tol(50);
  std::uintmax_t it = 200;
  const auto r = boost::math::tools::toms748_solve(f, lo, hi, tol, it);
  return 0.5 * (r.first + r.second);
}

nlohmann::json to_json(const BroachingModel& m) {
  const auto& d = m.prime;
  return {{"name", m.name},
          {"file", m.file},
          {"length_m", m.length},
          {"draft_m", m.draft},
          {"mass_kg", m.mass},
          {"ixx_kg_m2", m.ixx},
          {"izz_kg_m2", m.izz},
          {"mx_kg", m.mx},
          {"my_kg", m.my},
          {"jxx_kg_m2", m.jxx},
          {"jzz_kg_m2", m.jzz},
          {"z_h_m", m.z_h},
          {"rho_kg_m3", m.rho},
          {"gravity_m_s2", m.gravity},
          {"min_speed_m_s", m.min_speed},
          {"resistance", {{"kind", m.resistance.kind == Resistance::Kind::polynomial ? "polynomial" : "ct-table"},
                          {"polynomial", m.resistance.polynomial},
                          {"fr", m.resistance.froude},
                          {"ct", m.resistance.ct},
                          {"wetted_area_m2", m.resistance.wetted_area}}},
          {"gz_table", {{"angle_rad", m.restoring.angle}, {"gz_m", m.restoring.gz}}},
          {"gm_m", m.restoring.gm},
          {"roll_alpha_per_s", m.roll_alpha},
          {"roll_gamma", m.roll_gamma},
          {"prime",
           {{"x_vv", d.x_vv}, {"x_vr", d.x_vr}, {"x_rr", d.x_rr}, {"x_phiphi", d.x_phiphi},
            {"y_v", d.y_v}, {"y_r", d.y_r}, {"y_phi", d.y_phi}, {"y_vvv", d.y_vvv}, {"y_vvr", d.y_vvr},
            {"y_vrr", d.y_vrr}, {"y_rrr", d.y_rrr}, {"y_phiphiphi", d.y_phiphiphi},
            {"k_v", d.k_v}, {"k_r", d.k_r}, {"k_phi", d.k_phi}, {"k_vvv", d.k_vvv}, {"k_vvr", d.k_vvr},
            {"k_vrr", d.k_vrr}, {"k_rrr", d.k_rrr}, {"k_phiphiphi", d.k_phiphiphi},
            {"n_v", d.n_v}, {"n_r", d.n_r}, {"n_phi", d.n_phi}, {"n_vvv", d.n_vvv}, {"n_vvr", d.n_vvr},
            {"n_vrr", d.n_vrr}, {"n_rrr", d.n_rrr}, {"n_phiphiphi", d.n_phiphiphi}}},
          {"propellers", hydro::to_json(m.propellers)},
          {"rudders", hydro::to_json(m.rudders)},
          {"autopilot", control::to_json(m.autopilot)},
          {"provenance", m.provenance}};
}

std::string OperatingOptions::validate() const {
  if (!(propeller_rate >= 0.0) || !std::isfinite(propeller_rate)) return fmt::format("propeller rate must be >= 0 rev/s (got {})", propeller_rate);
  if (!(course >= -kPi - 1e-12 && course <= kPi + 1e-12)) return fmt::format("course must lie within [-180, 180] deg (got {} deg)", rad_to_deg(course));
  if (auto e = speed_control.validate(); !e.empty()) return e;
  return autopilot.validate();
}

Broaching4Dof::Broaching4Dof(std::shared_ptr<const BroachingModel> model, std::shared_ptr<const hydro::WaveForce> wave,
                             OperatingOptions options)
    : model_(std::move(model)), wave_(std::move(wave)), options_(std::move(options)) {
  if (auto e = model_->validate(); !e.empty()) throw InputError(fmt::format("{}: {}", model_->file, e));
  if (auto e = options_.validate(); !e.empty()) throw InputError(e);
  const auto& m = *model_;
  if (wave_) celerity_ = std::sqrt(m.gravity * wave_->wavelength() / (2.0 * kPi));
  fx_ = 0.5 * m.rho * m.length * m.draft;
  fk_ = fx_ * m.draft;
  fn_ = fx_ * m.length;
  minv_u_ = 1.0 / (m.mass + m.mx);
  minv_v_ = 1.0 / (m.mass + m.my);
  inv_ixx_ = 1.0 / (m.ixx + m.jxx);
  inv_izz_ = 1.0 / (m.izz + m.jzz);
  thrust_ = m.propellers.thrust_polynomial(m.rho);
  for (const auto& c : m.propellers.propellers) {
    kt_mean_[0] += c.c0;
    kt_mean_[1] += c.c1;
    kt_mean_[2] += c.c2;
  }
  for (auto& v : kt_mean_) v /= static_cast<double>(m.propellers.propellers.size());
  rudder_f0_ = 0.5 * m.rho * m.rudders.area * m.rudders.lift_slope() * m.rudders.epsilon * m.rudders.epsilon;
  inv_sqrt_gl_ = 1.0 / std::sqrt(m.gravity * m.length);
}

ForceBreakdown Broaching4Dof::forces(const double* x) const {
  const auto& m = *model_;
  const auto& d = m.prime;
  const double u = x[kU], v = x[kV], psi = x[kPsi], r = x[kR], phi = x[kPhi], p = x[kP];
  const double delta = std::clamp(x[kDelta], -options_.autopilot.max_angle, options_.autopilot.max_angle);
  const double uu = std::max(u, m.min_speed);
  const double L = m.length;
  // Prime-system polynomials times U^2: terms in v' = v/U, r' = rL/U.
  const double vp = v / uu, rp = r * L / uu, u2 = uu * uu;
  const double phi3 = phi * phi * phi;
  auto lateral = [&](double cv, double cr, double cphi, double cvvv, double cvvr, double cvrr, double crrr,
                     double cphi3) {
    return u2 * (cv * vp + cr * rp + cphi * phi + cvvv * vp * vp * vp + cvvr * vp * vp * rp + cvrr * vp * rp * rp +
                 crrr * rp * rp * rp + cphi3 * phi3);
  };
  ForceBreakdown f;
  f.propeller_rate = control::propeller_rate(options_.speed_control, options_.propeller_rate, options_.target_speed, u);
  const double n = f.propeller_rate;
  f.x_hull = fx_ * u2 * (d.x_vv * vp * vp + d.x_vr * vp * rp + d.x_rr * rp * rp + d.x_phiphi * phi * phi);
  f.x_resistance = -m.resistance.force_at(u, inv_sqrt_gl_, m.rho);
  f.x_propeller = thrust_[0] * n * n + thrust_[1] * u * n + thrust_[2] * u * u;
  f.y_hull = fx_ * lateral(d.y_v, d.y_r, d.y_phi, d.y_vvv, d.y_vvr, d.y_vrr, d.y_rrr, d.y_phiphiphi);
  f.k_hull = fk_ * lateral(d.k_v, d.k_r, d.k_phi, d.k_vvv, d.k_vvr, d.k_vrr, d.k_rrr, d.k_phiphiphi);
  f.n_hull = fn_ * lateral(d.n_v, d.n_r, d.n_phi, d.n_vvv, d.n_vvr, d.n_vrr, d.n_rrr, d.n_phiphiphi);
  // Rudder force of Eq. 2.32, as hydro::RudderSet::derivatives with the constants cached.
  {
    const auto& rs = m.rudders;
    const double w = 1.0 - m.propellers.wake_fraction;
    double slip = 0.0;
    if (n > 0.0) {
      const double nd = n * m.propellers.diameter;
      const double j = w * u / nd;
      const double kt = kt_mean_[0] + (kt_mean_[1] + kt_mean_[2] * j) * j;
      slip = std::max(0.0, rs.kappa * (8.0 / kPi) * kt * nd * nd / (w * w));
    }
    const double fr = rudder_f0_ * w * w * (u * u + slip) * delta;
    f.y_rudder = -(1.0 + rs.a_h) * fr;
    f.k_rudder = (1.0 + rs.a_h) * rs.z_r * fr;
    f.n_rudder = -(rs.x_r + rs.a_h * rs.x_h) * fr;
  }
  f.k_damping = -(m.ixx + m.jxx) * (2.0 * m.roll_alpha * p + m.roll_gamma * p * p * p);
  f.k_restoring = -m.mass * m.gravity * m.restoring.arm(phi);
  f.k_centripetal = m.z_h * m.mx * u * r;
  if (wave_) {
    const auto w = wave_->evaluate_at_speed(x[kXi], psi, u);
    f.x_wave = w.x;
    f.y_wave = w.y;
    f.k_wave = w.k;
    f.n_wave = w.n;
  }
  return f;
}

void Broaching4Dof::rhs(const double* x, double* dx) const {
  const auto& m = *model_;
  const ForceBreakdown f = forces(x);
  const double u = x[kU], v = x[kV], psi = x[kPsi], r = x[kR];
  const double cp = std::cos(psi), sp = std::sin(psi);
  dx[kXi] = u * cp - v * sp - celerity_;
  dx[kU] = options_.surge_free
               ? (f.x_hull + f.x_resistance + f.x_propeller + f.x_wave + (m.mass + m.my) * v * r) * minv_u_
               : 0.0;
  dx[kV] = options_.sway_free ? (f.y_hull + f.y_rudder + f.y_wave - (m.mass + m.mx) * u * r) * minv_v_ : 0.0;
  dx[kPsi] = r;
  dx[kR] = options_.yaw_free ? (f.n_hull + f.n_rudder + f.n_wave) * inv_izz_ : 0.0;
  dx[kPhi] = x[kP];
  dx[kP] = options_.roll_free ? (f.k_hull + f.k_damping + f.k_restoring + f.k_rudder + f.k_wave + f.k_centripetal) *
                                    inv_ixx_
                              : 0.0;
  const double e = wrap_angle(psi - options_.course);
  const auto& ap = options_.autopilot;
  const double cmd = control::rudder_command(ap, e, r, x[kHeadingErrorIntegral]);
  dx[kDelta] = control::rudder_rate(ap, x[kDelta], cmd);
  dx[kHeadingErrorIntegral] = ap.integral_gain > 0.0 ? e : 0.0;
}

dynamics::OdeRhs Broaching4Dof::ode() const {
  return [this](double, std::span<const double> x, std::span<double> dxdt) { rhs(x.data(), dxdt.data()); };
}

}  // namespace capsize::models
