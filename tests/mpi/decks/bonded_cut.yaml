# Bonded decomposition-invariance and restart scene: a 16^3 lattice of spheres bonded into
# a block (parallel bonds with strength scatter, one joint set), periodic in y so bonds
# cross the periodic boundary, with a blade cutting through it at 1.5 m/s. Bonds break and
# particles migrate between ranks; the bits and the bond count must not depend on the
# rank count.
name: bonded_cut
domain: {lo: [-0.01, 0, 0], hi: [0.03, 0.01616, 0.03], periodic: [false, true, false]}
gravity: [0, 0, -9.81]
time: {steps: 2000, local_damping: 0.1}
materials:
  rock: {density: 2650, youngs_modulus: 5.0e8, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
  steel: {density: 7800, youngs_modulus: 2.0e11, poisson_ratio: 0.3, restitution: 0.5, friction: 0.3}
particles: {source: file, file: ../../data/lattice_4k.csv, material: rock, velocity: [0, 0, 0]}
bonds:
  model: parallel
  modulus: 5.0e7
  stiffness_ratio: 2.5
  tensile_strength: 3.0e5
  tensile_strength_sd: 5.0e4
  shear_strength: 6.0e5
  shear_strength_sd: 1.0e5
  seed: 11
  joints:
    - {name: bedding, dip: 30, dip_direction: 90, origin: [0.008, 0.008, 0.008], spacing: 0.004, count: 3,
       tensile_strength: 5.0e4, shear_strength: 1.0e5}
  damage_regions:
    - {name: cut, lo: [-0.01, 0, 0.011], hi: [0.03, 0.01616, 0.03]}
walls:
  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
tools:
  - {type: blade, name: blade, edge: [-0.0006, 0.008, 0.012], width: 0.02, height: 0.01, thickness: 0.001,
     angle: 60, velocity: [1.5, 0, 0], material: steel}
output: {series_interval: 50, checkpoint_interval: 1000, checkpoint_keep: 3, progress_seconds: 0}
parallel: {rebalance_interval: 500, rebalance_threshold: 1.05}
