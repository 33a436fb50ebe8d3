# clay_chen_adhesion: calibrated by scripts/lab/calibrate.py (iteration 1): adhesion 2493 Pa over the cohesionless interface (tau / sigma_n 0.362), largest grip 0.87 (interface shear at 2000, 5000 Pa)
materials:
  clay:
    density: 2650
    youngs_modulus: 5.0e7
    poisson_ratio: 0.3
    restitution: 0.3
    friction: 0.577
    cohesion: 1.0e5
    surface_energy: 20.557062307146314
    wall_surface_energy: 15.223611826133599
