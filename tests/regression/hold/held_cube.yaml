# A bonded 2 x 2 x 2 cube of touching grains: the lower four are held (particles.hold),
# the upper four leave at 10 m/s. The four bonds between the layers break in tension;
# the upper layer's four go out of the domain intact with their grains (bonds_removed,
# not damage); the lower layer's four and its grains stay exactly where they were.
name: held_cube
domain: {lo: [0, 0, 0], hi: [0.01, 0.01, 0.008]}
gravity: [0, 0, 0]
time: {duration: 0.0012}
materials:
  rock: {density: 2650, youngs_modulus: 5.0e8, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
particles:
  source: file
  file: cube8.csv
  material: rock
  velocity: [0, 0, 10]
  hold: [{lo: [0, 0, 0], hi: [0.01, 0.01, 0.003]}]
bonds: {model: parallel, modulus: 5.0e8, tensile_strength: 1.0e5, shear_strength: 1.0e5}
output: {series_interval: 100, progress_seconds: 0}
