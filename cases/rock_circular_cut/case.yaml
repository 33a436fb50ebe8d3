# Helmons et al. (WODCON XXI 2016), circular rock cutting: a cutter head with 60 deg blades
# turns at 1.62 rad/s and is hauled at 0.2 m/s through a UCS 20 MPa rock (calibrated in
# kerf's virtual lab: cases/materials/helmons_circular_rock.yaml, E 5.0 GPa, UCS 20.4 MPa,
# BTS 3.1 MPa) at water depths of 0 to 30 m. One blade passage, 44 to 77 deg from the
# bottom of the circle (README.md "Scene" has the scaling):
#   - radius 40 mm, 6 blades; the haul over the tip speed is Helmons' 0.2 m/s over
#     1.62 rad/s x 0.5 m (0.247), so the edge's path is the trochoid of a 0.5 m head;
#   - the clock runs 20x faster: 32.4 rad/s and a 0.32 m/s haul (tip speed 1.30 m/s);
#   - the bed is a block whose face stands where the previous blade's circle left it,
#     one haul per blade (10.3 mm) inside this blade's circle at the axis' height;
#   - a slab 8 mm (4 grains) wide, periodic across the blades, of 2 mm grains.
# Depth: --set fluid.water_depth=30 (default 0). Dry: --set fluid.mode=off.
# Without grain crushing: --set materials.rock.crushing_strength=0.
# Worn blade (a 2 mm wear flat): --set tools[1].edge=[0.02609,0.004,0.014166] (see tools[1]).
# Finer (1 mm grains, about 8x the grains and 2x the steps; 4 mm cells stay 2 diameters+):
#   --set particles.generate.radius_min=0.45e-3 --set particles.generate.radius_max=0.55e-3
#   --set domain.hi=[0.062,0.004,0.08] (a 4 mm slab is again 4 grains wide) is optional.
# Helmons' own clock (20x the steps): rate 1.62, haul 0.016 m/s, duration 0.55 on both tools
#   (tools[0] and tools[1] .rotation.rate and .velocity, time.duration).
# See README.md.
name: rock_circular_cut
include: ../materials/helmons_circular_rock.yaml   # materials.rock and bonds
gravity: [0, 0, -9.81]
domain:
  lo: [-0.045, 0.0, 0.0]
  hi: [0.062, 0.008, 0.086]
  periodic: [false, true, false]
time:
  duration: 0.018            # 33 deg of rotation at 32.4 rad/s: the blade from 44 to 77 deg (it leaves the bed at 75.5)
  dt_fraction: 0.25          # of the bond time (stable limit 0.4), as rock_linear_cut
materials:
  rock:
    # A grain crushes at a contact force of sigma_c d^2, about 1 kN on a 2 mm grain: a model
    # parameter, not the rock's, that ends the jams a force chain to the end wall made
    # (README.md "Grain crushing"); 0 gives the runs before 2026-12-24 (later).
    crushing_strength: 2.5e8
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
    region_lo: [0.0297, 0.0, 0.0]     # the face: radius less one haul per blade (40 - 10.3 mm)
    region_hi: [0.0577, 0.008, 0.036]
    radius_min: 0.9e-3
    radius_max: 1.1e-3
    porosity: 0.40
    seed: 3
    settle_time: 0.08
    youngs_modulus: 1.0e8      # packed as a soft granular bed, then bonded (doc/physics.md "Sample preparation")
walls:
  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
  - {type: plane, name: end, point: [0.0577, 0, 0], normal: [-1, 0, 0], material: steel}
tools:
  - type: cutter_head
    name: head
    blades: 6
    radius: 0.04
    blade_length: 0.014        # y from -3 to 11 mm: across the 8 mm slab and beyond
    blade_height: 0.02         # reaches 17 mm in from the edge: more than the thickest chip
    blade_thickness: 0.002
    cutting_angle: 60
    ring_width: 0.005
    ring_thickness: 0.003      # y 11 to 14 mm: outside the slab
    position: [0.0, 0.011, 0.044]   # the axis, 8 mm above the settled bed top (36 mm)
    orientation: [90, 46, 0]   # the head's axis along -y; blade 0 at 44 deg from the bottom
    velocity: [0.32, 0, 0]     # haul
    rotation: {rate: 32.4, axis: [0, -1, 0], center: [0.0, 0.011, 0.044]}
    material: steel
  # The wear flat: a plate 2 mm long turning with the head. By default it is parked on the
  # axis, where no grain comes (the sharp blade). Worn (README.md "Wear flat"): put its edge
  # 2 mm behind blade 0's cutting edge, so its outer face runs along the edge's path:
  #   --set tools[1].edge=[0.02609,0.004,0.014166]
  - type: blade
    name: flat
    edge: [0.0, 0.004, 0.044]
    width: 0.014
    height: 0.002              # the wear flat's width along the path
    thickness: 0.001
    angle: 148                 # 180 - (44 - 12) deg: along the path 12 deg outward of the tangent
    velocity: [0.32, 0, 0]
    rotation: {rate: 32.4, axis: [0, -1, 0], center: [0.0, 0.011, 0.044]}
    material: steel
  # A clamp on the block's rear top (x 47.7-57.7 mm, clear of the cut, which ends at 46 mm),
  # as a test rig holds its sample: without it the first contact's horizontal tensile crack
  # ran to the end wall and the blade lifted the whole upper slab out (README.md "Limits").
  - type: blade
    name: clamp
    edge: [0.0477, 0.004, 0.0367]  # just above the highest grain (centre 35.5 mm + 1.1 mm)
    width: 0.014
    height: 0.01
    thickness: 0.002
    angle: 179                 # a plate lying on the bed, its working face looking down
    velocity: [0, 0, 0]
    material: steel
fluid:
  mode: darcy
  water_depth: 0
  permeability_diameter: 12e-6   # Kozeny-Carman: about 1e-13 m^2 in the packed bed, as rock_linear_cut
  cell_size: 4.2e-3          # two grain diameters
  coupling_interval: 15      # the start-up limit (32) is not conservative here: README.md "Pore water"
  boundary: {x_lo: ambient, x_hi: no_flow, z_hi: ambient}
guards:                      # as the virtual lab's and rock_linear_cut's
  max_speed: 500
  max_overlap: 0.3
output:
  series_interval: 400
  vtk_interval: 0
  progress_seconds: 10
