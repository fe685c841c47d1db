# diffraction must be none or slender-body: exit 2 naming the key.
kind: broaching-case
name: bad diffraction
model: ../../../examples/ships/onrt-manoeuvring.yaml
wave: {length_ratio: 1.25, steepness: 0.05}
wave_forces: {model: hull-froude-krylov, diffraction: strip-theory}
froude: 0.2
