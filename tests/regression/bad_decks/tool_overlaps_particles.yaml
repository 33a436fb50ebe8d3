# expect: overlaps particle
name: bad
domain: {lo: [0, 0, 0], hi: [0.03, 0.03, 0.03], periodic: [true, true, false]}
time: {steps: 10}
materials:
  grain: {density: 2650, youngs_modulus: 5.0e7, poisson_ratio: 0.3, restitution: 0.6, friction: 0.4}
particles: {source: file, file: ../../data/gas_2k.csv, material: grain}
tools:
  - {type: blade, name: blade, edge: [0.015, 0.015, 0.002], width: 0.03, height: 0.025, thickness: 0.004,
     angle: 60, velocity: [0.5, 0, 0], material: grain}
