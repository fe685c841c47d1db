// The general intact-stability criteria of the IMO 2008 Intact Stability Code (resolution
// MSC.267(85)), Part A §2.2, applied to a righting-arm curve GZ(φ):
//   2.2.1  area under GZ from 0 to 30 deg                         >= 0.055 m rad
//          area from 0 to 40 deg, or to the flooding angle φ_f when less   >= 0.090 m rad
//          area between 30 deg and 40 deg (or φ_f when less)        >= 0.030 m rad
//   2.2.2  GZ >= 0.20 m at an angle of heel >= 30 deg (here: the largest GZ at φ >= 30 deg)
//   2.2.3  the maximum GZ at an angle >= 25 deg
//   2.2.4  initial metacentric height GM_0 >= 0.15 m
// The code is written for full-scale ships. A model-scale curve (ship file `scale: λ`, full
// scale / model) is Froude-scaled first: lengths (GZ, GM) and areas under GZ (m rad) grow by λ,
// angles are unchanged. The curve between the computed heels is a natural cubic spline (its
// second derivative vanishes at φ = 0, as it must for a curve odd in φ); areas are the
// spline's exact integrals and the maximum GZ the spline's maximum. Units: m, rad inside
// (degrees only in the JSON keys named *_deg).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace capsize::hydrostatics {

struct ImoOptions {
  std::optional<double> flooding_angle;  ///< φ_f [rad]; none: no openings below 40 deg
  double scale = 1.0;                    ///< λ = full scale / model (1: the curve is full scale)
  std::string validate() const;
};

struct ImoCriterion {
  std::string key;       ///< JSON key, e.g. "area_0_30_m_rad"
  std::string name;      ///< what it is, e.g. "area under GZ from 0 to 30 deg"
  std::string clause;    ///< "2.2.1" ...
  std::string unit;      ///< "m rad", "m", "deg"
  double value = 0.0;    ///< at full scale, in `unit`
  double required = 0.0; ///< the code's minimum, in `unit`
  bool pass = false;     ///< value >= required
};

struct ImoVerdict {
  std::vector<ImoCriterion> criteria;  ///< in the order of §2.2 (six entries)
  double scale = 1.0;
  std::optional<double> flooding_angle;  ///< [rad]
  double area_limit = 0.0;   ///< min(40 deg, φ_f) [rad]
  double max_heel = 0.0;     ///< the last heel of the curve [rad]
  bool pass = false;         ///< every criterion passes
  std::vector<std::string> notes;  ///< scaling, a curve that stops short of 40 deg, ...
  std::string summary() const;  ///< e.g. "fails 2.2.1 area 0-30 (0.041 < 0.055 m rad), 2.2.4 GM"
};

/// Natural cubic spline through (x, y), x strictly increasing (at least 3 points).
class NaturalSpline {
 public:
  NaturalSpline(std::vector<double> x, std::vector<double> y);
  double operator()(double x) const;   ///< clamped to [x_0, x_n]
  double integral(double a, double b) const;  ///< exact, a <= b within [x_0, x_n]
  /// Largest value over [a, b] and where (the cubic's interior extrema and the ends).
  std::pair<double, double> maximum(double a, double b) const;
  double front() const { return x_.front(); }
  double back() const { return x_.back(); }

 private:
  std::size_t segment(double x) const;
  double primitive(std::size_t i, double t) const;  ///< ∫ from x_i to x_i + t
  std::vector<double> x_, y_, m_;  ///< m: second derivatives at the knots
};

/// The six criteria for GZ(φ) at heels `heel` [rad] (from 0, increasing) and `gz` [m], with
/// the upright `gm` [m]. InputError when the curve has fewer than 3 points, does not start at
/// 0, or options are invalid. A curve that stops before 40 deg (or φ_f) is evaluated to its
/// last heel, with a note.
ImoVerdict imo_general_criteria(const std::vector<double>& heel, const std::vector<double>& gz, double gm,
                                const ImoOptions& options = {});

/// {"standard": ..., "scale": λ, "criteria": {key: {value, required, pass, clause, name, unit}}, "pass": ...}
nlohmann::json to_json(const ImoVerdict& verdict);

}  // namespace capsize::hydrostatics
