#include "capsize/nonlinear/broaching_case.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "capsize/core/conventions.hpp"
#include "capsize/core/error.hpp"

namespace capsize::nonlinear {

using config::Schema;
using config::ValueType;

namespace {

std::shared_ptr<Schema> build_schema() {
  auto root = std::make_shared<Schema>("Broaching case", "One 4DOF broaching run or map: `kind: broaching-case`.");
  root->add("kind", ValueType::string).required().one_of({"broaching-case"}).doc("document type");
  root->add("name", ValueType::string).doc("case name");
  root->add("description", ValueType::string).doc("free text");
  root->add("model", ValueType::string).required().doc("manoeuvring-model file, relative to this file");
  root->add("loading", ValueType::string).doc("loading condition of the ship (default: the model file's)");
  auto wave = std::make_shared<Schema>("wave", "Regular wave.");
  wave->add("length_ratio", ValueType::number).required().positive().doc("lambda / L");
  wave->add("steepness", ValueType::number).required().positive().doc("H / lambda (at most 1/7)");
  root->add("wave", ValueType::mapping).required().of(wave).doc("the wave");
  root->add("froude", ValueType::number).doc("nominal Froude number (> 0); the propeller rate gives it in calm water").default_value("0.3");
  root->add("course_deg", ValueType::number).unit("deg").default_value("0").doc("autopilot course psi_C from the wave direction (0: following seas)");
  root->add("speed_controller_gain", ValueType::number).unit("rev/s per m/s").non_negative().default_value("0")
      .doc("propeller rate n = n_0 + K_u (u_nominal - u); 0 keeps the rate fixed, as in the free-running tests");
  auto ini = std::make_shared<Schema>("initial", "Initial state.");
  ini->add("phase_deg", ValueType::number).unit("deg").default_value("0").doc("360 xi_G / lambda (0: CG at a trough, 180: at a crest)");
  ini->add("speed", ValueType::number).unit("m/s").positive().doc("initial surge speed (default: the nominal speed)");
  ini->add("heading_offset_deg", ValueType::number).unit("deg").default_value("0").doc("psi(0) - psi_C");
  ini->add("roll_deg", ValueType::number).unit("deg").default_value("0").doc("initial roll");
  ini->add("rudder_deg", ValueType::number).unit("deg").default_value("0").doc("initial rudder angle");
  root->add("initial", ValueType::mapping).of(ini).doc("initial conditions");
  auto sim = std::make_shared<Schema>("simulation", "Integration and verdict settings.");
  sim->add("duration", ValueType::number).unit("s").positive().default_value("60").doc("simulated time");
  sim->add("step", ValueType::number).unit("s").positive().default_value("0.05").doc("RK4 step");
  sim->add("capsize_angle_deg", ValueType::number).unit("deg").positive().at_most(180).default_value("90").doc("phi_C of Eq. 2.78");
  sim->add("broaching_heading_deviation_deg", ValueType::number).unit("deg").positive().default_value("30")
      .doc("heading deviation that must be exceeded while Eq. 2.79 holds");
  sim->add("periodic_tolerance", ValueType::number).positive().default_value("0.02")
      .doc("largest change of the state between returns to the Poincare section (speeds by c, angles in rad) for a periodic verdict");
  sim->add("settle_fraction", ValueType::number).greater_than(0).less_than(1).default_value("0.3")
      .doc("last part of the run in which surf-riding is judged");
  root->add("simulation", ValueType::mapping).of(sim).doc("simulation settings");
  auto map = std::make_shared<Schema>("map", "Default ranges of `capsize broaching map`.");
  map->add("fr", ValueType::string).doc("A:B:STEP");
  map->add("course_deg", ValueType::string).doc("A:B:STEP [deg]");
  map->add("phases", ValueType::integer).at_least(1).default_value("1").doc("initial wave phases per cell, evenly over the wave");
  map->add("speeds", ValueType::sequence).elements(ValueType::number).doc("initial speeds as fractions of the nominal speed");
  root->add("map", ValueType::mapping).of(map).doc("verdict map ranges");
  auto wf = std::make_shared<Schema>("case wave forces", "Wave forces for this case instead of the model file's wave_forces section.");
  wf->add("model", ValueType::string).required().one_of({"hull-froude-krylov"})
      .doc("hull-froude-krylov: Froude-Krylov tables from the ship file's hull (models/hull_wave_force.hpp)");
  wf->add("xi_points", ValueType::integer).at_least(4).default_value("32").doc("positions over one wave");
  wf->add("heading_step_deg", ValueType::number).unit("deg").positive().at_most(90).default_value("10").doc("heading spacing (must divide 180)");
  wf->add("nonlinear", ValueType::boolean).default_value("false").doc("pressure up to the wave surface instead of over the calm-water hull");
  wf->add("diffraction", ValueType::string).one_of({"none", "slender-body"}).default_value("none")
      .doc("none (Froude-Krylov only) or slender-body: plus the low-encounter-frequency slender-body diffraction of "
           "Y_W, N_W, K_W (models/wave_diffraction.hpp)");
  wf->add("source", ValueType::string).doc("provenance note");
  root->add("wave_forces", ValueType::mapping).of(wf).doc("override of the model file's wave forces (e.g. hull tables for one case)");
  return root;
}

}  // namespace

const config::Schema& broaching_case_schema() {
  static const auto s = build_schema();
  return *s;
}

std::vector<double> Range::values() const {
  std::vector<double> v;
  if (step <= 0.0) return {first};
  const auto count = static_cast<long>(std::floor((last - first) / step + 1e-9));
  for (long i = 0; i <= count; ++i) v.push_back(first + static_cast<double>(i) * step);
  return v;
}

Range Range::parse(const std::string& text, const std::string& what) {
  std::vector<double> v;
  std::size_t start = 0;
  while (true) {
    const std::size_t colon = text.find(':', start);
    const std::string part = text.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    try {
      std::size_t used = 0;
      v.push_back(std::stod(part, &used));
      if (part.find_first_not_of(" \t", used) != std::string::npos) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throw InputError(fmt::format("{}: expected A:B:STEP or a number, found '{}'", what, text));
    }
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (v.size() == 1) return {v[0], v[0], 0.0};
  if (v.size() != 3 || !(v[2] > 0.0) || v[1] < v[0]) {
    throw InputError(fmt::format("{}: expected A:B:STEP with B >= A and STEP > 0, found '{}'", what, text));
  }
  return {v[0], v[1], v[2]};
}

void BroachingCase::check() const {
  if (!(froude > 0.0)) throw InputError(fmt::format("{}: froude: the nominal Froude number must be > 0 (got {})", file, froude));
  if (!(course >= -kPi - 1e-12 && course <= kPi + 1e-12)) {
    throw InputError(fmt::format("{}: course_deg: the course must lie within [-180, 180] deg (got {})", file, rad_to_deg(course)));
  }
  if (steepness > 1.0 / 7.0) {
    throw InputError(fmt::format("{}: wave.steepness: H/lambda = {} is steeper than breaking (1/7 = 0.1429)", file, steepness));
  }
}

BroachingCase load_broaching_case(const std::string& path) {
  namespace fs = std::filesystem;
  const auto root = config::load_checked(path, broaching_case_schema());
  BroachingCase c;
  c.file = path;
  const auto model_path = (fs::path(path).parent_path() / root["model"].as<std::string>()).string();
  c.model = models::load_broaching_model(model_path, root["loading"].as<std::string>(""));
  c.model_ptr = std::make_shared<models::BroachingModel>(c.model.model);
  if (root["wave_forces"]) c.model.wave_forces = YAML::Clone(root["wave_forces"]);
  c.wavelength_ratio = root["wave"]["length_ratio"].as<double>();
  c.steepness = root["wave"]["steepness"].as<double>();
  c.froude = root["froude"].as<double>(0.3);
  c.course = deg_to_rad(root["course_deg"].as<double>(0.0));
  c.speed_controller_gain = root["speed_controller_gain"].as<double>(0.0);
  if (const auto i = root["initial"]) {
    c.phase = i["phase_deg"].as<double>(0.0) / 360.0;
    if (i["speed"]) c.initial_speed = i["speed"].as<double>();
    c.initial_heading_offset = deg_to_rad(i["heading_offset_deg"].as<double>(0.0));
    c.initial_roll = deg_to_rad(i["roll_deg"].as<double>(0.0));
    c.initial_rudder = deg_to_rad(i["rudder_deg"].as<double>(0.0));
  }
  if (const auto s = root["simulation"]) {
    c.simulation.duration = s["duration"].as<double>(60.0);
    c.simulation.step = s["step"].as<double>(0.05);
    c.simulation.capsize_angle = deg_to_rad(s["capsize_angle_deg"].as<double>(90.0));
    c.simulation.broaching_heading_deviation = deg_to_rad(s["broaching_heading_deviation_deg"].as<double>(30.0));
    c.simulation.periodic_tolerance = s["periodic_tolerance"].as<double>(0.02);
    c.simulation.settle_fraction = s["settle_fraction"].as<double>(0.3);
  }
  if (const auto m = root["map"]) {
    if (m["fr"]) c.map_fr = Range::parse(m["fr"].as<std::string>(), path + ": map.fr");
    if (m["course_deg"]) c.map_course = Range::parse(m["course_deg"].as<std::string>(), path + ": map.course_deg");
    c.map_phases = m["phases"].as<int>(1);
    if (m["speeds"]) c.map_speeds = m["speeds"].as<std::vector<double>>();
  }
  if (auto e = c.simulation.validate(); !e.empty()) throw InputError(path + ": simulation: " + e);
  c.check();
  return c;
}

ResolvedRun resolve_run(const BroachingCase& c, double froude, double course, double phase, double speed_factor) {
  if (!(froude > 0.0)) throw InputError(fmt::format("Fr must be > 0 (got {})", froude));
  if (!(course >= -kPi - 1e-12 && course <= kPi + 1e-12)) {
    throw InputError(fmt::format("course must lie within [-180, 180] deg (got {})", rad_to_deg(course)));
  }
  const auto& m = c.model.model;
  ResolvedRun r;
  r.froude = froude;
  r.course = course;
  r.phase = phase;
  r.nominal_speed = m.speed(froude);
  r.propeller_rate = m.self_propulsion_rate(r.nominal_speed);
  r.initial.phase = phase;
  r.initial.u = speed_factor < 0.0 ? c.initial_speed.value_or(r.nominal_speed) : speed_factor * r.nominal_speed;
  r.initial.psi = course + c.initial_heading_offset;
  r.initial.phi = c.initial_roll;
  r.initial.delta = c.initial_rudder;
  return r;
}

models::Broaching4Dof make_system(const BroachingCase& c, const ResolvedRun& r,
                                  std::shared_ptr<const hydro::WaveForce> wave) {
  models::OperatingOptions o;
  o.propeller_rate = r.propeller_rate;
  o.course = r.course;
  o.target_speed = r.nominal_speed;
  o.autopilot = c.model.model.autopilot;
  o.speed_control.gain = c.speed_controller_gain;
  return models::Broaching4Dof(c.model_ptr, std::move(wave), o);
}

nlohmann::json to_json(const BroachingCase& c) {
  nlohmann::json j = {{"file", c.file},
                      {"model_file", c.model.model.file},
                      {"ship", c.model.ship.name},
                      {"loading", c.model.loading},
                      {"wave", {{"length_ratio", c.wavelength_ratio}, {"steepness", c.steepness},
                                {"wavelength_m", c.wavelength()}, {"height_m", c.wave_height()}}},
                      {"froude", c.froude},
                      {"course_deg", rad_to_deg(c.course)},
                      {"speed_controller_gain", c.speed_controller_gain},
                      {"initial", {{"phase_deg", 360.0 * c.phase},
                                   {"heading_offset_deg", rad_to_deg(c.initial_heading_offset)},
                                   {"roll_deg", rad_to_deg(c.initial_roll)},
                                   {"rudder_deg", rad_to_deg(c.initial_rudder)}}},
                      {"simulation", {{"duration_s", c.simulation.duration}, {"step_s", c.simulation.step},
                                      {"capsize_angle_deg", rad_to_deg(c.simulation.capsize_angle)},
                                      {"broaching_heading_deviation_deg", rad_to_deg(c.simulation.broaching_heading_deviation)},
                                      {"periodic_tolerance", c.simulation.periodic_tolerance},
                                      {"settle_fraction", c.simulation.settle_fraction}}}};
  if (c.initial_speed) j["initial"]["speed_m_s"] = *c.initial_speed;
  return j;
}

}  // namespace capsize::nonlinear
