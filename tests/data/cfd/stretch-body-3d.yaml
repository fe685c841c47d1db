kind: cfd-case
name: a 3D body on a stretched grid (refused, bodies on stretched grids are 2D only)
domain: {lower: [0, 0, 0], upper: [1, 1, 1], cells: [16, 16, 16], stretch: {y: {focus: 0.5, ratio: 1.5}}}
initial_surface: {type: flat, level: 0.5}
time: {end: 0.1}
bodies:
  - {name: ball, shape: sphere, radius: 0.1, centre: [0.5, 0.5, 0.5], mass: 2.09, free: [heave]}
