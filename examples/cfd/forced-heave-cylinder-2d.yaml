kind: cfd-case
name: forced heave of a half-immersed circular cylinder
source: "forced heave oscillation (Vugts 1968, Int. Shipbuild. Prog. 15, 251); linear theory: Ursell (1949) added mass and damping"
description: >
  The cylinder of heave-decay-cylinder-2d.yaml (radius 0.1 m, half immersed) driven in heave by
  the table forced-heave-cylinder-2d.csv: amplitude 0.02 m (0.2 r) at omega = sqrt(g / r)
  (K r = 1, T = 0.634 s), ramped in over the first period, 5 periods. motions.csv gives the
  heave (z) and the fluid force Fz: fit Fz = c0 + c1 sin(omega t) + c2 cos(omega t) after the
  ramp; added mass A33 = (c1 + 2 rho g r a) / (a omega^2), damping B33 = -c2 / (a omega).
domain:
  lower: [0.0, 0.0]
  upper: [2.4, 0.5]
  cells: [120, 25]
initial_surface: {type: flat, level: 0.3}
walls: {x_lower: slip, x_upper: slip, y_lower: slip, y_upper: slip}
time: {end: 3.17, cfl: 0.5}
bodies:
  - name: cylinder
    shape: circle
    radius: 0.1
    centre: [1.2, 0.3]
    mass: 15.6795        # rho pi r^2 / 2 with rho = 998.2 kg/m^3 (half immersed), kg per metre
    prescribed:
      - {dof: heave, file: forced-heave-cylinder-2d.csv}   # columns t_s, heave_m
output: {sample_interval: 0.005}
