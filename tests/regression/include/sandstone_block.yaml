# A deck that takes its rock from the shipped calibrated material file (include:) and
# overrides one of its keys: the run must carry the file's bonds and the deck's value.
name: include_material
include: ../../../cases/materials/sandstone_alvarez_grima.yaml
domain: {lo: [-0.001, -0.001, -0.001], hi: [0.017, 0.017, 0.017]}
gravity: [0, 0, 0]
time: {steps: 20}
materials:
  rock: {friction: 0.4}
particles: {source: file, file: ../../data/lattice_4k.csv, material: rock}
output: {progress_seconds: 0}
