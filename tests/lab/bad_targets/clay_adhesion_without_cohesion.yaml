# expect: material: .*clay_chen.yaml has no surface_energy
name: bad_adhesion_base
adhesion: 3000
material: ../../../cases/materials/clay_chen.yaml
