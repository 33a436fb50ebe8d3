# 6000 grains falling onto a floor under water with the pressure solved every 10 steps:
# the pressure after 10 coupling steps must agree on 1, 2 and 4 ranks (coupled_check.py).
gravity: [0, 0, -9.81]
domain: {lo: [0, 0, 0], hi: [0.04, 0.04, 0.1]}
time: {steps: 100}
materials:
  grain: {density: 2650, youngs_modulus: 5.0e7, poisson_ratio: 0.3, restitution: 0.3, friction: 0.5}
contact: {model: hertz_mindlin}
particles: {source: file, file: ../../data/bed30_6k.csv, material: grain}
walls:
  - {type: box, name: box, lo: [0, 0, 0], hi: [0.04, 0.04, 0.1], material: grain}
fluid: {mode: darcy, water_depth: 5, coupling_interval: 10, permeability_diameter: 0.1e-3}
output: {series_interval: 10, checkpoint_interval: 50, progress_seconds: 0}
