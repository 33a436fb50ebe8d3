# Every case under cases/ runs a smoke version on 2 ranks: a small bed (a short slice of
# the case's region, settled briefly) and a few hundred steps, and must write finite
# outputs with the columns its plot script reads. Physics is checked by the cases'
# READMEs and the validation script, not here.
set(CWORK ${CMAKE_BINARY_DIR}/tests/case_runs)
function(kerf_case_smoke name deck columns)
  set(extra "")
  foreach(arg ${ARGN})
    string(APPEND extra " '${arg}'")
  endforeach()
  add_test(NAME case_smoke_${name}
    COMMAND bash -c "rm -rf '${CWORK}/${name}' && ${MPIEXEC_EXECUTABLE} --oversubscribe -np 2 $<TARGET_FILE:kerf> run \
'${PROJECT_SOURCE_DIR}/cases/${deck}' --out '${CWORK}/${name}' -q${extra} && \
${KERF_PY} '${CMAKE_CURRENT_SOURCE_DIR}/case_smoke_check.py' '${CWORK}/${name}' ${columns}")
  set_tests_properties(case_smoke_${name} PROPERTIES LABELS "regression;mpi" PROCESSORS 2
    ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
endfunction()

set(SMOKE_SAND --set particles.generate.region_hi=[0.04,0.03,0.01] --set particles.generate.settle_time=0.005
    --set time.duration=0 --set time.steps=300 --set output.series_interval=50)
kerf_case_smoke(sand_blade_dry sand_blade_dry/case.yaml "blade_fx blade_fz blade_work" ${SMOKE_SAND})
kerf_case_smoke(sand_blade_30m sand_blade_30m/case.yaml "blade_fx blade_water_fx pore_p_min" ${SMOKE_SAND})
kerf_case_smoke(sand_blade_30m_cell_fraction sand_blade_30m/case.yaml "blade_fx blade_water_fx pore_p_min" ${SMOKE_SAND}
    --set fluid.tool_faces=cell_fraction)
set(SMOKE_CLAY --set particles.generate.region_hi=[0.02,0.0118,0.004] --set particles.generate.settle_time=0.003
    --set time.duration=0 --set time.steps=300 --set output.series_interval=50)
kerf_case_smoke(clay_blade_dry clay_blade/case.yaml "blade_fx blade_fz" ${SMOKE_CLAY} --set fluid.mode=off)
kerf_case_smoke(clay_blade_30m clay_blade/case.yaml "blade_fx blade_water_fx pore_p_min" ${SMOKE_CLAY})
kerf_case_smoke(clay_blade_cohesive clay_blade/cohesive.yaml "blade_fx blade_fz" ${SMOKE_CLAY})
# The small bed's mean grain is a few um above the case's 2.5 mm, so its 5 mm cells would
# be just under the 2-diameter minimum: the wet smoke takes 6 mm cells.
set(SMOKE_ROCK --set particles.generate.region_hi=[0.02,0.01,0.012] --set particles.generate.settle_time=0.005
    --set time.duration=0 --set time.steps=300 --set output.series_interval=50
    --set "particles.hold=[{lo: [-1, -1, -1], hi: [1, 1, 0.0025]}]")
kerf_case_smoke(rock_linear_cut_dry rock_linear_cut/case.yaml "blade_fx blade_fz bonds damage" ${SMOKE_ROCK}
    --set fluid.mode=off)
kerf_case_smoke(rock_linear_cut_2000m rock_linear_cut/case.yaml "blade_fx blade_water_fx pore_p_min damage"
    ${SMOKE_ROCK} --set fluid.water_depth=2000 --set fluid.cell_size=6e-3)
# debris.py reads the wet smoke run's final checkpoint and prints one row for it.
set_tests_properties(case_smoke_rock_linear_cut_2000m PROPERTIES FIXTURES_SETUP rock_linear_cut_2000m_run)
add_test(NAME case_debris_rock_linear_cut
  COMMAND bash -c "${KERF_PY} '${PROJECT_SOURCE_DIR}/cases/rock_linear_cut/debris.py' \
'${CWORK}/rock_linear_cut_2000m' | grep -E '^ *[0-9.]+mm +-?[0-9]+N'")
set_tests_properties(case_debris_rock_linear_cut PROPERTIES LABELS regression
  FIXTURES_REQUIRED rock_linear_cut_2000m_run ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 60)
# rock_pdc_cut: an 8 x 4 x 6 mm bed, the cutter clear of it; the wet smoke's bed has a
# mean grain a few um over the case's 1 mm, so it takes 2.1 mm cells (2 mm would be refused).
set(SMOKE_PDC --set particles.generate.region_hi=[0.008,0.004,0.006] --set walls[1].point=[0.008,0,0]
    --set particles.generate.settle_time=0.005 --set tools[0].edge=[-0.006,0.002,0.004]
    --set time.duration=0 --set time.steps=300 --set output.series_interval=50)
kerf_case_smoke(rock_pdc_cut rock_pdc_cut/case.yaml "cutter_fx cutter_fz cutter_work bonds_broken" ${SMOKE_PDC})
kerf_case_smoke(rock_pdc_cut_5MPa rock_pdc_cut/case.yaml "cutter_fx cutter_water_fx pore_p_min bonds_broken"
    ${SMOKE_PDC} --set fluid.mode=darcy --set fluid.water_depth=500 --set fluid.cell_size=2.1e-3)
kerf_case_smoke(rock_pdc_cut_joint rock_pdc_cut/case.yaml "cutter_fx bonds_broken" ${SMOKE_PDC} --set
    "bonds.joints=[{name: joint60, dip: 60, dip_direction: 90, spacing: 2.0e-3, count: 40, tensile_strength: 10.0e6, shear_strength: 10.0e6, friction: 0.25}]")

# rock_circular_cut: a 6 x 8 x 20 mm slice of the block; the head turns 0.4 deg in 300 steps
# and does not reach the face, so this checks the columns and finiteness, not the cut. The
# wet one runs at 30 m with the worn blade's flat in place.
set(SMOKE_CIRC --set particles.generate.region_hi=[0.0357,0.008,0.02] --set particles.generate.settle_time=0.005
    --set time.duration=0 --set time.steps=300 --set output.series_interval=50)
kerf_case_smoke(rock_circular_cut_dry rock_circular_cut/case.yaml "head_fx head_ty head_work head_angle flat_fx damage"
    ${SMOKE_CIRC} --set fluid.mode=off)
kerf_case_smoke(rock_circular_cut_30m_worn rock_circular_cut/case.yaml
    "head_fx head_water_fx flat_fx flat_work pore_p_min damage" ${SMOKE_CIRC} --set fluid.water_depth=30
    --set tools[1].edge=[0.02609,0.004,0.014166])

# The wet cases' own decks, their own beds included, must pass the start-up checks (the
# coupling interval against its stability limit, the cells against the grains): the
# smoke slices above have other beds and so other limits. One step each; the rock beds
# settle in a few seconds (sand_blade_30m's runs in the demo).
set(DECK_START --set time.duration=0 --set time.steps=1 --set output.series_interval=1)
kerf_case_smoke(rock_circular_cut_deck rock_circular_cut/case.yaml "head_fx pore_p_min" ${DECK_START})
kerf_case_smoke(rock_circular_cut_deck_30m rock_circular_cut/case.yaml "head_fx pore_p_min" ${DECK_START}
    --set fluid.water_depth=30)
kerf_case_smoke(rock_linear_cut_deck rock_linear_cut/case.yaml "blade_fx pore_p_min" ${DECK_START})
kerf_case_smoke(rock_linear_cut_deck_2000m rock_linear_cut/case.yaml "blade_fx pore_p_min" ${DECK_START}
    --set fluid.water_depth=2000)
kerf_case_smoke(rock_pdc_cut_deck_5MPa rock_pdc_cut/case.yaml "cutter_fx pore_p_min" ${DECK_START}
    --set fluid.mode=darcy --set fluid.water_depth=500)

# The validation's ratio tests at CI size (scripts/validation/validate.py, doc/validation.md):
# the non-cavitating force's speed slope, the cavitating force's speed independence and
# its growth with the head; the rock's F_x/(w d) over its UCS (rock_pdc_cut).
add_test(NAME validation_ratio_tests
  COMMAND ${KERF_PY} ${PROJECT_SOURCE_DIR}/scripts/validation/validate.py --size ci --runs ${CWORK}/validation)
set_tests_properties(validation_ratio_tests PROPERTIES LABELS "regression;mpi" PROCESSORS 2 TIMEOUT 900
  ENVIRONMENT "${KERF_TEST_ENV};KERF=$<TARGET_FILE:kerf>;MPIEXEC=${MPIEXEC_EXECUTABLE}")

# granite_pdc: a 6 x 16 x 4 mm bed settled briefly (grains the packing threw up are still
# in the air, so the cutter starts 12 mm back, clear of them); it checks the bonded bed,
# the PDC mesh and the columns plot.py reads.
set(SMOKE_GRANITE_PDC --set particles.generate.region_hi=[0.006,0.016,0.004] --set particles.generate.settle_time=0.005
    --set time.duration=0 --set time.steps=300 --set output.series_interval=50
    --set tools[0].position=[-0.012,0.008,0.0038])
kerf_case_smoke(granite_pdc granite_pdc/case.yaml "pdc_fx pdc_fz pdc_dx pdc_work bonds bonds_broken damage"
    ${SMOKE_GRANITE_PDC})

# saw_granite runs in two steps (bed.yaml packs the block, cut_bed.py saws the disc's
# profile out of it): a 17 mm slice of the block at the top of the arc of contact, settled
# briefly (cut_bed.py trims what has not settled), then 300 steps of the disc.
add_test(NAME case_smoke_saw_granite
  COMMAND bash -c "rm -rf '${CWORK}/saw_granite' && ${MPIEXEC_EXECUTABLE} --oversubscribe -np 2 $<TARGET_FILE:kerf> run \
'${PROJECT_SOURCE_DIR}/cases/saw_granite/bed.yaml' --out '${CWORK}/saw_granite/bed' -q \
--set particles.generate.region_lo=[0.045,0,0] --set particles.generate.region_hi=[0.062,0.006,0.0125] \
--set particles.generate.settle_time=0.005 && \
${KERF_PY} '${PROJECT_SOURCE_DIR}/cases/saw_granite/cut_bed.py' '${CWORK}/saw_granite/bed/bed.h5' \
'${CWORK}/saw_granite/bed.csv' && \
${MPIEXEC_EXECUTABLE} --oversubscribe -np 2 $<TARGET_FILE:kerf> run '${PROJECT_SOURCE_DIR}/cases/saw_granite/case.yaml' \
--out '${CWORK}/saw_granite/run' -q --set particles.file='${CWORK}/saw_granite/bed.csv' --set time.duration=0 \
--set time.steps=300 --set output.series_interval=50 && \
${KERF_PY} '${CMAKE_CURRENT_SOURCE_DIR}/case_smoke_check.py' '${CWORK}/saw_granite/run' saw_fx saw_fz saw_work saw_angle bonds damage")
set_tests_properties(case_smoke_saw_granite PROPERTIES LABELS "regression;mpi" PROCESSORS 2
  ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
