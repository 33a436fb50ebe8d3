# expect: adhesion: 300 Pa is below what the interface shear resolves
name: bad_adhesion
adhesion: 300
material: ../../../cases/materials/clay_chen_cohesive.yaml
