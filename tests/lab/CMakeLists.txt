# Virtual rock lab: UCS and Brazilian tests on the shipped calibrated sandstone, three
# packings each, must hit its targets within 5% as means (scripts/lab, cases/lab/README.md).
add_test(NAME lab_sandstone_ucs_bts
  COMMAND ${KERF_PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_lab.py
          ${PROJECT_SOURCE_DIR}/cases/materials/sandstone_alvarez_grima.yaml
          ${PROJECT_SOURCE_DIR}/cases/lab/targets/sandstone_alvarez_grima.yaml
          ${CMAKE_BINARY_DIR}/tests/lab_runs/sandstone $<TARGET_FILE:kerf>)
set_tests_properties(lab_sandstone_ucs_bts PROPERTIES LABELS verification
  ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 480)

# Calibration targets no material can have are refused (exit 2) before any lab run.
file(GLOB bad_targets CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_targets/*.yaml)
foreach(targets ${bad_targets})
  get_filename_component(case ${targets} NAME_WE)
  add_test(NAME lab_bad_target_${case}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_target_check.sh ${KERF_PY} ${PROJECT_SOURCE_DIR}/scripts/lab/calibrate.py
            ${targets} ${CMAKE_BINARY_DIR}/tests/lab_runs/bad_${case})
  set_tests_properties(lab_bad_target_${case} PROPERTIES LABELS regression TIMEOUT 30)
endforeach()
