# Regression cases run the kerf program on small decks.
set(SUPPORT ${PROJECT_SOURCE_DIR}/tests/support)
set(WORK ${CMAKE_BINARY_DIR}/tests/regression_runs)

# Bad input: every deck in bad_decks/ must be refused before any compute, with exit
# code 2 and the message its first line expects, leaving earlier output alone.
file(GLOB bad_decks CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_decks/*.yaml)
foreach(deck ${bad_decks})
  get_filename_component(case ${deck} NAME_WE)
  add_test(NAME bad_deck_${case}
    COMMAND ${SUPPORT}/bad_deck_check.sh $<TARGET_FILE:kerf> ${deck} ${WORK}/bad_${case})
  set_tests_properties(bad_deck_${case} PROPERTIES LABELS regression TIMEOUT 60
    ENVIRONMENT "${KERF_TEST_ENV}")
  # The same on 2 ranks: an error found on one rank (e.g. rank 0 reading the file)
  # must stop every rank with exit code 2, never leave one waiting.
  add_test(NAME bad_deck_${case}_np2
    COMMAND ${SUPPORT}/bad_deck_check.sh $<TARGET_FILE:kerf> ${deck} ${WORK}/bad_${case}_np2)
  set_tests_properties(bad_deck_${case}_np2 PROPERTIES LABELS "regression;mpi" TIMEOUT 90 PROCESSORS 2
    ENVIRONMENT "${KERF_TEST_ENV};KERF_LAUNCH=${MPIEXEC_EXECUTABLE} --oversubscribe -np 2")
endforeach()
# Overrides from the command line are checked like deck keys.
add_test(NAME bad_deck_set_unknown_key
  COMMAND ${SUPPORT}/bad_deck_check.sh $<TARGET_FILE:kerf> ${CMAKE_CURRENT_SOURCE_DIR}/set_override_base.yaml
          ${WORK}/bad_set_unknown_key --set time.stepz=5)
add_test(NAME bad_deck_set_bad_value
  COMMAND ${SUPPORT}/bad_deck_check.sh $<TARGET_FILE:kerf> ${CMAKE_CURRENT_SOURCE_DIR}/set_override_value.yaml
          ${WORK}/bad_set_bad_value --set materials.grain.friction=-2)
set_tests_properties(bad_deck_set_unknown_key bad_deck_set_bad_value PROPERTIES LABELS regression
  TIMEOUT 60 ENVIRONMENT "${KERF_TEST_ENV}")

# The deck reference in doc/ is generated from the schema and must match it.
add_test(NAME deck_reference_in_sync
  COMMAND ${SUPPORT}/deck_doc_check.sh $<TARGET_FILE:kerf> ${PROJECT_SOURCE_DIR}/doc/deck.md)
set_tests_properties(deck_reference_in_sync PROPERTIES LABELS regression TIMEOUT 60 ENVIRONMENT "${KERF_TEST_ENV}")

# include: a calibrated material file gives a deck its rock and bonds; the deck's own keys win.
add_test(NAME include_material_run
  COMMAND ${CMAKE_COMMAND} -E env ${KERF_TEST_ENV} $<TARGET_FILE:kerf> run
          ${CMAKE_CURRENT_SOURCE_DIR}/include/sandstone_block.yaml --out ${WORK}/include_material -q)
set_tests_properties(include_material_run PROPERTIES LABELS regression TIMEOUT 120 FIXTURES_SETUP include_material)
add_test(NAME include_material_bonds_and_override
  COMMAND ${SUPPORT}/json_check.sh ${WORK}/include_material/run.json
          "j['deck']['bonds']['model'] == 'parallel' and j['deck']['materials']['rock']['friction'] == 0.4 and j['deck']['materials']['rock']['density'] == 2650")
set_tests_properties(include_material_bonds_and_override PROPERTIES LABELS regression
  FIXTURES_REQUIRED include_material)

# A graded bed grows below the overlap guard: sand_blade's grains in a band over grains
# twice their radius. Seed 8's growth tripped the guard (0.103 at step 1176) when each
# stage grew the coarse grains by as much as a uniform bed's; it now peaks at 0.065.
add_test(NAME graded_bed_grows_below_the_overlap_guard
  COMMAND ${SUPPORT}/graded_growth_check.sh $<TARGET_FILE:kerf> ${PROJECT_SOURCE_DIR}/cases/sand_blade/case.yaml
          ${WORK}/graded_growth/bed.h5 0.08 --set particles.generate.seed=8
          --set particles.generate.region_hi=[0.1,0.03,0.045] --set particles.generate.fine.region_lo=[0,0,0.015]
          --set particles.generate.fine.region_hi=[0.1,0.03,0.045] --set particles.generate.fine.radius_min=0.0009
          --set particles.generate.fine.radius_max=0.0011 --set particles.generate.radius_min=0.0018
          --set particles.generate.radius_max=0.0022 --set particles.generate.settle_time=0.005)
set_tests_properties(graded_bed_grows_below_the_overlap_guard PROPERTIES LABELS "regression;mpi" TIMEOUT 120
  PROCESSORS 2 ENVIRONMENT "${KERF_TEST_ENV};KERF_LAUNCH=${MPIEXEC_EXECUTABLE} --oversubscribe -np 2")

# kerf loads Debian's reference BLAS and LAPACK, not whichever libblas.so.3 the system
# selects (cmake/KerfDependencies.cmake): a run's result must not change when another
# package switches it to OpenBLAS.
if(KERF_REFERENCE_BLAS)
  get_filename_component(reference_blas_dir ${KERF_REFERENCE_BLAS} DIRECTORY)
  add_test(NAME info_loads_the_reference_blas COMMAND $<TARGET_FILE:kerf> info)
  set_tests_properties(info_loads_the_reference_blas PROPERTIES LABELS regression TIMEOUT 60
    ENVIRONMENT "${KERF_TEST_ENV}" PASS_REGULAR_EXPRESSION "BLAS +${reference_blas_dir}/libblas"
    FAIL_REGULAR_EXPRESSION "openblas")
endif()

# particles.hold: held grains never move, a bond that leaves the domain with its grains is
# removed, not broken (damage counts breaks), and held_f is the load the held grains carry;
# on 1 and 2 ranks.
foreach(np 1 2)
  add_test(NAME held_column_np${np}
    COMMAND bash -c "rm -rf '${WORK}/held_column_np${np}' && ${MPIEXEC_EXECUTABLE} --oversubscribe -np ${np} \
$<TARGET_FILE:kerf> run '${CMAKE_CURRENT_SOURCE_DIR}/hold/held_column.yaml' --out '${WORK}/held_column_np${np}' -q && \
${KERF_PY} '${SUPPORT}/held_cube_check.py' '${WORK}/held_column_np${np}' weight")
  set_tests_properties(held_column_np${np} PROPERTIES LABELS "regression;mpi" TIMEOUT 60 PROCESSORS ${np}
    ENVIRONMENT "${KERF_TEST_ENV}")
  add_test(NAME held_cube_np${np}
    COMMAND bash -c "rm -rf '${WORK}/held_cube_np${np}' && ${MPIEXEC_EXECUTABLE} --oversubscribe -np ${np} \
$<TARGET_FILE:kerf> run '${CMAKE_CURRENT_SOURCE_DIR}/hold/held_cube.yaml' --out '${WORK}/held_cube_np${np}' -q && \
${KERF_PY} '${SUPPORT}/held_cube_check.py' '${WORK}/held_cube_np${np}'")
  set_tests_properties(held_cube_np${np} PROPERTIES LABELS "regression;mpi" TIMEOUT 60 PROCESSORS ${np}
    ENVIRONMENT "${KERF_TEST_ENV}")
endforeach()
