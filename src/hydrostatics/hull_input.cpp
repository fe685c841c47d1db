#include "capsize/hydrostatics/hull_input.hpp"

#include <fmt/format.h>

#include "capsize/core/error.hpp"
#include "capsize/geometry/generators.hpp"
#include "capsize/geometry/mesh_io.hpp"
#include "capsize/hydrostatics/hydrostatics.hpp"
#include "capsize/hydrostatics/ship_hull.hpp"

namespace capsize::hydrostatics {

std::string HullInput::validate() const {
  const int sources = !ship_file.empty() + !hull_file.empty() + !generator.empty();
  if (sources == 0) return "give a hull: --ship FILE.yaml, --hull PATH (stl, obj, csv) or --generator box|wigley|tumblehome";
  if (!ship_file.empty() && sources > 1) return "--ship cannot be combined with --hull or --generator";
  if (!hull_file.empty() && !generator.empty()) return "--hull and --generator are mutually exclusive";
  if (!generator.empty() && (!length || !beam || !depth)) return fmt::format("--generator {} needs --length, --beam and --depth", generator);
  if (!generator.empty() && generator != "box" && !draft) return fmt::format("--generator {} needs --draft (its design waterline)", generator);
  for (const auto& [name, v] : {std::pair{"length", length}, {"beam", beam}, {"depth", depth}, {"draft", draft},
                                {"mass", mass}, {"density", density}, {"gravity", gravity}}) {
    if (v && !(*v > 0.0)) return fmt::format("--{} must be > 0, got {}", name, *v);
  }
  if (kg && !std::isfinite(*kg)) return "--kg must be a finite number";
  if (!(scale > 0.0)) return "--scale must be > 0";
  return {};
}

ResolvedHull resolve_hull(const HullInput& in) {
  if (auto msg = in.validate(); !msg.empty()) throw InputError(msg);
  ResolvedHull r;
  nlohmann::json echo;
  if (!in.ship_file.empty()) {
    auto s = ship::load_ship(in.ship_file);
    if (in.stations > 0 || in.waterlines > 0) {
      // Resolution override for a generated hull (a coarser mesh for a quick look or a CI test).
      auto hull = s.document["hull"];
      if (!hull || !hull["generator"]) {
        throw InputError(fmt::format("{}: --stations and --waterlines apply to a generated hull ('hull: {{generator: ...}}'), "
                                     "not to a hull file",
                                     in.ship_file));
      }
      if (in.stations > 0) hull["stations"] = in.stations;
      if (in.waterlines > 0) hull["waterlines"] = in.waterlines;
    }
    auto sh = ship_hull(s, in.loading);
    r.mesh = std::move(sh.mesh);
    r.fluid = sh.fluid;
    r.load = sh.load;
    r.has_kg = true;
    r.model_scale = s.scale;
    r.draft = sh.design_draft;
    r.description = fmt::format("ship {} (loading {})", in.ship_file, sh.loading);
    echo["ship"] = in.ship_file;
    echo["loading"] = sh.loading;
    echo["kg_from_gm"] = sh.kg_from_gm;
    echo["hull"] = s.document["hull"]["generator"] ? s.document["hull"]["generator"].as<std::string>()
                                                    : s.document["hull"]["file"].as<std::string>("");
  } else {
    if (!in.hull_file.empty()) {
      geometry::HullFileOptions o;
      o.scale = in.scale;
      o.mirror = in.mirror;
      o.x_forward = !in.x_aft;
      r.mesh = geometry::load_hull_file(in.hull_file, o);
      echo["hull"] = in.hull_file;
    } else {
      geometry::GeneratorOptions g;
      g.kind = in.generator;
      g.length = *in.length;
      g.beam = *in.beam;
      g.depth = *in.depth;
      g.draft = in.draft.value_or(0.5 * *in.depth);
      g.stations = in.stations;
      g.waterlines = in.waterlines;
      r.mesh = geometry::generate(g);
      echo["generator"] = in.generator;
      echo["length"] = g.length;
      echo["beam"] = g.beam;
      echo["depth"] = g.depth;
    }
    r.fluid.density = kSeaWaterDensity;
    r.fluid.gravity = kDefaultGravity;
    r.description = r.mesh.source;
  }
  if (in.density) r.fluid.density = *in.density;
  if (in.gravity) r.fluid.gravity = *in.gravity;
  const double depth = geometry::bounding_box(r.mesh).extent().z();
  if (in.draft) {
    if (*in.draft >= depth) {
      throw InputError(fmt::format("--draft {} m is not below the top of the hull ({} m above the keel)", *in.draft, depth));
    }
    r.draft = *in.draft;
  }
  if (in.ship_file.empty()) {
    if (in.mass) {
      r.load.mass = *in.mass;
      if (!in.draft) r.draft = draft_for_mass(r.mesh, r.load.mass, r.fluid);
    } else if (in.draft) {
      r.load.mass = integrate_calm(r.mesh, Pose::at_draft(r.draft), r.fluid.density, r.fluid.gravity).volume * r.fluid.density;
    } else {
      throw InputError("give --draft or --mass (or a ship file) to fix the loading");
    }
    // LCG default: LCB at the upright draft, so the hull floats without trim.
    r.load.cg.x() = in.lcg ? *in.lcg : hydrostatics_at(r.mesh, Pose::at_draft(r.draft), r.fluid.density, r.fluid.gravity).centre_of_buoyancy.x();
    if (in.kg) { r.load.cg.z() = *in.kg; r.has_kg = true; }
  } else {
    if (in.mass) r.load.mass = *in.mass;
    if (in.lcg) r.load.cg.x() = *in.lcg;
    if (in.kg) r.load.cg.z() = *in.kg;
  }
  echo["triangles"] = r.mesh.size();
  echo["density"] = r.fluid.density;
  echo["gravity"] = r.fluid.gravity;
  echo["draft"] = r.draft;
  echo["mass"] = r.load.mass;
  echo["lcg"] = r.load.cg.x();
  echo["kg"] = r.has_kg ? nlohmann::json(r.load.cg.z()) : nlohmann::json(nullptr);
  r.echo = echo;
  return r;
}

}  // namespace capsize::hydrostatics
