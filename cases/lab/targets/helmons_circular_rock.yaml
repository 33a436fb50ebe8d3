# The rock of the circular-cutting study in the Helmons slides: lab targets for
# scripts/lab/calibrate.py (SI; Poisson's ratio not given there: 0.25 assumed; density
# 2650 assumed).
name: helmons_circular_rock
E: 5.0e9
nu: 0.25
UCS: 20.0e6
BTS: 3.0e6
density: 2650
material_out: cases/materials/helmons_circular_rock.yaml
