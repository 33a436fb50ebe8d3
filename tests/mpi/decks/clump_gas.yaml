# Clump momentum scene: the 2000 thrown spheres of gas_cut as tetrahedral clumps in a box
# periodic on every axis, without gravity, walls or tools. Clumps collide (friction,
# damping, spin) across rank and periodic boundaries; nothing outside acts on them, so
# their total momentum must stay what it was, to round-off.
name: clump_gas
domain: {lo: [0, 0, 0], hi: [0.03, 0.03, 0.03], periodic: [true, true, true]}
gravity: [0, 0, 0]
time: {steps: 4000}
materials:
  grain: {density: 2650, youngs_modulus: 5.0e7, poisson_ratio: 0.3, restitution: 0.6, friction: 0.4}
contact: {model: hertz_mindlin}
particles:
  source: file
  file: ../../data/gas_2k.csv
  material: grain
  clump: {shape: tetrahedron, spacing: 0.8, seed: 3}
output: {series_interval: 100, checkpoint_interval: 1000, checkpoint_keep: 4, progress_seconds: 0}
