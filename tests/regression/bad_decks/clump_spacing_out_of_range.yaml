# expect: particles.clump.spacing: 1.5 is out of range: must be >= 0.1 and <= 1
name: bad
domain: {lo: [0, 0, 0], hi: [0.03, 0.03, 0.03]}
gravity: [0, 0, -9.81]
time: {steps: 10}
materials:
  grain: {density: 2650, youngs_modulus: 5.0e7, poisson_ratio: 0.3, restitution: 0.6, friction: 0.4}
particles: {source: file, file: ../../data/gas_2k.csv, material: grain, clump: {shape: tetrahedron, spacing: 1.5}}
