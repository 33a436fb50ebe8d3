kerf_gtest(test_contact_impacts SOURCES test_contact_impacts.cpp DEPENDS kerf_engine
  LABEL verification MPI_MAIN TIMEOUT 300)
kerf_gtest(test_rolling SOURCES test_rolling.cpp DEPENDS kerf_engine
  LABEL verification MPI_MAIN TIMEOUT 300)
kerf_gtest(test_energy SOURCES test_energy.cpp DEPENDS kerf_engine
  LABEL verification MPI_MAIN TIMEOUT 600)

# The pressure grid alone: Terzaghi, undrained compression, layered steady flow (PETSc main).
add_executable(test_fluid_grid test_fluid_grid.cpp ${PROJECT_SOURCE_DIR}/tests/support/petsc_main.cpp)
target_link_libraries(test_fluid_grid PRIVATE kerf_fluid GTest::gtest)
kerf_set_flags(test_fluid_grid)
set_target_properties(test_fluid_grid PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
foreach(np 1 2)
  kerf_mpi_test(fluid_grid_np${np} NP ${np} COMMAND $<TARGET_FILE:test_fluid_grid> LABEL verification
    TIMEOUT 300)
endforeach()

# The coupling module: kernel, closures, stability map, rigid translation, packed column.
add_executable(test_coupling test_coupling.cpp ${PROJECT_SOURCE_DIR}/tests/support/petsc_main.cpp)
target_link_libraries(test_coupling PRIVATE kerf_coupling GTest::gtest)
kerf_set_flags(test_coupling)
set_target_properties(test_coupling PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
foreach(np 1 2)
  kerf_mpi_test(coupling_np${np} NP ${np} COMMAND $<TARGET_FILE:test_coupling> LABEL verification TIMEOUT 300)
endforeach()

# Coupled runs of the kerf program against analytical results (decks in coupled/,
# checks in tests/support/coupled_check.py; doc/verification.md "Pore water").
set(SUPPORT ${PROJECT_SOURCE_DIR}/tests/support)
set(COUPLED ${CMAKE_CURRENT_SOURCE_DIR}/coupled)
set(CWORK ${CMAKE_BINARY_DIR}/tests/coupled_runs)
set(COMPARE $<TARGET_FILE:compare_states>)
set(CHECK ${KERF_PY} ${SUPPORT}/coupled_check.py)

# name, ranks, deck, extra kerf arguments: a run that later checks read (a fixture).
function(kerf_coupled_run name np deck)
  add_test(NAME ${name}
    COMMAND ${SUPPORT}/run_compare.sh ${np} ${CWORK}/${name} - $<TARGET_FILE:kerf> ${COMPARE} ${COUPLED}/${deck}
            ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "verification;mpi" FIXTURES_SETUP ${name} PROCESSORS 2
    ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
endfunction()
function(kerf_coupled_check name fixtures)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS verification FIXTURES_REQUIRED "${fixtures}" TIMEOUT 60)
endfunction()

# Buoyancy: a stack at rest loses rho_w g V of its weight on the floor (1%).
kerf_coupled_run(coupled_buoyancy_np2 2 buoyancy.yaml)
kerf_coupled_check(coupled_buoyancy_floor_force coupled_buoyancy_np2
  ${CHECK} buoyancy ${CWORK}/coupled_buoyancy_np2 2650 1000)
# Settling: a lone grain reaches the Di Felice terminal velocity (2%).
kerf_coupled_run(coupled_settling_np1 1 settling.yaml)
kerf_coupled_check(coupled_settling_terminal_velocity coupled_settling_np1
  ${CHECK} settling ${CWORK}/coupled_settling_np1 0.5e-3 2650)
# Cavitation: a plate pulled up clamps the water under it at p_v, at 0 and 100 m.
# Tools in the grid by volume fraction: a plate compressing a closed column follows
# ln(V0/V)/beta within 5% and without jumps at cell faces; a blade in open water feels
# less than the Darcy drag scale mu v L A / kappa_max = 1e-3 * 0.5 * 0.02 * 4e-4 / 1e-6 N.
kerf_coupled_run(coupled_tool_compression_np2 2 compression.yaml)
kerf_coupled_check(coupled_tool_compression_follows_swept_volume coupled_tool_compression_np2
  ${CHECK} compression ${CWORK}/coupled_tool_compression_np2 1e-7 0.5 0.08)
kerf_coupled_run(coupled_tool_compression_np1 1 compression.yaml)
kerf_coupled_check(coupled_tool_compression_1_vs_2 "coupled_tool_compression_np1;coupled_tool_compression_np2"
  ${CHECK} ranks ${CWORK}/coupled_tool_compression_np1 ${CWORK}/coupled_tool_compression_np2)
# A restart in mid-stroke recomputes the plate's earlier pose: bit-exact.
add_test(NAME coupled_tool_restart_np2
  COMMAND ${SUPPORT}/restart_check.sh 2 ${CWORK}/coupled_tool_compression_np2 ${CWORK}/coupled_tool_restart_np2 3000
          $<TARGET_FILE:kerf> ${COMPARE} ${COUPLED}/compression.yaml)
set_tests_properties(coupled_tool_restart_np2 PROPERTIES LABELS "verification;mpi"
  FIXTURES_REQUIRED coupled_tool_compression_np2 PROCESSORS 2 ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
kerf_coupled_run(coupled_tool_open_water_np1 1 open_water_blade.yaml)
kerf_coupled_check(coupled_tool_open_water_force coupled_tool_open_water_np1
  ${CHECK} open_water ${CWORK}/coupled_tool_open_water_np1 4e-3)

kerf_coupled_run(coupled_piston_0m_np2 2 piston.yaml --set fluid.water_depth=0)
kerf_coupled_run(coupled_piston_100m_np2 2 piston.yaml --set fluid.water_depth=100)
kerf_coupled_check(coupled_piston_force_scales_with_p0_minus_pv "coupled_piston_0m_np2;coupled_piston_100m_np2"
  ${CHECK} piston ${CWORK}/coupled_piston_0m_np2 ${CWORK}/coupled_piston_100m_np2 4e-4 2340)
# Ranks: the pore pressure after 10 coupling steps agrees on 1, 2 and 4 ranks (1e-8).
foreach(np 1 2 4)
  kerf_coupled_run(coupled_ranks_np${np} ${np} ranks.yaml --set output.vtk_interval=50)
endforeach()
foreach(np 2 4)
  kerf_coupled_check(coupled_ranks_1_vs_${np} "coupled_ranks_np1;coupled_ranks_np${np}"
    ${CHECK} ranks ${CWORK}/coupled_ranks_np1 ${CWORK}/coupled_ranks_np${np})
endforeach()
# Restart on the same rank count continues bit-exactly: particles, held fluid forces,
# pore pressure, series.csv and the .pvd files (fluid cells included).
add_test(NAME coupled_restart_np2
  COMMAND ${SUPPORT}/restart_check.sh 2 ${CWORK}/coupled_ranks_np2 ${CWORK}/coupled_restart_np2 50
          $<TARGET_FILE:kerf> ${COMPARE} ${COUPLED}/ranks.yaml --set output.vtk_interval=50)
set_tests_properties(coupled_restart_np2 PROPERTIES LABELS "verification;mpi" FIXTURES_REQUIRED coupled_ranks_np2
  PROCESSORS 2 ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
# Coupling stability: stable at the limit, refused past it, unstable when forced past it.
add_test(NAME coupling_stability_limit_both_sides
  COMMAND ${SUPPORT}/coupling_limit_check.sh $<TARGET_FILE:kerf> ${COUPLED}/stability.yaml ${CWORK}/limit
          ${KERF_PY} ${SUPPORT}/coupled_check.py)
set_tests_properties(coupling_stability_limit_both_sides PROPERTIES LABELS "verification;mpi" PROCESSORS 2
  ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
# The same with each grain's own drag from its own size (the default; the deck keeps the
# cell permeability's): the weak drag lets the lattice's random motion decay only to about
# 5% of its energy at the limit (17 steps), and at 4 times it the run still blows up.
add_test(NAME coupling_stability_limit_both_sides_grain_size_drag
  COMMAND ${SUPPORT}/coupling_limit_check.sh $<TARGET_FILE:kerf> ${COUPLED}/stability.yaml ${CWORK}/limit_grain_size
          ${KERF_PY} ${SUPPORT}/coupled_check.py 0.2 fluid.grain_drag=grain_size)
set_tests_properties(coupling_stability_limit_both_sides_grain_size_drag PROPERTIES LABELS "verification;mpi"
  PROCESSORS 2 ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
# Forced four times past the limit (23 steps), the exchange's period-two mode grows: the
# oscillation watch stops the run (exit 3) and names the cell; at the limit (the test
# above) no cell flips more than a few times in a row, against the 16 the watch needs.
add_test(NAME coupling_oscillation_watch_stops_a_forced_run
  COMMAND bash -c "rm -rf '${CWORK}/oscillation' && ${MPIEXEC_EXECUTABLE} --oversubscribe -np 2 $<TARGET_FILE:kerf> run \
'${COUPLED}/stability.yaml' --out '${CWORK}/oscillation' -q --set fluid.coupling_interval=92 \
--set fluid.allow_unstable_coupling=true > '${CWORK}/oscillation.log' 2>&1; code=$?; cat '${CWORK}/oscillation.log'; \
[ $code -eq 3 ] && grep -q 'pore pressure oscillates with growing amplitude in cell' '${CWORK}/oscillation.log'")
set_tests_properties(coupling_oscillation_watch_stops_a_forced_run PROPERTIES LABELS "verification;mpi" PROCESSORS 2
  ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
# The watch's state is in the checkpoint: a restart goes on counting where it was.
add_test(NAME coupling_oscillation_watch_continues_across_a_restart
  COMMAND ${SUPPORT}/oscillation_restart_check.sh $<TARGET_FILE:kerf> ${COUPLED}/stability.yaml
          ${CWORK}/oscillation_restart)
set_tests_properties(coupling_oscillation_watch_continues_across_a_restart PROPERTIES LABELS "verification;mpi"
  PROCESSORS 3 ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
# The limit followed through the run: a plate packs a loose lattice; warned past it only.
add_test(NAME coupling_limit_followed_as_the_bed_packs
  COMMAND ${SUPPORT}/coupling_limit_followed_check.sh $<TARGET_FILE:kerf> ${COUPLED}/press.yaml
          ${CWORK}/limit_followed ${KERF_PY})
set_tests_properties(coupling_limit_followed_as_the_bed_packs PROPERTIES LABELS "verification;mpi" PROCESSORS 2
  ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
# Restart on another rank count (2 -> 3) continues the pore pressure to 1e-8 (the
# particle decomposition changes, so bits may differ in the solver's reductions).
add_test(NAME coupled_restart_np2_on_np3
  COMMAND bash -c "rm -rf '${CWORK}/coupled_restart_np3' && cp -r '${CWORK}/coupled_ranks_np2' '${CWORK}/coupled_restart_np3' \
&& rm '${CWORK}/coupled_restart_np3/checkpoint/ckpt_000000000100.h5' \
&& ${MPIEXEC_EXECUTABLE} --oversubscribe -np 3 $<TARGET_FILE:kerf> run '${COUPLED}/ranks.yaml' --out '${CWORK}/coupled_restart_np3' -q \
   --set output.vtk_interval=50 --restart '${CWORK}/coupled_restart_np3/checkpoint/ckpt_000000000050.h5' \
&& ${KERF_PY} '${SUPPORT}/coupled_check.py' ranks '${CWORK}/coupled_ranks_np2' '${CWORK}/coupled_restart_np3'")
set_tests_properties(coupled_restart_np2_on_np3 PROPERTIES LABELS "verification;mpi" FIXTURES_REQUIRED coupled_ranks_np2
  PROCESSORS 2 ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)

# Bonds through the step loop: single-bond loads and breaks, contact bonds, gap tolerance,
# joints, strength scatter.
kerf_gtest(test_bonds SOURCES test_bonds.cpp DEPENDS kerf_engine LABEL verification MPI_MAIN TIMEOUT 300)

# Clumps: mass properties against exact results, rigid-body motion, a clump at rest.
kerf_gtest(test_clumps SOURCES test_clumps.cpp DEPENDS kerf_engine LABEL verification MPI_MAIN TIMEOUT 300)

# Servo walls: a column and a lattice held at a stress (force within 1%, position from the
# contact law, stable, area_from, until).
kerf_gtest(test_servo SOURCES test_servo.cpp DEPENDS kerf_engine LABEL verification MPI_MAIN TIMEOUT 300)

# Tool wear: K m g v t off the triangles under a resting sphere's path, none without sliding.
kerf_gtest(test_tool_wear SOURCES test_tool_wear.cpp DEPENDS kerf_engine LABEL verification MPI_MAIN TIMEOUT 120)

# The contact-step guard: dt sqrt(k_n / m*) at the deepest contacts against the analytic
# value, and a Hertz contact pressed past guards.max_contact_step stops the run.
kerf_gtest(test_contact_step_guard SOURCES test_contact_step_guard.cpp DEPENDS kerf_engine LABEL verification MPI_MAIN TIMEOUT 120)
# In a bonded bed the estimate, whose only spring is the water, lies 1.4-1.75 times above
# the measured limit (doc/pore_water.md): kerf advises half of it, takes that for
# coupling_interval 0 and warns of an explicit interval between the two.
add_test(NAME coupling_interval_halved_in_a_bonded_bed
  COMMAND ${KERF_PY} ${SUPPORT}/bonded_coupling_check.py $<TARGET_FILE:kerf> ${PROJECT_SOURCE_DIR}/cases/rock_circular_cut/case.yaml
          ${CWORK}/bonded_coupling --set particles.generate.region_hi=[0.0357,0.008,0.02]
          --set particles.generate.settle_time=0.005 --set fluid.water_depth=30 --set fluid.compressibility=4.5e-12)
set_tests_properties(coupling_interval_halved_in_a_bonded_bed PROPERTIES LABELS "verification"
  ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)

# Grain crushing: the criterion against Hertz's force, the crushed grains' removal and count.
kerf_gtest(test_grain_crushing SOURCES test_grain_crushing.cpp DEPENDS kerf_engine LABEL verification MPI_MAIN
  TIMEOUT 120)
kerf_mpi_test(grain_crushing_np2 NP 2 COMMAND $<TARGET_FILE:test_grain_crushing>
  --gtest_filter=GrainCrushing.CrushedGrainsLeaveTheRunCounted LABEL verification TIMEOUT 120)
