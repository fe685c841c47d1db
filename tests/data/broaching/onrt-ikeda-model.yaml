# The ONRT model of examples/ships/onrt-manoeuvring.yaml with its roll damping from Ikeda's
# method (roll.damping_estimate) instead of the Table 6-5 values: tests of the damping source
# (tests/unit/models/broaching_roll_damping_test.cpp, tests/cli/broaching.cmake).
# 4DOF broaching model (Umeda-Hashimoto, Eq. 2.60-2.66) of the ONR tumblehome, OU model 1/48.9.
# Prime system: X, Y by 1/2 rho L d U^2, K by 1/2 rho L d^2 U^2, N by 1/2 rho L^2 d U^2,
# v' = v/U, r' = r L/U; added masses by 1/2 rho L^2 d, J_zz by 1/2 rho L^4 d.
# Signs are body axes x forward, y starboard, z down (standard). The thesis tabulates Y with
# the opposite sign (Y'_v = +0.3649 in Table 7-10 while N'_v < 0 and K'_v > 0, which only fit
# together with Y positive to port) and X as a resistance (X'_vv > 0); both are converted here.
# "external set" = the public ONRT MATLAB coefficient set quoted in
# shared/reference/onrt-data.md (a cross-check the thesis does not give: rotating-arm terms).
# docs/validation/broaching.md compares every value with the estimators and the external set.
kind: manoeuvring-model
name: ONR tumblehome 4DOF (OU model 1/48.9)
source: Sadat-Hosseini (2009) Tables 5-1, 6-5, 7-8, 7-10, 8-3; section 8.3.2
ship: ../../../examples/ships/onrt.yaml
loading: GM 0.0423
min_speed_froude: 0.02
prime_derivatives:
  x_vv: {value: -0.1803, source: "Table 7-10 EFD Fr 0.3 (sign converted: thesis X positive as resistance)"}
  x_vr: {value: 0.052212, source: "external set (thesis gives no rotating-arm tests)"}
  x_rr: {value: -0.02126, source: "external set"}
  x_phiphi: {value: -0.0024, source: "Table 7-8 EFD, mean of Fr 0.2 and 0.4 (sign converted)"}
  y_v: {value: -0.3649, source: "Table 7-10 EFD Fr 0.3 (sign converted)"}
  y_vvv: {value: -2.1744, source: "Table 7-10 EFD Fr 0.3 (sign converted)"}
  y_r: {value: -0.08316, source: "external set"}
  y_vvr: {value: 0.261986, source: "external set"}
  y_vrr: {value: -0.79966, source: "external set"}
  y_rrr: {value: 0.173916, source: "external set"}
  y_phi: {value: 0.0096, source: "Table 7-8 EFD, mean of Fr 0.2 and 0.4 (sign converted)"}
  y_phiphiphi: {value: -0.0523, source: "Table 7-8 EFD, mean of Fr 0.2 and 0.4 (sign converted)"}
  k_v: {value: 0.1796, source: "Table 7-10 EFD Fr 0.3"}
  k_vvv: {value: 0.7531, source: "Table 7-10 EFD Fr 0.3"}
  k_r: {value: 0.0409, source: "K = -z_H Y (Umeda), z_H' = K'_v / -Y'_v = 0.492 (Table 7-10), times y_r"}
  k_vvr: {value: -0.1289, source: "K = -z_H Y, z_H' = 0.492, times y_vvr"}
  k_vrr: {value: 0.3934, source: "K = -z_H Y, z_H' = 0.492, times y_vrr"}
  k_rrr: {value: -0.0856, source: "K = -z_H Y, z_H' = 0.492, times y_rrr"}
  k_phi: {value: 0.0009, source: "Table 7-8 EFD, mean of Fr 0.2 and 0.4"}
  k_phiphiphi: {value: -0.0043, source: "Table 7-8 EFD, mean of Fr 0.2 and 0.4"}
  n_v: {value: -0.1083, source: "Table 7-10 EFD Fr 0.3"}
  n_vvv: {value: -1.1992, source: "Table 7-10 EFD Fr 0.3"}
  n_r: {value: -0.05494, source: "external set"}
  n_vvr: {value: -0.62895, source: "external set"}
  n_vrr: {value: -0.13897, source: "external set"}
  n_rrr: {value: -0.00446, source: "external set"}
  n_phi: {value: 0.00725, source: "Table 7-8 EFD, mean of Fr 0.2 and 0.4"}
  n_phiphiphi: {value: -0.01155, source: "Table 7-8 EFD, mean of Fr 0.2 and 0.4"}
added_mass:
  mx: {value: 0.01307, source: "external set"}
  my: {value: 0.10901, source: "external set (Clarke 1982 estimate: 0.136)"}
  jzz: {value: 0.0083, source: "Clarke et al. (1982) estimator (hydro/estimators.hpp)"}
  jxx_ratio: {value: 0.10, source: "assumed: roll added inertia 10 % of I_xx (no roll period given for the OU model)"}
resistance:
  fr: [0.1, 0.2, 0.3, 0.4, 0.6]
  ct: [0.0055, 0.0054, 0.0056, 0.0063, 0.0061]
  wetted_area: {value: 1.248, source: "Denny-Mumford S = 1.7 L T + V/T (hydro/estimators.hpp)"}
  source: "X*' of Table 7-10 EFD (Fr 0.1-0.4) and Table 7-8 EFD (Fr 0.6), read as C_T on the wetted surface: it gives 4.16 N at Fr 0.2, the external set's 4.1657 N"
propellers:
  diameter: {value: 0.1066, source: "Table 8-3: r_p / L = 0.016937"}
  thrust_deduction: {value: 0.077, source: "Holtrop-Mennen (1982) twin-screw estimator, D/sqrt(BT)"}
  wake_fraction: {value: 0.069, source: "Holtrop-Mennen (1982) twin-screw estimator with C_V = 1.15 C_F(ITTC-57) at Fr 0.3"}
  kt:
    - {name: starboard, c0: 0.62702, c1: -0.26467, c2: -0.09665, source: "Table 8-3"}
    - {name: port, c0: 0.64111, c1: -0.27016, c2: -0.09319, source: "Table 8-3"}
rudders:
  area: {value: 0.024, source: "Table 5-1: 0.012 m^2 per rudder, twin rudders"}
  aspect_ratio: {value: 1.1814, source: "external set"}
  a_h: {value: 0.25, source: "external set (MMG practice)"}
  x_h: {value: -0.433, source: "external set -0.45 L from midship, moved to the CG (LCB 0.053 m aft)"}
  x_r: {value: -0.429, source: "external set -0.446 L from midship, moved to the CG"}
  z_r: {value: 0.10, source: "assumed: rudder centre near the keel, KG = 0.156 m (external set)"}
  epsilon: {value: 1.0, source: "external set"}
  kappa: {value: 0.5, source: "assumed: MMG-typical propeller-rudder interaction"}
roll:
  z_h: {value: 0.0511, source: "Table 7-10 EFD Fr 0.3: z_H' = 0.4566 of the draught"}
  damping_estimate: {method: ikeda, froude: 0.35}
autopilot:
  gain: 1
  derivative_time: 0
  integral_gain: 0
  steering_time: 0.1
  max_angle_deg: 35
  max_rate_deg_s: 16.2
  source: "section 8.3.2 (P = 1, I = D = 0, 35 deg); rate 2.32 deg/s full scale (SOLAS minimum) Froude-scaled; T_E assumed"
wave_forces:
  model: slender-froude-krylov
  roll_lever: {value: 0.10, source: "estimated: sway force at half draught, CG 0.044 m above the waterline (KG 0.156 m)"}
  source: "uniform-section Froude-Krylov estimate until the hull-based tables (issue 3) are available"
