#include "capsize/analysis/captive_derivatives.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "capsize/analysis/least_squares.hpp"
#include "capsize/core/conventions.hpp"
#include "capsize/core/error.hpp"
#include "capsize/io/json_number.hpp"

namespace capsize::analysis {

namespace {

/// One term of a fit: the derivative it gives and the powers of v, r, phi it multiplies.
struct Term {
  std::string name;
  int v = 0;
  int r = 0;
  int phi = 0;
};

/// The resolved test variables, one entry per CSV row.
struct Rows {
  std::vector<double> speed, v, r, radius, phi;
  std::map<char, std::vector<double>> force;  // 'X', 'Y', 'K', 'N' present in the file
};

bool unit_ok(const std::string& unit, std::initializer_list<const char*> accepted) {
  if (unit.empty()) return true;
  return std::any_of(accepted.begin(), accepted.end(), [&](const char* a) { return unit == a; });
}

void check_unit(const io::TimeSeries& data, const std::string& column, std::initializer_list<const char*> accepted,
                const char* expected) {
  const auto& unit = data.unit(column);
  if (!unit_ok(unit, accepted)) {
    throw InputError(fmt::format("{}: mixed units: column '{}' is declared in '{}' but capsize expects {} "
                                 "(convert the column or rename it)",
                                 data.origin(), column, unit, expected));
  }
}

std::vector<double> as_vector(std::span<const double> s) { return {s.begin(), s.end()}; }

/// Rejects ambiguous column names that suggest another unit than the one expected.
void reject_ambiguous(const io::TimeSeries& data, std::initializer_list<const char*> names, const char* wanted) {
  for (const char* n : names) {
    if (data.has_column(n)) {
      throw InputError(fmt::format("{}: column '{}' is ambiguous about its unit; give {}", data.origin(), n, wanted));
    }
  }
}

Rows resolve_rows(const io::TimeSeries& data, const CaptiveOptions& o) {
  Rows rows;
  const std::size_t n = data.rows();
  if (n == 0) throw InputError(fmt::format("{}: no data rows", data.origin()));
  const double sqrt_gl = std::sqrt(o.gravity * o.length);

  // Speed: fr or u (both: they must agree).
  reject_ambiguous(data, {"speed", "U", "Fr"}, "the speed as 'fr' (Froude number) or 'u' (m/s)");
  const bool has_fr = data.has_column("fr"), has_u = data.has_column("u");
  if (has_fr) check_unit(data, "fr", {"-", "1"}, "a Froude number (no unit)");
  if (has_u) check_unit(data, "u", {"m/s"}, "m/s");
  if (has_fr && has_u) {
    const auto fr = data.column("fr");
    const auto u = data.column("u");
    for (std::size_t i = 0; i < n; ++i) {
      if (std::abs(fr[i] * sqrt_gl - u[i]) > 0.01 * std::abs(u[i]) + 1e-9) {
        throw InputError(fmt::format("{}: mixed units: row {} has fr = {} and u = {} m/s, but fr sqrt(g L) = {:.6g} m/s "
                                     "(check the length and the speed unit)",
                                     data.origin(), i + 1, fr[i], u[i], fr[i] * sqrt_gl));
      }
    }
  }
  if (has_u) {
    rows.speed = as_vector(data.column("u"));
  } else if (has_fr) {
    for (double fr : data.column("fr")) rows.speed.push_back(fr * sqrt_gl);
  }

  if (data.has_column("r")) {
    check_unit(data, "r", {"rad/s", "1/s"}, "rad/s");
    rows.r = as_vector(data.column("r"));
  }
  if (data.has_column("radius")) {
    check_unit(data, "radius", {"m"}, "m");
    rows.radius = as_vector(data.column("radius"));
  }
  if (rows.speed.empty()) {
    if (o.test == CaptiveTest::rotating_arm && !rows.r.empty() && !rows.radius.empty()) {
      for (std::size_t i = 0; i < n; ++i) rows.speed.push_back(std::abs(rows.r[i] * rows.radius[i]));  // U = r R
    } else {
      throw InputError(fmt::format("{}: missing the speed: add a column 'fr' (Froude number) or 'u' (m/s){}",
                                   data.origin(), o.test == CaptiveTest::rotating_arm ? ", or 'r' and 'radius' (U = r R)" : ""));
    }
  }

  // Drift: beta_deg or v (both: v = -U sin beta must hold).
  if (o.test == CaptiveTest::static_drift || o.test == CaptiveTest::rotating_arm) {
    const bool has_beta = data.has_column("beta_deg"), has_v = data.has_column("v");
    if (!has_beta && !has_v) {
      reject_ambiguous(data, {"beta", "beta_rad", "drift"}, "the drift angle as 'beta_deg' (degrees) or the sway velocity 'v' (m/s)");
      throw InputError(fmt::format("{}: missing the drift: add a column 'beta_deg' (degrees) or 'v' (m/s)", data.origin()));
    }
    if (has_beta) check_unit(data, "beta_deg", {"deg"}, "degrees");
    if (has_v) check_unit(data, "v", {"m/s"}, "m/s");
    std::vector<double> from_beta;
    if (has_beta) {
      const auto beta = data.column("beta_deg");
      for (std::size_t i = 0; i < n; ++i) from_beta.push_back(-rows.speed[i] * std::sin(deg_to_rad(beta[i])));  // §2.5.2.3
    }
    if (has_v) {
      rows.v = as_vector(data.column("v"));
      if (has_beta) {
        for (std::size_t i = 0; i < n; ++i) {
          if (std::abs(rows.v[i] - from_beta[i]) > 0.01 * std::abs(rows.v[i]) + 1e-6 * std::max(1.0, rows.speed[i])) {
            throw InputError(fmt::format("{}: mixed units: row {} has v = {} m/s but -U sin(beta_deg) = {:.6g} m/s",
                                         data.origin(), i + 1, rows.v[i], from_beta[i]));
          }
        }
      }
    } else {
      rows.v = from_beta;
    }
  }
  if (o.test == CaptiveTest::static_heel) {
    if (!data.has_column("heel_deg")) {
      reject_ambiguous(data, {"heel", "phi", "heel_rad", "roll"}, "the heel angle as 'heel_deg' (degrees)");
      throw InputError(fmt::format("{}: missing the heel angle: add a column 'heel_deg' (degrees)", data.origin()));
    }
    check_unit(data, "heel_deg", {"deg"}, "degrees");
    for (double h : data.column("heel_deg")) rows.phi.push_back(deg_to_rad(h));
  }
  if (o.test == CaptiveTest::rotating_arm && rows.r.empty()) {
    throw InputError(fmt::format("{}: the rotating-arm test needs a yaw-rate column 'r' (rad/s)", data.origin()));
  }

  for (const char f : {'X', 'Y', 'K', 'N'}) {
    const std::string name(1, f);
    if (!data.has_column(name)) continue;
    if (f == 'X' || f == 'Y') {
      check_unit(data, name, {"N"}, "N");
    } else {
      check_unit(data, name, {"N m", "N.m", "Nm", "N*m", "N·m"}, "N m");
    }
    rows.force[f] = as_vector(data.column(name));
  }
  if (rows.force.empty()) {
    throw InputError(fmt::format("{}: no measured force: add at least one of the columns X, Y (N), K, N (N m)", data.origin()));
  }
  if (o.test == CaptiveTest::resistance && !rows.force.count('X')) {
    throw InputError(fmt::format("{}: the resistance test needs the axial force column 'X' (N)", data.origin()));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(rows.speed[i] > 0.0) && o.test != CaptiveTest::resistance) {
      throw InputError(fmt::format("{}: row {}: the speed must be > 0 for a {} test (got {} m/s)", data.origin(), i + 1,
                                   to_string(o.test), rows.speed[i]));
    }
  }
  return rows;
}

/// Groups rows whose speeds lie within the relative tolerance of the group's first (slowest) row.
std::vector<std::vector<std::size_t>> group_by_speed(const std::vector<double>& speed, double tolerance) {
  std::vector<std::size_t> order(speed.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return speed[a] < speed[b]; });
  std::vector<std::vector<std::size_t>> groups;
  double first = 0.0;
  for (std::size_t i : order) {
    if (groups.empty() || std::abs(speed[i] - first) > tolerance * std::max(std::abs(first), 1e-12)) {
      groups.push_back({});
      first = speed[i];
    }
    groups.back().push_back(i);
  }
  return groups;
}

double reference_area(char force, const CaptiveOptions& o) {
  switch (force) {
    case 'N': return o.length * o.length * o.draft;
    case 'K': return o.length * o.draft * o.draft;
    default: return o.length * o.draft;
  }
}

std::string unit_of(char force, const Term& t) {
  const std::string base = (force == 'X' || force == 'Y') ? "N" : "N m";
  const int speed_power = t.v;  // v in m/s
  const int rate_power = t.r;   // r in rad/s
  std::vector<std::string> factors;
  if (speed_power > 0) factors.push_back(speed_power == 1 ? "(m/s)" : fmt::format("(m/s)^{}", speed_power));
  if (rate_power > 0) factors.push_back(rate_power == 1 ? "(rad/s)" : fmt::format("(rad/s)^{}", rate_power));
  if (t.phi > 0) factors.push_back(t.phi == 1 ? "rad" : fmt::format("rad^{}", t.phi));
  return factors.empty() ? base : fmt::format("{} / {}", base, fmt::join(factors, " "));
}

double power(double x, int p) { return p == 0 ? 1.0 : std::pow(x, p); }

struct GroupFit {
  ForceFit report;
  std::vector<Derivative> derivatives;
};

/// Fits force `f` over the rows of one speed with the given terms.
GroupFit fit_force(char f, const std::vector<Term>& terms, const std::vector<double>& v, const std::vector<double>& r,
                   const std::vector<double>& phi, const std::vector<double>& y, double speed, const CaptiveOptions& o,
                   const std::string& context) {
  const auto n = static_cast<Eigen::Index>(y.size());
  Eigen::MatrixXd a(n, static_cast<Eigen::Index>(terms.size()));
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    for (std::size_t j = 0; j < terms.size(); ++j) {
      const auto& t = terms[j];
      a(i, static_cast<Eigen::Index>(j)) = power(v.empty() ? 0.0 : v[k], t.v) * power(r.empty() ? 0.0 : r[k], t.r) *
                                           power(phi.empty() ? 0.0 : phi[k], t.phi);
    }
  }
  const Eigen::Map<const Eigen::VectorXd> yy(y.data(), n);
  std::vector<std::string> names;
  for (const auto& t : terms) names.push_back(t.name);
  const auto fit = least_squares(a, yy, names, context);
  GroupFit out;
  out.report.force = std::string(1, f);
  out.report.terms = names;
  out.report.measured = y;
  out.report.fitted.assign(fit.fitted.data(), fit.fitted.data() + n);
  out.report.residuals.assign(fit.residuals.data(), fit.residuals.data() + n);
  out.report.residual_rms = fit.residual_rms;
  out.report.r_squared = fit.r_squared;
  out.report.degrees_of_freedom = fit.degrees_of_freedom;
  for (std::size_t j = 0; j < terms.size(); ++j) {
    const auto& t = terms[j];
    const double factor = prime_factor(f, t.v, t.r, speed, o);
    const auto jj = static_cast<Eigen::Index>(j);
    out.derivatives.push_back({t.name, fit.coefficients(jj), fit.standard_errors(jj), factor * fit.coefficients(jj),
                               factor * fit.standard_errors(jj), unit_of(f, t)});
  }
  return out;
}

std::vector<Term> drift_terms(char f) {
  const std::string s(1, f);
  if (f == 'X') return {{"X_star", 0, 0, 0}, {"X_vv", 2, 0, 0}};
  return {{s + "_v", 1, 0, 0}, {s + "_vvv", 3, 0, 0}};
}

std::vector<Term> heel_terms(char f) {
  if (f == 'X') return {{"X_star", 0, 0, 0}, {"X_phiphi", 0, 0, 2}};
  if (f == 'K') return {{"K_phi_minus_l1", 0, 0, 1}, {"K_phiphiphi_minus_l3", 0, 0, 3}};
  const std::string s(1, f);
  return {{s + "_phi", 0, 0, 1}, {s + "_phiphiphi", 0, 0, 3}};
}

std::vector<Term> arm_terms(char f, bool with_v) {
  const std::string s(1, f);
  std::vector<Term> all;
  if (f == 'X') {
    all = {{"X_star", 0, 0, 0}, {"X_vv", 2, 0, 0}, {"X_rr", 0, 2, 0}, {"X_vr", 1, 1, 0}, {"X_vrr", 1, 2, 0}, {"X_vvr", 2, 1, 0}};
  } else {
    all = {{s + "_v", 1, 0, 0}, {s + "_vvv", 3, 0, 0}, {s + "_r", 0, 1, 0}, {s + "_rrr", 0, 3, 0}, {s + "_vrr", 1, 2, 0}, {s + "_vvr", 2, 1, 0}};
  }
  if (with_v) return all;
  std::vector<Term> kept;
  for (const auto& t : all) if (t.v == 0) kept.push_back(t);
  return kept;
}

template <class T>
std::vector<T> pick(const std::vector<T>& all, const std::vector<std::size_t>& rows) {
  std::vector<T> out;
  if (all.empty()) return out;
  for (std::size_t i : rows) out.push_back(all[i]);
  return out;
}

std::string nice(double x) { return fmt::format("{:.4g}", x); }

}  // namespace

CaptiveTest parse_captive_test(const std::string& name) {
  if (name == "static-drift") return CaptiveTest::static_drift;
  if (name == "static-heel") return CaptiveTest::static_heel;
  if (name == "rotating-arm") return CaptiveTest::rotating_arm;
  if (name == "resistance") return CaptiveTest::resistance;
  throw InputError(fmt::format("unknown captive test '{}': expected static-drift, static-heel, rotating-arm or resistance", name));
}

std::string to_string(CaptiveTest test) {
  switch (test) {
    case CaptiveTest::static_drift: return "static-drift";
    case CaptiveTest::static_heel: return "static-heel";
    case CaptiveTest::rotating_arm: return "rotating-arm";
    case CaptiveTest::resistance: return "resistance";
  }
  return "?";
}

std::string CaptiveOptions::validate() const {
  std::vector<std::string> problems;
  if (!(length > 0.0)) problems.push_back("the ship length must be > 0 m (--length or --ship)");
  if (!(draft > 0.0)) problems.push_back("the draft must be > 0 m (--draft or --ship)");
  if (!(density > 0.0)) problems.push_back("the water density must be > 0 kg/m^3");
  if (!(gravity > 0.0)) problems.push_back("gravity must be > 0 m/s^2");
  if (mass < 0.0) problems.push_back("the mass must be >= 0 kg");
  if (gm < 0.0) problems.push_back("GM must be >= 0 m (0: unknown)");
  if (gm > 0.0 && !(mass > 0.0)) problems.push_back("l_1 = m g GM needs the mass (--mass or --ship)");
  if (test == CaptiveTest::rotating_arm && centrifugal_sign != 0.0 && !(mass > 0.0)) {
    problems.push_back("the rotating-arm centrifugal correction (m - Y_vdot) r^2 R needs the mass (--mass or --ship), "
                       "or --centrifugal-sign 0 when the record has it removed");
  }
  if (centrifugal_sign != 1.0 && centrifugal_sign != -1.0 && centrifugal_sign != 0.0) {
    problems.push_back("the centrifugal sign must be +1, -1 or 0");
  }
  if (!(speed_tolerance >= 0.0 && speed_tolerance < 0.5)) problems.push_back("the speed tolerance must lie in [0, 0.5)");
  if (resistance_degree < 0 || resistance_degree > 8) problems.push_back("the resistance polynomial degree must lie in 0..8");
  return fmt::format("{}", fmt::join(problems, "; "));
}

double prime_factor(char force, int v_power, int r_power, double speed, const CaptiveOptions& o) {
  if (!(speed > 0.0)) return kNaN;
  const double num = std::pow(speed, v_power + r_power) * std::pow(o.length, -r_power);
  return num / (0.5 * o.density * speed * speed * reference_area(force, o));
}

const Derivative* SpeedRecord::find(const std::string& name) const {
  for (const auto& d : derivatives) if (d.name == name) return &d;
  return nullptr;
}

CaptiveResult fit_captive(const io::TimeSeries& data, const CaptiveOptions& o) {
  if (const auto problem = o.validate(); !problem.empty()) throw InputError(problem);
  CaptiveResult result;
  result.options = o;
  const Rows rows = resolve_rows(data, o);
  const auto groups = group_by_speed(rows.speed, o.speed_tolerance);
  const std::string origin = data.origin().empty() ? "captive data" : data.origin();

  if (o.test == CaptiveTest::resistance) {
    const auto& x = rows.force.at('X');
    const double sqrt_gl = std::sqrt(o.gravity * o.length);
    for (const auto& g : groups) {
      SpeedRecord rec;
      rec.rows = g;
      double sum = 0.0, sum_u = 0.0;
      for (std::size_t i : g) { sum += x[i]; sum_u += rows.speed[i]; }
      const double mean = sum / static_cast<double>(g.size());
      rec.speed = sum_u / static_cast<double>(g.size());
      rec.froude = rec.speed / sqrt_gl;
      double se = kNaN;
      if (g.size() > 1) {
        double ss = 0.0;
        for (std::size_t i : g) ss += (x[i] - mean) * (x[i] - mean);
        se = std::sqrt(ss / static_cast<double>(g.size() - 1) / static_cast<double>(g.size()));
      }
      const double factor = prime_factor('X', 0, 0, rec.speed, o);
      rec.derivatives.push_back({"X_star", mean, se, factor * mean, factor * se, "N"});
      result.speeds.push_back(std::move(rec));
    }
    const auto n = static_cast<Eigen::Index>(x.size());
    const auto p = static_cast<Eigen::Index>(o.resistance_degree + 1);
    Eigen::MatrixXd a(n, p);
    std::vector<std::string> names;
    for (Eigen::Index k = 0; k < p; ++k) names.push_back(fmt::format("c_{}", k));
    for (Eigen::Index i = 0; i < n; ++i) {
      const double fr = rows.speed[static_cast<std::size_t>(i)] / sqrt_gl;
      for (Eigen::Index k = 0; k < p; ++k) a(i, k) = power(fr, static_cast<int>(k));
    }
    const auto fit = least_squares(a, Eigen::Map<const Eigen::VectorXd>(x.data(), n), names,
                                   fmt::format("{}: resistance polynomial X*(Fr) of degree {}", origin, o.resistance_degree));
    ResistancePolynomial poly;
    poly.coefficients.assign(fit.coefficients.data(), fit.coefficients.data() + p);
    poly.standard_errors.assign(fit.standard_errors.data(), fit.standard_errors.data() + p);
    poly.residual_rms = fit.residual_rms;
    result.resistance = poly;
    return result;
  }

  bool with_v = true;
  if (o.test == CaptiveTest::rotating_arm) {
    const double vmax = std::accumulate(rows.v.begin(), rows.v.end(), 0.0, [](double m, double x) { return std::max(m, std::abs(x)); });
    const double umax = *std::max_element(rows.speed.begin(), rows.speed.end());
    if (vmax <= 1e-12 * umax) {
      with_v = false;
      result.notes.push_back("no drift in the record (v = 0 everywhere): only the yaw-rate terms are fitted");
    }
  }

  for (const auto& g : groups) {
    SpeedRecord rec;
    rec.rows = g;
    double sum_u = 0.0;
    for (std::size_t i : g) sum_u += rows.speed[i];
    rec.speed = sum_u / static_cast<double>(g.size());
    rec.froude = froude_number(rec.speed, o.length, o.gravity);
    rec.v = pick(rows.v, g);
    rec.r = pick(rows.r, g);
    rec.heel = pick(rows.phi, g);
    const std::string where = fmt::format("{}: {} at Fr {}", origin, to_string(o.test), nice(rec.froude));

    std::map<char, std::vector<double>> y;
    for (const auto& [f, values] : rows.force) y[f] = pick(values, g);

    if (o.test == CaptiveTest::rotating_arm && o.centrifugal_sign != 0.0 && y.count('Y')) {
      if (rows.radius.empty()) {
        throw InputError(fmt::format("{}: the centrifugal correction (m - Y_vdot) r^2 R needs a column 'radius' (m); "
                                     "use --centrifugal-sign 0 when the record has it removed", origin));
      }
      const auto radius = pick(rows.radius, g);
      for (std::size_t k = 0; k < g.size(); ++k) {
        y['Y'][k] -= o.centrifugal_sign * (o.mass - o.y_vdot) * rec.r[k] * rec.r[k] * radius[k];
      }
    }

    for (const char f : {'X', 'Y', 'K', 'N'}) {
      if (!y.count(f)) continue;
      const auto& values = y[f];
      std::vector<Term> terms;
      switch (o.test) {
        case CaptiveTest::static_drift: terms = drift_terms(f); break;
        case CaptiveTest::static_heel: terms = heel_terms(f); break;
        case CaptiveTest::rotating_arm: terms = arm_terms(f, with_v); break;
        case CaptiveTest::resistance: break;
      }
      if (o.test == CaptiveTest::rotating_arm && f == 'K' && o.has_z_h) continue;  // Eq. 2.72 below
      auto gf = fit_force(f, terms, rec.v, rec.r, rec.heel, values, rec.speed, o, fmt::format("{}, {}", where, f));
      rec.fits.push_back(std::move(gf.report));
      for (auto& d : gf.derivatives) rec.derivatives.push_back(std::move(d));
    }

    if (o.test == CaptiveTest::static_drift && y.count('K') && y.count('Y')) {
      // z_H from the K–Y line through the origin (Eq. 2.68).
      const auto& yv = y['Y'];
      const auto n = static_cast<Eigen::Index>(yv.size());
      const Eigen::MatrixXd a = Eigen::Map<const Eigen::VectorXd>(yv.data(), n);
      const auto fit = least_squares(a, Eigen::Map<const Eigen::VectorXd>(y['K'].data(), n), {"z_H"},
                                     fmt::format("{}, K-Y line", where));
      ForceFit ky{"K/Y", {"z_H"}, y['K'], {}, {}, fit.residual_rms, fit.r_squared, fit.degrees_of_freedom};
      ky.fitted.assign(fit.fitted.data(), fit.fitted.data() + n);
      ky.residuals.assign(fit.residuals.data(), fit.residuals.data() + n);
      rec.fits.push_back(std::move(ky));
      rec.derivatives.push_back({"z_H", fit.coefficients(0), fit.standard_errors(0), fit.coefficients(0) / o.draft,
                                 fit.standard_errors(0) / o.draft, "m"});
    }
    if (o.test == CaptiveTest::static_heel && o.gm > 0.0 && rec.find("K_phi_minus_l1")) {
      const double l1 = o.mass * o.gravity * o.gm;  // m g GZ ~ m g GM phi
      const auto e = *rec.find("K_phi_minus_l1");
      const double factor = prime_factor('K', 0, 0, rec.speed, o);
      rec.derivatives.push_back({"l_1", l1, 0.0, factor * l1, 0.0, "N m / rad"});
      rec.derivatives.push_back({"K_phi", e.value + l1, e.standard_error, factor * (e.value + l1), e.prime_standard_error, e.unit});
      if (o.has_l3) {
        const auto fder = *rec.find("K_phiphiphi_minus_l3");
        rec.derivatives.push_back({"l_3", o.l3, 0.0, factor * o.l3, 0.0, "N m / rad^3"});
        rec.derivatives.push_back({"K_phiphiphi", fder.value + o.l3, fder.standard_error, factor * (fder.value + o.l3),
                                   fder.prime_standard_error, fder.unit});
      }
    }
    if (o.test == CaptiveTest::rotating_arm && o.has_z_h && y.count('Y')) {
      // K coefficients from Y's through z_H (Eq. 2.72).
      std::vector<Derivative> k_derivatives;
      for (const auto& d : rec.derivatives) {
        if (d.name.rfind("Y_", 0) != 0) continue;
        const auto terms = arm_terms('Y', with_v);
        const auto t = std::find_if(terms.begin(), terms.end(), [&](const Term& x) { return x.name == d.name; });
        const double factor = prime_factor('K', t->v, t->r, rec.speed, o);
        Derivative k{"K" + d.name.substr(1), o.z_h * d.value, std::abs(o.z_h) * d.standard_error, 0.0, 0.0, ""};
        k.prime = factor * k.value;
        k.prime_standard_error = factor * k.standard_error;
        k.unit = unit_of('K', *t);
        k_derivatives.push_back(k);
      }
      if (y.count('K')) {
        // Reconstruction of the measured K with those coefficients: a check of Eq. 2.72.
        const auto& yfit = std::find_if(rec.fits.begin(), rec.fits.end(), [](const ForceFit& f) { return f.force == "Y"; })->fitted;
        ForceFit kf{"K", {}, y['K'], {}, {}, 0.0, 1.0, 0};
        double ss = 0.0;
        for (std::size_t k = 0; k < yfit.size(); ++k) {
          kf.fitted.push_back(o.z_h * yfit[k]);
          kf.residuals.push_back(kf.measured[k] - kf.fitted.back());
          ss += kf.residuals.back() * kf.residuals.back();
        }
        for (const auto& d : k_derivatives) kf.terms.push_back(d.name);
        kf.residual_rms = std::sqrt(ss / static_cast<double>(yfit.size()));
        kf.degrees_of_freedom = yfit.size();  // nothing fitted to K itself
        rec.fits.push_back(std::move(kf));
      }
      for (auto& d : k_derivatives) rec.derivatives.push_back(std::move(d));
    }
    result.speeds.push_back(std::move(rec));
  }
  if (o.test == CaptiveTest::rotating_arm && o.centrifugal_sign != 0.0) {
    result.notes.push_back(fmt::format("Y corrected by {}(m - Y_vdot) r^2 R with m = {} kg, Y_vdot = {} kg",
                                       o.centrifugal_sign > 0 ? "-" : "+", o.mass, o.y_vdot));
  }
  if (o.test == CaptiveTest::rotating_arm && o.has_z_h) {
    result.notes.push_back(fmt::format("K derivatives = z_H x Y derivatives with z_H = {} m (Eq. 2.72)", o.z_h));
  }
  return result;
}

nlohmann::json to_json(const CaptiveResult& r) {
  const auto& o = r.options;
  nlohmann::json inputs = {{"test", to_string(o.test)}, {"length", o.length}, {"draft", o.draft}, {"mass", o.mass},
                           {"density", o.density}, {"gravity", o.gravity}, {"speed_tolerance", o.speed_tolerance},
                           {"source", o.source}};
  if (o.test == CaptiveTest::static_heel) {
    inputs["gm"] = o.gm;
    inputs["l3"] = o.has_l3 ? nlohmann::json(o.l3) : nlohmann::json(nullptr);
  }
  if (o.test == CaptiveTest::rotating_arm) {
    inputs["z_H"] = o.has_z_h ? nlohmann::json(o.z_h) : nlohmann::json(nullptr);
    inputs["Y_vdot"] = o.y_vdot;
    inputs["centrifugal_sign"] = o.centrifugal_sign;
  }
  if (o.test == CaptiveTest::resistance) inputs["resistance_degree"] = o.resistance_degree;
  nlohmann::json doc = {{"test", to_string(o.test)}, {"inputs", inputs},
                        {"prime_system", "X', Y' = F / (0.5 rho L d U^2); N' = N / (0.5 rho L^2 d U^2); "
                                         "K' = K / (0.5 rho L d^2 U^2); v' = v / U; r' = r L / U; z_H' = z_H / d"}};
  nlohmann::json speeds = nlohmann::json::array();
  for (const auto& s : r.speeds) {
    nlohmann::json dim = nlohmann::json::object(), prime = nlohmann::json::object(), se = nlohmann::json::object(),
                   pse = nlohmann::json::object(), units = nlohmann::json::object();
    for (const auto& d : s.derivatives) {
      dim[d.name] = io::number_or_null(d.value);
      prime[d.name] = io::number_or_null(d.prime);
      se[d.name] = io::number_or_null(d.standard_error);
      pse[d.name] = io::number_or_null(d.prime_standard_error);
      units[d.name] = d.unit;
    }
    nlohmann::json fits = nlohmann::json::array();
    for (const auto& f : s.fits) {
      nlohmann::json points = nlohmann::json::array();
      for (std::size_t k = 0; k < f.measured.size(); ++k) {
        nlohmann::json p = {{"row", s.rows[k] + 1}, {"measured", f.measured[k]}, {"fitted", f.fitted[k]}, {"residual", f.residuals[k]}};
        if (!s.v.empty()) p["v"] = s.v[k];
        if (!s.r.empty()) p["r"] = s.r[k];
        if (!s.heel.empty()) p["heel_deg"] = rad_to_deg(s.heel[k]);
        points.push_back(p);
      }
      fits.push_back({{"force", f.force}, {"terms", f.terms}, {"residual_rms", f.residual_rms}, {"r_squared", f.r_squared},
                      {"dof", f.degrees_of_freedom}, {"points", points}});
    }
    speeds.push_back({{"fr", s.froude}, {"u", s.speed}, {"points", s.rows.size()}, {"dimensional", dim}, {"prime", prime},
                      {"stderr", se}, {"prime_stderr", pse}, {"units", units}, {"fits", fits}});
  }
  doc["speeds"] = speeds;
  if (r.resistance) {
    nlohmann::json c = nlohmann::json::array(), e = nlohmann::json::array();
    for (std::size_t k = 0; k < r.resistance->coefficients.size(); ++k) {
      c.push_back(r.resistance->coefficients[k]);
      e.push_back(io::number_or_null(r.resistance->standard_errors[k]));
    }
    doc["resistance_polynomial"] = {{"variable", "fr"}, {"form", "X_star = sum_k c_k fr^k [N]"}, {"coefficients", c},
                                    {"stderr", e}, {"residual_rms", r.resistance->residual_rms}};
  }
  doc["notes"] = r.notes;
  return doc;
}

std::string ship_yaml_block(const CaptiveResult& r) {
  std::string out = fmt::format(
      "# Prime-system derivatives from `capsize captive fit --test {}`{} (standard errors in comments).\n"
      "# X', Y' = F / (0.5 rho L d U^2); N' = N / (0.5 rho L^2 d U^2); K' = K / (0.5 rho L d^2 U^2);\n"
      "# v' = v / U; r' = r L / U; z_H' = z_H / d; angles in rad. L = {} m, d = {} m, rho = {} kg/m^3.\n"
      "captive_derivatives:\n  {}:\n    source: \"{}\"\n    speeds:\n",
      to_string(r.options.test), r.options.source.empty() ? "" : " on " + r.options.source, r.options.length,
      r.options.draft, r.options.density, to_string(r.options.test),
      r.options.source.empty() ? std::string("capsize captive fit") : "capsize captive fit, " + r.options.source);
  for (const auto& s : r.speeds) {
    out += fmt::format("      - fr: {:.4g}\n", s.froude);
    for (const auto& d : s.derivatives) {
      const std::string se = std::isfinite(d.prime_standard_error) ? fmt::format("{:.3g}", d.prime_standard_error) : "n/a";
      out += fmt::format("        {}: {:.6g}   # stderr {}\n", d.name, d.prime, se);
    }
  }
  if (r.resistance) {
    out += "    resistance_polynomial_fr:   # X_star [N] = sum c_k Fr^k\n";
    for (std::size_t k = 0; k < r.resistance->coefficients.size(); ++k) {
      out += fmt::format("      - {:.8g}\n", r.resistance->coefficients[k]);
    }
  }
  return out;
}

}  // namespace capsize::analysis
