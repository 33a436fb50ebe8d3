# Virtual rock lab: UCS and Brazilian tests on the shipped calibrated sandstone, three
# packings each, must hit its targets within 5% as means (scripts/lab, cases/lab/README.md).
add_test(NAME lab_sandstone_ucs_bts
  COMMAND ${KERF_PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_lab.py
          ${PROJECT_SOURCE_DIR}/cases/materials/sandstone_alvarez_grima.yaml
          ${PROJECT_SOURCE_DIR}/cases/lab/targets/sandstone_alvarez_grima.yaml
          ${CMAKE_BINARY_DIR}/tests/lab_runs/sandstone $<TARGET_FILE:kerf>)
# Six lab runs: 375 s on an idle but slower day of this machine (2026-12-19), so the
# timeout leaves room above that rather than at it.
set_tests_properties(lab_sandstone_ucs_bts PROPERTIES LABELS verification
  ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 900)

# Calibration targets no material can have are refused (exit 2) before any lab run.
file(GLOB bad_targets CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_targets/*.yaml)
foreach(targets ${bad_targets})
  get_filename_component(case ${targets} NAME_WE)
  add_test(NAME lab_bad_target_${case}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_target_check.sh ${KERF_PY} ${PROJECT_SOURCE_DIR}/scripts/lab/calibrate.py
            ${targets} ${CMAKE_BINARY_DIR}/tests/lab_runs/bad_${case})
  set_tests_properties(lab_bad_target_${case} PROPERTIES LABELS regression TIMEOUT 30)
endforeach()

# Servo-confined triaxial and angle of repose (tests/lab/check_triaxial.py): the shipped
# sand at 10 and 20 kPa (confinement held, peak rising, phi 10-45 deg, c ~ 0) and its
# repose angle against a smooth sand's; the sandstone with a bond friction angle at 0.5
# and 2 MPa (confinement held, peak rising faster than sigma3).
add_test(NAME lab_sand_triaxial_repose
  COMMAND ${KERF_PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_triaxial.py sand
          ${PROJECT_SOURCE_DIR}/cases/materials/sand_blade.yaml ${CMAKE_BINARY_DIR}/tests/lab_runs/sand
          $<TARGET_FILE:kerf>)
add_test(NAME lab_sandstone_triaxial
  COMMAND ${KERF_PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_triaxial.py rock
          ${PROJECT_SOURCE_DIR}/cases/materials/sandstone_alvarez_grima.yaml
          ${CMAKE_BINARY_DIR}/tests/lab_runs/sandstone_triaxial $<TARGET_FILE:kerf>)
# The calibrated clay (DMT surface energy): its triaxial cohesion against the target, and
# none without the surface energy.
add_test(NAME lab_clay_triaxial_cohesion
  COMMAND ${KERF_PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_triaxial.py clay
          ${PROJECT_SOURCE_DIR}/cases/materials/clay_chen_cohesive.yaml ${CMAKE_BINARY_DIR}/tests/lab_runs/clay
          $<TARGET_FILE:kerf> --targets ${PROJECT_SOURCE_DIR}/cases/lab/targets/clay_chen_cohesion.yaml)
set_tests_properties(lab_sand_triaxial_repose lab_sandstone_triaxial lab_clay_triaxial_cohesion PROPERTIES LABELS verification
  ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 480)

# Interface shear (scripts/lab/shear.py) of the calibrated clay on a steel plate: Coulomb's
# bound tau <= mu sigma_n without a wall surface energy, an adhesion above it with one; with
# a gripping plate the clay shears within itself, between that bound and its envelope.
add_test(NAME lab_clay_interface_shear
  COMMAND ${KERF_PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_shear.py
          ${PROJECT_SOURCE_DIR}/cases/materials/clay_chen_cohesive.yaml ${CMAKE_BINARY_DIR}/tests/lab_runs/clay_shear
          $<TARGET_FILE:kerf>)
set_tests_properties(lab_clay_interface_shear PROPERTIES LABELS verification
  ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)

# The blade adhesion calibrated at a blade face's stresses: its adhesion, its slip at the
# plate, and the low-stress calibration's slip into the clay at those stresses.
add_test(NAME lab_clay_adhesion_at_face_stress
  COMMAND ${KERF_PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_adhesion.py
          ${PROJECT_SOURCE_DIR}/cases/lab/targets/clay_chen_adhesion_face.yaml
          ${CMAKE_BINARY_DIR}/tests/lab_runs/clay_adhesion_face $<TARGET_FILE:kerf>)
set_tests_properties(lab_clay_adhesion_at_face_stress PROPERTIES LABELS verification
  ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
