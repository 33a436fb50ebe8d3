# Chen et al. (WODCON/Procedia 2015, the clay seed): a clay-like bed cut by a 51.5 deg
# blade at 0.2 m/s, recoverable cohesion 100 kPa between grains and 66 kPa adhesion to
# the blade, internal / external friction 30 / 20 deg, dry and under 30 m of water
# (300 kPa). The bed is the paper's 110 mm x 11.8 mm x 10.2 mm sample with grains scaled
# from d50 0.4 mm to 1 mm (about 15,000 grains instead of 200,000), periodic across the
# blade width; the pore water sees the paper's 0.4 mm grains (permeability_diameter).
# Finer: --set particles.generate.radius_min=0.18e-3 --set particles.generate.radius_max=0.22e-3
# Dry: --set fluid.mode=off. See README.md.
name: clay_blade
gravity: [0, 0, -9.81]
domain:
  lo: [-0.03, 0.0, 0.0]
  hi: [0.11, 0.0118, 0.03]
  periodic: [false, true, false]
time:
  duration: 0.2              # 40 mm of blade travel at 0.2 m/s
materials:
  clay:
    density: 2650
    youngs_modulus: 5.0e7
    poisson_ratio: 0.3
    restitution: 0.3
    friction: 0.577          # tan 30 deg, internal friction
    cohesion: 1.0e5          # k_c between grains [Pa]
  steel:
    density: 7850
    youngs_modulus: 2.0e9
    poisson_ratio: 0.3
    restitution: 0.3
    friction: 0.364          # tan 20 deg, external friction
contact:
  model: hertz_mindlin
  pairs:
    - {materials: [clay, steel], cohesion: 6.6e4, friction: 0.364}   # adhesion to the blade
particles:
  source: generate
  material: clay
  generate:
    region_lo: [0.0, 0.0, 0.0]
    region_hi: [0.11, 0.0118, 0.0102]
    radius_min: 0.45e-3
    radius_max: 0.55e-3
    porosity: 0.40
    seed: 11
    settle_time: 0.03
walls:
  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
  - {type: plane, name: end, point: [0.11, 0, 0], normal: [-1, 0, 0], material: steel}
tools:
  - type: blade
    name: blade
    edge: [-0.002, 0.0059, 0.0052]   # cutting edge 5 mm below the bed surface
    width: 0.0128
    height: 0.0116
    thickness: 0.0002
    angle: 51.5
    velocity: [0.2, 0, 0]
    material: steel
fluid:
  mode: auto
  water_depth: 30
  permeability_diameter: 0.4e-3
  coupling_interval: 10
  boundary: {x_lo: ambient, z_hi: ambient}
output:
  series_interval: 200
  vtk_interval: 0
  progress_seconds: 10
