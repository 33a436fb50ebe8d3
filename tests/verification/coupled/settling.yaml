# One 0.5 mm quartz grain settling in still water from rest (Di Felice drag; the
# grain's cell is 99.9% water): it must reach the closure's terminal velocity.
gravity: [0, 0, -9.81]
domain: {lo: [0, 0, 0], hi: [0.02, 0.02, 0.1], periodic: [true, true, false]}
time: {duration: 0.15}
materials:
  quartz: {density: 2650, youngs_modulus: 1.0e6, poisson_ratio: 0.3, restitution: 0.3, friction: 0.5}
contact: {model: hertz_mindlin}
particles: {source: file, file: ../../data/one_sphere.csv, material: quartz}
fluid:
  mode: darcy
  closure: di_felice
  cell_size: 0.0025
  kernel_width: 0.005
  coupling_interval: 10
output: {series_interval: 100, progress_seconds: 0}
