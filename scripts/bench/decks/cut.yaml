# Benchmark scene "cut" (../shared/bench/bench_spec.md section 4): the bed without the
# x = 0 wall, cut by a 60 degree blade (40 x 15 x 1 mm) at 1 m/s for 20,000 steps.
name: bench_cut
domain: {lo: [-0.015, 0, 0], hi: [0.045, 0.04, 0.06]}
time: {dt: 1.0e-6, steps: 20000}
materials:
  glass: {density: 2650, youngs_modulus: 5.0e8, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
contact: {model: hertz_mindlin, skin: 1.0e-4}
particles: {source: file, material: glass}
walls:
  - {type: plane, name: x1, point: [0.04, 0, 0], normal: [-1, 0, 0], material: glass}
  - {type: plane, name: y0, point: [0, 0, 0], normal: [0, 1, 0], material: glass}
  - {type: plane, name: y1, point: [0, 0.04, 0], normal: [0, -1, 0], material: glass}
  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
tools:
  - type: blade
    name: blade
    edge: [-0.002, 0.02, 0.02116]
    width: 0.04
    height: 0.015
    thickness: 0.001
    angle: 60
    velocity: [1, 0, 0]
    material: glass
output: {series_interval: 100, progress_seconds: 0}
