# The calibrated clay (cases/materials/clay_chen_cohesive.yaml, c 10 kPa) given an adhesion
# to steel of 2.5 kPa, a quarter of its cohesion, through the grains' wall surface energy:
# targets for scripts/lab/calibrate.py (SI), measured by lab.py's interface shear on a
# plate of friction 0.364 (tan 20 deg, clay_blade's). The grains keep everything else.
# Reached in 2 iterations (cases/lab/README.md "Calibrating an adhesion").
name: clay_chen_adhesion
adhesion: 2.5e3
material: ../../materials/clay_chen_cohesive.yaml
normal: [2.0e3, 5.0e3]
interface_friction: 0.364
material_out: cases/materials/clay_chen_adhesive.yaml
