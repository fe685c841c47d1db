// `bodies:` of a CFD case file (kind cfd-case): schema, reading and checks (cfd/body.hpp).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "capsize/cfd/body.hpp"
#include "capsize/core/error.hpp"

namespace capsize::cfd {

using config::Schema;
using config::ValueType;

namespace {
constexpr double kPi = 3.14159265358979323846;

// The inertia tensor about the CG from whichever key the body gives (schema: at most one), checked
// symmetric and positive definite (Eq. 2.1 needs an invertible mass matrix).
Eigen::Matrix3d inertia_of(const YAML::Node& n, const BodyOptions& b, const std::string& file, std::size_t k) {
  const int line = n.Mark().line + 1;
  auto values = [&](const char* key, std::size_t count) {
    const auto seq = n[key];
    if (seq.size() != count) {
      throw InputError(fmt::format("{}:{}: bodies[{}].{}: give {} values, found {}", file, seq.Mark().line + 1, k, key, count, seq.size()));
    }
    std::vector<double> v;
    for (const auto& x : seq) v.push_back(x.as<double>());
    return v;
  };
  Eigen::Matrix3d tensor = Eigen::Matrix3d::Zero();
  std::string key = "inertia";
  if (n["inertia"]) {
    tensor = n["inertia"].as<double>() * Eigen::Matrix3d::Identity();
  } else if (n["radius_of_gyration"]) {
    const double r = n["radius_of_gyration"].as<double>();
    tensor = b.mass * r * r * Eigen::Matrix3d::Identity();
    key = "radius_of_gyration";
  } else if (n["inertia_tensor"]) {
    key = "inertia_tensor";
    const auto v = values("inertia_tensor", 9);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) tensor(i, j) = v[static_cast<std::size_t>(3 * i + j)];
    }
    const double scale = tensor.cwiseAbs().maxCoeff();
    for (int i = 0; i < 3; ++i) {
      for (int j = i + 1; j < 3; ++j) {
        if (std::abs(tensor(i, j) - tensor(j, i)) > 1e-9 * scale) {
          throw InputError(fmt::format("{}:{}: bodies[{}].inertia_tensor: not symmetric: element ({}, {}) = {} but ({}, {}) = {} kg m^2",
                                       file, line, k, i + 1, j + 1, tensor(i, j), j + 1, i + 1, tensor(j, i)));
        }
      }
    }
  } else if (n["radii_of_gyration"]) {
    key = "radii_of_gyration";
    const auto r = values("radii_of_gyration", 3);
    for (int i = 0; i < 3; ++i) tensor(i, i) = b.mass * r[static_cast<std::size_t>(i)] * r[static_cast<std::size_t>(i)];
  } else if (b.free[Dof::roll] || b.free[Dof::pitch] || b.free[Dof::yaw]) {
    throw InputError(fmt::format("{}:{}: bodies[{}]: a body free to rotate needs inertia, radius_of_gyration, inertia_tensor or radii_of_gyration",
                                 file, line, k));
  } else {
    // not used when the rotations are fixed; a uniform body's value keeps the tensor valid
    const double j2 = b.shape == BodyShape::circle ? 0.5 * b.radius * b.radius
                      : b.shape == BodyShape::stl  ? 0.5 * b.section->radius * b.section->radius
                                                   : (b.width * b.width + b.height * b.height) / 12.0;
    tensor = b.mass * j2 * Eigen::Matrix3d::Identity();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (tensor + tensor.transpose()));
  const auto moments = eig.eigenvalues();
  if (!(moments.minCoeff() > 0.0)) {
    throw InputError(fmt::format("{}:{}: bodies[{}].{}: the inertia tensor must be positive definite: its principal moments are "
                                 "{:.6g}, {:.6g}, {:.6g} kg m^2", file, line, k, key, moments[0], moments[1], moments[2]));
  }
  return tensor;
}

// One `prescribed:` entry: the table inline or from CSV, in SI units; InputError naming the key.
TimeTable table_of(const YAML::Node& n, const std::string& file, std::size_t k, std::size_t i, int* dof) {
  const auto name = n["dof"].as<std::string>();
  const int line = n.Mark().line + 1;
  *dof = name == "sway" ? Dof::sway : name == "heave" ? Dof::heave : Dof::roll;
  const std::string column = name == "roll" ? "roll_deg" : name + "_m";
  const double factor = name == "roll" ? kPi / 180.0 : 1.0;
  const std::string key = fmt::format("bodies[{}].prescribed[{}]", k, i);
  TimeTable table;
  table.source = fmt::format("{}:{}: {}", file, line, key);
  if (n["file"]) {
    const std::filesystem::path csv = std::filesystem::path(file).parent_path() / n["file"].as<std::string>();
    table.source = fmt::format("{}:{}: {}.file '{}'", file, line, key, csv.string());
    io::TimeSeries ts;
    try {
      ts = io::read_csv(csv);
      const auto t = ts.column("t_s"), v = ts.column(column);
      table.t.assign(t.begin(), t.end());
      table.value.assign(v.begin(), v.end());
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {} (expected columns t_s and {})", table.source, e.what(), column));
    }
  } else {
    for (const auto& x : n["t_s"]) table.t.push_back(x.as<double>());
    if (!n[column]) throw InputError(fmt::format("{}: {}: give {} (dof {}) with t_s", file, line, key + "." + column, column, name));
    for (const auto& x : n[column]) table.value.push_back(x.as<double>());
    for (const char* other : {"sway_m", "heave_m", "roll_deg"}) {
      if (other != column && n[other]) {
        throw InputError(fmt::format("{}:{}: {}.{}: this entry prescribes {} (give {})", file, line, key, other, name, column));
      }
    }
  }
  if (table.t.size() < 2 || table.t.size() != table.value.size()) {
    throw InputError(fmt::format("{}: need at least two rows and as many {} values as t_s ({} and {})", table.source, column,
                                 table.t.size(), table.value.size()));
  }
  for (std::size_t r = 0; r < table.t.size(); ++r) {
    if (!std::isfinite(table.t[r]) || !std::isfinite(table.value[r])) throw InputError(fmt::format("{}: row {} is not finite", table.source, r + 1));
    if (r > 0 && !(table.t[r] > table.t[r - 1])) {
      throw InputError(fmt::format("{}: t_s must increase strictly: row {} has t = {} s after {} s", table.source, r + 1, table.t[r], table.t[r - 1]));
    }
    table.value[r] *= factor;
  }
  return table;
}

}  // namespace

std::shared_ptr<Schema> body_schema() {
  auto initial = std::make_shared<Schema>("body initial offsets", "The body's offsets at t = 0 from `centre` (released at rest).");
  initial->add("sway", ValueType::number).unit("m").default_value("0").doc("offset across (case x)");
  initial->add("heave", ValueType::number).unit("m").default_value("0").doc("offset up (case y)");
  initial->add("roll_deg", ValueType::number).unit("deg").default_value("0").doc("roll about the centroid, counter-clockwise in the case plane");
  auto added = std::make_shared<Schema>("body added-mass estimate",
                                        "Per DOF: the coupling's added-mass estimate (thesis §3.4.1); it corrects the fluid force for the "
                                        "difference between the body's acceleration and that of the fluid in its region, and matters only "
                                        "when the body's mass or inertia differ from those of that fluid.");
  added->add("sway", ValueType::number).unit("kg").non_negative().default_value("0").doc("sway added mass (per metre of span in 2D)");
  added->add("heave", ValueType::number).unit("kg").non_negative().default_value("0").doc("heave added mass (per metre of span in 2D)");
  added->add("roll", ValueType::number).unit("kg m^2").non_negative().default_value("0").doc("roll added inertia (per metre of span in 2D)");

  auto table = std::make_shared<Schema>("body prescribed motion",
                                        "One prescribed DOF: its offset from `centre` (sway, heave; m) or its angle (roll; deg) against "
                                        "time, linearly interpolated; the table must cover the run, t in [0, time.end]. Inline (t_s with "
                                        "the DOF's column) or from a CSV file with the same column names.");
  table->add("dof", ValueType::string).required().one_of({"sway", "heave", "roll"}).doc("the prescribed degree of freedom (2D)");
  table->add("file", ValueType::string).doc("CSV file (relative to the case file) with columns t_s and sway_m, heave_m or roll_deg");
  table->add("t_s", ValueType::sequence).elements(ValueType::number).at_least_items(2).unit("s").doc("times, strictly increasing");
  table->add("sway_m", ValueType::sequence).elements(ValueType::number).unit("m").doc("dof sway: offset across at each t_s");
  table->add("heave_m", ValueType::sequence).elements(ValueType::number).unit("m").doc("dof heave: offset up at each t_s");
  table->add("roll_deg", ValueType::sequence).elements(ValueType::number).unit("deg").doc("dof roll: angle at each t_s");
  table->mutually_exclusive({"file", "t_s"});
  table->require_any_of({"file", "t_s"});

  auto s = std::make_shared<Schema>("CFD body", "A rigid body in the flow (immersed boundary, 6DOF motion of its free DOFs).");
  s->add("name", ValueType::string).required().doc("name (the folder of its motions.csv when there are several bodies)");
  s->add("shape", ValueType::string).required().one_of({"box", "circle", "stl"})
      .doc("box: a rectangle width x height; circle: radius; stl: the section of a closed STL mesh (file) by the plane x = section_x of its frame");
  s->add("width", ValueType::number).unit("m").positive().doc("box: across (case x)");
  s->add("height", ValueType::number).unit("m").positive().doc("box: vertical (case y)");
  s->add("radius", ValueType::number).unit("m").positive().doc("circle");
  s->add("file", ValueType::string).doc("stl: the mesh (ASCII or binary STL, metres, relative to the case file), closed; its axes x along the span, "
                                        "y across (case x), z up (case y); the section's centroid is the body origin, placed at centre");
  s->add("section_x", ValueType::number).unit("m").doc("stl: the cutting plane x in the mesh's frame; default: the middle of its x extent");
  s->add("centre", ValueType::sequence).required().elements(ValueType::number).at_least_items(2).unit("m")
      .doc("[x, y] of the shape's centroid (the body origin) before the initial offsets");
  s->add("mass", ValueType::number).required().unit("kg").positive().doc("mass (per metre of span in 2D)");
  s->add("cg", ValueType::sequence).elements(ValueType::number).at_least_items(2).unit("m")
      .doc("centre of gravity from the centroid in body axes [across, up]; default [0, 0]");
  s->add("inertia", ValueType::number).unit("kg m^2").positive().doc("roll moment of inertia about the CG (per metre of span in 2D); the tensor is then diagonal with this value on every axis");
  s->add("radius_of_gyration", ValueType::number).unit("m").positive().doc("roll radius of gyration about the CG (instead of inertia)");
  s->add("inertia_tensor", ValueType::sequence).elements(ValueType::number).at_least_items(9).unit("kg m^2")
      .doc("the full inertia tensor about the CG in body axes (x span, y across, z up), 9 values row by row "
           "[Ixx, Ixy, Ixz, Iyx, Iyy, Iyz, Izx, Izy, Izz]; off-diagonals are the tensor's elements, -int(x y) dm; "
           "must be symmetric and positive definite (per metre of span in 2D, where only Ixx, roll, acts)");
  s->add("radii_of_gyration", ValueType::sequence).elements(ValueType::number).at_least_items(3).unit("m")
      .doc("[k_xx, k_yy, k_zz] about the CG in body axes: a diagonal tensor m k^2 (instead of inertia_tensor)");
  s->add("free", ValueType::sequence).elements(ValueType::string)
      .doc("free degrees of freedom, of sway, heave, roll (2D); the others are fixed or prescribed. Default: none (a fixed body)");
  s->add("prescribed", ValueType::sequence).elements(ValueType::mapping).of(table)
      .doc("prescribed degrees of freedom, each from a time table (forced oscillation); its fluid force is in motions.csv");
  s->add("initial", ValueType::mapping).of(initial).doc("initial offsets");
  s->add("added_mass", ValueType::mapping).of(added).doc("added-mass estimate of the coupling, per DOF");
  s->mutually_exclusive({"inertia", "radius_of_gyration", "inertia_tensor", "radii_of_gyration"});
  return s;
}

std::vector<BodyOptions> bodies_from_node(const YAML::Node& bodies, const std::string& file) {
  std::vector<BodyOptions> out;
  if (!bodies) return out;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const auto n = bodies[k];
    const int line = n.Mark().line + 1;
    BodyOptions b;
    b.name = n["name"].as<std::string>();
    auto need = [&](const char* key) {
      if (!n[key]) {
        throw InputError(fmt::format("{}:{}: bodies[{}].{}: required for shape '{}'", file, line, k, key, n["shape"].as<std::string>()));
      }
      return n[key].as<double>();
    };
    if (n["shape"].as<std::string>() == "circle") {
      b.shape = BodyShape::circle;
      b.radius = need("radius");
    } else if (n["shape"].as<std::string>() == "stl") {
      b.shape = BodyShape::stl;
      if (!n["file"]) throw InputError(fmt::format("{}:{}: bodies[{}].file: required for shape 'stl'", file, line, k));
      b.file = (std::filesystem::path(file).parent_path() / n["file"].as<std::string>()).string();
      b.section_x = n["section_x"].as<double>(std::nan(""));
      b.section = load_section(b.file, b.section_x, fmt::format("{}:{}: bodies[{}].file '{}'", file, n["file"].Mark().line + 1, k, b.file));
    } else {
      b.shape = BodyShape::box;
      b.width = need("width");
      b.height = need("height");
    }
    if (n["centre"].size() != 2) {
      throw InputError(fmt::format("{}:{}: bodies[{}].centre: give two values [x, y] (3D bodies are not yet implemented)", file, line, k));
    }
    b.centre = {n["centre"][0].as<double>(), n["centre"][1].as<double>()};
    b.mass = n["mass"].as<double>();
    if (!(b.mass > 0.0)) throw InputError(fmt::format("{}:{}: bodies[{}].mass: must be > 0 kg, found {}", file, line, k, b.mass));
    if (const auto cg = n["cg"]) {
      if (cg.size() != 2) throw InputError(fmt::format("{}:{}: bodies[{}].cg: give two values [across, up]", file, line, k));
      b.cg = {cg[0].as<double>(), cg[1].as<double>()};
    }
    if (const auto f = n["free"]) {
      for (const auto& d : f) {
        const auto dof = d.as<std::string>();
        if (dof == "sway") b.free[Dof::sway] = true;
        else if (dof == "heave") b.free[Dof::heave] = true;
        else if (dof == "roll") b.free[Dof::roll] = true;
        else throw InputError(fmt::format("{}:{}: bodies[{}].free: '{}': expected sway, heave or roll (2D)", file, d.Mark().line + 1, k, dof));
      }
    }
    b.inertia = inertia_of(n, b, file, k);
    if (const auto i = n["initial"]) {
      b.sway0 = i["sway"].as<double>(0.0);
      b.heave0 = i["heave"].as<double>(0.0);
      b.roll0 = i["roll_deg"].as<double>(0.0) * kPi / 180.0;
    }
    if (const auto p = n["prescribed"]) {
      for (std::size_t i = 0; i < p.size(); ++i) {
        int dof = 0;
        auto table = table_of(p[i], file, k, i, &dof);
        const auto d = static_cast<std::size_t>(dof);
        const char* name = dof == Dof::sway ? "sway" : dof == Dof::heave ? "heave" : "roll";
        const int at = p[i].Mark().line + 1;
        if (b.free[d]) throw InputError(fmt::format("{}:{}: bodies[{}].prescribed[{}]: {} is also in free: a DOF is free or prescribed", file, at, k, i, name));
        if (b.is_prescribed(dof)) throw InputError(fmt::format("{}:{}: bodies[{}].prescribed[{}]: {} is prescribed twice", file, at, k, i, name));
        const auto initial = n["initial"];
        const char* initial_key = dof == Dof::roll ? "roll_deg" : name;
        if (initial && initial[initial_key]) {
          throw InputError(fmt::format("{}:{}: bodies[{}].initial.{}: {} is prescribed: its table gives the initial value", file,
                                       initial[initial_key].Mark().line + 1, k, initial_key, name));
        }
        // the table's first value where the run starts (the domain check sees the start pose)
        if (table.t.front() <= 0.0 && table.t.back() >= 0.0) {
          (dof == Dof::sway ? b.sway0 : dof == Dof::heave ? b.heave0 : b.roll0) = table.at(0.0);
        }
        b.prescribed[d] = std::move(table);
      }
    }
    if (const auto a = n["added_mass"]) {
      b.added_mass[Dof::sway] = a["sway"].as<double>(0.0);
      b.added_mass[Dof::heave] = a["heave"].as<double>(0.0);
      b.added_mass[Dof::roll] = a["roll"].as<double>(0.0);
    }
    for (const auto& other : out) {
      if (other.name == b.name) throw InputError(fmt::format("{}:{}: bodies[{}].name: '{}' is used twice", file, line, k, b.name));
    }
    out.push_back(b);
  }
  return out;
}

std::string validate_bodies(const std::vector<BodyOptions>& bodies, const std::array<double, 2>& lower,
                            const std::array<double, 2>& upper, double margin, const std::string& where) {
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const auto& b = bodies[k];
    // the extent at the initial pose: a rotated rectangle's corners, or the circle
    double ex = b.radius, ey = b.radius;
    if (b.shape == BodyShape::box) {
      const double c = std::abs(std::cos(b.roll0)), s = std::abs(std::sin(b.roll0));
      ex = 0.5 * (b.width * c + b.height * s);
      ey = 0.5 * (b.width * s + b.height * c);
    } else if (b.shape == BodyShape::stl) {
      // the rotated section's extent (symmetric about the centroid, conservatively)
      ex = ey = 0.0;
      const double c = std::cos(b.roll0), s = std::sin(b.roll0);
      for (const auto& g : b.section->segments) {
        for (const auto& q : g) {
          ex = std::max(ex, std::abs(c * q.x() - s * q.y()));
          ey = std::max(ey, std::abs(s * q.x() + c * q.y()));
        }
      }
    }
    // a prescribed translation: every position of its table
    auto range = [&](int dof, double initial) {
      const auto& table = b.prescribed[static_cast<std::size_t>(dof)];
      if (table.empty()) return std::array<double, 2>{initial, initial};
      return std::array<double, 2>{*std::min_element(table.value.begin(), table.value.end()),
                                   *std::max_element(table.value.begin(), table.value.end())};
    };
    const auto sx = range(Dof::sway, b.sway0), sy = range(Dof::heave, b.heave0);
    const double x0 = b.centre[0] + sx[0], x1 = b.centre[0] + sx[1], y0 = b.centre[1] + sy[0], y1 = b.centre[1] + sy[1];
    if (x0 - ex < lower[0] + margin || x1 + ex > upper[0] - margin || y0 - ey < lower[1] + margin || y1 + ey > upper[1] - margin) {
      return fmt::format("{}: bodies[{}] '{}': the body (x in [{:.4g}, {:.4g}] m, y in [{:.4g}, {:.4g}] m at t = 0{}) is outside the "
                         "domain [{}, {}] x [{}, {}] m or closer than {:.3g} m (3 cells) to a wall",
                         where, k, b.name, x0 - ex, x1 + ex, y0 - ey, y1 + ey,
                         b.is_prescribed(Dof::sway) || b.is_prescribed(Dof::heave) ? " or on its prescribed path" : "",
                         lower[0], upper[0], lower[1], upper[1], margin);
    }
  }
  return {};
}

std::string validate_prescribed(const std::vector<BodyOptions>& bodies, double end_time) {
  for (const auto& b : bodies) {
    for (const auto& table : b.prescribed) {
      if (table.empty()) continue;
      if (table.t.front() > 0.0 || table.t.back() < end_time) {
        return fmt::format("{}: the table covers t in [{}, {}] s but the run needs [0, {}] s (time.end)", table.source, table.t.front(),
                           table.t.back(), end_time);
      }
    }
  }
  return {};
}

nlohmann::json to_json(const BodyOptions& b) {
  std::vector<std::string> free;
  const char* names[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  nlohmann::json prescribed = nlohmann::json::object();
  for (std::size_t k = 0; k < 6; ++k) {
    if (b.free[k]) free.emplace_back(names[k]);
    if (!b.prescribed[k].empty()) {
      prescribed[names[k]] = {{"source", b.prescribed[k].source}, {"rows", b.prescribed[k].t.size()},
                              {"t_s", {b.prescribed[k].t.front(), b.prescribed[k].t.back()}}};
    }
  }
  return {{"name", b.name},
          {"shape", b.shape == BodyShape::circle ? "circle" : b.shape == BodyShape::stl ? "stl" : "box"},
          {"file", b.file},
          {"section_area_m2", b.area()},
          {"width_m", b.width},
          {"height_m", b.height},
          {"radius_m", b.radius},
          {"centre_m", b.centre},
          {"mass_kg", b.mass},
          {"cg_m", b.cg},
          {"inertia_cg_kg_m2", {{b.inertia(0, 0), b.inertia(0, 1), b.inertia(0, 2)},
                                {b.inertia(1, 0), b.inertia(1, 1), b.inertia(1, 2)},
                                {b.inertia(2, 0), b.inertia(2, 1), b.inertia(2, 2)}}},
          {"free", free},
          {"prescribed", prescribed},
          {"initial_sway_m", b.sway0},
          {"initial_heave_m", b.heave0},
          {"initial_roll_deg", b.roll0 * 180.0 / kPi},
          {"added_mass_sway_kg", b.added_mass[Dof::sway]},
          {"added_mass_heave_kg", b.added_mass[Dof::heave]},
          {"added_mass_roll_kg_m2", b.added_mass[Dof::roll]}};
}

}  // namespace capsize::cfd
