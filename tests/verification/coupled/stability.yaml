# 16^3 grains on a lattice 1% apart (porosity 0.49, no contacts) with random velocities
# in a periodic block of water: the held pressure force damps them when the coupling
# interval is within the stability limit and makes them grow past it.
# The grains' own drag from the cell permeability (fluid.grain_drag: permeability): the
# limit is then that of the drag's over-correction, and the lattice's random motion
# decays within the run; with the grains' own size the drag is 100 times weaker and it
# would not.
gravity: [0, 0, 0]
domain: {lo: [0, 0, 0], hi: [0.01616, 0.01616, 0.01616], periodic: [true, true, true]}
time: {steps: 3000}
materials:
  grain: {density: 2650, youngs_modulus: 5.0e7, poisson_ratio: 0.3, restitution: 0.9, friction: 0.3}
contact: {model: hertz_mindlin}
particles: {source: file, file: ../../data/lattice_4k.csv, material: grain}
fluid: {mode: darcy, water_depth: 10, coupling_interval: 1, permeability_diameter: 0.1e-3, cell_size: 0.003,
        grain_drag: permeability}
output: {series_interval: 250, progress_seconds: 0}
