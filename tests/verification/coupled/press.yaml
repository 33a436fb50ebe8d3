# 8^3 grains on a loose lattice (1.2 diameters apart, porosity about 0.69 by cell) pressed
# down by a plate spanning the periodic column: over 24 ms the cells pack to porosity 0.59
# and the coupling stability limit falls from 134 steps at the start to 29 (2 ranks). The
# start-up check passes 10 and 40 steps alike; Engine::follow_coupling_limit must warn
# once the interval exceeds the limit of the packed cells, before the exchange grows an
# oscillation that the overlap guard stops (coupling_limit_followed_check.sh). The grains'
# own drag comes from the cell permeability (fluid.grain_drag: permeability): the limit
# is then set by the drag. Pressed further, the packed lattice reaches the overlap guard
# even at 10 steps per solve since the tool's hand-over is net of the grains (2026-12-21).
gravity: [0, 0, 0]
domain: {lo: [0, 0, 0], hi: [0.0192, 0.0192, 0.03], periodic: [true, true, false]}
time: {duration: 0.024}
materials:
  grain: {density: 2650, youngs_modulus: 5.0e7, poisson_ratio: 0.3, restitution: 0.3, friction: 0.3}
  steel: {density: 7850, youngs_modulus: 2.0e9, poisson_ratio: 0.3, restitution: 0.3, friction: 0.3}
contact: {model: hertz_mindlin}
particles: {source: file, file: ../../data/loose_lattice_512.csv, material: grain}
walls:
  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: grain}
tools:
  # angle ~0: a horizontal plate over the whole column, 2.5 mm above the top grains
  - {type: blade, name: plate, edge: [0.0192, 0.0096, 0.0215], width: 0.0192, height: 0.02, thickness: 0.002,
     angle: 0.001, velocity: [0, 0, -0.2], material: steel}
fluid: {mode: darcy, water_depth: 0, coupling_interval: 10, cell_size: 0.0048, permeability_diameter: 0.1e-3,
        grain_drag: permeability}
output: {series_interval: 200, progress_seconds: 0}
