# Benchmark scene "bed" (../shared/bench/bench_spec.md section 3): the settled 50k bed at
# rest under gravity in a 40 x 40 mm box, LIGGGHTS's hertz/tangential history law.
# particles.file is given on the command line (--set particles.file=.../bed_50k.csv).
name: bench_bed
domain: {lo: [0, 0, 0], hi: [0.04, 0.04, 0.06]}
time: {dt: 1.0e-6, steps: 5050}
materials:
  glass: {density: 2650, youngs_modulus: 5.0e8, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
contact: {model: hertz_mindlin, skin: 1.0e-4}
particles: {source: file, material: glass}
walls:
  - {type: box, name: box, lo: [0, 0, 0], hi: [0.04, 0.04, 0.06], open: [z1], material: glass}
output: {series_interval: 1000, progress_seconds: 0}
