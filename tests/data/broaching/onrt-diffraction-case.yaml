# The ONRT case with coarse hull Froude-Krylov tables plus the slender-body diffraction (every
# 30 deg, lambda/8): a quick end-to-end test of wave_forces.diffraction (tests/cli/broaching.cmake).
kind: broaching-case
name: ONRT, coarse hull FK tables + slender-body diffraction
model: ../../../examples/ships/onrt-manoeuvring.yaml
loading: GM 0.0423
wave: {length_ratio: 1.25, steepness: 0.05}
wave_forces: {model: hull-froude-krylov, xi_points: 8, heading_step_deg: 30, diffraction: slender-body}
froude: 0.2
course_deg: 10
simulation: {duration: 30, step: 0.05}
