# expect: particles\.hold\[1\]: holds no particle
name: bad
domain: {lo: [0, 0, 0], hi: [0.0162, 0.0162, 0.0162]}
gravity: [0, 0, 0]
time: {steps: 10}
materials:
  rock: {density: 2650, youngs_modulus: 5.0e8, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
particles:
  source: file
  file: ../../data/lattice_4k.csv
  material: rock
  hold: [{lo: [0, 0, 0], hi: [0.0162, 0.0162, 0.002]}, {lo: [0.03, 0, 0], hi: [0.04, 0.0162, 0.002]}]
