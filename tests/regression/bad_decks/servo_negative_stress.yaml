# expect: walls\[1\]\.servo\.stress: -2\.0e6 is out of range: must be > 0 \[Pa\]
name: bad
domain: {lo: [0, 0, 0], hi: [0.03, 0.03, 0.03], periodic: [true, true, false]}
time: {steps: 10}
materials:
  grain: {density: 2650, youngs_modulus: 5.0e7, poisson_ratio: 0.3, restitution: 0.6, friction: 0.4}
particles: {source: file, file: ../../data/gas_2k.csv, material: grain}
walls:
  - {type: plane, name: side, point: [0, 0, 0], normal: [1, 0, 0], material: grain}
  - {type: plane, name: lid, point: [0, 0, 0.03], normal: [0, 0, -1], material: grain,
     servo: {stress: -2.0e6, area: 9.0e-4}}
