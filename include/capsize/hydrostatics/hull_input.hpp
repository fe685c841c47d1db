// How a hydrostatic analysis names its hull and loading, resolved in one place for every
// command-line and C++ caller: either a ship file (its `hull:` section, environment and a
// loading condition) or direct values — a hull file or generator with L, B, D, T, and the
// draft, KG, LCG, mass, density and gravity. Direct values override the ship file's.
// Defaults without a ship: density 1025 kg/m^3 (sea water; model tests use 1000), g = 9.81,
// mass = rho V at the draft, LCG = LCB at that draft (zero trim).
// Units: m, kg, kg/m^3, m/s^2.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "capsize/geometry/mesh.hpp"
#include "capsize/hydrostatics/equilibrium.hpp"

namespace capsize::hydrostatics {

struct HullInput {
  std::string ship_file;   ///< kind: ship YAML with a hull section
  std::string loading;     ///< loading condition name (ship file; default the first)
  std::string hull_file;   ///< STL / OBJ / offsets CSV
  std::string generator;   ///< box | wigley | tumblehome
  std::optional<double> length, beam, depth, draft;
  std::optional<double> kg, lcg, mass;
  std::optional<double> density, gravity;
  int stations = 0, waterlines = 0;  ///< generator resolution (0: default); with a ship file, overrides its generated hull's
  bool mirror = false;     ///< hull file holds one side
  bool x_aft = false;      ///< hull file's x points aft
  double scale = 1.0;      ///< hull file unit scale
  std::string validate() const;
};

struct ResolvedHull {
  geometry::Mesh mesh;
  Fluid fluid;
  double draft = 0.0;               ///< design (or given) draft [m]; the upright draft for the mass otherwise
  LoadCase load;                    ///< mass and CG (KG = 0 when unknown)
  bool has_kg = false;
  double model_scale = 1.0;         ///< ship file `scale` (full scale / model); 1 without a ship file
  std::string description;          ///< e.g. "ship onrt.yaml (loading GM 0.0423)"
  nlohmann::json echo;              ///< the resolved inputs, for --json output
};

/// Throws InputError for missing or contradictory inputs.
ResolvedHull resolve_hull(const HullInput& input);

}  // namespace capsize::hydrostatics
