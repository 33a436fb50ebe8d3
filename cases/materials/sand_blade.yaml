# Sand of the blade cases (cases/sand_blade_dry, cases/sand_blade_30m): cohesionless
# spheres, Hertz-Mindlin with the cases' softened modulus. No bonds: a granular material
# for lab.py triaxial (friction angle, c ~ 0) and lab.py repose (angle of repose); see
# cases/lab/README.md for its measured macro properties.
materials:
  sand:
    density: 2650
    youngs_modulus: 5.0e7
    poisson_ratio: 0.3
    restitution: 0.3
    friction: 0.5
