// IMO 2008 IS Code Part A §2.2 general criteria on a GZ curve (see imo_criteria.hpp).
#include "capsize/hydrostatics/imo_criteria.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "capsize/core/conventions.hpp"
#include "capsize/core/error.hpp"

namespace capsize::hydrostatics {

std::string ImoOptions::validate() const {
  if (!(scale > 0.0) || !std::isfinite(scale)) return fmt::format("IMO criteria: scale {} must be a finite number > 0", scale);
  if (flooding_angle && !(*flooding_angle > 0.0 && *flooding_angle <= kPi / 2)) {
    return fmt::format("IMO criteria: flooding angle {} deg must be in (0, 90] deg", rad_to_deg(*flooding_angle));
  }
  return {};
}

NaturalSpline::NaturalSpline(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  const std::size_t n = x_.size();
  if (n < 3 || y_.size() != n) throw InputError(fmt::format("spline: need at least 3 points with as many values, got {} and {}", n, y_.size()));
  for (std::size_t i = 1; i < n; ++i) {
    if (!(x_[i] > x_[i - 1])) throw InputError("spline: abscissae must be strictly increasing");
  }
  // Tridiagonal system for the interior second derivatives, m_0 = m_{n-1} = 0 (Thomas algorithm).
  m_.assign(n, 0.0);
  std::vector<double> diag(n, 1.0), upper(n, 0.0), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = x_[i] - x_[i - 1], h1 = x_[i + 1] - x_[i];
    const double lower = h0;
    diag[i] = 2.0 * (h0 + h1);
    upper[i] = h1;
    rhs[i] = 6.0 * ((y_[i + 1] - y_[i]) / h1 - (y_[i] - y_[i - 1]) / h0);
    if (i > 1) {
      const double w = lower / diag[i - 1];
      diag[i] -= w * upper[i - 1];
      rhs[i] -= w * rhs[i - 1];
    }
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    m_[i] = (rhs[i] - upper[i] * m_[i + 1]) / diag[i];
    if (i == 1) break;
  }
}

std::size_t NaturalSpline::segment(double x) const {
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - x_.begin()));
  return std::min(i, x_.size() - 1) - 1;
}

double NaturalSpline::operator()(double x) const {
  x = std::clamp(x, x_.front(), x_.back());
  const std::size_t i = segment(x);
  const double h = x_[i + 1] - x_[i], t = x - x_[i];
  const double b = (y_[i + 1] - y_[i]) / h - h * (2.0 * m_[i] + m_[i + 1]) / 6.0;
  return y_[i] + b * t + 0.5 * m_[i] * t * t + (m_[i + 1] - m_[i]) / (6.0 * h) * t * t * t;
}

double NaturalSpline::primitive(std::size_t i, double t) const {
  const double h = x_[i + 1] - x_[i];
  const double b = (y_[i + 1] - y_[i]) / h - h * (2.0 * m_[i] + m_[i + 1]) / 6.0;
  return y_[i] * t + 0.5 * b * t * t + m_[i] * t * t * t / 6.0 + (m_[i + 1] - m_[i]) / (24.0 * h) * t * t * t * t;
}

double NaturalSpline::integral(double a, double b) const {
  a = std::clamp(a, x_.front(), x_.back());
  b = std::clamp(b, x_.front(), x_.back());
  if (b <= a) return 0.0;
  const std::size_t ia = segment(a), ib = segment(b);
  if (ia == ib) return primitive(ia, b - x_[ia]) - primitive(ia, a - x_[ia]);
  double sum = primitive(ia, x_[ia + 1] - x_[ia]) - primitive(ia, a - x_[ia]);
  for (std::size_t i = ia + 1; i < ib; ++i) sum += primitive(i, x_[i + 1] - x_[i]);
  return sum + primitive(ib, b - x_[ib]);
}

std::pair<double, double> NaturalSpline::maximum(double a, double b) const {
  a = std::clamp(a, x_.front(), x_.back());
  b = std::clamp(b, x_.front(), x_.back());
  std::pair<double, double> best{(*this)(a), a};
  const auto consider = [&](double x) {
    if (x < a || x > b) return;
    const double v = (*this)(x);
    if (v > best.first) best = {v, x};
  };
  consider(b);
  for (std::size_t i = 0; i + 1 < x_.size(); ++i) {
    consider(x_[i]);
    // S'(t) = b + m_i t + (m_{i+1} - m_i) / (2h) t^2 = 0 inside the segment.
    const double h = x_[i + 1] - x_[i];
    const double lin = m_[i], quad = (m_[i + 1] - m_[i]) / (2.0 * h);
    const double c0 = (y_[i + 1] - y_[i]) / h - h * (2.0 * m_[i] + m_[i + 1]) / 6.0;
    std::vector<double> roots;
    if (std::abs(quad) < 1e-300) {
      if (lin != 0.0) roots.push_back(-c0 / lin);
    } else {
      const double disc = lin * lin - 4.0 * quad * c0;
      if (disc >= 0.0) {
        // Without cancellation (Numerical Recipes §5.6): q = -(lin + sign(lin) sqrt(disc)) / 2.
        const double q = -0.5 * (lin + std::copysign(std::sqrt(disc), lin));
        if (q != 0.0) {
          roots.push_back(q / quad);
          roots.push_back(c0 / q);
        } else {
          roots.push_back(0.0);
        }
      }
    }
    for (double t : roots) {
      if (t > 0.0 && t < h) consider(x_[i] + t);
    }
  }
  return best;
}

namespace {

ImoCriterion criterion(std::string key, std::string name, std::string clause, std::string unit, double value, double required) {
  return {std::move(key), std::move(name), std::move(clause), std::move(unit), value, required,
          std::isfinite(value) && value >= required};
}

}  // namespace

ImoVerdict imo_general_criteria(const std::vector<double>& heel, const std::vector<double>& gz, double gm, const ImoOptions& options) {
  if (const auto e = options.validate(); !e.empty()) throw InputError(e);
  if (heel.size() < 3 || heel.size() != gz.size()) {
    throw InputError(fmt::format("IMO criteria: need a GZ curve of at least 3 heels (got {} heels, {} GZ values)", heel.size(), gz.size()));
  }
  if (std::abs(heel.front()) > 1e-12) throw InputError("IMO criteria: the GZ curve must start at 0 deg heel");
  for (double g : gz) {
    if (!std::isfinite(g)) throw InputError("IMO criteria: the GZ curve has a non-finite value");
  }
  const double lambda = options.scale;
  std::vector<double> gz_full(gz.size());
  std::transform(gz.begin(), gz.end(), gz_full.begin(), [lambda](double g) { return lambda * g; });  // Froude: lengths x λ
  const NaturalSpline s(heel, gz_full);

  ImoVerdict v;
  v.scale = lambda;
  v.flooding_angle = options.flooding_angle;
  v.max_heel = heel.back();
  const double d30 = deg_to_rad(30.0), d40 = deg_to_rad(40.0);
  v.area_limit = options.flooding_angle ? std::min(d40, *options.flooding_angle) : d40;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool reaches_30 = v.max_heel >= d30 - 1e-9;

  const double area30 = reaches_30 ? s.integral(0.0, d30) : nan;
  const double area40 = s.integral(0.0, v.area_limit);
  const double area3040 = v.area_limit > d30 ? s.integral(d30, v.area_limit) : 0.0;
  const double gz30 = reaches_30 ? s.maximum(d30, v.max_heel).first : nan;
  const auto [max_gz, at_max] = s.maximum(0.0, v.max_heel);
  (void)max_gz;
  const std::string limit = options.flooding_angle && *options.flooding_angle < d40
                                ? fmt::format("the flooding angle {:.1f} deg", rad_to_deg(*options.flooding_angle))
                                : std::string("40 deg");
  v.criteria = {
      criterion("area_0_30_m_rad", "area under GZ from 0 to 30 deg", "2.2.1", "m rad", area30, 0.055),
      criterion("area_0_40_m_rad", "area under GZ from 0 to " + limit, "2.2.1", "m rad", area40, 0.090),
      criterion("area_30_40_m_rad", "area under GZ from 30 deg to " + limit, "2.2.1", "m rad", area3040, 0.030),
      criterion("gz_at_30_or_more_m", "largest GZ at a heel of 30 deg or more", "2.2.2", "m", gz30, 0.20),
      criterion("angle_of_max_gz_deg", "heel of the maximum GZ", "2.2.3", "deg", rad_to_deg(at_max), 25.0),
      criterion("initial_gm_m", "initial metacentric height GM_0", "2.2.4", "m", lambda * gm, 0.15),
  };
  v.pass = std::all_of(v.criteria.begin(), v.criteria.end(), [](const ImoCriterion& c) { return c.pass; });
  if (lambda != 1.0) {
    v.notes.push_back(fmt::format("model-scale curve Froude-scaled to full scale (λ = {:g}): GZ, GM and areas x {:g}, angles unchanged",
                                  lambda, lambda));
  }
  if (!reaches_30) v.notes.push_back(fmt::format("the curve stops at {:.1f} deg, below 30 deg: 2.2.1 (0-30) and 2.2.2 cannot be assessed", rad_to_deg(v.max_heel)));
  else if (v.max_heel < v.area_limit - 1e-9) {
    v.notes.push_back(fmt::format("the curve stops at {:.1f} deg: the areas to {} are taken to the last heel (an underestimate)",
                                  rad_to_deg(v.max_heel), limit));
  }
  if (std::abs(at_max - v.max_heel) < 1e-9 && gz_full.back() > 0.0) {
    v.notes.push_back("GZ still rises at the last heel: the maximum may lie beyond the computed range");
  }
  return v;
}

std::string ImoVerdict::summary() const {
  std::vector<std::string> failed;
  for (const auto& c : criteria) {
    if (!c.pass) {
      failed.push_back(std::isfinite(c.value) ? fmt::format("{} {} ({:.4g} < {:g} {})", c.clause, c.name, c.value, c.required, c.unit)
                                              : fmt::format("{} {} (not assessed)", c.clause, c.name));
    }
  }
  const std::string at = scale != 1.0 ? fmt::format(" at full scale (λ = {:g})", scale) : std::string{};
  if (failed.empty()) return fmt::format("meets all six general criteria of the IMO 2008 IS Code, Part A §2.2{}", at);
  std::string out = fmt::format("fails {} of six IMO 2008 IS Code §2.2 criteria{}: ", failed.size(), at);
  for (std::size_t i = 0; i < failed.size(); ++i) out += (i ? "; " : "") + failed[i];
  return out;
}

nlohmann::json to_json(const ImoVerdict& v) {
  nlohmann::json criteria = nlohmann::json::object();
  for (const auto& c : v.criteria) {
    criteria[c.key] = {{"value", std::isfinite(c.value) ? nlohmann::json(c.value) : nlohmann::json(nullptr)},
                       {"required", c.required}, {"pass", c.pass}, {"clause", c.clause}, {"criterion", c.name}, {"unit", c.unit}};
  }
  return {{"standard", "IMO 2008 Intact Stability Code (MSC.267(85)), Part A 2.2 general criteria"},
          {"scale", v.scale},
          {"full_scale", v.scale == 1.0 ? "the curve as given" : fmt::format("Froude-scaled from model scale, lambda = {:g}", v.scale)},
          {"flooding_angle_deg", v.flooding_angle ? nlohmann::json(rad_to_deg(*v.flooding_angle)) : nlohmann::json(nullptr)},
          {"area_limit_deg", rad_to_deg(v.area_limit)},
          {"criteria", criteria},
          {"pass", v.pass},
          {"notes", v.notes},
          {"summary", v.summary()}};
}

}  // namespace capsize::hydrostatics
