# Alvarez Grima sandstone (cutting tests): lab targets for scripts/lab/calibrate.py (SI).
name: sandstone_alvarez_grima
E: 8.0e9
nu: 0.28
UCS: 9.9e6
BTS: 1.47e6
density: 2650
material_out: cases/materials/sandstone_alvarez_grima.yaml
