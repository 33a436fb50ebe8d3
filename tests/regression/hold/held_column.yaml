# The bonded cube of held_cube.yaml at rest under gravity, its lower four grains held: once
# local damping has settled it, the held grains carry the upper four's weight, so
# series.csv's held_fz is -4 m g (and held_fx, held_fy 0).
name: held_column
domain: {lo: [0, 0, 0], hi: [0.01, 0.01, 0.008]}
gravity: [0, 0, -9.81]
time: {duration: 0.002, local_damping: 0.5}
materials:
  rock: {density: 2650, youngs_modulus: 5.0e8, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
particles:
  source: file
  file: cube8.csv
  material: rock
  hold: [{lo: [0, 0, 0], hi: [0.01, 0.01, 0.003]}]
bonds: {model: parallel, modulus: 5.0e8, tensile_strength: 1.0e7, shear_strength: 1.0e7}
output: {series_interval: 100, progress_seconds: 0}
