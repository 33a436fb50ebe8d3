# sandstone_alvarez_grima: calibrated by scripts/lab/calibrate.py (iteration 3): E 7.84 GPa, nu 0.271, UCS 10.1 MPa, BTS 1.42 MPa
materials:
  rock:
    density: 2650.0
    youngs_modulus: 31308761592.7459
    poisson_ratio: 0.25
    restitution: 0.5
    friction: 0.5
bonds:
  model: parallel
  gap_ratio: 0.05
  radius_multiplier: 1.0
  modulus: 31308761592.7459
  stiffness_ratio: 8.842538632299533
  tensile_strength: 36877697.95875845
  tensile_strength_sd: 0.0
  shear_strength: 29637760.812601246
  shear_strength_sd: 0.0
  seed: 1
