// Wave-induced surge, sway, roll and yaw forces of the 4DOF broaching model (X_W, Y_W, K_W,
// N_W in Eq. 2.60-2.63) as functions of the ship's position in the wave, xi_G / lambda, and
// its heading relative to the wave direction, psi (Umeda's model: slowly varying forces of
// a ship whose encounter frequency is near zero).
//
// WaveForce is the interface every source implements: user-given amplitude functions
// (HarmonicWaveForce), tables over xi_G / lambda x heading (TabulatedWaveForce; what the
// hull-based Froude-Krylov tables of the hydrostatics module plug into), or the slender-body
// Froude-Krylov estimate below.
//
// Conventions: xi_G [m] is the CG's distance from a wave trough along the wave direction
// (Eq. 2.74); the wave elevation at earth position xi is zeta = -(H/2) cos(k xi). psi [rad]
// is the heading from the wave direction (0: following seas, waves from astern; +: bow
// turned to starboard). Forces in body axes (x forward, y starboard, z down) [N], moments
// about the CG [N m].
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace capsize::hydro {

struct WaveLoad {
  double x = 0.0;  ///< X_W [N]
  double y = 0.0;  ///< Y_W [N]
  double k = 0.0;  ///< K_W [N m]
  double n = 0.0;  ///< N_W [N m]
};

class WaveForce {
 public:
  virtual ~WaveForce() = default;
  /// Forces at CG position xi [m] from a trough and heading psi [rad].
  virtual WaveLoad evaluate(double xi, double psi) const = 0;
  /// Forces when they also depend on the ship's surge speed u [m/s] (the slender-body lift of
  /// the wave particle velocity, models/wave_diffraction.hpp); the default ignores u.
  virtual WaveLoad evaluate_at_speed(double xi, double psi, double u) const {
    (void)u;
    return evaluate(xi, psi);
  }
  /// The wave the forces belong to.
  virtual double wavelength() const = 0;  ///< lambda [m]
  virtual double height() const = 0;      ///< H [m]
  virtual std::string describe() const = 0;
  virtual nlohmann::json to_json() const = 0;
};

/// One component as A(psi) cos(k xi) + B(psi) sin(k xi), with A and B tabulated against
/// psi on an ascending grid in [-pi, pi] and interpolated linearly (periodically).
struct HarmonicComponent {
  std::vector<double> cos_amplitude;  ///< A at the grid headings [N or N m]
  std::vector<double> sin_amplitude;  ///< B at the grid headings [N or N m]
};

class HarmonicWaveForce final : public WaveForce {
 public:
  /// headings [rad] ascending within [-pi, pi]; each component has one value per heading.
  HarmonicWaveForce(double wavelength, double height, std::vector<double> headings, HarmonicComponent x,
                    HarmonicComponent y, HarmonicComponent k, HarmonicComponent n, std::string source);
  /// X_W = -f sin(k xi) at every heading, no sway/roll/yaw force: the surge-only model
  /// (m - X_udot) udot = T - R - f sin(k xi) of the surf-riding threshold.
  static HarmonicWaveForce surge_only(double wavelength, double height, double amplitude);

  WaveLoad evaluate(double xi, double psi) const override;
  double wavelength() const override { return wavelength_; }
  double height() const override { return height_; }
  std::string describe() const override { return source_; }
  nlohmann::json to_json() const override;
  const std::vector<double>& headings() const { return headings_; }

 private:
  double wavelength_, height_, k_;
  double uniform_step_ = 0.0;  // > 0 when the headings are evenly spaced
  std::vector<double> headings_;
  HarmonicComponent c_[4];
  std::string source_;
};

/// Values on a grid xi/lambda in [0, 1) (uniform, periodic) x heading (ascending, [-pi, pi]),
/// bilinear interpolation. values[i_heading][i_xi] per component.
class TabulatedWaveForce final : public WaveForce {
 public:
  using Grid = std::vector<std::vector<double>>;
  TabulatedWaveForce(double wavelength, double height, std::size_t xi_points, std::vector<double> headings,
                     Grid x, Grid y, Grid k, Grid n, std::string source);
  WaveLoad evaluate(double xi, double psi) const override;
  double wavelength() const override { return wavelength_; }
  double height() const override { return height_; }
  std::string describe() const override { return source_; }
  nlohmann::json to_json() const override;

 private:
  double wavelength_, height_;
  std::size_t nxi_;
  std::vector<double> headings_;
  Grid g_[4];
  std::string source_;
};

/// base + speed-independent part + u x part per unit speed: F(xi, psi, u) = B + D0 + u D1, all
/// three sampled on their own grids. evaluate(xi, psi) gives B + D0 (the speed-free part; the
/// surge-only uses of X_W are unaffected as long as D0, D1 have no X component).
class SpeedDependentWaveForce final : public WaveForce {
 public:
  SpeedDependentWaveForce(std::shared_ptr<const WaveForce> base, std::shared_ptr<const WaveForce> at_rest,
                          std::shared_ptr<const WaveForce> per_speed, std::string source);
  WaveLoad evaluate(double xi, double psi) const override;
  WaveLoad evaluate_at_speed(double xi, double psi, double u) const override;
  double wavelength() const override { return base_->wavelength(); }
  double height() const override { return base_->height(); }
  std::string describe() const override { return source_; }
  nlohmann::json to_json() const override;
  const WaveForce& base() const { return *base_; }
  const WaveForce& at_rest() const { return *d0_; }
  const WaveForce& per_speed() const { return *d1_; }

 private:
  std::shared_ptr<const WaveForce> base_, d0_, d1_;
  std::string source_;
};

/// The slender-body Froude-Krylov estimate for a ship of uniform sectional area
/// A = volume / L over its length L, with the pressure attenuated at mean depth T/2
/// (factor exp(-k T/2)). Integrating the incident-wave pressure gradient over the length
/// (Umeda's linear Froude-Krylov forces with constant sections) gives, with zeta_a = H/2,
/// q = rho g zeta_a k exp(-k T / 2) volume and s = sinc(k L cos(psi) / 2):
///   X_W = -q cos(psi) s sin(k xi)
///   Y_W =  q sin(psi) s sin(k xi)
///   N_W =  q sin(psi) cos(k xi) J(k cos psi) / L,
///          J(b) = int_{-L/2}^{L/2} x sin(b x) dx = 2 (sin(bL/2)/b^2 - L cos(bL/2)/(2b))  (-> b L^3/12),
///   K_W = -roll_lever * Y_W   (the sway force acting roll_lever below the CG, + down).
/// It is an estimator for ships without hull offsets; the hull-based tables replace it.
struct SlenderFroudeKrylov {
  double length = 0.0;    ///< L [m]
  double draft = 0.0;     ///< T [m]
  double volume = 0.0;    ///< displacement volume [m^3]
  double rho = 999.1;     ///< [kg/m^3]
  double gravity = 9.81;  ///< [m/s^2]
  double roll_lever = 0.0;  ///< depth of the sway force below the CG [m]

  /// Harmonic forces for the wave (lambda, H), tabulated every `step_deg` of heading.
  HarmonicWaveForce build(double wavelength, double height, double step_deg = 2.5) const;
};

}  // namespace capsize::hydro
