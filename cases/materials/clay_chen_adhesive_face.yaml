# clay_chen_adhesion_face: calibrated by scripts/lab/calibrate.py (iteration 2): adhesion 1449 Pa over the cohesionless interface (tau / sigma_n 0.302), largest grip 0.49 (interface shear at 5000, 10000, 15000 Pa)
materials:
  clay:
    density: 2650
    youngs_modulus: 5.0e7
    poisson_ratio: 0.3
    restitution: 0.3
    friction: 0.577
    cohesion: 1.0e5
    surface_energy: 20.557062307146314
    wall_surface_energy: 6.93179861801097
