# sandstone_alvarez_grima: calibrated by scripts/lab/calibrate.py (iteration 3): E 7.94 GPa, nu 0.281, UCS 9.9 MPa, BTS 1.45 MPa
materials:
  rock:
    density: 2650.0
    youngs_modulus: 31831171961.330544
    poisson_ratio: 0.25
    restitution: 0.5
    friction: 0.5
bonds:
  model: parallel
  gap_ratio: 0.05
  radius_multiplier: 1.0
  modulus: 31831171961.330544
  stiffness_ratio: 8.40089020564109
  tensile_strength: 42516646.624190815
  tensile_strength_sd: 0.0
  shear_strength: 25580708.399684183
  shear_strength_sd: 0.0
  seed: 1
