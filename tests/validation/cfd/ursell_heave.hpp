// Linear potential theory of a heaving half-immersed circular cylinder in deep water: Ursell's
// (1949) multipole method (F. Ursell, "On the heaving motion of a circular cylinder on the surface
// of a fluid", Q. J. Mech. Appl. Math. 2, 218-231), as tabulated by Vugts (1968, Int. Shipbuild.
// Prog. 15, 251) and laid out in R. Castro's 2025 notes (rodpcastro.github.io, "2D cylinder free
// surface": a wave source plus N multipoles fitted by least squares on the body). The principal-
// value wave integral is evaluated in closed form here, int_0^inf e^{-k zeta} / (k - iK) dk =
// e^{-iK zeta} E1(-iK zeta), zeta = x - i y (x across, y down), instead of by quadrature.
// Independent of the CFD code: it is the reference for the heave-decay validation.
#pragma once

#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Dense>

namespace capsize::cfd::testing {

struct UrsellHeave {
  double added_mass = 0.0;  ///< A33 / (rho pi a^2 / 2)
  double damping = 0.0;     ///< B33 / (rho pi a^2 / 2 * omega)
  double wave_ratio = 0.0;  ///< radiated wave amplitude / heave amplitude
};

namespace ursell_detail {

using cd = std::complex<double>;

// E1(w), principal branch, by its power series (|w| here is K a < 3: no cancellation).
inline cd e1(cd w) {
  constexpr double euler_gamma = 0.57721566490153286;
  cd sum = 0.0, term = 1.0;
  for (int n = 1; n < 200; ++n) {
    term *= -w / static_cast<double>(n);
    const cd add = term / static_cast<double>(n);
    sum += add;
    if (std::abs(add) < 1e-17 * std::abs(sum)) break;
  }
  return -euler_gamma - std::log(w) - sum;
}

// int_0^inf e^{-k x} (cos k y, sin k y) (k + iK) / (k^2 + K^2) dk as one complex number whose
// real part is the integral with (k cos ky - K sin ky) and imaginary part with (k sin ky + K cos ky).
inline cd wave_integral(double K, double x, double y) {
  const cd zeta(x, -y);
  const cd w = cd(0.0, -K) * zeta;
  return std::exp(w) * e1(w);
}

}  // namespace ursell_detail

/// Heave coefficients at K a = omega^2 a / g (radius a = 1 in the formulas; they are non-dimensional).
inline UrsellHeave ursell_heave(double ka, int terms = 8) {
  using ursell_detail::wave_integral;
  const double pi = 3.14159265358979323846;
  const double K = ka, a = 1.0;
  // theta from the downward vertical; body point (x, y) = (a sin theta, a cos theta), y down
  auto psi_c = [&](double th) { return pi * std::exp(-K * a * std::cos(th)) * std::sin(K * a * std::sin(th)); };
  auto phi_c = [&](double th) { return pi * std::exp(-K * a * std::cos(th)) * std::cos(K * a * std::sin(th)); };
  // the integrals use e^{-k r sin(theta)} with cos(k r cos(theta)): x <-> r sin, y <-> r cos
  auto psi_s = [&](double th) {
    return wave_integral(K, a * std::sin(th), a * std::cos(th)).imag() - pi * std::exp(-K * a * std::cos(th)) * std::cos(K * a * std::sin(th));
  };
  auto phi_s = [&](double th) {
    return -wave_integral(K, a * std::sin(th), a * std::cos(th)).real() + pi * std::exp(-K * a * std::cos(th)) * std::sin(K * a * std::sin(th));
  };
  const int rows = 2 * terms + 1;
  Eigen::MatrixXd F(rows, terms);
  Eigen::VectorXd c(rows), s(rows);
  for (int i = 0; i < rows; ++i) {
    const double th = (i + 1) * (pi / 2) / rows;  // (0, pi/2]: theta = 0 gives an empty row
    c[i] = psi_c(th) - psi_c(pi / 2) * std::sin(th);
    s[i] = psi_s(th) - psi_s(pi / 2) * std::sin(th);
    for (int m = 1; m <= terms; ++m) {
      F(i, m - 1) = -std::sin(2 * m * th) - K * a / (2 * m - 1) * (std::sin((2 * m - 1) * th) - std::sin(th) * std::sin((2 * m - 1) * pi / 2));
    }
  }
  const Eigen::VectorXd p = F.colPivHouseholderQr().solve(c), q = F.colPivHouseholderQr().solve(s);
  double A = psi_c(pi / 2), B = psi_s(pi / 2);
  for (int m = 1; m <= terms; ++m) {
    const double t = ((m - 1) % 2 == 0 ? 1.0 : -1.0) * K * a / (2 * m - 1);
    A += t * p[m - 1];
    B += t * q[m - 1];
  }
  // int_0^{pi/2} Phi(theta) cos(theta) d theta by Gauss-Legendre in s, theta = (pi/2) s^2 (the
  // wave integral has a log singularity at theta = 0)
  double im = 0.0, in = 0.0;
  {
    constexpr int n = 64;
    // Gauss-Legendre nodes on [0, 1] by Newton on P_n
    for (int k = 0; k < n; ++k) {
      double x = std::cos(pi * (k + 0.75) / (n + 0.5)), dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = x;
        for (int l = 2; l <= n; ++l) {
          const double p2 = ((2 * l - 1) * x * p1 - (l - 1) * p0) / l;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1.0);
        const double dx = p1 / dp;
        x -= dx;
        if (std::abs(dx) < 1e-15) break;
      }
      const double weight = 2.0 / ((1.0 - x * x) * dp * dp) * 0.5, sv = 0.5 * (x + 1.0);
      const double th = pi / 2 * sv * sv, jac = pi * sv;
      im += weight * jac * phi_s(th) * std::cos(th);
      in += weight * jac * phi_c(th) * std::cos(th);
    }
  }
  double M = im + pi * K * a / 4 * q[0], N = in + pi * K * a / 4 * p[0];
  for (int m = 1; m <= terms; ++m) {
    const double t = ((m - 1) % 2 == 0 ? 1.0 : -1.0) / (4.0 * m * m - 1.0);
    M += t * q[m - 1];
    N += t * p[m - 1];
  }
  UrsellHeave out;
  out.added_mass = 4.0 / pi * (M * B + N * A) / (A * A + B * B);
  out.damping = 4.0 / pi * (M * A - N * B) / (A * A + B * B);
  out.wave_ratio = pi * K * a / std::sqrt(A * A + B * B);
  return out;
}

/// Undamped natural frequency of the freely floating half-immersed cylinder: omega^2 (m + A33) =
/// 2 rho g a with m = rho pi a^2 / 2, i.e. K a = 4 / (pi (1 + C_a(K a))), by fixed point.
/// Returns K a; `coefficients` receives the coefficients there.
inline double ursell_natural_ka(UrsellHeave* coefficients = nullptr) {
  const double pi = 3.14159265358979323846;
  double ka = 0.7;
  for (int it = 0; it < 100; ++it) {
    const double next = 4.0 / (pi * (1.0 + ursell_heave(ka).added_mass));
    if (std::abs(next - ka) < 1e-12) break;
    ka = 0.5 * (ka + next);
  }
  if (coefficients != nullptr) *coefficients = ursell_heave(ka);
  return ka;
}

/// Linear free heave decay of the half-immersed cylinder released at rest from an offset: x(t) / x0
/// at the times t (seconds; radius a, gravity g), the transient of Maskell & Ursell (1970, J. Fluid
/// Mech. 44, 303) from Ursell's frequency-domain coefficients, for the set-up of Ito's (1977)
/// experiment. Releasing the body is a force step, so in w = omega sqrt(a / g), tau = t sqrt(g / a)
/// (per unit mass rho pi a^2 / 2; restoring 2 rho g a / m = 4 / pi):
///   x / x0 = 1 - s(tau),  s(tau) = (4 / pi) (2 / pi) int_0^inf Re H(w) sin(w tau) / w dw,
///   H(w) = 1 / (4 / pi - w^2 (1 + C_a(w^2)) + i w^2 Bbar(w^2)),
/// the causal step response (h(t) = (2 / pi) int Re H cos wt dw). Unlike the single-mode decay
/// exp(-pi zeta / sqrt(1 - zeta^2)) per half period it keeps A33 and B33 over all frequencies: the
/// low-frequency part (C_a grows like -log K a, Bbar tends to 8 / pi) adds a slowly decaying
/// offset, so successive half-period ratios alternate. Midpoint rule, dw = 0.002 up to K a = 6, and
/// above it C_a held at its K a = 6 value and Bbar = 0 (Bbar(6) = 0.006); halving dw or raising the
/// cut to K a = 10 changes the crossings and peaks by 1e-4 or less. frozen_ka > 0 holds C_a and B33
/// at their values at that K a (the single-mode decay; the check of this integral).
inline std::vector<double> ursell_heave_decay(const std::vector<double>& t, double a, double g, double frozen_ka = 0.0) {
  const double pi = 3.14159265358979323846, dw = 0.002, ka_cut = 6.0, w_cut = std::sqrt(ka_cut);
  std::vector<double> w, weight;  // weight = Re H(w) dw / w
  for (double x = dw / 2; x < w_cut; x += dw) {
    auto c = ursell_heave(frozen_ka > 0.0 ? frozen_ka : x * x);
    if (frozen_ka > 0.0) c.damping *= std::sqrt(frozen_ka) / x;  // B33 itself constant
    const std::complex<double> H = 1.0 / std::complex<double>(4 / pi - x * x * (1 + c.added_mass), x * x * c.damping);
    w.push_back(x);
    weight.push_back(H.real() * dw / x);
  }
  const double ca_cut = ursell_heave(frozen_ka > 0.0 ? frozen_ka : ka_cut).added_mass;
  for (double x = w_cut + dw / 2, step = dw; x < 400.0; x += step, step = dw * (1 + (x - w_cut))) {
    w.push_back(x);  // tail: H real, ~ -1 / (w^2 (1 + C_a)), integrand ~ w^-3
    weight.push_back(step / (x * (4 / pi - x * x * (1 + ca_cut))));
  }
  std::vector<double> x(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double tau = t[k] * std::sqrt(g / a);
    double s = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) s += weight[i] * std::sin(w[i] * tau);
    x[k] = 1.0 - 8.0 / (pi * pi) * s;
  }
  return x;
}

}  // namespace capsize::cfd::testing
