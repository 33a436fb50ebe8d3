# expect: friction_angle: 95 deg is out of range: must be > 0 and < 90
name: bad
friction_angle: 95
material: ../../../cases/materials/sand_blade.yaml
