#include "capsize/analysis/comparison_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "capsize/core/conventions.hpp"
#include "capsize/core/error.hpp"
#include "capsize/io/json_number.hpp"

namespace capsize::analysis {

std::string ComparisonOptions::validate() const {
  if (range < 0.0) return "the data range DR must be >= 0 (0: max D - min D)";
  if (reference < 0.0) return "the reference value must be >= 0 (0: max |D|)";
  if (!(zero_tolerance >= 0.0)) return "the zero tolerance must be >= 0";
  return {};
}

ComparisonResult compare_series(std::span<const double> x_d, std::span<const double> d, std::span<const double> x_s,
                                std::span<const double> s, const ComparisonOptions& o) {
  if (const auto p = o.validate(); !p.empty()) throw InputError("compare: " + p);
  if (x_d.size() != d.size() || x_s.size() != s.size()) throw InputError("compare: abscissa and values differ in length");
  if (d.empty() || s.empty()) throw InputError("compare: both series need at least one point");
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!std::isfinite(d[i]) || !std::isfinite(x_d[i])) throw InputError(fmt::format("compare: reference point {} is not finite", i + 1));
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s[i]) || !std::isfinite(x_s[i])) throw InputError(fmt::format("compare: candidate point {} is not finite", i + 1));
    if (i > 0 && !(x_s[i] > x_s[i - 1])) {
      throw InputError(fmt::format("compare: the candidate's abscissa must increase strictly (point {}: {} after {})", i + 1, x_s[i], x_s[i - 1]));
    }
  }
  ComparisonResult r;
  r.options = o;
  const double lo = x_s.front(), hi = x_s.back();
  const double slack = 1e-9 * std::max(1.0, std::abs(hi - lo));
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double x = x_d[i];
    if (x < lo - slack || x > hi + slack) {
      ++r.dropped;
      continue;
    }
    double sv;
    if (s.size() == 1) {
      sv = s[0];
    } else {
      auto it = std::upper_bound(x_s.begin(), x_s.end(), x);
      std::size_t k = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(it - x_s.begin(), 1, static_cast<std::ptrdiff_t>(s.size() - 1)));
      const double w = std::clamp((x - x_s[k - 1]) / (x_s[k] - x_s[k - 1]), 0.0, 1.0);
      sv = s[k - 1] + w * (s[k] - s[k - 1]);
    }
    r.points.push_back({x, d[i], sv, d[i] - sv, 0.0, 0.0});
  }
  if (r.points.empty()) {
    throw InputError(fmt::format("compare: the series do not overlap (reference abscissa {}..{}, candidate {}..{})",
                                 *std::min_element(x_d.begin(), x_d.end()), *std::max_element(x_d.begin(), x_d.end()), lo, hi));
  }
  double dmin = r.points.front().d, dmax = dmin, absmax = 0.0;
  for (const auto& p : r.points) {
    dmin = std::min(dmin, p.d);
    dmax = std::max(dmax, p.d);
    absmax = std::max(absmax, std::abs(p.d));
  }
  r.data_range = o.range > 0.0 ? o.range : dmax - dmin;
  r.reference = o.reference > 0.0 ? o.reference : absmax;
  const double zero = o.zero_tolerance * absmax;
  const auto n = static_cast<double>(r.points.size());
  double sum_d = 0.0, sum_dr = 0.0, sum_sq_d = 0.0, sum_sq_ref = 0.0;
  std::size_t used_d = 0;
  double best_d = -1.0, best_dr = -1.0;
  for (auto& p : r.points) {
    p.e_pct_dr = r.data_range > 0.0 ? 100.0 * p.e / r.data_range : kNaN;
    if (std::abs(p.d) > zero && absmax > 0.0) {
      p.e_pct_d = 100.0 * p.e / p.d;
      sum_d += std::abs(p.e / p.d);
      sum_sq_d += (p.e / p.d) * (p.e / p.d);
      ++used_d;
      if (std::abs(p.e_pct_d) > best_d) { best_d = std::abs(p.e_pct_d); r.max_e_pct_d = p.e_pct_d; r.max_e_pct_d_at = p.x; }
    } else {
      p.e_pct_d = kNaN;
      ++r.zero_d;
    }
    if (r.data_range > 0.0) {
      sum_dr += std::abs(p.e / r.data_range);
      if (std::abs(p.e_pct_dr) > best_dr) { best_dr = std::abs(p.e_pct_dr); r.max_e_pct_dr = p.e_pct_dr; r.max_e_pct_dr_at = p.x; }
    }
    if (r.reference > 0.0) sum_sq_ref += (p.e / r.reference) * (p.e / r.reference);
  }
  if (used_d > 0) {
    const auto nd = static_cast<double>(used_d);
    r.mean_abs_e_pct_d = 100.0 * sum_d / nd;
    r.rss_e_pct_d = 100.0 * std::sqrt(sum_sq_d) / nd;
  } else {
    r.mean_abs_e_pct_d = r.rss_e_pct_d = r.max_e_pct_d = r.max_e_pct_d_at = kNaN;
  }
  if (r.data_range > 0.0) {
    r.mean_abs_e_pct_dr = 100.0 * sum_dr / n;
  } else {
    r.mean_abs_e_pct_dr = r.max_e_pct_dr = r.max_e_pct_dr_at = kNaN;
  }
  r.rss_e_pct_reference = r.reference > 0.0 ? 100.0 * std::sqrt(sum_sq_ref) / n : kNaN;
  return r;
}

ComparisonResult compare_values(std::span<const double> d, std::span<const double> s, const ComparisonOptions& o) {
  if (d.size() != s.size()) {
    throw InputError(fmt::format("compare: {} reference values but {} candidate values", d.size(), s.size()));
  }
  std::vector<double> x(d.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<double>(i);
  return compare_series(x, d, x, s, o);
}

nlohmann::json to_json(const ComparisonResult& r) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : r.points) {
    points.push_back({{"x", p.x}, {"D", p.d}, {"S", p.s}, {"E", p.e}, {"E_pct_D", io::number_or_null(p.e_pct_d)},
                      {"E_pct_DR", io::number_or_null(p.e_pct_dr)}});
  }
  return {{"points_compared", r.points.size()},
          {"points_dropped", r.dropped},
          {"points_with_zero_D", r.zero_d},
          {"DR", r.data_range},
          {"reference", r.reference},
          {"E_ave_pct_D", io::number_or_null(r.mean_abs_e_pct_d)},
          {"E_ave_pct_DR", io::number_or_null(r.mean_abs_e_pct_dr)},
          {"E_ave_RSS_pct_D", io::number_or_null(r.rss_e_pct_d)},
          {"E_RSS_pct_reference", io::number_or_null(r.rss_e_pct_reference)},
          {"max_E_pct_D", {{"value", io::number_or_null(r.max_e_pct_d)}, {"x", io::number_or_null(r.max_e_pct_d_at)}}},
          {"max_E_pct_DR", {{"value", io::number_or_null(r.max_e_pct_dr)}, {"x", io::number_or_null(r.max_e_pct_dr_at)}}},
          {"points", points}};
}

}  // namespace capsize::analysis
