# expect: materials: the checkpoint .* was written with the materials \[grain, steel\] in this order, this deck has \[steel, grain\]
# The restart scene with its two materials swapped: restarting from the gas_cut checkpoint must be refused.
name: gas_cut
domain: {lo: [0, 0, 0], hi: [0.03, 0.03, 0.03], periodic: [true, true, false]}
gravity: [0, 0, -400]   # strong, so the gas piles into a bed with many contacts in 2000 steps
time: {steps: 2000}
materials:
  steel: {density: 7800, youngs_modulus: 2.0e8, poisson_ratio: 0.3, restitution: 0.5, friction: 0.3}
  grain: {density: 2650, youngs_modulus: 5.0e7, poisson_ratio: 0.3, restitution: 0.6, friction: 0.4}
contact: {model: hertz_mindlin}
particles: {source: file, file: ../data/gas_2k.csv, material: grain}
walls:
  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
tools:
  - {type: blade, name: blade, edge: [0.006, 0.015, 0.0215], width: 0.012, height: 0.008, thickness: 0.001,
     angle: 60, velocity: [0.5, 0, -1.5], material: steel}
output: {series_interval: 50, checkpoint_interval: 1000, checkpoint_keep: 3, progress_seconds: 0}
parallel: {rebalance_interval: 500, rebalance_threshold: 1.05}
