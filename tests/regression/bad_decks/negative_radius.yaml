# expect: particles.generate.radius_min
name: bad
domain: {lo: [0, 0, 0], hi: [0.03, 0.03, 0.03], periodic: [true, true, false]}
time: {steps: 10}
materials:
  grain: {density: 2650, youngs_modulus: 5.0e7, poisson_ratio: 0.3, restitution: 0.6, friction: 0.4}
particles:
  source: generate
  material: grain
  generate: {region_lo: [0, 0, 0], region_hi: [0.03, 0.03, 0.01], radius_min: -1.0e-3, radius_max: 1.0e-3, porosity: 0.4}
