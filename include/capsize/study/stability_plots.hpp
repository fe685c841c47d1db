// From hydrostatics / Froude–Krylov / Mathieu results to the plain data of
// plot/stability_figures.hpp, and the figures that `capsize gz|gz-waves|froude-krylov|mathieu
// chart|parametric-roll instability --plot` and the study's analyses draw. The plot module
// does not know these result types; this is the one place that converts them.
// Units: heel in degrees and lengths in metres on the figures; radians inside.
#pragma once

#include <string>
#include <vector>

#include "capsize/hydro/froude_krylov.hpp"
#include "capsize/hydrostatics/gz.hpp"
#include "capsize/hydrostatics/gz_waves.hpp"
#include "capsize/hydrostatics/imo_criteria.hpp"
#include "capsize/nonlinear/parametric_roll.hpp"
#include "capsize/plot/stability_figures.hpp"

namespace capsize::study {

/// A calm-water GZ curve as plot data (heel in deg).
plot::GzCurveData gz_curve_data(const hydrostatics::GzCurve& curve, std::string label,
                                plot::LineStyle line = plot::LineStyle::solid);

/// Index of the computed wave position nearest to ξ_G/λ = `target` (0 trough, 0.5 crest).
std::size_t nearest_position(const hydrostatics::GzWaves& w, double target);

/// Calm water, crest amidships (ξ_G/λ = 0.5) and trough amidships (0): three curves.
std::vector<plot::GzCurveData> gz_wave_curves(const hydrostatics::GzWaves& w);

/// GM(ξ_G) points, the Fourier series through them, calm and mean GM.
plot::GmOverWaveData gm_over_wave_data(const hydrostatics::GzWaves& w);

/// The IMO 2008 IS Code §2.2 criteria on a computed GZ curve (its points and upright GM).
hydrostatics::ImoVerdict imo_verdict(const hydrostatics::GzCurve& curve, const hydrostatics::ImoOptions& options = {});

/// With `imo`: dashed lines at 30 deg and at the area limit (40 deg or φ_f), the verdict in the
/// panel title.
plot::Figure gz_figure(const hydrostatics::GzCurve& curve, std::string title, const hydrostatics::ImoVerdict* imo = nullptr);
/// The IMO reference lines and the verdict title on a GZ panel.
void draw_imo_marks(plot::Axes& ax, const hydrostatics::ImoVerdict& imo);
/// Two panels: GZ calm / crest / trough, and GM over the wave.
plot::Figure gz_waves_figure(const hydrostatics::GzWaves& w, std::string title);
/// Six panels X, Y, Z [N], K, M, N [N m] over ξ_G/λ.
plot::Figure froude_krylov_figure(const hydro::FroudeKrylovTable& t, std::string title);

/// Undamped zones 1..zones (and zone 0) on q = 0..q_max (`points` values); with mu > 0 also the
/// damped tongues at that mu = α/ω_e.
plot::InceStruttChartData ince_strutt_chart(double q_max, int zones, int points = 41, double mu = 0.0);

/// The operating line of a scan over Fr (nonlinear::InstabilityResult::scan).
plot::OperatingLine operating_line(std::string label, const std::vector<nonlinear::LinearStabilityPoint>& scan);

/// The chart with the given operating lines, its q range and zones fitted to them.
plot::Figure ince_strutt_with_lines(std::vector<plot::OperatingLine> lines, std::string title);

}  // namespace capsize::study
