# expect: fluid.coupling_interval: 0 asks for the coupling stability limit, but at dt = [0-9.e+-]+ s even 1 step is too long
name: bad
gravity: [0, 0, 0]
domain: {lo: [0, 0, 0], hi: [0.01616, 0.01616, 0.01616], periodic: [true, true, true]}
time: {steps: 10}
materials:
  grain: {density: 2650, youngs_modulus: 5.0e7, poisson_ratio: 0.3, restitution: 0.9, friction: 0.3}
particles: {source: file, file: ../../data/lattice_4k.csv, material: grain}
fluid: {mode: darcy, water_depth: 10, coupling_interval: 0, permeability_diameter: 0.01e-3, cell_size: 0.003}
