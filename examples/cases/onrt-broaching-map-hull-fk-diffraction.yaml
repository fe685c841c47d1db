# The verdict map of onrt-broaching-map-hull-fk.yaml (Fig. 8-24/8-25 conditions: lambda/L = 1.25,
# H/lambda = 1/20, GM 0.0423 m) with the slender-body diffraction of the wave sway force, yaw
# and roll moments added to the hull's linear Froude-Krylov tables (models/wave_diffraction.hpp:
# low encounter frequency, Lewis sway added masses of the hull's sections, the lift of the wave
# particle velocity growing with the ship's speed). docs/validation/broaching.md compares the
# maps with the thesis.
kind: broaching-case
name: ONRT verdict map, hull Froude-Krylov + slender-body diffraction wave forces
model: ../ships/onrt-manoeuvring.yaml
loading: GM 0.0423
wave: {length_ratio: 1.25, steepness: 0.05}
wave_forces: {model: hull-froude-krylov, xi_points: 32, heading_step_deg: 5, diffraction: slender-body}
froude: 0.3
course_deg: 0
simulation: {duration: 60, step: 0.05, capsize_angle_deg: 90}
map:
  fr: "0.2:0.45:0.01"
  course_deg: "0:55:5"
  phases: 8
