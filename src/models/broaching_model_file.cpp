#include "capsize/models/broaching_model_file.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "capsize/core/conventions.hpp"
#include "capsize/core/error.hpp"
#include "capsize/models/broaching_roll_damping.hpp"
#include "capsize/models/hull_wave_force.hpp"
#include "capsize/models/wave_diffraction.hpp"

namespace capsize::models {

using config::Schema;
using config::ValueType;
using config::Field;

namespace {

std::shared_ptr<Schema> coefficient_schema() {
  static const auto s = [] {
    auto c = std::make_shared<Schema>("coefficient", "A number with its provenance.");
    c->add("value", ValueType::number).required().doc("the value, in the unit of the key");
    c->add("source", ValueType::string).doc("where it comes from: table, estimator, assumption");
    return c;
  }();
  return s;
}

Field& coef(Schema& s, const std::string& name, const std::string& unit, const std::string& doc) {
  return s.add(name, ValueType::mapping).of(coefficient_schema()).unit(unit).doc(doc + " ({value, source})");
}

const char* kRequiredPrime[] = {"x_vv", "x_vr", "x_rr", "y_v", "y_r", "y_vvv", "y_vvr", "y_vrr", "y_rrr",
                                "k_v", "n_v", "n_r", "n_vvv", "n_vvr", "n_vrr", "n_rrr"};
const char* kOptionalPrime[] = {"x_phiphi", "y_phi", "y_phiphiphi", "k_r", "k_phi", "k_vvv", "k_vvr", "k_vrr",
                                "k_rrr", "k_phiphiphi", "n_phi", "n_phiphiphi"};

std::shared_ptr<Schema> build_schema() {
  auto root = std::make_shared<Schema>(
      "Manoeuvring-model file",
      "Coefficients of the 4DOF surge-sway-yaw-roll broaching model (Eq. 2.60-2.66): `kind: manoeuvring-model`. "
      "Prime system: X, Y by 1/2 rho L d U^2, K by 1/2 rho L d^2 U^2, N by 1/2 rho L^2 d U^2, v' = v/U, r' = r L/U, "
      "phi in rad; added masses by 1/2 rho L^2 d, J_zz by 1/2 rho L^4 d. Signs: body axes x forward, y starboard, z down.");
  root->add("kind", ValueType::string).required().one_of({"manoeuvring-model"}).doc("document type");
  root->add("name", ValueType::string).required().doc("model name");
  root->add("description", ValueType::string).doc("free text");
  root->add("source", ValueType::string).doc("provenance of the coefficient set");
  root->add("ship", ValueType::string).required().doc("ship file (kind: ship), relative to this file");
  root->add("loading", ValueType::string).doc("loading condition of the ship file (default: its first)");
  root->add("min_speed_froude", ValueType::number).positive().default_value("0.02")
      .doc("Froude number below which the prime-system speed U is held (the derivatives are undefined at U = 0)");

  auto prime = std::make_shared<Schema>("prime derivatives", "Hull derivatives in the prime system.");
  for (const char* k : kRequiredPrime) coef(*prime, k, "-", fmt::format("{}' (prime)", k)).required();
  for (const char* k : kOptionalPrime) coef(*prime, k, "-", fmt::format("{}' (prime), 0 when absent", k));
  root->add("prime_derivatives", ValueType::mapping).required().of(prime).doc("hull derivatives of Eq. 2.60-2.63");

  auto added = std::make_shared<Schema>("added mass", "Added masses and inertias.");
  coef(*added, "mx", "-", "m_x' = -X_udot / (1/2 rho L^2 d)").required();
  coef(*added, "my", "-", "m_y' = -Y_vdot / (1/2 rho L^2 d)").required();
  coef(*added, "jzz", "-", "J_zz' = -N_rdot / (1/2 rho L^4 d)").required();
  coef(*added, "jxx_ratio", "-", "J_xx / I_xx (roll added inertia over the rigid-body roll inertia)").required();
  root->add("added_mass", ValueType::mapping).required().of(added).doc("added masses and inertias");

  auto res = std::make_shared<Schema>("resistance", "Calm-water resistance R(u) = -X_*: a C_T(Fr) table on the wetted area, or a cubic.");
  res->add("fr", ValueType::sequence).elements(ValueType::number).at_least_items(1).doc("Froude numbers, ascending");
  res->add("ct", ValueType::sequence).elements(ValueType::number).at_least_items(1).doc("C_T = R / (1/2 rho S U^2) at each fr");
  coef(*res, "wetted_area", "m^2", "wetted surface S the C_T refer to");
  res->add("polynomial", ValueType::sequence).elements(ValueType::number).doc("[r1, r2, r3]: R = r1 u + r2 u^2 + r3 u^3 in N, u in m/s");
  res->add("source", ValueType::string).doc("provenance");
  res->require_any_of({"ct", "polynomial"});
  res->mutually_exclusive({"ct", "polynomial"});
  root->add("resistance", ValueType::mapping).required().of(res).doc("calm-water resistance");

  auto kt = std::make_shared<Schema>("K_T curve", "K_T(J) = c0 + c1 J + c2 J^2 of one propeller.");
  kt->add("name", ValueType::string).doc("e.g. starboard");
  kt->add("c0", ValueType::number).required().positive().doc("K_T at J = 0");
  kt->add("c1", ValueType::number).required().doc("linear coefficient");
  kt->add("c2", ValueType::number).required().doc("quadratic coefficient");
  kt->add("source", ValueType::string).doc("provenance");
  auto prop = std::make_shared<Schema>("propellers", "Propellers (Eq. 2.29-2.30).");
  coef(*prop, "diameter", "m", "propeller diameter D_p").required();
  coef(*prop, "thrust_deduction", "-", "thrust deduction t_p").required();
  coef(*prop, "wake_fraction", "-", "effective wake fraction w_p").required();
  prop->add("kt", ValueType::sequence).required().elements(ValueType::mapping).of(kt).at_least_items(1)
      .doc("one open-water curve per propeller");
  root->add("propellers", ValueType::mapping).required().of(prop).doc("propellers");

  auto rud = std::make_shared<Schema>("rudders", "Rudders (Eq. 2.31-2.33).");
  coef(*rud, "area", "m^2", "total rudder area A_R (all rudders)").required();
  coef(*rud, "aspect_ratio", "-", "rudder aspect ratio Lambda").required();
  coef(*rud, "a_h", "-", "hull-rudder interaction a_H").required();
  coef(*rud, "x_h", "L", "x_H / L from the CG, + forward").required();
  coef(*rud, "x_r", "L", "x_R / L from the CG, + forward").required();
  coef(*rud, "z_r", "m", "depth of the rudder force centre below the CG, + down").required();
  coef(*rud, "epsilon", "-", "wake ratio rudder/propeller eps_R").required();
  coef(*rud, "kappa", "-", "propeller-rudder interaction kappa_P").required();
  root->add("rudders", ValueType::mapping).required().of(rud).doc("rudders");

  auto roll = std::make_shared<Schema>("roll", "Roll restoring and damping.");
  coef(*roll, "z_h", "m", "depth below the CG of the acting point of X_udot, z_H of Eq. 2.62").required();
  coef(*roll, "damping_alpha", "1/s", "linear damping alpha of phi'' + 2 alpha phi' + gamma phi'^3 + ... (required unless damping_estimate)");
  coef(*roll, "damping_gamma", "s/rad^2", "cubic damping gamma (required unless damping_estimate)");
  auto de = std::make_shared<Schema>("roll damping estimate",
                                     "Roll damping alpha, gamma from an empirical estimator instead of damping_alpha / damping_gamma.");
  de->add("method", ValueType::string).required().one_of({"ikeda"})
      .doc("ikeda: Ikeda's method (Himeno 1981, Kawahara et al. 2009 regressions) at the natural roll frequency, "
           "fitted over 5-25 deg (models/broaching_roll_damping.hpp; as `capsize broaching estimate`)");
  de->add("froude", ValueType::number).positive().default_value("0.3").doc("nominal Fr of the speed the damping is estimated at");
  de->add("midship_coefficient", ValueType::number).positive().at_most(1).doc("C_m (default: from the hull mesh)");
  de->add("bilge_keel_length", ValueType::number).unit("m").non_negative().default_value("0").doc("bilge keel length, each side (0: none)");
  de->add("bilge_keel_breadth", ValueType::number).unit("m").non_negative().default_value("0").doc("bilge keel breadth");
  roll->add("damping_estimate", ValueType::mapping).of(de).doc("damping source instead of damping_alpha / damping_gamma");
  roll->add("gz_angle_deg", ValueType::sequence).elements(ValueType::number).doc("heel angles of a GZ table, ascending from 0 [deg]");
  roll->add("gz", ValueType::sequence).elements(ValueType::number).doc("GZ at those angles [m] (default: GM sin(phi))");
  roll->add("source", ValueType::string).doc("provenance of the GZ table");
  root->add("roll", ValueType::mapping).required().of(roll).doc("roll restoring and damping");

  auto ap = std::make_shared<Schema>("autopilot", "Autopilot (Eq. 2.66, PID of Eq. 3.29).");
  ap->add("gain", ValueType::number).non_negative().default_value("1").doc("rudder gain K_R");
  ap->add("derivative_time", ValueType::number).unit("s").non_negative().default_value("0").doc("T_D");
  ap->add("integral_gain", ValueType::number).unit("1/s").non_negative().default_value("0").doc("K_I");
  ap->add("steering_time", ValueType::number).unit("s").positive().default_value("0.1").doc("steering-gear time constant T_E");
  ap->add("max_angle_deg", ValueType::number).unit("deg").positive().at_most(90).default_value("35").doc("maximum rudder angle");
  ap->add("max_rate_deg_s", ValueType::number).unit("deg/s").positive().doc("maximum rudder rate (default: unlimited)");
  ap->add("source", ValueType::string).doc("provenance");
  root->add("autopilot", ValueType::mapping).of(ap).doc("autopilot settings");

  auto comp = std::make_shared<Schema>("harmonic component", "A(psi) cos(k xi_G) + B(psi) sin(k xi_G), per unit H/lambda.");
  comp->add("cos", ValueType::sequence).elements(ValueType::number).required().doc("A at each heading [N or N m per unit H/lambda]");
  comp->add("sin", ValueType::sequence).elements(ValueType::number).required().doc("B at each heading");
  auto wf = std::make_shared<Schema>("wave forces", "X_W, Y_W, K_W, N_W as functions of xi_G / lambda and heading.");
  wf->add("model", ValueType::string).required().one_of({"slender-froude-krylov", "harmonic", "table", "hull-froude-krylov"})
      .doc("slender-froude-krylov: the uniform-section estimate (hydro/wave_force.hpp); harmonic: the amplitudes below; "
           "table: values over xi_G/lambda per heading (e.g. hull Froude-Krylov tables); "
           "hull-froude-krylov: Froude-Krylov tables computed from the ship file's hull for the case's wave (models/hull_wave_force.hpp)");
  wf->add("heading_step_deg", ValueType::number).unit("deg").positive().at_most(90).default_value("10")
      .doc("hull-froude-krylov: heading spacing of the table (must divide 180)");
  wf->add("nonlinear", ValueType::boolean).default_value("false")
      .doc("hull-froude-krylov: pressure integrated up to the wave surface instead of over the calm-water hull");
  wf->add("diffraction", ValueType::string).one_of({"none", "slender-body"}).default_value("none")
      .doc("hull-froude-krylov: none (Froude-Krylov only) or slender-body: plus the low-encounter-frequency slender-body "
           "diffraction of Y_W, N_W, K_W from Lewis sway added masses of the hull's sections (models/wave_diffraction.hpp)");
  coef(*wf, "roll_lever", "m", "slender-froude-krylov: depth of the wave sway force below the CG (K_W = -lever Y_W)");
  wf->add("wavelength_ratio", ValueType::number).positive().doc("harmonic: the lambda / L the amplitudes hold for");
  wf->add("heading_deg", ValueType::sequence).elements(ValueType::number).doc("harmonic: headings, ascending in [-180, 180]");
  for (const char* c : {"x", "y", "k", "n"}) wf->add(c, ValueType::mapping).of(comp).doc(fmt::format("harmonic: {}_W amplitudes", c));
  auto row = std::make_shared<Schema>("wave-force table row", "X_W, Y_W, K_W, N_W at xi_G/lambda = i / xi_points, per unit H/lambda, at one heading.");
  row->add("heading_deg", ValueType::number).required().unit("deg").at_least(-180).at_most(180).doc("heading from the wave direction");
  for (const char* c : {"x", "y", "k", "n"}) {
    row->add(c, ValueType::sequence).elements(ValueType::number).required().doc(fmt::format("{}_W at the xi_points positions [N or N m per unit H/lambda]", c));
  }
  wf->add("xi_points", ValueType::integer).at_least(2)
      .doc("table: points over one wavelength, xi_G/lambda = i / xi_points; hull-froude-krylov: the same (default 32, >= 4)");
  wf->add("rows", ValueType::sequence).elements(ValueType::mapping).of(row).doc("table: one row per heading, ascending");
  wf->add("source", ValueType::string).doc("provenance");
  root->add("wave_forces", ValueType::mapping).of(wf).doc("wave forces (default: slender-froude-krylov with the roll lever 0)");
  return root;
}

double value(const YAML::Node& n) { return n["value"].as<double>(); }

// wave_forces: {model: hull-froude-krylov}: the tables from the ship's hull for this wave.
std::shared_ptr<const hydro::WaveForce> hull_wave_force(const BroachingModelFile& f, double wavelength, double height) {
  const YAML::Node w = f.wave_forces;
  HullWaveForceOptions o;
  if (w["xi_points"]) o.xi_points = w["xi_points"].as<int>();
  if (w["heading_step_deg"]) o.heading_step_deg = w["heading_step_deg"].as<double>();
  if (w["nonlinear"]) o.nonlinear = w["nonlinear"].as<bool>();
  const std::string diffraction = w["diffraction"] ? w["diffraction"].as<std::string>() : "none";
  try {
    auto fk = hull_froude_krylov_wave_force(f.ship, f.loading, wavelength, height, o);
    if (diffraction == "none") return fk;
    const auto strips = hull_sway_strips(f.ship, f.loading);
    return with_slender_body_diffraction(std::move(fk), strips, f.model.gravity, o.xi_points, o.heading_step_deg);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: wave_forces (hull-froude-krylov): {}", f.model.file, e.what()));
  }
}

std::string source_of(const YAML::Node& n) { return n["source"] ? n["source"].as<std::string>() : std::string("(no source given)"); }

}  // namespace

const config::Schema& manoeuvring_model_schema() {
  static const auto s = build_schema();
  return *s;
}

BroachingModelFile load_broaching_model(const std::string& path, const std::string& loading) {
  return broaching_model_from_node(config::load_checked(path, manoeuvring_model_schema()), path, loading);
}

BroachingModelFile broaching_model_from_node(const YAML::Node& root, const std::string& file,
                                             const std::string& loading_name) {
  namespace fs = std::filesystem;
  BroachingModelFile out;
  const fs::path ship_path = fs::path(file).parent_path() / root["ship"].as<std::string>();
  out.ship = ship::load_ship(ship_path.string());
  const std::string wanted = !loading_name.empty() ? loading_name : root["loading"].as<std::string>("");
  const auto& lc = out.ship.loading(wanted);
  out.loading = lc.name;
  auto& m = out.model;
  auto& prov = m.provenance;
  m.name = root["name"].as<std::string>();
  m.file = file;
  const auto& p = out.ship.particulars;
  m.length = p.length;
  m.draft = p.draft;
  m.mass = p.mass;
  m.rho = out.ship.environment.water_density;
  m.gravity = out.ship.environment.gravity;
  m.ixx = m.mass * lc.kxx * lc.kxx;
  m.izz = m.mass * lc.kzz * lc.kzz;
  m.restoring.gm = lc.gm;
  m.min_speed = root["min_speed_froude"].as<double>(0.02) * std::sqrt(m.gravity * m.length);
  prov["ship"] = fmt::format("{} (loading '{}')", ship_path.string(), lc.name);

  const auto pd = root["prime_derivatives"];
  auto set = [&](const char* key, double& dst) {
    if (const auto n = pd[key]) {
      dst = value(n);
      prov[std::string("prime.") + key] = source_of(n);
    }
  };
  auto& d = m.prime;
  set("x_vv", d.x_vv); set("x_vr", d.x_vr); set("x_rr", d.x_rr); set("x_phiphi", d.x_phiphi);
  set("y_v", d.y_v); set("y_r", d.y_r); set("y_phi", d.y_phi); set("y_vvv", d.y_vvv); set("y_vvr", d.y_vvr);
  set("y_vrr", d.y_vrr); set("y_rrr", d.y_rrr); set("y_phiphiphi", d.y_phiphiphi);
  set("k_v", d.k_v); set("k_r", d.k_r); set("k_phi", d.k_phi); set("k_vvv", d.k_vvv); set("k_vvr", d.k_vvr);
  set("k_vrr", d.k_vrr); set("k_rrr", d.k_rrr); set("k_phiphiphi", d.k_phiphiphi);
  set("n_v", d.n_v); set("n_r", d.n_r); set("n_phi", d.n_phi); set("n_vvv", d.n_vvv); set("n_vvr", d.n_vvr);
  set("n_vrr", d.n_vrr); set("n_rrr", d.n_rrr); set("n_phiphiphi", d.n_phiphiphi);

  const double mass_scale = 0.5 * m.rho * m.length * m.length * m.draft;
  const auto am = root["added_mass"];
  m.mx = value(am["mx"]) * mass_scale;
  m.my = value(am["my"]) * mass_scale;
  m.jzz = value(am["jzz"]) * mass_scale * m.length * m.length;
  m.jxx = value(am["jxx_ratio"]) * m.ixx;
  for (const char* k : {"mx", "my", "jzz", "jxx_ratio"}) prov[std::string("added_mass.") + k] = source_of(am[k]);

  const auto rs = root["resistance"];
  if (rs["polynomial"]) {
    const auto v = rs["polynomial"].as<std::vector<double>>();
    if (v.size() != 3) {
      throw InputError(fmt::format("{}:{}: resistance.polynomial: expected [r1, r2, r3], found {} numbers", file,
                                   rs["polynomial"].Mark().line + 1, v.size()));
    }
    m.resistance.kind = Resistance::Kind::polynomial;
    m.resistance.polynomial = {v[0], v[1], v[2]};
  } else {
    m.resistance.kind = Resistance::Kind::ct_table;
    m.resistance.froude = rs["fr"] ? rs["fr"].as<std::vector<double>>() : std::vector<double>{};
    m.resistance.ct = rs["ct"].as<std::vector<double>>();
    if (!rs["wetted_area"]) throw InputError(fmt::format("{}: resistance.wetted_area: required with a ct table", file));
    m.resistance.wetted_area = value(rs["wetted_area"]);
    prov["resistance.wetted_area"] = source_of(rs["wetted_area"]);
  }
  prov["resistance"] = rs["source"].as<std::string>("(no source given)");

  const auto pr = root["propellers"];
  m.propellers.diameter = value(pr["diameter"]);
  m.propellers.thrust_deduction = value(pr["thrust_deduction"]);
  m.propellers.wake_fraction = value(pr["wake_fraction"]);
  for (const char* k : {"diameter", "thrust_deduction", "wake_fraction"}) prov[std::string("propellers.") + k] = source_of(pr[k]);
  for (const auto& c : pr["kt"]) {
    m.propellers.propellers.push_back({c["c0"].as<double>(), c["c1"].as<double>(), c["c2"].as<double>()});
  }
  prov["propellers.kt"] = pr["kt"][0]["source"].as<std::string>("(no source given)");

  const auto rd = root["rudders"];
  auto& r = m.rudders;
  r.area = value(rd["area"]);
  r.aspect_ratio = value(rd["aspect_ratio"]);
  r.a_h = value(rd["a_h"]);
  r.x_h = value(rd["x_h"]) * m.length;
  r.x_r = value(rd["x_r"]) * m.length;
  r.z_r = value(rd["z_r"]);
  r.epsilon = value(rd["epsilon"]);
  r.kappa = value(rd["kappa"]);
  for (const char* k : {"area", "aspect_ratio", "a_h", "x_h", "x_r", "z_r", "epsilon", "kappa"}) {
    prov[std::string("rudders.") + k] = source_of(rd[k]);
  }

  const auto ro = root["roll"];
  m.z_h = value(ro["z_h"]);
  const YAML::Node estimate = ro["damping_estimate"];
  if (estimate && (ro["damping_alpha"] || ro["damping_gamma"])) {
    throw InputError(fmt::format("{}: roll: give either damping_alpha and damping_gamma or damping_estimate, not both", file));
  }
  if (!estimate) {
    std::string missing;
    for (const char* k : {"damping_alpha", "damping_gamma"}) {
      if (!ro[k]) missing += std::string(missing.empty() ? "" : ", ") + "roll." + k;
    }
    if (!missing.empty()) {
      throw InputError(fmt::format("{}: missing {} (or give roll.damping_estimate: {{method: ikeda}})", file, missing));
    }
    m.roll_alpha = value(ro["damping_alpha"]);
    m.roll_gamma = value(ro["damping_gamma"]);
    for (const char* k : {"damping_alpha", "damping_gamma"}) prov[std::string("roll.") + k] = source_of(ro[k]);
  }
  prov["roll.z_h"] = source_of(ro["z_h"]);
  if (ro["gz"] || ro["gz_angle_deg"]) {
    const auto a = ro["gz_angle_deg"] ? ro["gz_angle_deg"].as<std::vector<double>>() : std::vector<double>{};
    const auto g = ro["gz"] ? ro["gz"].as<std::vector<double>>() : std::vector<double>{};
    if (a.size() != g.size() || a.size() < 2) {
      throw InputError(fmt::format("{}: roll.gz_angle_deg and roll.gz must have the same length (>= 2)", file));
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i] < 0.0 || (i > 0 && !(a[i] > a[i - 1]))) {
        throw InputError(fmt::format("{}: roll.gz_angle_deg must ascend from >= 0 deg", file));
      }
      m.restoring.angle.push_back(deg_to_rad(a[i]));
    }
    m.restoring.gz = g;
    prov["roll.gz"] = ro["source"].as<std::string>("(no source given)");
  }

  if (const auto ap = root["autopilot"]) {
    auto& o = m.autopilot;
    o.gain = ap["gain"].as<double>(1.0);
    o.derivative_time = ap["derivative_time"].as<double>(0.0);
    o.integral_gain = ap["integral_gain"].as<double>(0.0);
    o.steering_time = ap["steering_time"].as<double>(0.1);
    o.max_angle = deg_to_rad(ap["max_angle_deg"].as<double>(35.0));
    if (ap["max_rate_deg_s"]) o.max_rate = deg_to_rad(ap["max_rate_deg_s"].as<double>());
    prov["autopilot"] = ap["source"].as<std::string>("(no source given)");
  }
  out.wave_forces = root["wave_forces"];
  if (estimate) {  // needs the mass, inertias and GM set above
    IkedaDampingOptions o;
    o.froude = estimate["froude"].as<double>(0.3);
    o.midship_coefficient = estimate["midship_coefficient"].as<double>(0.0);
    o.bilge_keel_length = estimate["bilge_keel_length"].as<double>(0.0);
    o.bilge_keel_breadth = estimate["bilge_keel_breadth"].as<double>(0.0);
    IkedaDampingReport ikeda;
    try {
      ikeda = ikeda_broaching_damping(m, out.ship, out.loading, o);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: roll.damping_estimate: {}", file, e.what()));
    }
    m.roll_alpha = ikeda.fit.alpha;
    m.roll_gamma = ikeda.fit.gamma;
    const std::string src = fmt::format("Ikeda (Himeno 1981; Kawahara et al. 2009) at Fr {}, fitted over 5-25 deg (roll.damping_estimate; C_m from {})",
                                        o.froude, ikeda.midship_source);
    prov["roll.damping_alpha"] = src;
    prov["roll.damping_gamma"] = src;
  }
  if (auto e = m.validate(); !e.empty()) throw InputError(fmt::format("{}: {}", file, e));
  return out;
}

std::shared_ptr<const hydro::WaveForce> make_wave_force(const BroachingModelFile& f, double wavelength,
                                                        double height) {
  const auto& m = f.model;
  const YAML::Node w = f.wave_forces;
  const std::string model = w && w["model"] ? w["model"].as<std::string>() : "slender-froude-krylov";
  if (model != "hull-froude-krylov" && w && w["diffraction"] && w["diffraction"].as<std::string>() != "none") {
    throw InputError(fmt::format("{}: wave_forces: diffraction needs model hull-froude-krylov (the hull's sections), not {}",
                                 m.file, model));
  }
  if (model == "slender-froude-krylov") {
    hydro::SlenderFroudeKrylov fk;
    fk.length = m.length;
    fk.draft = m.draft;
    fk.volume = m.mass / m.rho;
    fk.rho = m.rho;
    fk.gravity = m.gravity;
    fk.roll_lever = w && w["roll_lever"] ? w["roll_lever"]["value"].as<double>() : 0.0;
    return std::make_shared<hydro::HarmonicWaveForce>(fk.build(wavelength, height));
  }
  if (model == "hull-froude-krylov") return hull_wave_force(f, wavelength, height);
  // harmonic and table: values per unit steepness for one lambda / L
  const double ratio = w["wavelength_ratio"] ? w["wavelength_ratio"].as<double>() : 0.0;
  if (!(ratio > 0.0)) throw InputError(fmt::format("{}: wave_forces: model {} needs wavelength_ratio", m.file, model));
  if (std::abs(wavelength / m.length - ratio) > 1e-6 * ratio) {
    throw InputError(fmt::format("{}: wave_forces: the {} values hold for lambda/L = {}, the case asks for {}",
                                 m.file, model, ratio, wavelength / m.length));
  }
  const double steepness = height / wavelength;
  if (model == "table") {
    if (!w["xi_points"] || !w["rows"]) throw InputError(fmt::format("{}: wave_forces: model table needs xi_points and rows", m.file));
    const auto np = static_cast<std::size_t>(w["xi_points"].as<int>());
    std::vector<double> headings;
    hydro::TabulatedWaveForce::Grid g[4];
    const char* keys[4] = {"x", "y", "k", "n"};
    for (const auto& r : w["rows"]) {
      headings.push_back(deg_to_rad(r["heading_deg"].as<double>()));
      for (int c = 0; c < 4; ++c) {
        auto v = r[keys[c]].as<std::vector<double>>();
        for (auto& x : v) x *= steepness;
        g[c].push_back(std::move(v));
      }
    }
    return std::make_shared<hydro::TabulatedWaveForce>(wavelength, height, np, headings, g[0], g[1], g[2], g[3],
                                                       w["source"].as<std::string>("wave-force table"));
  }
  if (!w["heading_deg"]) throw InputError(fmt::format("{}: wave_forces: model harmonic needs heading_deg", m.file));
  std::vector<double> headings;
  for (double h : w["heading_deg"].as<std::vector<double>>()) headings.push_back(deg_to_rad(h));
  const double steep = steepness;
  auto comp = [&](const char* key) {
    hydro::HarmonicComponent c;
    if (w[key]) {
      c.cos_amplitude = w[key]["cos"].as<std::vector<double>>();
      c.sin_amplitude = w[key]["sin"].as<std::vector<double>>();
      for (auto& v : c.cos_amplitude) v *= steep;
      for (auto& v : c.sin_amplitude) v *= steep;
    } else {
      c.cos_amplitude.assign(headings.size(), 0.0);
      c.sin_amplitude.assign(headings.size(), 0.0);
    }
    return c;
  };
  return std::make_shared<hydro::HarmonicWaveForce>(wavelength, height, headings, comp("x"), comp("y"), comp("k"),
                                                    comp("n"), w["source"].as<std::string>("harmonic amplitudes"));
}

}  // namespace capsize::models
