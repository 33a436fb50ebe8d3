# Dry sand cut by a 60 degree blade at constant depth and speed (the default demo case).
# Scaled sand: 2 mm grains with a softened modulus so the case runs in minutes; the bed
# is periodic across the blade width (plane strain), generated and settled on first use
# and kept in OUT/bed.h5 for later runs. See README.md.
name: sand_blade_dry
gravity: [0, 0, -9.81]
domain:
  lo: [-0.12, 0.0, 0.0]   # room for the bed face to slump under the blade
  hi: [0.20, 0.03, 0.09]
  periodic: [false, true, false]
time:
  duration: 0.2            # 0.1 m of blade travel at 0.5 m/s
materials:
  sand:
    density: 2650
    youngs_modulus: 5.0e7
    poisson_ratio: 0.3
    restitution: 0.3
    friction: 0.5
  steel:
    density: 7850
    youngs_modulus: 2.0e9  # stiffer than the grains; the contact stiffness is set by both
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
    edge: [-0.004, 0.015, 0.025]   # cutting edge 20 mm below the bed surface, 4 mm in front of it
    width: 0.036                   # wider than the periodic width: no end effects
    height: 0.04
    thickness: 0.002
    angle: 60
    velocity: [0.5, 0, 0]
    material: steel
output:
  series_interval: 200
  vtk_interval: 5000
  checkpoint_interval: 0
  progress_seconds: 10
