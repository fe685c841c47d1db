// Frequency-dependent heave and pitch added mass and radiation damping of a hull by strip theory:
// 2D sectional a33(omega), b33(omega) of each station's actual offsets by Frank's close-fit source
// method (hydro/section_radiation.hpp), integrated along the length with the speed terms of
// Salvesen, Tuck & Faltinsen (1970, "Ship motions and sea loads", Trans. SNAME 78, Table 1 without
// the transom terms), converted to this model's axes (h up, theta bow up, x forward from the CG,
// so that a section moves by h + x theta; STF's pitch is bow down, which flips the couplings):
//   A33 = int a33 dx                       B33 = int b33 dx
//   A35 = int x a33 dx + U / w^2 B33        B35 = int x b33 dx - U A33
//   A53 = int x a33 dx - U / w^2 B33        B53 = int x b33 dx + U A33
//   A55 = int x^2 a33 dx + U^2 / w^2 A33    B55 = int x^2 b33 dx + U^2 / w^2 B33
// where row 3 is the heave force and row 5 the bow-up moment, F = -A [h'', theta''] - B [h', theta'].
// Omega is the frequency of oscillation (the encounter frequency in waves); no 3D end correction.
//
// Stations: equal strips over the hull's length at the calm upright floating position; each
// section's starboard half contour is sampled by rays from the centreline waterline point
// (the farthest crossing of the section's mesh cut at angles from the keel to the waterline), so
// sections must be star-shaped from that point (true for ordinary hull sections below water).
// Sections shallower than 1e-3 of the deepest are skipped (counted in `skipped`).
// Units: SI; omega [rad/s], U [m/s].
#pragma once

#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "capsize/geometry/mesh.hpp"
#include "capsize/hydrostatics/equilibrium.hpp"

namespace capsize::models {

struct StripSection {
  double lever = 0.0;   ///< x - x_G [m], + forward (hull frame)
  double width = 0.0;   ///< strip length dx [m]
  std::vector<Eigen::Vector2d> offsets;  ///< starboard half, waterline to keel (y, z) [m]
};

struct StripSections {
  std::vector<StripSection> sections;
  int skipped = 0;
  double density = 1025.0, gravity = 9.81;
};

/// Cuts the hull at `stations` equal strips at the calm floating position with `points` offsets
/// per half section. InputError for stations < 4 or points < 4.
StripSections strip_sections(const geometry::Mesh& mesh, const hydrostatics::LoadCase& load, const hydrostatics::Fluid& fluid,
                             int stations = 40, int points = 17);

struct StripRadiation {
  double omega = 0.0;  ///< [rad/s]
  double a33 = 0.0, a35 = 0.0, a53 = 0.0, a55 = 0.0;  ///< [kg], [kg m], [kg m], [kg m^2]
  double b33 = 0.0, b35 = 0.0, b53 = 0.0, b55 = 0.0;  ///< [N s/m], [N s], [N s], [N m s]
  int stations = 0, skipped = 0;
  nlohmann::json to_json() const;
};

/// The strip integrals above at frequency omega > 0 and speed U >= 0.
StripRadiation strip_radiation(const StripSections& sections, double omega, double speed);

}  // namespace capsize::models
