# A 10 x 10 x 6 stack of 2 mm grains on the floor of a periodic column under 10 m of
# water: at rest the floor carries the grains' weight less rho_w g V (coupled_check.py).
gravity: [0, 0, -9.81]
domain: {lo: [0, 0, 0], hi: [0.02, 0.02, 0.04], periodic: [true, true, false]}
time: {steps: 3000}
materials:
  grain: {density: 2650, youngs_modulus: 5.0e7, poisson_ratio: 0.3, restitution: 0.3, friction: 0.5}
contact: {model: hertz_mindlin}
particles: {source: file, file: ../../data/stack_600.csv, material: grain}
walls:
  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: grain}
fluid: {mode: darcy, water_depth: 10, coupling_interval: 10, permeability_diameter: 0.2e-3}
output: {series_interval: 250, progress_seconds: 0}
