# Servo walls on 1-3 ranks and across restarts: the simple cubic stack of stack_600.csv
# (20 x 20 x 12 mm) in a box, pressed by a servo lid (20 kPa) and a servo side wall
# (10 kPa), each on the area between the walls beside it (area_from), under gravity. The
# walls' forces are summed in gid order, so the control and with it the run are the same
# bits on any rank count.
name: servo_stack
domain: {lo: [-0.001, -0.001, -0.001], hi: [0.025, 0.021, 0.015]}
time: {steps: 1200, local_damping: 0.3}
materials:
  grain: {density: 2650, youngs_modulus: 5.0e7, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
particles: {source: file, file: ../../data/stack_600.csv, material: grain}
walls:
  - {type: box, name: box, lo: [0, 0, 0], hi: [0.025, 0.02, 0.015], open: [x1, z1], material: grain}
  - {type: plane, name: side, point: [0.02, 0, 0], normal: [-1, 0, 0], material: grain,
     servo: {stress: 1.0e4, area_from: [box_y0, box_y1, box_z0, lid], max_speed: 0.2}}
  - {type: plane, name: lid, point: [0, 0, 0.01195], normal: [0, 0, -1], material: grain,
     servo: {stress: 2.0e4, area_from: [box_x0, side, box_y0, box_y1], max_speed: 0.2}}
output: {series_interval: 50, checkpoint_interval: 300, checkpoint_keep: 10, progress_seconds: 0}
