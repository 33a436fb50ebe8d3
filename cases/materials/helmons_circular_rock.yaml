# helmons_circular_rock: calibrated by scripts/lab/calibrate.py (iteration 1): E 5.01 GPa, nu 0.251, UCS 20.4 MPa, BTS 3.14 MPa
materials:
  rock:
    density: 2650.0
    youngs_modulus: 17086740111.181526
    poisson_ratio: 0.25
    restitution: 0.5
    friction: 0.5
bonds:
  model: parallel
  gap_ratio: 0.05
  radius_multiplier: 1.0
  modulus: 17086740111.181526
  stiffness_ratio: 5.709489614979094
  tensile_strength: 38839937.55511207
  tensile_strength_sd: 0.0
  shear_strength: 68974436.50302261
  shear_strength_sd: 0.0
  seed: 1
