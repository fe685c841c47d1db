kind: cfd-case
name: sloshing 3D, (1,1) mode of a rectangular tank
source: "linear theory of standing waves in a closed two-layer tank, omega^2 = g k (rho_w - rho_a) / (rho_w coth(k h_w) + rho_a coth(k h_a)), k = pi sqrt(1/Lx^2 + 1/Lz^2) (Lamb, Hydrodynamics, 1932, §231 and §257); rho_a -> 0 gives omega^2 = g k tanh(k h)"
description: >
  Square tank 0.5 m x 0.5 m, water 0.25 m deep, air 0.125 m above; the surface starts as the
  (1,1) mode eta = a cos(pi x / Lx) cos(pi z / Lz), a = 0.01 m, at rest, so it varies along both
  horizontal axes (y is vertical). probes.csv gives the elevation near the corners (x-, z-) and
  (x+, z-), where the mode is largest and of opposite sign. 20 x 15 x 20 cells, about a minute on one core.
domain:
  lower: [0.0, 0.0, 0.0]
  upper: [0.5, 0.375, 0.5]
  cells: [20, 15, 20]
initial_surface: {type: standing_wave, level: 0.25, amplitude: 0.01, mode: 1, mode_z: 1}
walls: {x_lower: slip, x_upper: slip, y_lower: slip, y_upper: slip, z_lower: slip, z_upper: slip}
time: {end: 1.2, cfl: 0.5, max_dt: 0.01}
output: {probes: [0.0125, 0.4875], probes_z: [0.0125, 0.0125]}
