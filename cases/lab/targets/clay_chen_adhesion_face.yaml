# The calibrated clay (cases/materials/clay_chen_cohesive.yaml, c 10 kPa) given an adhesion
# to steel of 1.5 kPa at the normal stresses a cutting blade's face carries: clay_blade's
# face bears about 10 kPa in Miedema's equilibrium (scripts/validation/clay.py), where
# clay_chen_adhesion.yaml's 2.5 kPa, calibrated at 2 and 5 kPa, moves the interface
# test's slip into the layer (grip 0.68-0.72 at 10-20 kPa): a face law measured there
# would be the soil's, not the interface's. Targets for scripts/lab/calibrate.py (SI),
# measured by lab.py's interface shear on a plate of friction 0.364 (tan 20 deg,
# clay_blade's); the grains keep everything else (cases/lab/README.md "Calibrating an
# adhesion").
name: clay_chen_adhesion_face
adhesion: 1.5e3
material: ../../materials/clay_chen_cohesive.yaml
normal: [5.0e3, 10.0e3, 15.0e3]
interface_friction: 0.364
material_out: cases/materials/clay_chen_adhesive_face.yaml
