# A plate spanning a closed periodic column is pulled up out of the water below it
# faster than any water can follow: the pressure under it clamps at the vapour pressure
# and the water holds the plate down with (p0 - p_v) times its area.
gravity: [0, 0, -9.81]
domain: {lo: [0, 0, 0], hi: [0.02, 0.02, 0.06], periodic: [true, true, false]}
time: {steps: 400}
materials:
  grain: {density: 2650, youngs_modulus: 5.0e7, poisson_ratio: 0.3, restitution: 0.3, friction: 0.5}
  steel: {density: 7850, youngs_modulus: 2.0e9, poisson_ratio: 0.3, restitution: 0.3, friction: 0.4}
contact: {model: hertz_mindlin}
particles: {source: file, file: ../../data/stack_600.csv, material: grain}
walls:
  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: grain}
tools:
  - {type: blade, name: plate, edge: [0.02, 0.01, 0.03], width: 0.02, height: 0.02, thickness: 0.002,
     angle: 0.001, velocity: [0, 0, 1.0], material: steel}
fluid: {mode: darcy, water_depth: 0, coupling_interval: 10, cell_size: 0.005, permeability_diameter: 0.2e-3}
output: {series_interval: 50, progress_seconds: 0}
