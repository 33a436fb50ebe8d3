# expect: bonds.joints\[0\].friction: a friction coefficient >= 0, or -1 for the materials'
name: bad
domain: {lo: [0, 0, 0], hi: [0.0162, 0.0162, 0.0162]}
gravity: [0, 0, 0]
time: {steps: 10}
materials:
  rock: {density: 2650, youngs_modulus: 5.0e8, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
particles: {source: file, file: ../../data/lattice_4k.csv, material: rock}
bonds:
  model: parallel
  modulus: 5.0e8
  tensile_strength: 1.0e6
  shear_strength: 1.0e6
  joints: [{normal: [0, 0, 1], spacing: 0.002, tensile_strength: 1.0e5, shear_strength: 1.0e5, friction: -0.5}]
