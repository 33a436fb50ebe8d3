# expect: materials.rock.crushing_reference_diameter: crushing_weibull_modulus 3 needs the diameter d0
name: bad
domain: {lo: [0, 0, 0], hi: [0.0162, 0.0162, 0.0162]}
gravity: [0, 0, 0]
time: {steps: 10}
materials:
  rock: {density: 2650, youngs_modulus: 5.0e8, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5,
         crushing_strength: 1.0e8, crushing_weibull_modulus: 3}
particles: {source: file, file: ../../data/lattice_4k.csv, material: rock}
