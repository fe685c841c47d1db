// Sharp-interface direct forcing of a constrained body (BodyOptions::sharp_boundary; experimental,
// issue 9): the alternative to the smoothed near-rigid inclusion of immersed_body.hpp, in the
// style of Fadlun, Verzicco, Orlandi & Mohd-Yusof (2000, J. Comput. Phys. 161, 35-60), Sec. 3:
//   - a face whose point is inside the body (signed distance < 0) gets the rigid velocity;
//   - a fluid face with a neighbour inside along x or y gets the velocity interpolated linearly
//     along that grid line between the body's velocity at the surface crossing (the signed
//     distance's linear zero between the two faces) and the next face beyond it on the fluid side
//     (the mean over the directions that cross, at a corner);
//   - all other faces are untouched.
// In the pressure solve the inside faces carry rho_rigid (the sharp indicator instead of chi), the
// force is the staircase volume form -sum(grad p dV) over the inside faces.
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "immersed_body.hpp"
#include "petsc_util.hpp"

namespace capsize::cfd {

namespace {

Eigen::Vector3d sharp_point(double x, double y) { return {0.0, x, y}; }  // case plane -> (y, z)

}  // namespace

bool ImmersedBodies::sharp(std::size_t k) const { return motions_[k].constrained() && motions_[k].options().sharp_boundary; }

void ImmersedBodies::impose_body(std::size_t k, const Pose& pose, const dynamics::Vector6d& velocity, Vec u, Vec v) const {
  if (sharp(k)) impose_sharp(motions_[k].options(), pose, velocity, u, v);
  else impose(motions_[k].options(), pose, velocity, u, v);
}

// The region of a sharp body: its inside faces, chi = 1 (the force's staircase volume).
void ImmersedBodies::sharp_faces(Region& r, const BodyOptions& b) const {
  r.u.clear();
  r.v.clear();
  const double reach = b.bounding_radius() + 2.0 * eps_;
  const double oy = r.pose.origin.y(), oz = r.pose.origin.z();
  for (PetscInt j = g_.ys; j < g_.ys + g_.ym; ++j) {
    for (PetscInt i = g_.xs; i < g_.xs + g_.xm; ++i) {
      if (i > 0 && std::hypot(xu(i) - oy, yu(j) - oz) < reach && signed_distance(b, r.pose, sharp_point(xu(i), yu(j))) < 0.0) {
        const double dv = dv_u(i, j);
        r.u.push_back({i, j, rho_rigid_ * dv, 1.0, dv, xu(i) - oy, yu(j) - oz});
      }
      if (j > 0 && std::hypot(xv(i) - oy, yv(j) - oz) < reach && signed_distance(b, r.pose, sharp_point(xv(i), yv(j))) < 0.0) {
        const double dv = dv_v(i, j);
        r.v.push_back({i, j, rho_rigid_ * dv, 1.0, dv, xv(i) - oy, yv(j) - oz});
      }
    }
  }
}

void ImmersedBodies::impose_sharp(const BodyOptions& b, const Pose& pose, const dynamics::Vector6d& velocity, Vec u, Vec v) const {
  const double reach = b.bounding_radius() + 3.0 * h_ref_;
  const double oy = pose.origin.y(), oz = pose.origin.z();
  PetscScalar **a = nullptr, **c = nullptr;
  CAPSIZE_PETSC(DMDAVecGetArray(g_.da, u, &a));
  CAPSIZE_PETSC(DMDAVecGetArray(g_.da, v, &c));
  for (const int comp : {0, 1}) {  // 0: u faces (velocity y of the case plane), 1: v faces
    PetscScalar** q = comp == 0 ? a : c;
    auto at = [&](PetscInt i, PetscInt j) { return comp == 0 ? std::pair{xu(i), yu(j)} : std::pair{xv(i), yv(j)}; };
    // A face this rank owns that is an unknown (u: i > 0, v: j > 0).
    auto valid = [&](PetscInt i, PetscInt j) {
      return i >= g_.xs && i < g_.xs + g_.xm && j >= g_.ys && j < g_.ys + g_.ym && (comp == 0 ? i > 0 : j > 0);
    };
    auto rigid = [&](double x, double y) {
      const auto w = BodyMotion::point_velocity(pose, velocity, sharp_point(x, y));
      return comp == 0 ? w.y() : w.z();
    };
    auto distance = [&](double x, double y) { return signed_distance(b, pose, sharp_point(x, y)); };
    std::vector<std::array<double, 3>> updates;  // i, j, value: read from the unforced field
    for (PetscInt j = g_.ys; j < g_.ys + g_.ym; ++j) {
      for (PetscInt i = g_.xs; i < g_.xs + g_.xm; ++i) {
        if (!valid(i, j)) continue;
        const auto [x, y] = at(i, j);
        if (std::hypot(x - oy, y - oz) > reach) continue;
        const double d0 = distance(x, y);
        if (d0 < 0.0) {
          updates.push_back({static_cast<double>(i), static_cast<double>(j), rigid(x, y)});
          continue;
        }
        double sum = 0.0;
        int count = 0;
        for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
          const auto [xn, yn] = at(i + di, j + dj);
          const double dn = distance(xn, yn);
          if (dn >= 0.0) continue;
          const double s = d0 / (d0 - dn);  // the crossing, as a fraction of the spacing from this face
          const double vs = rigid(x + s * (xn - x), y + s * (yn - y));
          const PetscInt i2 = i - di, j2 = j - dj;
          if (!valid(i2, j2)) {
            sum += vs;  // no face beyond (wall or another rank's): the body's velocity
            ++count;
            continue;
          }
          const auto [x2, y2] = at(i2, j2);
          const double u2 = distance(x2, y2) < 0.0 ? rigid(x2, y2) : static_cast<double>(q[j2][i2]);
          // linear between the crossing (a = s h_n from this face) and the face beyond (h_2 further)
          const double a_n = s * std::hypot(xn - x, yn - y), h2 = std::hypot(x - x2, y - y2);
          sum += vs + (u2 - vs) * a_n / (a_n + h2);
          ++count;
        }
        if (count > 0) updates.push_back({static_cast<double>(i), static_cast<double>(j), sum / count});
      }
    }
    for (const auto& [i, j, value] : updates) q[static_cast<PetscInt>(j)][static_cast<PetscInt>(i)] = value;
  }
  CAPSIZE_PETSC(DMDAVecRestoreArray(g_.da, v, &c));
  CAPSIZE_PETSC(DMDAVecRestoreArray(g_.da, u, &a));
}

}  // namespace capsize::cfd
