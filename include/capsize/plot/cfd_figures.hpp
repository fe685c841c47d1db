// Figures of `capsize cfd run` and `capsize verify-grid`: what a CFD case writes (probe
// elevations, the dam-break surge front against Martin & Moyce 1952, body motions) and the grid
// verification of Stern et al. (2001) (thesis Table 7-4): three solutions against grid spacing
// with the Richardson extrapolate and the uncertainty band.
//
// Plain data in: plot depends on neither cfd nor analysis (the CLI converts the results).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "capsize/plot/figure.hpp"

namespace capsize::plot {

/// A labelled series over time.
struct TimeLine {
  std::string label;
  std::vector<double> value;
};

/// Dam break in Martin & Moyce's variables: Z = x / a over T = t sqrt(2 g / a).
struct DamBreakFront {
  std::vector<double> T, Z;                   ///< computed
  std::vector<double> reference_T, reference_Z;  ///< experiment (markers)
  std::string reference_label;
};

/// One rigid body: displacements from the start [m] and roll [deg] over time.
struct BodyMotionPlot {
  std::string name;
  std::vector<double> t;
  std::vector<TimeLine> displacement_m;  ///< e.g. sway, heave (only the moving ones)
  std::vector<double> roll_deg;          ///< empty: no roll panel
};

struct CfdRunPlot {
  std::vector<double> t;               ///< s, of the history rows
  std::vector<TimeLine> probes_m;      ///< free-surface elevation η at each probe [m]
  std::vector<double> front_m;         ///< surge-front position from the left wall [m]; empty: none
  std::optional<DamBreakFront> dam_break;  ///< replaces the front panel when set
  std::vector<BodyMotionPlot> bodies;
  std::vector<double> volume_change_pct;   ///< water volume change from the start [%], drawn when nothing else is
};

inline Color cfd_computed_color() { return palette_color(0); }
inline Color cfd_reference_color() { return palette_color(1); }

/// One panel per thing the case writes, stacked: the front (or the dam break in Z, T with the
/// experiment as markers), the probes, each body's displacements and roll; the water volume
/// change alone when the case writes none of them (still water).
Figure cfd_run_figure(const CfdRunPlot& data, std::string title = {});

/// Grid verification of one quantity: S1 (finest), S2, S3 at relative spacings 1, r, r^2.
struct GridStudyPlot {
  std::string quantity;             ///< y axis name (with unit if any)
  std::vector<double> spacing;      ///< h / h_1 of S1, S2, S3
  std::vector<double> value;        ///< S1, S2, S3
  std::optional<double> extrapolate;   ///< Richardson S_RE = S1 - δ*_RE (at h = 0)
  std::optional<double> corrected;     ///< S_C = S1 - δ*_G
  std::optional<double> order;         ///< p_G: draws S_RE + (S1 - S_RE) (h/h_1)^p through the points
  std::optional<double> uncertainty;   ///< U_G: band S1 ± U_G
  std::string convergence;             ///< "monotonic", ...
};

inline Color grid_solution_color() { return palette_color(0); }
inline Color grid_band_color() { return palette_color(2); }

Figure grid_study_figure(const GridStudyPlot& data, std::string title = {});

/// Along a curve (one verification per abscissa): S1, S2, S3 lines and the S1 ± U_G band.
struct GridCurvePlot {
  std::string x_name;
  std::vector<double> x, s1, s2, s3, uncertainty;  ///< uncertainty NaN where divergent
};

Figure grid_curve_figure(const GridCurvePlot& data, std::string title = {});

}  // namespace capsize::plot
