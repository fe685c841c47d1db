kind: cfd-case
name: roll decay of a floating rectangular section from an STL mesh
source: "hydrostatics (GM = KB + BM - KG, BM = B^2 / 12 d) and a roll added-inertia estimate of a rectangular section (Vugts 1968, Int. Shipbuild. Prog. 15, 251)"
description: >
  The case of roll-decay-box-2d.yaml with the box given as a closed STL mesh (its section by the
  plane x = 0 of the mesh: y across, z up); it gives the same motions. A box 0.3 m wide and 0.2 m high floating at a draft of 0.1 m (mass = displaced water), its
  centre of gravity 0.05 m below the centroid (KG = 0.05 m, GM = 0.075 m), radius of gyration
  0.1 m about the CG, released at rest from 10 deg of heel; heave and roll free, sway fixed.
  Analyse with: capsize roll-decay analyze OUT/motions.csv --time-column t --roll-column roll
domain:
  lower: [0.0, 0.0]
  upper: [2.0, 1.0]
  cells: [160, 80]
initial_surface: {type: flat, level: 0.5}
walls: {x_lower: slip, x_upper: slip, y_lower: slip, y_upper: slip}
time: {end: 5.0, cfl: 0.5}
bodies:
  - name: box
    shape: stl
    file: box-0.3x0.2.stl   # a 1 m long prism, 0.3 m across (y), 0.2 m high (z); cut at its middle, x = 0
    centre: [1.0, 0.5]
    mass: 29.946         # rho B d = 998.2 * 0.3 * 0.1, kg per metre
    cg: [0.0, -0.05]
    radius_of_gyration: 0.1
    free: [heave, roll]
    initial: {roll_deg: 10}
output: {sample_interval: 0.01}
