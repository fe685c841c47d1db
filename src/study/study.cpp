#include "capsize/study/study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include <fmt/format.h>

#include "capsize/core/conventions.hpp"
#include "capsize/core/error.hpp"
#include "capsize/core/text.hpp"
#include "capsize/core/version.hpp"
#include "capsize/report/ship_report.hpp"
#include "capsize/ship/summary.hpp"
#include "detail/analyses.hpp"

namespace capsize::study {

using config::Schema;
using config::ValueType;

namespace {

std::shared_ptr<Schema> encounter_schema() {
  auto s = std::make_shared<Schema>("encounter", "Options of the `encounter` analysis: speeds and wave condition.");
  s->add("froude", ValueType::sequence).elements(ValueType::number).at_least_items(2)
      .doc("Froude numbers of the table, increasing (default: froude_min to froude_max by froude_step)");
  s->add("froude_min", ValueType::number).non_negative().default_value("0").doc("first Froude number");
  s->add("froude_max", ValueType::number).positive().default_value("0.6").doc("last Froude number");
  s->add("froude_step", ValueType::number).positive().default_value("0.05").doc("Froude number step");
  s->add("wavelength_ratio", ValueType::number).positive().default_value("1").doc("wave length over ship length λ/L");
  s->add("heading", ValueType::number).unit("deg").at_least(0.0).at_most(180.0).default_value("0")
      .doc("wave heading μ: 0 head seas, 180 following seas");
  s->mutually_exclusive({"froude", "froude_min"});
  s->mutually_exclusive({"froude", "froude_max"});
  s->mutually_exclusive({"froude", "froude_step"});
  s->rule([](const YAML::Node& node, std::vector<config::Issue>& issues) {
    const auto lo = node["froude_min"].as<double>(0.0), hi = node["froude_max"].as<double>(0.6);
    if (!node["froude"] && !(hi > lo)) issues.push_back({"", 0, 0, "froude_max", "froude_max must exceed froude_min"});
    if (node["froude"] && node["froude"].IsSequence()) {
      for (std::size_t i = 1; i < node["froude"].size(); ++i) {
        if (!(node["froude"][i].as<double>(0.0) > node["froude"][i - 1].as<double>(0.0))) {
          issues.push_back({"", node["froude"][i].Mark().line + 1, node["froude"][i].Mark().column + 1,
                            fmt::format("froude[{}]", i), "Froude numbers must increase"});
          break;
        }
      }
    }
  });
  return s;
}

nlohmann::json run_particulars(const AnalysisContext& c, report::Report& r) {
  const auto summary = ship::summarize(c.ship);
  report::add_ship_section(r, c.ship, summary);
  return ship::to_json(c.ship, summary);
}

nlohmann::json run_encounter(const AnalysisContext& c, report::Report& r) {
  const YAML::Node& o = c.options;
  std::vector<double> froude;
  if (o && o["froude"]) {
    for (const auto& v : o["froude"]) froude.push_back(v.as<double>());
  } else {
    const double lo = o && o["froude_min"] ? o["froude_min"].as<double>() : 0.0;
    const double hi = o && o["froude_max"] ? o["froude_max"].as<double>() : 0.6;
    const double step = o && o["froude_step"] ? o["froude_step"].as<double>() : 0.05;
    for (long i = 0;; ++i) {
      const double fr = lo + static_cast<double>(i) * step;
      if (fr > hi + 1e-9 * step) break;
      froude.push_back(std::round(fr * 1e9) / 1e9);
    }
  }
  const double ratio = o && o["wavelength_ratio"] ? o["wavelength_ratio"].as<double>() : 1.0;
  const double heading_deg = o && o["heading"] ? o["heading"].as<double>() : 0.0;
  const auto& p = c.ship.particulars;
  const double g = c.ship.environment.gravity;
  const double omega = wave_frequency_from_length(ratio * p.length, g);
  std::vector<ship::SpeedRow> rows;
  for (double fr : froude) {
    ship::SpeedRow row;
    row.froude = fr;
    row.speed = speed_from_froude(fr, p.length, g);
    row.encounter_frequency = encounter_frequency(omega, row.speed, deg_to_rad(heading_deg), g);
    row.encounter_period = row.encounter_frequency == 0.0 ? INFINITY : 2.0 * kPi / std::abs(row.encounter_frequency);
    rows.push_back(row);
    c.progress(rows.size(), froude.size());
  }
  const auto summary = ship::summarize(c.ship, {});
  const std::string waves = heading_deg == 0.0 ? fmt::format("head waves, λ/L = {:g}", ratio)
                                               : fmt::format("waves at μ = {:g} deg, λ/L = {:g}", heading_deg, ratio);
  report::add_encounter_section(r, c.ship, summary.roll_period_estimate, rows, waves);
  nlohmann::json table = nlohmann::json::array();
  for (const auto& row : rows) {
    table.push_back({{"froude", row.froude}, {"speed_m_s", row.speed}, {"encounter_frequency_rad_s", row.encounter_frequency},
                     {"encounter_period_s", row.encounter_period}});
  }
  nlohmann::json crossings = nlohmann::json::array();
  for (const auto& x : report::principal_resonance(c.ship, summary.roll_period_estimate, rows)) {
    crossings.push_back({{"loading", x.loading}, {"roll_frequency_estimate_rad_s", x.roll_frequency},
                         {"froude", x.froude >= 0.0 ? nlohmann::json(x.froude) : nlohmann::json(nullptr)}});
  }
  return {{"wavelength_ratio", ratio}, {"heading_deg", heading_deg}, {"wave_frequency_rad_s", omega},
          {"table", table}, {"principal_resonance", crossings}};
}

std::vector<std::string> analysis_names() {
  std::vector<std::string> names;
  for (const auto& a : analyses()) names.push_back(a.name);
  return names;
}

std::shared_ptr<Schema> build_study_schema() {
  auto s = std::make_shared<Schema>("Study file", "A ship and the analyses gathered into one report: `kind: study`.");
  s->add("kind", ValueType::string).required().one_of({"study"}).doc("document type");
  s->add("title", ValueType::string).doc("report title (default: the ship's name)");
  s->add("description", ValueType::string).doc("free text shown under the title");
  s->add("ship", ValueType::string).required().doc("ship file (kind: ship), relative to the study file");
  s->add("analyses", ValueType::sequence).elements(ValueType::string).required().at_least_items(1).one_of(analysis_names())
      .doc("the analyses to run, in any order (the report keeps the order of this list)");
  for (const auto& a : analyses()) {
    if (a.options) s->add(a.name, ValueType::mapping).of(a.options).doc("options of the `" + a.name + "` analysis");
  }
  return s;
}

std::string now_utc() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M UTC", &tm);
  return buffer;
}

}  // namespace

const std::vector<Analysis>& analyses() {
  static const std::vector<Analysis> table = {
      {"particulars", "ship particulars, derived quantities and loading conditions with their sources", nullptr, run_particulars},
      {"encounter", "encounter frequency over Fr against the principal parametric resonance 2 omega_phi", encounter_schema(), run_encounter},
      detail::gz_analysis(),
      detail::gz_waves_analysis(),
      detail::parametric_roll_zones_analysis(),
      detail::broaching_map_analysis(),
  };
  return table;
}

const config::Schema& study_schema() {
  static const std::shared_ptr<Schema> schema = build_study_schema();
  return *schema;
}

Study load_study(const std::filesystem::path& path) {
  Study s;
  s.document = config::load_checked(path.string(), study_schema());
  s.file = path;
  const auto& d = s.document;
  s.title = d["title"] ? d["title"].as<std::string>() : std::string{};
  s.description = d["description"] ? d["description"].as<std::string>() : std::string{};
  const std::filesystem::path ship = d["ship"].as<std::string>();
  s.ship_file = (ship.is_absolute() ? ship : path.parent_path() / ship).lexically_normal();
  std::error_code ec;
  if (!std::filesystem::exists(s.ship_file, ec)) {
    throw InputError(fmt::format("{}:{}:{}: ship: file '{}' not found (resolved to '{}', relative to the study file)",
                                 path.string(), d["ship"].Mark().line + 1, d["ship"].Mark().column + 1, ship.string(),
                                 s.ship_file.string()));
  }
  for (const auto& a : d["analyses"]) s.analyses.push_back(a.as<std::string>());
  return s;
}

std::string ReportOptions::validate() const {
  if (out_dir.empty()) return "no output folder given";
  if (file_name.empty() || file_name.find('/') != std::string::npos) return "file_name must be a plain file name";
  return {};
}

ReportResult write_report(const Study& study, const ReportOptions& options, const std::function<void(const std::string&)>& log,
                          const ProgressFactory& progress) {
  if (const auto error = options.validate(); !error.empty()) throw InputError("report: " + error);
  auto say = [&log](const std::string& line) { if (log) log(line); };
  const ship::Ship ship = ship::load_ship(study.ship_file.string());
  report::Report r(study.title.empty() ? ship.name : study.title);
  r.subtitle(study.description.empty() ? "Stability in waves: capsize study report" : study.description);
  r.meta("ship", fmt::format("{} ({})", ship.name, study.ship_file.string()));
  if (!ship.source.empty()) r.meta("data source", ship.source);
  if (!study.file.empty()) r.meta("study file", study.file.string());
  std::vector<std::string> listed = study.analyses;
  r.meta("analyses", join(listed, ", "));
  r.meta("capsize version", version());
  r.meta("generated", now_utc());

  ReportResult result;
  result.summary["study"] = {{"title", r.title()}, {"file", study.file.string()}, {"ship_file", study.ship_file.string()},
                             {"analyses", study.analyses}};
  result.summary["analyses"] = nlohmann::json::object();
  for (const auto& name : study.analyses) {
    const auto it = std::find_if(analyses().begin(), analyses().end(), [&](const Analysis& a) { return a.name == name; });
    if (it == analyses().end()) throw InputError(fmt::format("study: unknown analysis '{}'", name));
    say(fmt::format("report: {} ({})", it->name, it->description));
    const YAML::Node options_node = study.document.IsMap() ? study.document[name] : YAML::Node(YAML::NodeType::Undefined);
    ProgressCallback callback = progress ? progress(name) : ProgressCallback{};
    if (!callback) callback = [](std::size_t, std::size_t) {};
    AnalysisContext context{study, ship, options_node, log, callback};
    result.summary["analyses"][name] = it->run(context, r);
    if (progress) progress({});  // the analysis's last progress line before the next log line
  }
  result.html = options.out_dir / options.file_name;
  r.write(result.html);
  result.summary["report"] = r.outline();
  result.summary["report"]["file"] = result.html.string();
  say(fmt::format("report: wrote {}", result.html.string()));
  return result;
}

}  // namespace capsize::study
