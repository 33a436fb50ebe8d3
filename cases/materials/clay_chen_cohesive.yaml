# clay_chen_cohesion: calibrated by scripts/lab/calibrate.py (iteration 1): cohesion 1.046e+04 Pa, friction angle 26.7 deg (triaxial at 5000, 20000 Pa)
materials:
  clay:
    density: 2650
    youngs_modulus: 5.0e7
    poisson_ratio: 0.3
    restitution: 0.3
    friction: 0.577
    cohesion: 1.0e5
    surface_energy: 20.557062307146314
