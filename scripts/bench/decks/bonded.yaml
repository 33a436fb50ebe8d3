# Benchmark scene "bonded" (../shared/bench/README.md "The bonded scene"): the settled 50k
# bed bonded into a block (every pair with a gap below 5% of r_a + r_b), no side walls,
# compressed between the fixed floor and a platen moving down at 0.05 m/s; no gravity,
# dt = 1e-6 s, Cundall local damping 0.2, as the Yade deck peers/yade_bonded.py.
# Same work as Yade's CohFrictMat: Yade's bond and contact stiffness kn = E r (E = 5e8,
# equal radii), ks = 0.3 kn, is kerf's linear contact k_n = 2.5e5 N/m and a bond modulus
# Ebar = 2E/pi (kn Abar = Ebar / 2r * pi r^2 = E r); Yade's strengths 1 MPa act on r^2,
# kerf's on pi r^2, so sigma_c = tau_c = 1e6/pi. dt = 1e-6 is 0.5 of sqrt(m/k) of the
# smallest grain, above the linear law's general limit (0.2): allowed here, as in Yade.
# particles.file and the platen height come from the command line (scripts/bench/bonded.sh).
name: bench_bonded
domain: {lo: [-0.005, -0.005, -0.001], hi: [0.045, 0.045, 0.035]}
gravity: [0, 0, 0]
time: {dt: 1.0e-6, steps: 350, allow_unstable_dt: true, local_damping: 0.2}
materials:
  rock: {density: 2650, youngs_modulus: 5.0e8, poisson_ratio: 0.3, restitution: 1.0, friction: 0.5,
         normal_stiffness: 2.5e5, tangential_stiffness: 7.5e4}
contact: {model: linear, skin: 1.0e-4}
particles: {source: file, material: rock}
bonds: {model: parallel, gap_ratio: 0.05, radius_multiplier: 1.0, modulus: 3.1830988618e8,
        stiffness_ratio: 3.3333333333, tensile_strength: 3.1830988618e5, shear_strength: 3.1830988618e5}
walls:
  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: rock}
  - {type: plane, name: platen, point: [0, 0, 0.03], normal: [0, 0, -1], material: rock, velocity: [0, 0, -0.05]}
output: {series_interval: 50, progress_seconds: 0}
