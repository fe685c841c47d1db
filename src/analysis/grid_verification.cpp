#include "capsize/analysis/grid_verification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "capsize/core/conventions.hpp"
#include "capsize/core/error.hpp"
#include "capsize/io/json_number.hpp"

namespace capsize::analysis {

std::string to_string(Convergence c) {
  switch (c) {
    case Convergence::monotonic: return "monotonic";
    case Convergence::oscillatory: return "oscillatory";
    case Convergence::divergent: return "divergent";
    case Convergence::converged: return "converged";
  }
  return "?";
}

std::string GridOptions::validate() const {
  if (!(ratio > 1.0) || !std::isfinite(ratio)) return fmt::format("the refinement ratio must be > 1 (got {})", ratio);
  if (!(theoretical_order > 0.0) || !std::isfinite(theoretical_order)) {
    return fmt::format("the theoretical order must be > 0 (got {})", theoretical_order);
  }
  return {};
}

GridVerification verify_grid(double s1, double s2, double s3, const GridOptions& o) {
  if (const auto p = o.validate(); !p.empty()) throw InputError("verify-grid: " + p);
  if (!std::isfinite(s1) || !std::isfinite(s2) || !std::isfinite(s3)) {
    throw InputError("verify-grid: the three solutions must be finite numbers");
  }
  GridVerification g;
  g.s1 = s1;
  g.s2 = s2;
  g.s3 = s3;
  g.options = o;
  g.epsilon21 = s2 - s1;
  g.epsilon32 = s3 - s2;
  g.order = g.correction_factor = g.richardson_error = g.corrected_error = kNaN;
  g.corrected_solution = g.corrected_uncertainty = g.richardson_solution = kNaN;
  // Differences at round-off level of the solutions count as zero.
  const double scale = std::max({std::abs(s1), std::abs(s2), std::abs(s3)});
  const double tiny = 1e-14 * scale;
  const bool zero21 = std::abs(g.epsilon21) <= tiny, zero32 = std::abs(g.epsilon32) <= tiny;
  if (zero21 && zero32) {
    g.convergence = Convergence::converged;
    g.convergence_ratio = 0.0;
    g.uncertainty = 0.0;
    return g;
  }
  if (zero32) {
    g.convergence = Convergence::divergent;
    g.convergence_ratio = std::numeric_limits<double>::infinity();
    g.uncertainty = kNaN;
    return g;
  }
  g.convergence_ratio = zero21 ? 0.0 : g.epsilon21 / g.epsilon32;
  const double rg = g.convergence_ratio;
  if (rg >= 0.0 && rg < 1.0) {
    g.convergence = Convergence::monotonic;
    if (zero21) {
      g.order = std::numeric_limits<double>::infinity();
      g.richardson_error = g.corrected_error = 0.0;
      g.uncertainty = g.corrected_uncertainty = 0.0;
      g.richardson_solution = g.corrected_solution = s1;
      return g;
    }
    const double r = o.ratio;
    g.order = std::log(g.epsilon32 / g.epsilon21) / std::log(r);
    g.richardson_error = g.epsilon21 / (std::pow(r, g.order) - 1.0);
    g.correction_factor = (std::pow(r, g.order) - 1.0) / (std::pow(r, o.theoretical_order) - 1.0);
    const double d = std::abs(1.0 - g.correction_factor);
    const double e = std::abs(g.richardson_error);
    g.uncertainty = d < 0.125 ? (9.6 * d * d + 1.1) * e : (2.0 * d + 1.0) * e;
    g.corrected_error = g.correction_factor * g.richardson_error;
    g.corrected_solution = s1 - g.corrected_error;
    g.corrected_uncertainty = d < 0.25 ? (2.4 * d * d + 0.1) * e : d * e;
    g.richardson_solution = s1 - g.richardson_error;
  } else if (rg < 0.0 && rg > -1.0) {
    g.convergence = Convergence::oscillatory;
    g.uncertainty = 0.5 * (std::max({s1, s2, s3}) - std::min({s1, s2, s3}));
  } else {
    g.convergence = Convergence::divergent;
    g.uncertainty = kNaN;
  }
  return g;
}

nlohmann::json to_json(const GridVerification& g) {
  nlohmann::json doc = {
      {"inputs", {{"S1", g.s1}, {"S2", g.s2}, {"S3", g.s3}, {"ratio", g.options.ratio}, {"theoretical_order", g.options.theoretical_order}}},
      {"epsilon21", g.epsilon21},
      {"epsilon32", g.epsilon32},
      {"R_G", io::number_or_null(g.convergence_ratio)},
      {"convergence", to_string(g.convergence)},
      {"p_G", io::number_or_null(g.order)},
      {"C_G", io::number_or_null(g.correction_factor)},
      {"delta_RE", io::number_or_null(g.richardson_error)},
      {"richardson_solution", io::number_or_null(g.richardson_solution)},
      {"U_G", io::number_or_null(g.uncertainty)},
      {"U_G_pct_S1", io::number_or_null(g.s1 != 0.0 ? 100.0 * g.uncertainty / std::abs(g.s1) : kNaN)},
      {"U_G_pct_S2", io::number_or_null(g.s2 != 0.0 ? 100.0 * g.uncertainty / std::abs(g.s2) : kNaN)},
      {"correction", io::number_or_null(g.corrected_error)},
      {"corrected_solution", io::number_or_null(g.corrected_solution)},
      {"U_GC", io::number_or_null(g.corrected_uncertainty)}};
  if (g.convergence == Convergence::divergent) {
    doc["note"] = "divergent: |R_G| > 1, the solutions do not converge with refinement and no uncertainty can be estimated";
  }
  if (g.convergence == Convergence::monotonic && std::isinf(g.order)) doc["note"] = "S1 = S2: converged on the two finest grids";
  return doc;
}

GridCurveVerification verify_grid_curve(const std::vector<double>& x, const std::vector<double>& s1,
                                        const std::vector<double>& s2, const std::vector<double>& s3,
                                        const GridOptions& options) {
  if (x.size() != s1.size() || x.size() != s2.size() || x.size() != s3.size()) {
    throw InputError("verify-grid: the abscissa and the three solution columns differ in length");
  }
  if (x.empty()) throw InputError("verify-grid: no rows to verify");
  GridCurveVerification c;
  c.x = x;
  double lo = s2.front(), hi = s2.front();
  for (double v : s2) { lo = std::min(lo, v); hi = std::max(hi, v); }
  c.data_range_s2 = hi - lo;
  double sum_s2 = 0.0, sum_dr = 0.0, sum_sq = 0.0;
  std::size_t used = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    c.points.push_back(verify_grid(s1[i], s2[i], s3[i], options));
    const double u = c.points.back().uncertainty;
    if (!std::isfinite(u)) { ++c.divergent; continue; }
    if (s2[i] == 0.0) continue;
    ++used;
    sum_s2 += std::abs(u / s2[i]);
    sum_sq += (u / s2[i]) * (u / s2[i]);
    if (c.data_range_s2 > 0.0) sum_dr += std::abs(u / c.data_range_s2);
  }
  const double n = static_cast<double>(used);
  c.mean_u_pct_s2 = used ? 100.0 * sum_s2 / n : kNaN;
  c.rss_u_pct_s2 = used ? 100.0 * std::sqrt(sum_sq) / n : kNaN;
  c.mean_u_pct_dr = used && c.data_range_s2 > 0.0 ? 100.0 * sum_dr / n : kNaN;
  return c;
}

nlohmann::json to_json(const GridCurveVerification& c) {
  nlohmann::json points = nlohmann::json::array();
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    auto p = to_json(c.points[i]);
    p["x"] = c.x[i];
    points.push_back(p);
  }
  return {{"points", points},
          {"divergent_points", c.divergent},
          {"DR_S2", c.data_range_s2},
          {"U_G_ave_pct_S2", io::number_or_null(c.mean_u_pct_s2)},
          {"U_G_ave_pct_DR", io::number_or_null(c.mean_u_pct_dr)},
          {"U_G_ave_RSS_pct_S2", io::number_or_null(c.rss_u_pct_s2)}};
}

}  // namespace capsize::analysis
