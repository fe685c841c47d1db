kind: cfd-case
name: a body from an STL mesh that is not closed
domain: {lower: [0, 0], upper: [2, 1], cells: [64, 32]}
initial_surface: {type: flat, level: 0.5}
time: {end: 0.1}
bodies:
  - {name: box, shape: stl, file: open-box.stl, centre: [1.0, 0.5], mass: 29.946, free: [heave]}
