kind: cfd-case
name: a prescribed heave whose table ends before the run
domain: {lower: [0, 0], upper: [1, 1], cells: [32, 32]}
initial_surface: {type: flat, level: 0.5}
time: {end: 0.2}
bodies:
  - name: cylinder
    shape: circle
    radius: 0.1
    centre: [0.5, 0.5]
    mass: 15.68
    prescribed:
      - {dof: heave, t_s: [0, 0.05, 0.1], heave_m: [0, 0.01, 0]}
