# The PFC2D seed rock (Potyondy-Cundall type study in ../shared/seeds): lab targets for
# scripts/lab/calibrate.py (SI).
name: pfc_seed_rock
E: 32.0e9
nu: 0.28
UCS: 121.0e6
BTS: 22.4e6
density: 2620
material_out: cases/materials/pfc_seed_rock.yaml
