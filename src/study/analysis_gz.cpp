// Study analyses `gz` (calm-water righting arms of every loading condition, Eq. 2.41) and
// `gz-waves` (GZ at wave crest / trough amidships and GM(ξ_G) over a head wave: the
// hydrostatic GM_m, GM_a of Table 6-9). Both use the ship file's hull (hydrostatics/ship_hull).
#include <algorithm>
#include <optional>
#include <cmath>

#include <fmt/format.h>

#include "capsize/core/conventions.hpp"
#include "capsize/core/error.hpp"
#include "capsize/hydrostatics/gz.hpp"
#include "capsize/hydrostatics/gz_waves.hpp"
#include "capsize/hydrostatics/ship_hull.hpp"
#include "capsize/io/table.hpp"
#include "capsize/study/stability_plots.hpp"
#include "detail/analyses.hpp"

namespace capsize::study::detail {

using config::Schema;
using config::ValueType;
using io::format_number;
namespace hs = hydrostatics;

double option_number(const YAML::Node& o, const char* key, double fallback) {
  return o && o.IsMap() && o[key] ? o[key].as<double>() : fallback;
}

std::string study_relative_path(const Study& study, const std::string& path) {
  const std::filesystem::path p = path;
  if (p.is_absolute() || study.file.empty()) return p.string();
  return (study.file.parent_path() / p).lexically_normal().string();
}

namespace {

/// 0, step, ..., max [rad] from degrees.
std::vector<double> heel_range(const YAML::Node& o, double max_default_deg, double step_default_deg) {
  const double max_deg = option_number(o, "heel_max", max_default_deg), step_deg = option_number(o, "heel_step", step_default_deg);
  if (!(step_deg > 0.0) || !(max_deg >= step_deg)) throw InputError(fmt::format("study: heel_step {} deg must be > 0 and <= heel_max {} deg", step_deg, max_deg));
  return hs::GzOptions::range(deg_to_rad(max_deg), deg_to_rad(step_deg));
}

std::string angle_text(const std::optional<double>& a) {
  return a ? fmt::format("{:.1f} deg", rad_to_deg(*a)) : std::string("beyond the computed range");
}

std::shared_ptr<Schema> gz_schema() {
  auto s = std::make_shared<Schema>("gz", "Options of the `gz` analysis: calm-water righting arm curves.");
  s->add("loadings", ValueType::sequence).elements(ValueType::string).at_least_items(1)
      .doc("loading conditions of the ship file to compute (default: all)");
  s->add("heel_max", ValueType::number).unit("deg").greater_than(0.0).at_most(180.0).default_value("80").doc("largest heel");
  s->add("heel_step", ValueType::number).unit("deg").greater_than(0.0).at_most(45.0).default_value("5").doc("heel step");
  s->add("free_trim", ValueType::boolean).default_value("true").doc("balance trim at each heel (else hold the upright trim)");
  s->add("flooding_angle", ValueType::number).unit("deg").greater_than(0.0).at_most(90.0)
      .doc("downflooding angle φ_f for the IMO 2008 IS Code 2.2.1 areas (default: none below 40 deg)");
  return s;
}

nlohmann::json run_gz(const AnalysisContext& c, report::Report& r) {
  const YAML::Node& o = c.options;
  std::vector<std::string> names;
  if (o && o["loadings"]) {
    for (const auto& n : o["loadings"]) names.push_back(n.as<std::string>());
  } else {
    for (const auto& l : c.ship.loading_conditions) names.push_back(l.name);
  }
  if (names.empty()) names.push_back({});  // the ship's single mass distribution
  hs::GzOptions go;
  go.heels = heel_range(o, 80.0, 5.0);
  go.free_trim = !(o && o["free_trim"]) || o["free_trim"].as<bool>();
  std::vector<hs::GzCurve> curves;
  std::vector<std::string> labels;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto hull = hs::ship_hull(c.ship, names[i]);  // InputError naming an unknown loading
    if (c.log) c.log(fmt::format("report: gz: {} ({} heels)", hull.loading, go.heels.size()));
    curves.push_back(hs::compute_gz(hull.mesh, hull.load, hull.fluid, go));
    labels.push_back(hull.loading);
    c.progress(i + 1, names.size());
  }
  // IMO 2008 IS Code Part A 2.2 at full scale: a model-scale ship file is Froude-scaled by its `scale`.
  hs::ImoOptions imo_options;
  imo_options.scale = c.ship.scale;
  if (o && o["flooding_angle"]) imo_options.flooding_angle = deg_to_rad(o["flooding_angle"].as<double>());
  std::vector<hs::ImoVerdict> imo;
  for (const auto& cv : curves) imo.push_back(imo_verdict(cv, imo_options));

  auto& section = r.add_section("GZ curves in calm water");
  section.text(fmt::format(
      "Righting arm GZ(φ) = −M_{{X}}/(m g) of the ship file's hull, free to sink{} at every heel (quasi-static, "
      "hydrostatics/gz.hpp); KG from each loading condition's GM. The dotted line is the tangent GZ = GM φ of the "
      "first condition. The odd polynomial of Eq. 2.41 is fitted to each curve for the roll models.",
      go.free_trim ? " and trim" : " (trim held)"));
  std::vector<std::string> head{"φ [deg]"};
  for (const auto& l : labels) head.push_back(fmt::format("GZ {} [m]", l));
  report::Table t{head, {}, "Righting arm in calm water"};
  for (std::size_t k = 0; k < curves.front().points.size(); ++k) {
    std::vector<std::string> row{format_number(rad_to_deg(curves.front().points[k].heel), 3)};
    for (const auto& cv : curves) row.push_back(k < cv.points.size() ? format_number(cv.points[k].gz, 4) : "");
    t.row(row);
  }
  section.table(std::move(t));
  std::vector<plot::GzCurveData> data;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    data.push_back(gz_curve_data(curves[i], labels[i], i == 0 ? plot::LineStyle::solid : plot::LineStyle::dashed));
  }
  auto gz_fig = plot::gz_curves_figure(data, curves.front().gm, c.ship.name + ": GZ in calm water");
  draw_imo_marks(gz_fig.axes(), imo.front());
  if (curves.size() > 1) {
    std::string title = "IMO 2008 IS Code 2.2:";
    for (std::size_t i = 0; i < curves.size(); ++i) title += fmt::format("{} {} {}", i ? "," : "", labels[i], imo[i].pass ? "meets" : "fails");
    gz_fig.axes().title(title);
  }
  section.figure(std::move(gz_fig), "GZ(φ) in calm water for each loading condition; dotted: GM tangent of the first; dashed: "
                                    "the 30 deg and 40 deg (or flooding angle) limits of the IMO 2.2.1 areas.");
  {
    std::vector<std::string> ihead{"IMO 2008 IS Code 2.2", "criterion", "required"};
    for (const auto& l : labels) ihead.push_back(l);
    report::Table it{ihead, {}, imo.front().scale != 1.0
                                    ? fmt::format("General intact-stability criteria at full scale (model Froude-scaled, λ = {:g}: "
                                                  "GZ, GM and areas × λ)", imo.front().scale)
                                    : std::string("General intact-stability criteria")};
    for (std::size_t k = 0; k < imo.front().criteria.size(); ++k) {
      const auto& first = imo.front().criteria[k];
      std::vector<std::string> row{first.clause, first.name, fmt::format("≥ {:g} {}", first.required, first.unit)};
      for (const auto& v : imo) {
        const auto& q = v.criteria[k];
        row.push_back(std::isfinite(q.value) ? fmt::format("{} {}", format_number(q.value, 4), q.pass ? "pass" : "FAIL") : "not assessed");
      }
      it.row(row);
    }
    section.table(std::move(it));
  }

  nlohmann::json out = nlohmann::json::object();
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const auto& cv = curves[i];
    report::Verdict v;
    v.criterion = fmt::format("calm-water stability, {}", labels[i]);
    v.level = cv.gm > 0.0 && cv.max_gz > 0.0 ? report::Verdict::Level::pass : report::Verdict::Level::fail;
    v.outcome = fmt::format("GM {:.4f} m, max GZ {:.4f} m at {:.0f} deg, vanishing at {}", cv.gm, cv.max_gz,
                            rad_to_deg(cv.angle_of_max_gz), angle_text(cv.vanishing_angle));
    v.detail = fmt::format("positive GM and GZ required; dynamic stability {:.4g} m rad", cv.dynamic_stability);
    section.verdict(v);
    report::Verdict iv;
    iv.criterion = fmt::format("IMO 2008 IS Code 2.2 general criteria, {}", labels[i]);
    iv.level = imo[i].pass ? report::Verdict::Level::pass : report::Verdict::Level::fail;
    iv.outcome = imo[i].summary();
    for (const auto& n : imo[i].notes) iv.detail += (iv.detail.empty() ? "" : "; ") + n;
    section.verdict(iv);
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : cv.points) pts.push_back({{"heel_deg", rad_to_deg(p.heel)}, {"gz_m", p.gz}});
    out[labels[i]] = {{"gm_m", cv.gm}, {"kg_m", cv.kg}, {"max_gz_m", cv.max_gz}, {"angle_of_max_gz_deg", rad_to_deg(cv.angle_of_max_gz)},
                      {"vanishing_angle_deg", cv.vanishing_angle ? nlohmann::json(rad_to_deg(*cv.vanishing_angle)) : nlohmann::json(nullptr)},
                      {"dynamic_stability_m_rad", cv.dynamic_stability}, {"points", pts}, {"imo_2008", hs::to_json(imo[i])}};
  }
  return {{"free_trim", go.free_trim}, {"loadings", out}};
}

std::shared_ptr<Schema> gz_waves_schema() {
  auto s = std::make_shared<Schema>("gz-waves", "Options of the `gz-waves` analysis: GZ and GM over a regular wave.");
  s->add("loading", ValueType::string).doc("loading condition of the ship file (default: the first)");
  s->add("wavelength_ratio", ValueType::number).positive().default_value("1").doc("wave length over ship length λ/L");
  s->add("wave_steepness", ValueType::number).positive().at_most(1.0 / 7.0).default_value("0.0366")
      .doc("wave height over length H/λ (0.0366: Ak = 0.115 of the parametric-roll tests, Sec. 6.4)");
  s->add("heading", ValueType::number).unit("deg").at_least(0.0).at_most(180.0).default_value("0")
      .doc("wave heading μ: 0 head seas, 180 following seas");
  s->add("positions", ValueType::integer).at_least(6).at_most(96).default_value("12").doc("crest positions over one wave");
  s->add("heel_max", ValueType::number).unit("deg").greater_than(0.0).at_most(90.0).default_value("60").doc("largest heel");
  s->add("heel_step", ValueType::number).unit("deg").greater_than(0.0).at_most(30.0).default_value("10").doc("heel step");
  return s;
}

nlohmann::json run_gz_waves(const AnalysisContext& c, report::Report& r) {
  const YAML::Node& o = c.options;
  const std::string loading = o && o["loading"] ? o["loading"].as<std::string>() : std::string{};
  const auto hull = hs::ship_hull(c.ship, loading);
  hs::GzWavesOptions w;
  const double ratio = option_number(o, "wavelength_ratio", 1.0), steepness = option_number(o, "wave_steepness", 0.0366);
  const double heading_deg = option_number(o, "heading", 0.0);
  w.wave_length = ratio * c.ship.particulars.length;
  w.wave_height = steepness * w.wave_length;
  w.heading = deg_to_rad(heading_deg);
  w.positions = static_cast<int>(option_number(o, "positions", 12));
  w.harmonics = std::min(2, (w.positions - 1) / 2);
  w.heels = heel_range(o, 60.0, 10.0);
  if (const auto e = w.validate(); !e.empty()) throw InputError("study: gz-waves: " + e);
  if (c.log) c.log(fmt::format("report: gz-waves: {} positions x {} heels on λ/L = {:g}, H/λ = {:g}", w.positions, w.heels.size(), ratio, steepness));
  c.progress(0, 1);
  const auto g = hs::compute_gz_waves(hull.mesh, hull.load, hull.fluid, w);
  c.progress(1, 1);

  const std::string waves = fmt::format("{}, λ/L = {:g}, H/λ = {:.4g} (H = {:.4g} m)",
                                        heading_deg == 0.0 ? "head waves" : fmt::format("waves at μ = {:g} deg", heading_deg),
                                        ratio, steepness, w.wave_height);
  auto& section = r.add_section("GZ and GM in waves");
  section.text(fmt::format(
      "Quasi-static righting arm on a regular Airy wave ({}), {}: the hull balanced in sinkage and trim at each "
      "of {} crest positions ξ_{{G}}/λ over one wave (0: trough amidships, 0.5: crest amidships) and each heel; GM(ξ_{{G}}) "
      "from the small-heel slope. GM_{{m}} (mean change from calm water) and GM_{{a}} (first-harmonic amplitude) are the "
      "hydrostatic inputs of the Mathieu model, as in Table 6-9.",
      waves, hull.loading, w.positions));
  std::vector<std::string> head{"ξ_{G}/λ", "GM [m]"};
  for (double h : w.heels) head.push_back(fmt::format("GZ {:g}° [m]", rad_to_deg(h)));
  report::Table t{head, {}, "GM and GZ over the wave position"};
  for (std::size_t j = 0; j < g.positions.size(); ++j) {
    std::vector<std::string> row{format_number(g.positions[j], 3), format_number(g.gm[j], 4)};
    for (double v : g.gz[j]) row.push_back(format_number(v, 4));
    t.row(row);
  }
  section.table(std::move(t));
  section.figure(plot::gz_curves_figure(gz_wave_curves(g), g.gm_calm, c.ship.name + ": GZ on a wave, " + waves),
                 "GZ(φ) in calm water and with the wave crest and trough amidships.");
  section.figure(plot::gm_over_wave_figure(gm_over_wave_data(g), c.ship.name + ": GM over one wave, " + waves),
                 "GM(ξ_{G}) over one wave: computed points and their Fourier series (2 harmonics).");
  const double gm_min = *std::min_element(g.gm.begin(), g.gm.end());
  const double gm_max = *std::max_element(g.gm.begin(), g.gm.end());
  const std::size_t crest = nearest_position(g, 0.5);
  report::Verdict v;
  v.criterion = fmt::format("GM on the wave, {}", hull.loading);
  v.level = gm_min > 0.0 ? report::Verdict::Level::info : report::Verdict::Level::caution;
  v.outcome = fmt::format("GM {:.4f} to {:.4f} m (calm {:.4f} m); GM_m {:+.4f} m, GM_a {:.4f} m", gm_min, gm_max, g.gm_calm,
                          g.gm_mean_change, g.gm_amp);
  v.detail = gm_min > 0.0 ? "GM stays positive over the wave"
                          : "GM becomes negative on part of the wave: pure loss of stability there";
  section.verdict(v);
  nlohmann::json table = nlohmann::json::array();
  for (std::size_t j = 0; j < g.positions.size(); ++j) table.push_back({{"xi_over_lambda", g.positions[j]}, {"gm_m", g.gm[j]}});
  nlohmann::json crest_gz = nlohmann::json::array();
  for (std::size_t h = 0; h < w.heels.size(); ++h) crest_gz.push_back({{"heel_deg", rad_to_deg(w.heels[h])}, {"gz_m", g.gz[crest][h]}});
  return {{"loading", hull.loading}, {"wavelength_ratio", ratio}, {"wave_steepness", steepness}, {"heading_deg", heading_deg},
          {"gm_calm_m", g.gm_calm}, {"gm_mean_m", g.gm_mean}, {"gm_mean_change_m", g.gm_mean_change}, {"gm_amp_m", g.gm_amp},
          {"gm_min_m", gm_min}, {"gm_max_m", gm_max}, {"gm_over_wave", table}, {"gz_crest", crest_gz}};
}

}  // namespace

Analysis gz_analysis() {
  return {"gz", "righting arm curves GZ(phi) in calm water for the loading conditions (Eq. 2.41)", gz_schema(), run_gz};
}

Analysis gz_waves_analysis() {
  return {"gz-waves", "GZ at wave crest / trough and GM over a head wave: GM_m, GM_a of Table 6-9", gz_waves_schema(), run_gz_waves};
}

}  // namespace capsize::study::detail
