#include "capsize/plot/cfd_figures.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "capsize/core/error.hpp"

namespace capsize::plot {
namespace {

SeriesStyle colored(std::size_t i, double width = 2.0) {
  SeriesStyle s;
  s.color = palette_color(i);
  s.width = width;
  return s;
}

SeriesStyle markers(Color color, Marker marker, double size = 9.0) {
  SeriesStyle s;
  s.color = color;
  s.marker = marker;
  s.marker_size = size;
  return s;
}

double panel_height(std::size_t panels) { return std::clamp(140.0 + 220.0 * static_cast<double>(panels), 360.0, 1500.0); }

}  // namespace

Figure cfd_run_figure(const CfdRunPlot& d, std::string title) {
  std::size_t panels = (d.dam_break || !d.front_m.empty() ? 1 : 0) + (d.probes_m.empty() ? 0 : 1);
  for (const auto& b : d.bodies) panels += (b.displacement_m.empty() ? 0 : 1) + (b.roll_deg.empty() ? 0 : 1);
  const bool volume_only = panels == 0;
  if (volume_only) panels = 1;
  Figure fig(820, panel_height(panels));
  fig.title(std::move(title));
  std::size_t p = 0;
  auto next = [&]() -> Axes& { return fig.axes(p++); };
  if (d.dam_break) {
    auto& ax = next();
    ax.title("surge front against Martin & Moyce (1952)");
    ax.x_label("T = t √(2g/a)").y_label("front Z = x/a");
    ax.line("capsize", d.dam_break->T, d.dam_break->Z, colored(0, 2.2));
    ax.scatter(d.dam_break->reference_label, d.dam_break->reference_T, d.dam_break->reference_Z,
               markers(cfd_reference_color(), Marker::circle, 7.0));
  } else if (!d.front_m.empty()) {
    auto& ax = next();
    ax.x_label("time t", "s").y_label("surge front x", "m").legend(LegendPosition::hidden);
    ax.line("front", d.t, d.front_m, colored(0));
  }
  if (!d.probes_m.empty()) {
    auto& ax = next();
    ax.x_label("time t", "s").y_label("free-surface elevation η", "m");
    for (std::size_t i = 0; i < d.probes_m.size(); ++i) ax.line(d.probes_m[i].label, d.t, d.probes_m[i].value, colored(i, 1.6));
  }
  for (const auto& b : d.bodies) {
    if (!b.displacement_m.empty()) {
      auto& ax = next();
      ax.title(b.name).x_label("time t", "s").y_label("displacement from the start", "m");
      for (std::size_t i = 0; i < b.displacement_m.size(); ++i) ax.line(b.displacement_m[i].label, b.t, b.displacement_m[i].value, colored(i));
    }
    if (!b.roll_deg.empty()) {
      auto& ax = next();
      if (b.displacement_m.empty()) ax.title(b.name);
      ax.x_label("time t", "s").y_label("roll φ", "deg").legend(LegendPosition::hidden);
      ax.line("roll", b.t, b.roll_deg, colored(b.displacement_m.size()));
      ax.hline(0.0);
    }
  }
  if (volume_only) {
    auto& ax = next();
    ax.x_label("time t", "s").y_label("water volume change", "%").legend(LegendPosition::hidden);
    ax.line("volume", d.t, d.volume_change_pct, colored(0));
    ax.hline(0.0);
  }
  return fig;
}

Figure grid_study_figure(const GridStudyPlot& d, std::string title) {
  if (d.spacing.size() != d.value.size() || d.value.empty()) {
    throw InputError("grid figure: the spacings and the solutions must have the same (non-zero) count");
  }
  Figure fig(800, 520);
  fig.title(std::move(title));
  auto& ax = fig.axes();
  ax.x_label("relative grid spacing h/h_{1}").y_label(d.quantity.empty() ? std::string("solution S") : d.quantity);
  ax.title(d.convergence.empty() ? std::string{} : "convergence: " + d.convergence);
  const double h_max = *std::max_element(d.spacing.begin(), d.spacing.end());
  if (d.uncertainty && std::isfinite(*d.uncertainty)) {
    const double s1 = d.value.front();
    ax.fill_between(fmt::format("S_{{1}} ± U_{{G}} (U_{{G}} = {:.4g})", *d.uncertainty), {0.0, h_max}, {s1 - *d.uncertainty, s1 - *d.uncertainty},
                    {s1 + *d.uncertainty, s1 + *d.uncertainty}, grid_band_color());
  }
  if (d.extrapolate && d.order && std::isfinite(*d.extrapolate) && std::isfinite(*d.order)) {
    // S(h) = S_RE + (S1 - S_RE) (h/h_1)^p passes through the three solutions when p = p_G.
    std::vector<double> h, s;
    for (int i = 0; i <= 60; ++i) {
      h.push_back(h_max * i / 60.0);
      s.push_back(*d.extrapolate + (d.value.front() - *d.extrapolate) * std::pow(h.back() / d.spacing.front(), *d.order));
    }
    SeriesStyle fit = colored(0, 1.4);
    fit.line = LineStyle::dashed;
    ax.line(fmt::format("S_{{RE}} + C h^{{p}}, p_{{G}} = {:.3g}", *d.order), h, s, fit);
  }
  ax.scatter("S_{1}, S_{2}, S_{3}", d.spacing, d.value, markers(grid_solution_color(), Marker::circle));
  if (d.extrapolate && std::isfinite(*d.extrapolate)) {
    ax.scatter(fmt::format("Richardson S_{{RE}} = {:.5g}", *d.extrapolate), {0.0}, {*d.extrapolate}, markers(palette_color(1), Marker::square));
  }
  if (d.corrected && std::isfinite(*d.corrected)) {
    ax.scatter(fmt::format("corrected S_{{C}} = {:.5g}", *d.corrected), {0.0}, {*d.corrected}, markers(palette_color(3), Marker::triangle));
  }
  ax.x_limits(0.0, 1.1 * h_max);
  return fig;
}

Figure grid_curve_figure(const GridCurvePlot& d, std::string title) {
  const std::size_t n = d.x.size();
  if (d.s1.size() != n || d.s2.size() != n || d.s3.size() != n || d.uncertainty.size() != n) {
    throw InputError("grid curve figure: x, S1, S2, S3 and U_G must have the same length");
  }
  Figure fig(820, 520);
  fig.title(std::move(title));
  auto& ax = fig.axes();
  ax.x_label(d.x_name).y_label("solution S");
  std::vector<double> lo(n), hi(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = std::isfinite(d.uncertainty[i]) ? d.uncertainty[i] : 0.0;
    lo[i] = d.s1[i] - u;
    hi[i] = d.s1[i] + u;
  }
  ax.fill_between("S_{1} ± U_{G} (0 where divergent)", d.x, lo, hi, grid_band_color());
  ax.line("S_{1} (finest)", d.x, d.s1, colored(0, 2.2));
  SeriesStyle s2 = colored(1, 1.6);
  s2.line = LineStyle::dashed;
  ax.line("S_{2}", d.x, d.s2, s2);
  SeriesStyle s3 = colored(3, 1.6);
  s3.line = LineStyle::dotted;
  ax.line("S_{3} (coarsest)", d.x, d.s3, s3);
  return fig;
}

}  // namespace capsize::plot
