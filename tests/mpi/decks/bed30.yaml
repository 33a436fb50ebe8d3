# Load balance: a bed filling only the bottom 30% of the box, on 4 ranks.
name: bed30
domain: {lo: [0, 0, 0], hi: [0.04, 0.04, 0.1]}
time: {steps: 1}
materials:
  grain: {density: 2650, youngs_modulus: 5.0e7, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
particles: {source: file, file: ../../data/bed30_6k.csv, material: grain}
walls:
  - {type: box, lo: [0, 0, 0], hi: [0.04, 0.04, 0.1], material: grain}
output: {progress_seconds: 0}
