# The demo's blade and sand bed cut at 0.2 m/s under 30 m of water (about 400 kPa at the
# bed). The grains are the demo's scaled 2 mm spheres; the pore water sees the
# permeability of a 0.2 mm sand (Kozeny-Carman), so the sheared layer dilates faster
# than water can flow in: the pore pressure drops and the cutting force grows above the
# dry value. The same at 0 m: --set fluid.water_depth=0; dry: --set fluid.mode=off.
# See README.md.
name: sand_blade_30m
gravity: [0, 0, -9.81]
domain:
  lo: [-0.12, 0.0, 0.0]   # room for the bed face to slump under the blade
  hi: [0.20, 0.03, 0.09]
  periodic: [false, true, false]
time:
  duration: 0.15           # 30 mm of blade travel at 0.2 m/s
materials:
  sand:
    density: 2650
    youngs_modulus: 5.0e7
    poisson_ratio: 0.3
    restitution: 0.3
    friction: 0.5
  steel:
    density: 7850
    youngs_modulus: 2.0e9
    poisson_ratio: 0.3
    restitution: 0.3
    friction: 0.4
contact:
  model: hertz_mindlin
particles:
  source: generate
  material: sand
  generate:
    region_lo: [0.0, 0.0, 0.0]
    region_hi: [0.20, 0.03, 0.045]
    radius_min: 0.9e-3
    radius_max: 1.1e-3
    porosity: 0.40
    seed: 7
    settle_time: 0.05
walls:
  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
  - {type: plane, name: end, point: [0.2, 0, 0], normal: [-1, 0, 0], material: steel}
tools:
  - type: blade
    name: blade
    edge: [-0.004, 0.015, 0.025]   # cutting edge 20 mm below the bed surface
    width: 0.036
    height: 0.04
    thickness: 0.002
    angle: 60
    velocity: [0.2, 0, 0]
    material: steel
fluid:
  mode: auto                     # chooses darcy here (see the start-up report)
  water_depth: 30
  permeability_diameter: 0.2e-3  # the real sand's grain size for the permeability
  coupling_interval: 10
  boundary: {x_lo: ambient, z_hi: ambient}   # open water in front of the bed and above
output:
  series_interval: 200
  vtk_interval: 7000
  progress_seconds: 10
