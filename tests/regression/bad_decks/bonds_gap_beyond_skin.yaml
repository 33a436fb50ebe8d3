# expect: bonds.gap_ratio: 0.4 lets bonds span gaps up to
name: bad
domain: {lo: [0, 0, 0], hi: [0.0162, 0.0162, 0.0162]}
gravity: [0, 0, 0]
time: {steps: 10}
materials:
  rock: {density: 2650, youngs_modulus: 5.0e8, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
contact: {skin: 1.0e-4}
particles: {source: file, file: ../../data/lattice_4k.csv, material: rock}
bonds: {model: parallel, gap_ratio: 0.4, modulus: 5.0e8, tensile_strength: 1.0e6, shear_strength: 1.0e6}
