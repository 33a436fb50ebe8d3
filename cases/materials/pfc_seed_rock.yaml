# pfc_seed_rock: calibrated by scripts/lab/calibrate.py (iteration 4): E 31.4 GPa, nu 0.274, UCS 121 MPa, BTS 23.4 MPa
materials:
  rock:
    density: 2620.0
    youngs_modulus: 126332733175.5846
    poisson_ratio: 0.25
    restitution: 0.5
    friction: 0.5
bonds:
  model: parallel
  gap_ratio: 0.05
  radius_multiplier: 1.0
  modulus: 126332733175.5846
  stiffness_ratio: 9.027670335829352
  tensile_strength: 496520950.5964882
  tensile_strength_sd: 0.0
  shear_strength: 279302325.3570744
  shear_strength_sd: 0.0
  seed: 1
