kind: cfd-case
name: a prescribed roll from a CSV file that does not exist
domain: {lower: [0, 0], upper: [1, 1], cells: [32, 32]}
initial_surface: {type: flat, level: 0.5}
time: {end: 0.2}
bodies:
  - name: box
    shape: box
    width: 0.2
    height: 0.1
    centre: [0.5, 0.5]
    mass: 10
    prescribed:
      - {dof: roll, file: no-such-roll-table.csv}
