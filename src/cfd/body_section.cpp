// The section of a closed mesh by a plane x = x0 (cfd/body_section.hpp).
#include "capsize/cfd/body_section.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "capsize/core/error.hpp"
#include "capsize/geometry/mesh_io.hpp"
#include "capsize/geometry/watertight.hpp"

namespace capsize::cfd {

double BodySection::signed_distance(const Eigen::Vector2d& q) const {
  double best = std::numeric_limits<double>::infinity();
  bool inside = false;
  for (const auto& s : segments) {
    const Eigen::Vector2d d = s[1] - s[0];
    const double len2 = d.squaredNorm();
    const double w = len2 > 0.0 ? std::clamp((q - s[0]).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (q - (s[0] + w * d)).norm());
    // even-odd crossing of the ray from q towards +across
    const bool a = s[0].y() > q.y(), b = s[1].y() > q.y();
    if (a != b) {
      const double x = s[0].x() + (q.y() - s[0].y()) * d.x() / d.y();
      if (x > q.x()) inside = !inside;
    }
  }
  return inside ? -best : best;
}

BodySection section_of(const geometry::Mesh& mesh, double plane_x, const std::string& what) {
  const auto box = geometry::bounding_box(mesh);
  const double extent = std::max(box.extent().maxCoeff(), 1e-300);
  double x0 = std::isnan(plane_x) ? 0.5 * (box.min.x() + box.max.x()) : plane_x;
  if (!(x0 > box.min.x() && x0 < box.max.x())) {
    throw InputError(fmt::format("{}: the plane x = {} m misses the mesh (x in [{}, {}] m)", what, x0, box.min.x(), box.max.x()));
  }
  for (int attempt = 0; attempt < 10; ++attempt) {
    bool on_vertex = false;
    for (const auto& v : mesh.vertices) on_vertex = on_vertex || std::abs(v.x() - x0) < 1e-9 * extent;
    if (!on_vertex) break;
    x0 += 1e-7 * extent;
  }
  BodySection s;
  s.plane_x = x0;
  for (const auto& t : mesh.triangles) {
    const geometry::Vec3 p[3] = {mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]};
    std::vector<Eigen::Vector2d> cut;
    for (int e = 0; e < 3; ++e) {
      const auto& a = p[e];
      const auto& b = p[(e + 1) % 3];
      const double da = a.x() - x0, db = b.x() - x0;
      if ((da < 0.0) != (db < 0.0)) {
        const double w = da / (da - db);
        const geometry::Vec3 c = a + w * (b - a);
        cut.emplace_back(c.y(), c.z());
      }
    }
    if (cut.size() != 2) continue;
    // counter-clockwise around the material: the outward normal on the segment's right
    const geometry::Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]);
    const Eigen::Vector2d tangent(-n.z(), n.y());
    if ((cut[1] - cut[0]).dot(tangent) < 0.0) std::swap(cut[0], cut[1]);
    s.segments.push_back({cut[0], cut[1]});
  }
  // area and centroid by Green's theorem over the oriented segments
  double a2 = 0.0, cy = 0.0, cz = 0.0;
  for (const auto& g : s.segments) {
    const double cross = g[0].x() * g[1].y() - g[1].x() * g[0].y();
    a2 += cross;
    cy += (g[0].x() + g[1].x()) * cross;
    cz += (g[0].y() + g[1].y()) * cross;
  }
  if (s.segments.empty() || !(a2 > 0.0)) {
    throw InputError(fmt::format("{}: the section by the plane x = {} m is empty or has no positive area (is the mesh oriented outwards?)", what, x0));
  }
  s.area = 0.5 * a2;
  s.centroid = Eigen::Vector2d(cy / (3.0 * a2), cz / (3.0 * a2));
  for (auto& g : s.segments) {
    for (auto& q : g) {
      q -= s.centroid;
      s.radius = std::max(s.radius, q.norm());
    }
  }
  return s;
}

std::shared_ptr<const BodySection> load_section(const std::string& path, double plane_x, const std::string& what) {
  auto mesh = geometry::read_stl(path);
  const auto report = geometry::check_watertight(mesh);
  if (!report.closed()) throw InputError(fmt::format("{}: the mesh is not closed, so it has no inside: {}", what, report.problems()));
  geometry::repair_orientation(mesh);  // consistent and outward: the segments' orientation comes from it
  return std::make_shared<const BodySection>(section_of(mesh, plane_x, what));
}

}  // namespace capsize::cfd
