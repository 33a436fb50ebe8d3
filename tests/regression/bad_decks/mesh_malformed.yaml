# expect: tools\[0\]\.file: .*malformed\.stl: line 5: expected 'vertex', got 'vertx'
name: bad
domain: {lo: [0, 0, 0], hi: [0.03, 0.03, 0.03], periodic: [true, true, false]}
time: {steps: 10}
materials:
  grain: {density: 2650, youngs_modulus: 5.0e7, poisson_ratio: 0.3, restitution: 0.6, friction: 0.4}
particles: {source: file, file: ../../data/gas_2k.csv, material: grain}
tools:
  - {type: mesh, file: ../meshes/malformed.stl, position: [0.01, 0.01, 0.035], material: grain}
