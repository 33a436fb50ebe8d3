# clay_blade with a macroscopic cohesion: the same bed and blade, the grains' DMT surface
# energy calibrated in the virtual lab to c = 10 kPa (cases/materials/clay_chen_cohesive.yaml,
# cases/lab/README.md "Clay"), dry. Chen's linear k_c stays (it adds a few Pa). The floor
# and the end wall stand for the clay that continues below and ahead, so the grains stick
# to them as to each other; the blade has no adhesion, so the cut compares with Miedema's
# c-phi equilibrium without A (scripts/validation/clay.py, doc/validation.md). See README.md.
include: [../materials/clay_chen_cohesive.yaml, case.yaml]
name: clay_blade_cohesive
time:
  duration: 0.15             # 30 mm of blade travel at 0.2 m/s
materials:
  base:                      # the clay below and ahead of the bed, as a wall
    density: 2650
    youngs_modulus: 5.0e7
    poisson_ratio: 0.3
    restitution: 0.3
    friction: 0.577
contact:
  model: hertz_mindlin
  pairs:
    - {materials: [clay, steel], friction: 0.364}           # external friction 20 deg, no adhesion
    - {materials: [clay, base], surface_energy: 20.557062307146314}
walls:
  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: base}
  - {type: plane, name: end, point: [0.11, 0, 0], normal: [-1, 0, 0], material: base}
fluid:
  mode: off
guards:
  max_overlap: 0.3           # the pull-off presses grains to 3-6.5% of their radius at rest, past 20% in the chip
