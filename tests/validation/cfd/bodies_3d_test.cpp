// Rigid bodies in the 3D solver (issue 9), CI variants on coarse grids; the finer runs are in
// bodies_3d_slow_test.cpp. Sources and criteria:
//
// 1. At rest (Archimedes): the box of examples/cfd/floating-box-3d.yaml without its heel,
//    B = 0.3 m, L = 0.3 m, mass rho B d L, floats at its hydrostatic draft d = m / (rho B L) =
//    0.1 m, in a smaller tank (3.3 cells across the draft). Criterion (the issue's): the CG stays
//    within 1 % of d of its hydrostatic height, and roll and pitch within 0.1 deg, for 0.25 s,
//    which covers the first and largest half-cycle of the heave oscillation the discrete start
//    excites (as in 2D, docs/validation/cfd.md; measured 0.51 %, and 0.80 % over 0.5 s on the
//    example's grid in the slow test).
// 2. A 3D run of a 2D case reproduces the 2D run (an independent check of the 3D body code: the
//    region sums over u, v and w faces, the 3D shape, the axis permutation and the 6DOF reduction):
//    the box of examples/cfd/roll-decay-box-2d.yaml released from 10 deg of heel, run in 2D and as
//    3D with 2 cells of dx across z between slip walls, the box a prism spanning the tank through
//    both z walls (mass and inertia those of the part inside), once analytic and once the closed
//    mesh examples/cfd/box-0.3x0.2.stl (the 3D STL path: winding number and triangle distance on
//    a grid level with the mesh's faces). Criterion: the same steps, and the
//    CG heave and roll within 1e-7 m and 1e-5 deg of the 2D run at every sample. Why: the
//    pressure CG stops at a relative residual of 1e-9 and the AMG hierarchies differ between the
//    2D and the 3D matrix (the flow-only Cfd2DAs3D sees 1e-11 m); a wrong axis, sign or missing
//    face type gives differences of the order of the motion (mm, degrees).
// 3. A settled 3D box (bodies[].settle in the 3D solver): the box of CfdFloatingBody.
//    SettledStaysAtDraft as a prism through both z walls (2 cells across z), 3.2 cells across the
//    draft, settle 0.6 s at rate 10, then 0.3 s free (heave and roll), max_dt 0.004 s. Criterion (the
//    issue's and the 2D test's): after the release the CG within 1 % of d of its hydrostatic height,
//    the mean of the last 0.1 s within 0.5 % of d of the height at the release, roll < 0.1 deg.
//    A closed box in a 3D tank is not checked here: at the CI's 3.3 cells across the draft its
//    settled equilibrium is itself about 1 % of d above Archimedes' (docs/validation/cfd.md).
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "bodies.hpp"
#include "capsize/cfd/body_mesh.hpp"
#include "compare_2d_3d.hpp"

namespace test_validation_cfd_bodies_3d_test {

namespace {

using namespace capsize::cfd;
using namespace capsize::cfd::testing;

TEST(CfdBodies3D, FloatingBoxStaysAtDraft) {
  // the example's box in a smaller tank, 0.6 m x 0.45 m x 0.54 m with 0.24 m of water (3 cells
  // between the box and each wall), dx = 0.03 m: 3.3 cells across the draft, 5400 cells
  auto c = at_rest_case("floating-box-3d.yaml", {.upper = {0.6, 0.45}, .cells = {20, 15}, .level = 0.24}, 0.25, 0.0025);
  c.z_upper = 0.54;
  c.cells_z = 18;
  c.bodies[0].centre = {0.3, 0.24, 0.27};
  const double draft = 0.1, z0 = c.level - 0.05;  // the centroid at the waterline, the CG 0.05 m below
  AtRest r;
  ASSERT_NO_FATAL_FAILURE(run_at_rest(c, z0, {"roll", "pitch"}, &r));
  std::printf("3D floating box at rest (B/dx = %.3g): max |dz| = %.3g mm (%.2f %% of d), max |roll|, |pitch| = %.2g deg, %d steps, %.3g s\n",
              0.3 / c.dx(), 1e3 * r.worst_heave, 100 * r.worst_heave / draft, r.worst_angle, r.run.steps, r.run.wall_seconds);
  EXPECT_LT(r.worst_heave, 0.01 * draft);
  EXPECT_LT(r.worst_angle, 0.1);
}

TEST(CfdBodies3D, SettledPrismStaysAtDraft) {
  auto c = section_as_3d(settled_box_case(0.6, 0.9));
  c.max_dt = 0.004;  // 225 steps for the CI's 2 s of CPU (0.0025 s: 360 steps, 0.79 % of d, 2.6 s)
  check_settled(c, "3D box prism");
}

TEST(CfdBodies3D, SectionAs3DReproduces2D) {
  auto c2 = body_case("roll-decay-box-2d.yaml", 40, 0.3);
  c2.max_dt = 0.0025;  // binds in both runs (as Cfd2DAs3D)
  auto c3 = section_as_3d(c2);
  const double span = c3.z_upper - c3.z_lower;
  ASSERT_TRUE(c3.validate().empty()) << c3.validate();
  // the same prism from the closed mesh of examples/cfd/box-0.3x0.2.stl (1 m long along its x)
  auto c4 = c3;
  auto& m = c4.bodies[0];
  m.shape = BodyShape::stl;
  m.mesh = load_body_mesh(std::string(CAPSIZE_SOURCE_DIR) + "/examples/cfd/box-0.3x0.2.stl", "box");
  ASSERT_TRUE(c4.validate().empty()) << c4.validate();
  const auto a = run_case(c2);
  for (const auto* c : {&c3, &c4}) {
    const auto r = run_case(*c);
    const char* what = c == &c3 ? "box" : "STL box";
    ASSERT_EQ(r.dimensions, 3);
    ASSERT_EQ(a.steps, r.steps);
    ASSERT_EQ(a.motions.size(), 1u);
    ASSERT_EQ(r.motions.size(), 1u);
    const std::string section = std::string(what) + " section";
    ASSERT_NO_FATAL_FAILURE(expect_records_agree(a.motions[0], r.motions[0], {"z", "y"}, 1e-7, section));
    ASSERT_NO_FATAL_FAILURE(expect_records_agree(a.motions[0], r.motions[0], {"roll"}, 1e-5, section));
    // the 3D force is the 2D force per metre times the span
    const auto f2 = a.motions[0].column("Fz"), f3 = r.motions[0].column("Fz");
    EXPECT_NEAR(f3.back(), f2.back() * span, 1e-6 * std::abs(f2.back() * span)) << what;
  }
}

}  // namespace

}  // namespace test_validation_cfd_bodies_3d_test
