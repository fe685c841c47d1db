#include "capsize/study/stability_plots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "capsize/core/conventions.hpp"
#include "capsize/nonlinear/mathieu.hpp"

namespace capsize::study {

plot::GzCurveData gz_curve_data(const hydrostatics::GzCurve& curve, std::string label, plot::LineStyle line) {
  plot::GzCurveData d;
  d.label = std::move(label);
  d.line = line;
  for (const auto& p : curve.points) {
    d.heel_deg.push_back(rad_to_deg(p.heel));
    d.gz_m.push_back(p.gz);
  }
  return d;
}

std::size_t nearest_position(const hydrostatics::GzWaves& w, double target) {
  std::size_t best = 0;
  double distance = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < w.positions.size(); ++j) {
    double d = std::abs(w.positions[j] - target);
    d = std::min(d, 1.0 - d);  // periodic in xi/lambda
    if (d < distance) {
      distance = d;
      best = j;
    }
  }
  return best;
}

std::vector<plot::GzCurveData> gz_wave_curves(const hydrostatics::GzWaves& w) {
  std::vector<plot::GzCurveData> curves;
  curves.push_back(gz_curve_data(w.calm, "calm water"));
  const std::size_t crest = nearest_position(w, 0.5), trough = nearest_position(w, 0.0);
  for (const auto& [j, name, line] : {std::tuple{crest, "crest amidships", plot::LineStyle::dashed},
                                      std::tuple{trough, "trough amidships", plot::LineStyle::dotted}}) {
    plot::GzCurveData d;
    d.label = fmt::format("{} (ξ_{{G}}/λ = {:.3g})", name, w.positions.empty() ? 0.0 : w.positions[j]);
    d.line = line;
    if (!w.gz.empty()) {
      for (std::size_t h = 0; h < w.options.heels.size() && h < w.gz[j].size(); ++h) {
        d.heel_deg.push_back(rad_to_deg(w.options.heels[h]));
        d.gz_m.push_back(w.gz[j][h]);
      }
    }
    curves.push_back(std::move(d));
  }
  return curves;
}

plot::GmOverWaveData gm_over_wave_data(const hydrostatics::GzWaves& w) {
  plot::GmOverWaveData d;
  d.position = w.positions;
  d.gm_m = w.gm;
  if (!w.positions.empty()) {  // close the period: the point at 1 repeats the one at 0
    d.position.push_back(1.0);
    d.gm_m.push_back(w.gm.front());
  }
  for (int i = 0; i <= 120; ++i) {
    const double x = i / 120.0;
    d.fit_position.push_back(x);
    d.fit_gm_m.push_back(w.gm_at(x));
  }
  d.gm_calm_m = w.gm_calm;
  d.gm_mean_m = w.gm_mean;
  return d;
}

hydrostatics::ImoVerdict imo_verdict(const hydrostatics::GzCurve& curve, const hydrostatics::ImoOptions& options) {
  std::vector<double> heel, gz;
  for (const auto& p : curve.points) {
    heel.push_back(p.heel);
    gz.push_back(p.gz);
  }
  return hydrostatics::imo_general_criteria(heel, gz, curve.gm, options);
}

void draw_imo_marks(plot::Axes& ax, const hydrostatics::ImoVerdict& imo) {
  ax.vline(30.0, "IMO 2.2 area limits (30, 40 deg or φ_{f})");
  ax.vline(rad_to_deg(imo.area_limit));
  std::size_t failed = 0;
  for (const auto& c : imo.criteria) failed += c.pass ? 0 : 1;
  const std::string at = imo.scale != 1.0 ? fmt::format(" at full scale (λ = {:g})", imo.scale) : std::string{};
  ax.title(failed == 0 ? fmt::format("IMO 2008 IS Code 2.2: all six criteria met{}", at)
                       : fmt::format("IMO 2008 IS Code 2.2: {} of six criteria failed{}", failed, at));
}

plot::Figure gz_figure(const hydrostatics::GzCurve& curve, std::string title, const hydrostatics::ImoVerdict* imo) {
  auto fig = plot::gz_curves_figure({gz_curve_data(curve, "calm water")}, curve.gm, std::move(title));
  if (imo) draw_imo_marks(fig.axes(), *imo);
  return fig;
}

plot::Figure gz_waves_figure(const hydrostatics::GzWaves& w, std::string title) {
  plot::Figure fig(780, 820);
  fig.title(std::move(title));
  auto& top = fig.axes(0);
  plot::draw_gz_curves(top, gz_wave_curves(w), w.gm_calm);
  top.title("GZ in calm water and on the wave");
  auto& bottom = fig.axes(1);
  plot::draw_gm_over_wave(bottom, gm_over_wave_data(w));
  bottom.title(fmt::format("GM over one wave: GM_{{m}} = {:+.4g} m, GM_{{a}} = {:.4g} m", w.gm_mean_change, w.gm_amp));
  return fig;
}

plot::Figure froude_krylov_figure(const hydro::FroudeKrylovTable& t, std::string title) {
  static const char* names[] = {"X (surge)", "Y (sway)", "Z (heave)", "K (roll)", "M (pitch)", "N (yaw)"};
  // Components that vanish by symmetry (Y, K, N in head seas) come out as round-off (1e-15 N);
  // they are drawn as zero rather than as magnified noise.
  double scale = 0.0;
  for (const auto& f : t.forces) for (double v : f) scale = std::max(scale, std::abs(v));
  std::vector<double> position = t.positions;
  if (!position.empty()) position.push_back(1.0);  // close the period
  std::vector<plot::ComponentData> components;
  for (std::size_t c = 0; c < 6; ++c) {
    plot::ComponentData d{names[c], c < 3 ? "N" : "N m", {}};
    double largest = 0.0;
    for (const auto& f : t.forces) {
      d.value.push_back(f[c]);
      largest = std::max(largest, std::abs(f[c]));
    }
    if (!d.value.empty()) d.value.push_back(d.value.front());
    if (largest <= 1e-9 * scale) {
      std::fill(d.value.begin(), d.value.end(), 0.0);
      d.name += " ≈ 0";
    }
    components.push_back(std::move(d));
  }
  return plot::components_over_wave_figure(position, components, std::move(title));
}

plot::InceStruttChartData ince_strutt_chart(double q_max, int zones, int points, double mu) {
  plot::InceStruttChartData chart;
  points = std::max(points, 2);
  for (int n = 1; n <= zones; ++n) chart.zones.push_back({n, {}, {}, {}});
  if (mu > 0.0) {
    for (int n = 1; n <= zones; ++n) chart.damped_zones.push_back({n, {}, {}, {}});
    chart.damped_label = fmt::format("unstable with damping μ = {:.3g}", mu);
  }
  for (int i = 0; i < points; ++i) {
    const double q = q_max * i / (points - 1);
    const auto undamped = nonlinear::ince_strutt_boundaries(q, zones);
    for (std::size_t k = 0; k < undamped.size() && k < chart.zones.size(); ++k) {
      chart.zones[k].q.push_back(q);
      chart.zones[k].p_lower.push_back(undamped[k].p_lower);
      chart.zones[k].p_upper.push_back(undamped[k].p_upper);
    }
    if (mu > 0.0) {
      const auto damped = nonlinear::damped_zone_boundaries(q, mu, zones);
      for (std::size_t k = 0; k < damped.size() && k < chart.damped_zones.size(); ++k) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        chart.damped_zones[k].q.push_back(q);
        chart.damped_zones[k].p_lower.push_back(damped[k].open ? damped[k].p_lower : nan);
        chart.damped_zones[k].p_upper.push_back(damped[k].open ? damped[k].p_upper : nan);
      }
    }
    chart.zone0_q.push_back(q);
    chart.zone0_p_upper.push_back(nonlinear::zone0_upper(q));
  }
  return chart;
}

plot::OperatingLine operating_line(std::string label, const std::vector<nonlinear::LinearStabilityPoint>& scan) {
  plot::OperatingLine line;
  line.label = std::move(label);
  for (const auto& s : scan) {
    line.froude.push_back(s.fr);
    line.p.push_back(s.p);
    line.q.push_back(s.q);
    line.unstable.push_back(!s.stable);
  }
  return line;
}

plot::Figure ince_strutt_with_lines(std::vector<plot::OperatingLine> lines, std::string title) {
  double p_max = 0.0, q_max = 0.0;
  for (const auto& l : lines) {
    for (double p : l.p) if (std::isfinite(p)) p_max = std::max(p_max, p);
    for (double q : l.q) if (std::isfinite(q)) q_max = std::max(q_max, q);
  }
  // Zone n is born at p = n^2/4: the zones born inside the plotted p range (about 1.1 p_max);
  // q a little above the lines. 21 q values: each boundary is a root search (~20 ms).
  const double p_plot = 1.08 * std::max(p_max, 0.0) + 0.02;
  const int zones = std::clamp(static_cast<int>(std::floor(2.0 * std::sqrt(p_plot + 0.1))), 1, 6);
  auto chart = ince_strutt_chart(q_max > 0.0 ? 1.4 * q_max : 1.0, zones, 21);
  chart.lines = std::move(lines);
  return plot::ince_strutt_figure(chart, std::move(title));
}

}  // namespace capsize::study
