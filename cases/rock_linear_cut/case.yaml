# Helmons et al. (WODCON XXI 2016; Eng. Geol. 2016), linear rock cutting: a 68 deg blade
# cuts 20 mm deep at 1 m/s through the Alvarez Grima sandstone (calibrated in kerf's
# virtual lab: E 7.9 GPa, nu 0.28, UCS 9.9 MPa, BTS 1.45 MPa), at water depths from 0 to
# 2000 m. The bed is a 60 x 35 mm slice, periodic across a 10 mm blade width, of 2.5 mm
# grains (the material was calibrated on 1 mm grains; its bond strengths are stresses,
# so they carry over to other grain sizes, approximately); the cut is 32 mm long.
# Depth: --set fluid.water_depth=2000 (default 0). Dry: --set fluid.mode=off.
# Finer (the calibrated 1 mm grains, about 16x the grains and 2.5x the steps):
#   --set particles.generate.radius_min=0.45e-3 --set particles.generate.radius_max=0.55e-3
# The bottom and back layers are held (particles.hold), as a rig clamps its sample.
# See README.md.
name: rock_linear_cut
include: ../materials/sandstone_alvarez_grima.yaml   # materials.rock and bonds
gravity: [0, 0, -9.81]
domain:
  lo: [-0.02, 0.0, 0.0]
  hi: [0.07, 0.01, 0.07]
  periodic: [false, true, false]
time:
  duration: 0.032            # 32 mm of blade travel at 1 m/s
  dt_fraction: 0.25          # of the bond time (stable limit 0.4; default 0.15)
materials:
  steel:
    density: 7850
    youngs_modulus: 2.0e11
    poisson_ratio: 0.3
    restitution: 0.5
    friction: 0.4
particles:
  source: generate
  material: rock
  generate:
    region_lo: [0.0, 0.0, 0.0]
    region_hi: [0.06, 0.01, 0.035]
    radius_min: 1.125e-3
    radius_max: 1.375e-3
    porosity: 0.40
    seed: 3
    settle_time: 0.05
    youngs_modulus: 1.0e8      # packed as a soft granular bed, then bonded (doc/physics.md "Sample preparation")
  hold:                        # the rig's clamp: the grains of the bottom and back layers never move (README.md)
    - {lo: [-1, -1, -1], hi: [1, 1, 0.0025]}
    - {lo: [0.0575, -1, -1], hi: [1, 1, 1]}
walls:
  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
  - {type: plane, name: end, point: [0.06, 0, 0], normal: [-1, 0, 0], material: steel}
tools:
  - type: blade
    name: blade
    edge: [-0.002, 0.005, 0.014]   # cutting edge 20 mm below the settled bed surface (34 mm)
    width: 0.011
    height: 0.04
    thickness: 0.002
    angle: 68
    velocity: [1.0, 0, 0]
    material: steel
fluid:
  mode: darcy
  water_depth: 0
  permeability_diameter: 12e-6   # Kozeny-Carman: about 1e-13 m^2 in the packed bed (README.md)
  cell_size: 5.0e-3          # two grain diameters: the cut is four cells deep
  coupling_interval: 10
  boundary: {x_lo: ambient, x_hi: no_flow, z_hi: ambient}
guards:                      # as the virtual lab's: brittle failure flings fragments,
  max_speed: 500             # and the edge presses single grains deep into the rock
  max_overlap: 0.3
output:
  series_interval: 500
  vtk_interval: 0
  progress_seconds: 10
