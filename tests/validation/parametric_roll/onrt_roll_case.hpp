// The 1DOF parametric-roll case shared by the response-curve, averaging and Eq. 2.47 tests and
// by bench/parametric_roll_bench.cpp: the ONR-tumblehome-like INSEAN model at GM = 0.038 m
// (Table 4-1 / 6-9 magnitudes): L = λ = 3.305 m, k_xx = 0.133 m (OU, Table 6-10),
// GM_m = 0.0335 m, GM_a = 0.012 m (Table 6-9, OU), α = 0.25 1/s, γ = 0.1 s/rad² (Table 6-5
// magnitudes), softening GZ with l'_3 = -0.6 (illustrative: the thesis gives its GZ only as
// Fig. 6-12/6-22c). Callers change what their check needs (more GZ terms, damping over Fr).
#pragma once

#include "capsize/nonlinear/roll_response.hpp"

namespace capsize::nonlinear::testing {

inline NonlinearRollCase onrt_gm038_roll_case() {
  NonlinearRollCase c;
  c.length = c.wavelength = 3.305;
  c.kxx = 0.133;
  c.gm = 0.038;
  c.gz_normalized = {-0.6};
  c.gm_mean = FroudeTable::constant(0.0335);
  c.gm_amp = FroudeTable::constant(0.012);
  c.alpha = FroudeTable::constant(0.25);
  c.gamma = FroudeTable::constant(0.1);
  return c;
}

}  // namespace capsize::nonlinear::testing
