// A 2D CFD body from a closed triangle mesh (issue 9, `shape: stl`): the mesh's section by the
// plane x = x0 of its own frame (x along the span, y across, z up: the STL's axes; the section's
// (y, z) become the case's (x, y)). The section is a set of segments forming closed loops (the
// mesh is closed, geometry/watertight.hpp), oriented counter-clockwise around the material by the
// triangles' outward normals; inside/outside by ray crossing (even-odd), distance to the nearest
// segment. Stored relative to the section's centroid, which is the body origin.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "capsize/geometry/mesh.hpp"

namespace capsize::cfd {

struct BodySection {
  std::vector<std::array<Eigen::Vector2d, 2>> segments;  ///< (across, up) from the centroid, m
  double area = 0.0;                                    ///< m^2
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  ///< in the mesh's (y, z) before centring, m
  double plane_x = 0.0;                                 ///< the cutting plane used, mesh x, m
  double radius = 0.0;                                  ///< farthest segment end from the centroid, m

  /// Signed distance (negative inside) from a point (across, up) relative to the centroid, m.
  double signed_distance(const Eigen::Vector2d& q) const;
};

/// The section of `mesh` by x = plane_x (NaN: the middle of its x extent). A vertex within
/// 1e-9 of the extent of the plane moves the plane by 1e-7 of the extent (a prism's section is
/// the same). InputError naming `what` when the plane misses the mesh or the section is empty.
BodySection section_of(const geometry::Mesh& mesh, double plane_x, const std::string& what);

/// Reads an STL file, requires it closed (InputError naming `what` and the open edges otherwise)
/// and returns its section (section_of).
std::shared_ptr<const BodySection> load_section(const std::string& path, double plane_x, const std::string& what);

}  // namespace capsize::cfd
