#include "capsize/hydro/wave_force.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "capsize/core/conventions.hpp"
#include "capsize/core/error.hpp"

namespace capsize::hydro {
namespace {

// Index i and weight w so that value = (1 - w) v[i] + w v[i + 1], periodic over 2 pi when the
// grid does not reach both ends. A single heading is a constant.
struct Bracket {
  std::size_t i0 = 0, i1 = 0;
  double w = 0.0;
};

double wrap_pi(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a - kPi;
}

Bracket bracket_heading(const std::vector<double>& h, double psi) {
  const std::size_t n = h.size();
  if (n == 1) return {0, 0, 0.0};
  psi = wrap_pi(psi);
  if (psi <= h.front() || psi >= h.back()) {
    // between the last and (first + 2 pi)
    const double span = h.front() + 2.0 * kPi - h.back();
    double d = psi >= h.back() ? psi - h.back() : psi + 2.0 * kPi - h.back();
    return {n - 1, 0, span > 0.0 ? std::clamp(d / span, 0.0, 1.0) : 0.0};
  }
  const auto it = std::upper_bound(h.begin(), h.end(), psi);
  const std::size_t i1 = static_cast<std::size_t>(it - h.begin());
  const std::size_t i0 = i1 - 1;
  return {i0, i1, (psi - h[i0]) / (h[i1] - h[i0])};
}

void check_headings(const std::vector<double>& h, const std::string& what) {
  if (h.empty()) throw InputError(what + ": at least one heading is needed");
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (h[i] < -kPi - 1e-12 || h[i] > kPi + 1e-12) throw InputError(what + ": headings must lie within [-180, 180] deg");
    if (i > 0 && !(h[i] > h[i - 1])) throw InputError(what + ": headings must be strictly ascending");
  }
}

}  // namespace

HarmonicWaveForce::HarmonicWaveForce(double wavelength, double height, std::vector<double> headings,
                                     HarmonicComponent x, HarmonicComponent y, HarmonicComponent k,
                                     HarmonicComponent n, std::string source)
    : wavelength_(wavelength), height_(height), k_(2.0 * kPi / wavelength), headings_(std::move(headings)),
      c_{std::move(x), std::move(y), std::move(k), std::move(n)}, source_(std::move(source)) {
  if (!(wavelength > 0.0)) throw InputError(fmt::format("wave forces: wavelength must be > 0 m (got {})", wavelength));
  check_headings(headings_, "wave forces");
  for (const auto& c : c_) {
    if (c.cos_amplitude.size() != headings_.size() || c.sin_amplitude.size() != headings_.size()) {
      throw InputError("wave forces: every component needs one cos and one sin amplitude per heading");
    }
  }
  if (headings_.size() >= 2) {
    const double step = (headings_.back() - headings_.front()) / static_cast<double>(headings_.size() - 1);
    bool uniform = true;
    for (std::size_t i = 1; i < headings_.size(); ++i) {
      if (std::abs(headings_[i] - headings_[i - 1] - step) > 1e-9 * step) uniform = false;
    }
    if (uniform) uniform_step_ = step;
  }
}

HarmonicWaveForce HarmonicWaveForce::surge_only(double wavelength, double height, double amplitude) {
  HarmonicComponent zero{{0.0}, {0.0}};
  return HarmonicWaveForce(wavelength, height, {0.0}, HarmonicComponent{{0.0}, {-amplitude}}, zero, zero, zero,
                           fmt::format("surge only: X_W = -{} sin(k xi_G) N", amplitude));
}

WaveLoad HarmonicWaveForce::evaluate(double xi, double psi) const {
  Bracket b;
  if (uniform_step_ > 0.0 && psi >= headings_.front() && psi < headings_.back()) {
    // uniform grid covering [-pi, pi]: index directly
    const double pos = (psi - headings_.front()) / uniform_step_;
    b.i0 = std::min(static_cast<std::size_t>(pos), headings_.size() - 2);
    b.i1 = b.i0 + 1;
    b.w = pos - static_cast<double>(b.i0);
  } else {
    b = bracket_heading(headings_, psi);
  }
  const double ph = k_ * xi, cs = std::cos(ph), sn = std::sin(ph);
  double out[4];
  for (int j = 0; j < 4; ++j) {
    const auto& c = c_[j];
    const double a = (1.0 - b.w) * c.cos_amplitude[b.i0] + b.w * c.cos_amplitude[b.i1];
    const double s = (1.0 - b.w) * c.sin_amplitude[b.i0] + b.w * c.sin_amplitude[b.i1];
    out[j] = a * cs + s * sn;
  }
  return {out[0], out[1], out[2], out[3]};
}

nlohmann::json HarmonicWaveForce::to_json() const {
  nlohmann::json h = nlohmann::json::array();
  for (double v : headings_) h.push_back(rad_to_deg(v));
  const char* names[4] = {"x", "y", "k", "n"};
  nlohmann::json j = {{"model", "harmonic"}, {"wavelength_m", wavelength_}, {"height_m", height_},
                      {"source", source_}, {"heading_deg", h}};
  for (int i = 0; i < 4; ++i) j[names[i]] = {{"cos", c_[i].cos_amplitude}, {"sin", c_[i].sin_amplitude}};
  return j;
}

TabulatedWaveForce::TabulatedWaveForce(double wavelength, double height, std::size_t xi_points,
                                       std::vector<double> headings, Grid x, Grid y, Grid k, Grid n,
                                       std::string source)
    : wavelength_(wavelength), height_(height), nxi_(xi_points), headings_(std::move(headings)),
      g_{std::move(x), std::move(y), std::move(k), std::move(n)}, source_(std::move(source)) {
  if (!(wavelength > 0.0)) throw InputError("tabulated wave forces: wavelength must be > 0 m");
  if (nxi_ < 2) throw InputError("tabulated wave forces: at least 2 points over xi/lambda are needed");
  check_headings(headings_, "tabulated wave forces");
  for (const auto& g : g_) {
    if (g.size() != headings_.size()) throw InputError("tabulated wave forces: one row per heading is needed");
    for (const auto& row : g) {
      if (row.size() != nxi_) throw InputError(fmt::format("tabulated wave forces: each row needs {} values over xi/lambda", nxi_));
    }
  }
}

WaveLoad TabulatedWaveForce::evaluate(double xi, double psi) const {
  const Bracket b = bracket_heading(headings_, psi);
  double s = xi / wavelength_;
  s -= std::floor(s);
  const double pos = s * static_cast<double>(nxi_);
  const std::size_t j0 = std::min(static_cast<std::size_t>(pos), nxi_ - 1);
  const std::size_t j1 = (j0 + 1) % nxi_;
  const double wj = pos - static_cast<double>(j0);
  double out[4];
  for (int c = 0; c < 4; ++c) {
    const auto& g = g_[c];
    const double v0 = (1.0 - wj) * g[b.i0][j0] + wj * g[b.i0][j1];
    const double v1 = (1.0 - wj) * g[b.i1][j0] + wj * g[b.i1][j1];
    out[c] = (1.0 - b.w) * v0 + b.w * v1;
  }
  return {out[0], out[1], out[2], out[3]};
}

SpeedDependentWaveForce::SpeedDependentWaveForce(std::shared_ptr<const WaveForce> base, std::shared_ptr<const WaveForce> at_rest,
                                                 std::shared_ptr<const WaveForce> per_speed, std::string source)
    : base_(std::move(base)), d0_(std::move(at_rest)), d1_(std::move(per_speed)), source_(std::move(source)) {
  if (!base_ || !d0_ || !d1_) throw InputError("wave forces: speed-dependent wave force needs all three parts");
}

WaveLoad SpeedDependentWaveForce::evaluate(double xi, double psi) const {
  const WaveLoad b = base_->evaluate(xi, psi), d = d0_->evaluate(xi, psi);
  return {b.x + d.x, b.y + d.y, b.k + d.k, b.n + d.n};
}

WaveLoad SpeedDependentWaveForce::evaluate_at_speed(double xi, double psi, double u) const {
  const WaveLoad b = base_->evaluate(xi, psi), d = d0_->evaluate(xi, psi), l = d1_->evaluate(xi, psi);
  return {b.x + d.x + u * l.x, b.y + d.y + u * l.y, b.k + d.k + u * l.k, b.n + d.n + u * l.n};
}

nlohmann::json SpeedDependentWaveForce::to_json() const {
  return {{"model", "speed-dependent"}, {"source", source_}, {"base", base_->to_json()},
          {"at_rest", d0_->to_json()}, {"per_unit_speed", d1_->to_json()}};
}

nlohmann::json TabulatedWaveForce::to_json() const {
  nlohmann::json h = nlohmann::json::array();
  for (double v : headings_) h.push_back(rad_to_deg(v));
  return {{"model", "table"}, {"wavelength_m", wavelength_}, {"height_m", height_}, {"xi_points", nxi_},
          {"heading_deg", h}, {"source", source_}};
}

HarmonicWaveForce SlenderFroudeKrylov::build(double wavelength, double height, double step_deg) const {
  if (!(length > 0.0) || !(draft > 0.0) || !(volume > 0.0)) {
    throw InputError("slender-body Froude-Krylov wave forces need length, draft and volume > 0");
  }
  const double k = 2.0 * kPi / wavelength;
  const double q = rho * gravity * 0.5 * height * k * std::exp(-0.5 * k * draft) * volume;
  const double half = 0.5 * length;
  std::vector<double> headings;
  HarmonicComponent x, y, kk, n;
  const int count = static_cast<int>(std::lround(360.0 / step_deg));
  for (int i = 0; i <= count; ++i) {
    const double psi = deg_to_rad(-180.0 + step_deg * i);
    headings.push_back(psi);
    const double b = k * std::cos(psi);
    const double s = std::abs(b * half) < 1e-8 ? 1.0 : std::sin(b * half) / (b * half);
    // J(b) = int x sin(b x) dx over the length, with its small-b series.
    const double jb = std::abs(b * half) < 1e-4
                          ? b * std::pow(length, 3) / 12.0
                          : 2.0 * (std::sin(b * half) / (b * b) - half * std::cos(b * half) / b);
    const double sy = q * std::sin(psi) * s;
    x.cos_amplitude.push_back(0.0);
    x.sin_amplitude.push_back(-q * std::cos(psi) * s);
    y.cos_amplitude.push_back(0.0);
    y.sin_amplitude.push_back(sy);
    kk.cos_amplitude.push_back(0.0);
    kk.sin_amplitude.push_back(-roll_lever * sy);
    n.cos_amplitude.push_back(q * std::sin(psi) * jb / length);
    n.sin_amplitude.push_back(0.0);
  }
  return HarmonicWaveForce(wavelength, height, std::move(headings), std::move(x), std::move(y), std::move(kk),
                           std::move(n),
                           fmt::format("slender-body Froude-Krylov estimate (uniform sections, depth T/2): "
                                       "surge amplitude {:.4g} N in following seas", q * std::abs(
                                           std::sin(k * half) / (k * half))));
}

}  // namespace capsize::hydro
