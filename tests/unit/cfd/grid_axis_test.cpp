// The stretched grid axis (cfd/grid_axis.hpp): the sinh map hits both ends exactly and the focus
// at its smallest spacing, is monotone, has the asked ratio of largest to smallest metric
// (to 1e-9: it is solved for), its cell widths grow smoothly (the ratio of the widths differs
// from the metric ratio only by the discretisation, O(1/n^2)), the inverse inverts it, and a
// uniform axis gives exactly the uniform solver's expressions (bit-identical runs).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "capsize/cfd/case.hpp"
#include "capsize/cfd/grid_axis.hpp"

namespace test_unit_cfd_grid_axis_test {

namespace {

using capsize::cfd::AxisStretch;
using capsize::cfd::GridAxis;

TEST(CfdGridAxis, UniformIsExactlyTheUniformGrid) {
  const double lower = 0.1, upper = 1.3;
  const int n = 37;
  const GridAxis a(lower, upper, n);
  const double h = (upper - lower) / n;
  EXPECT_FALSE(a.stretched());
  for (int i = -GridAxis::kGhost; i < n + GridAxis::kGhost; ++i) {
    EXPECT_EQ(a.face(i), lower + static_cast<double>(i) * h);
    EXPECT_EQ(a.centre(i), lower + (static_cast<double>(i) + 0.5) * h);
    EXPECT_EQ(a.width(i), h);
    EXPECT_EQ(a.gap(i), h);
    EXPECT_EQ(a.metric_centre(i), h);
  }
  EXPECT_EQ(a.inverse(0.7), (0.7 - lower) / h);
}

TEST(CfdGridAxis, StretchedMapProperties) {
  for (const auto& [focus, ratio] : {std::pair{0.5, 3.0}, {0.3, 2.0}, {0.0, 4.0}, {1.0, 1.5}, {0.8, 6.0}}) {
    const int n = 60;
    const GridAxis a(0.0, 1.0, n, AxisStretch{focus, ratio});
    EXPECT_TRUE(a.stretched());
    EXPECT_EQ(a.face(0), 0.0);
    EXPECT_EQ(a.face(n), 1.0);
    EXPECT_NEAR(a.map(a.inverse(focus)), focus, 1e-12);
    double mmin = 1e300, mmax = 0.0;
    for (int k = 0; k <= 6000; ++k) {
      const double xi = n * k / 6000.0, m = (a.map(xi + 1e-6) - a.map(xi - 1e-6)) / 2e-6;
      mmin = std::min(mmin, m);
      mmax = std::max(mmax, m);
    }
    EXPECT_NEAR(mmax / mmin, ratio, 1e-5 * ratio) << "focus " << focus;
    // the smallest metric sits at the focus
    const double at_focus = (a.map(a.inverse(focus) + 1e-6) - a.map(a.inverse(focus) - 1e-6)) / 2e-6;
    EXPECT_NEAR(at_focus, mmin, 1e-6 * mmin);
    for (int i = 0; i < n; ++i) {
      EXPECT_GT(a.width(i), 0.0);
      EXPECT_LT(a.face(i), a.centre(i));
      EXPECT_LT(a.centre(i), a.face(i + 1));
      EXPECT_NEAR(a.width(i), a.metric_centre(i), 2e-3 * a.width(i));  // the midpoint rule on a smooth map
      EXPECT_NEAR(a.inverse(a.centre(i)), i + 0.5, 1e-9);
    }
    const double width_ratio = a.max_width() / a.min_width();
    EXPECT_NEAR(width_ratio, ratio, 0.05 * ratio) << "focus " << focus;  // the end cells' centres lie half a cell inside
    EXPECT_LT(a.max_growth(), 1.0 + 3.0 * std::acosh(ratio) / n);  // smooth: growth ~ beta / n
    // mirrored beyond the walls: the first ghost cell is the first cell's image
    EXPECT_NEAR(a.width(-1), a.width(0), 1e-14);  // 2 lower - face: rounding of the subtraction
    EXPECT_NEAR(a.width(n), a.width(n - 1), 1e-14);
    EXPECT_NEAR(a.gap(0), 2.0 * (a.centre(0) - 0.0), 1e-15);
    double total = 0.0;
    for (int i = 0; i < n; ++i) total += a.width(i);
    EXPECT_NEAR(total, 1.0, 1e-13);
  }
}

TEST(CfdGridAxis, CaseRefusesBadStretching) {
  auto c = capsize::cfd::load_case(std::string(CAPSIZE_SOURCE_DIR) + "/examples/cfd/sloshing-stretched-2d.yaml");
  EXPECT_TRUE(c.stretched());
  EXPECT_TRUE(c.validate().empty()) << c.validate();
  EXPECT_EQ(capsize::cfd::to_json(c).at("stretch").at("y").at("ratio"), 3.0);
  auto bad = c;
  bad.stretch[1].focus = 1.5;
  EXPECT_NE(bad.validate().find("domain.stretch.y.focus"), std::string::npos) << bad.validate();
  bad = c;
  bad.stretch[1].ratio = 10.0;  // 24 cells cannot grow by 10 smoothly
  EXPECT_NE(bad.validate().find("domain.stretch.y.ratio"), std::string::npos) << bad.validate();
  bad = c;
  bad.stretch[0] = {0.5, 4.0};
  bad.cells[0] = 120;  // x cells 16x smaller at the focus than the largest y cells (2D limit 10)
  EXPECT_NE(bad.validate().find("aspect ratio"), std::string::npos) << bad.validate();
  // bodies: on a stretched 2D grid accepted (immersed_body.cpp), on a stretched 3D grid refused
  auto body = capsize::cfd::load_case(std::string(CAPSIZE_SOURCE_DIR) + "/examples/cfd/roll-decay-box-2d.yaml");
  body.stretch[0] = {1.0, 2.0};
  body.stretch[1] = {0.5, 2.0};
  EXPECT_TRUE(body.validate().empty()) << body.validate();
  auto body3d = capsize::cfd::load_case(std::string(CAPSIZE_SOURCE_DIR) + "/examples/cfd/floating-box-3d.yaml");
  body3d.stretch[1] = {body3d.level, 1.5};
  EXPECT_NE(body3d.validate().find("bodies on a stretched grid are 2D only"), std::string::npos) << body3d.validate();
  bad = c;
  bad.stretch[2] = {0.5, 2.0};  // z in a 2D case
  EXPECT_NE(bad.validate().find("domain.stretch.z: the z axis needs a 3D domain"), std::string::npos) << bad.validate();
  // 3D: y and z stretched are accepted (solver3d.cpp); z's focus is checked against z's extent
  auto three = capsize::cfd::load_case(std::string(CAPSIZE_SOURCE_DIR) + "/examples/cfd/sloshing-3d.yaml");
  three.stretch[1] = {0.25, 1.5};
  three.stretch[2] = {0.0, 1.5};
  EXPECT_TRUE(three.stretched());
  EXPECT_TRUE(three.validate().empty()) << three.validate();
  EXPECT_EQ(capsize::cfd::to_json(three).at("stretch").at("z").at("ratio"), 1.5);
  three.stretch[2].focus = 0.6;
  EXPECT_NE(three.validate().find("domain.stretch.z.focus"), std::string::npos) << three.validate();
}

}  // namespace

}  // namespace test_unit_cfd_grid_axis_test
