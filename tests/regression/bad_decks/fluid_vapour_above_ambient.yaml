# expect: fluid.vapour_pressure: 2e\+05 Pa is not below the still-water pressure
name: bad
gravity: [0, 0, -9.81]
domain: {lo: [0, 0, 0], hi: [0.02, 0.02, 0.04], periodic: [true, true, false]}
time: {steps: 10}
materials:
  grain: {density: 2650, youngs_modulus: 5.0e7, poisson_ratio: 0.3, restitution: 0.3, friction: 0.5}
particles: {source: file, file: ../../data/stack_600.csv, material: grain}
fluid: {mode: darcy, vapour_pressure: 2.0e5}
