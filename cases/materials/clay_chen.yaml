# Clay-like grains of Chen et al. (the clay seed; cases/clay_blade): Hertz-Mindlin with a
# softened modulus, internal friction 30 deg, recoverable cohesion k_c = 100 kPa between
# grains (the paper's micro value; the bed's macroscopic cohesion is far lower, measured by
# lab.py triaxial: cases/lab/README.md). The clay_blade case adds the blade's 66 kPa
# adhesion and 20 deg external friction.
materials:
  clay:
    density: 2650
    youngs_modulus: 5.0e7
    poisson_ratio: 0.3
    restitution: 0.3
    friction: 0.577
    cohesion: 1.0e5
