// One axis of the CFD grid: uniform, or smoothly stretched so that the cells are smallest at a
// focus point and grow away from it (docs/cfd.md, "Stretched grids").
//
// The computational index xi runs uniformly over [0, n] (faces at integers, centres at halves);
// the physical coordinate is the analytic map
//     x(s) = f + c sinh(beta (s - s0)),   s = xi / n in [0, 1],
// (the interior clustering of Anderson, Computational Fluid Dynamics, 1995, §5.6, written with
// sinh: dx/ds = c beta cosh(beta (s - s0)) is smallest at s0 where x = f and grows smoothly),
// with x(0) = lower, x(1) = upper and x(s0) = focus. beta is chosen so that the ratio of the
// largest to the smallest metric dx/dxi over the axis, cosh(beta max(s0, 1 - s0)), is `ratio`;
// ratio 1 is the uniform grid. The solver uses the face and centre coordinates, the cell widths,
// the distances between neighbouring centres (finite volumes) and the metric dx/dxi at faces and
// centres (WENO5 in xi). Uniform axes give exactly the numbers of the uniform code
// (lower + i h, lower + (i + 1/2) h, h), so uniform runs are bit for bit those of before.
// Outside the axis (ghost cells) the grid is mirrored about the walls, as the fields are.
#pragma once

#include <vector>

namespace capsize::cfd {

struct AxisStretch {
  double focus = 0.0;  ///< m: where the cells are smallest
  double ratio = 1.0;  ///< largest / smallest spacing (metric) over the axis; 1 = uniform
  bool active() const { return ratio != 1.0; }
};

class GridAxis {
 public:
  static constexpr int kGhost = 4;  ///< mirrored cells kept beyond each end

  GridAxis() = default;
  GridAxis(double lower, double upper, int cells, AxisStretch stretch = {});

  int cells() const { return n_; }
  bool stretched() const { return stretched_; }
  double lower() const { return lower_; }
  double upper() const { return upper_; }
  /// Physical coordinate of computational coordinate xi in [0, n] (the map; uniform: lower + xi h).
  double map(double xi) const;
  /// The inverse of map (analytic, asinh; uniform: (x - lower) / h).
  double inverse(double x) const;
  /// Face i (i = 0 .. n; mirrored beyond): x(i).
  double face(int i) const { return faces_[static_cast<std::size_t>(i + kGhost)]; }
  /// Centre of cell i: x(i + 1/2).
  double centre(int i) const { return centres_[static_cast<std::size_t>(i + kGhost)]; }
  /// Width of cell i, face(i + 1) - face(i).
  double width(int i) const { return widths_[static_cast<std::size_t>(i + kGhost)]; }
  /// Distance between the centres either side of face i, centre(i) - centre(i - 1).
  double gap(int i) const { return gaps_[static_cast<std::size_t>(i + kGhost)]; }
  /// dx/dxi at centre i and at face i (WENO5 runs in xi and divides by it).
  double metric_centre(int i) const { return metric_c_[static_cast<std::size_t>(i + kGhost)]; }
  double metric_face(int i) const { return metric_f_[static_cast<std::size_t>(i + kGhost)]; }
  /// The local spacing dx/dxi at the physical coordinate x (uniform: h).
  double spacing(double x) const { return stretched_ ? metric(inverse(x)) : h_; }
  double min_width() const { return min_width_; }
  double max_width() const { return max_width_; }
  /// Largest ratio of neighbouring cell widths (>= 1): how abruptly the grid grows.
  double max_growth() const { return max_growth_; }

 private:
  double metric(double xi) const;
  double lower_ = 0.0, upper_ = 1.0, h_ = 1.0;
  int n_ = 1;
  bool stretched_ = false;
  double f_ = 0.0, c_ = 0.0, beta_ = 0.0, s0_ = 0.0;
  std::vector<double> faces_, centres_, widths_, gaps_, metric_c_, metric_f_;
  double min_width_ = 0.0, max_width_ = 0.0, max_growth_ = 1.0;
};

}  // namespace capsize::cfd
