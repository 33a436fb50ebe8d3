set(SUPPORT ${PROJECT_SOURCE_DIR}/tests/support)
set(DECKS ${CMAKE_CURRENT_SOURCE_DIR}/decks)
set(WORK ${CMAKE_BINARY_DIR}/tests/mpi_runs)
set(COMPARE $<TARGET_FILE:compare_states>)

add_executable(test_checkpoint_mpi test_checkpoint_mpi.cpp)   # has its own main()
target_link_libraries(test_checkpoint_mpi PRIVATE kerf_io VTK::IOParallelXML GTest::gtest)
kerf_set_flags(test_checkpoint_mpi)
set_target_properties(test_checkpoint_mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
foreach(np 1 2 3 4)
  kerf_mpi_test(checkpoint_io_np${np} NP ${np} COMMAND $<TARGET_FILE:test_checkpoint_mpi>)
endforeach()
kerf_mpi_test(checkpoint_restart_write_np3 NP 3 COMMAND $<TARGET_FILE:test_checkpoint_mpi>
  --gtest_filter=CheckpointOtherRankCount.WriteForRestart
  --write-for-restart ${CMAKE_BINARY_DIR}/tests/ckpt_xrank FIXTURES_SETUP ckpt_xrank)
kerf_mpi_test(checkpoint_restart_read_np2 NP 2 COMMAND $<TARGET_FILE:test_checkpoint_mpi>
  --gtest_filter=CheckpointOtherRankCount.ReadWrittenByAnotherRun
  --read-from ${CMAKE_BINARY_DIR}/tests/ckpt_xrank FIXTURES_REQUIRED ckpt_xrank)

# Decomposition invariance: the same DEM run on 1, 2, 3, 4 ranks, bit-identical after
# 2000 steps of particles crossing rank and periodic boundaries (and ids conserved).
add_test(NAME decomposition_np1
  COMMAND ${SUPPORT}/run_compare.sh 1 ${WORK}/det_np1 - $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/gas_cut.yaml)
set_tests_properties(decomposition_np1 PROPERTIES LABELS mpi FIXTURES_SETUP det ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
foreach(np 2 3 4)
  add_test(NAME decomposition_np${np}
    COMMAND ${SUPPORT}/run_compare.sh ${np} ${WORK}/det_np${np} ${WORK}/det_np1/checkpoint/ckpt_000000002000.h5
            $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/gas_cut.yaml)
  set_tests_properties(decomposition_np${np} PROPERTIES LABELS mpi FIXTURES_REQUIRED det PROCESSORS 2
    ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
endforeach()

# kerf_ranks_and_restart(<name> <deck> [kerf args...]): the deck with those arguments on 1
# rank (fixture <name>), on 3 ranks to the bits of its step-2000 checkpoint, and restarted
# from its step 1000 on 2 ranks bit-exactly (fixture <name>_ranks after both).
function(kerf_ranks_and_restart name deck)
  add_test(NAME ${name}_np1
    COMMAND ${SUPPORT}/run_compare.sh 1 ${WORK}/${name}_np1 - $<TARGET_FILE:kerf> ${COMPARE} ${deck} ${ARGN})
  set_tests_properties(${name}_np1 PROPERTIES LABELS mpi FIXTURES_SETUP ${name} ENVIRONMENT "${KERF_TEST_ENV}"
    TIMEOUT 300)
  add_test(NAME ${name}_np3
    COMMAND ${SUPPORT}/run_compare.sh 3 ${WORK}/${name}_np3 ${WORK}/${name}_np1/checkpoint/ckpt_000000002000.h5
            $<TARGET_FILE:kerf> ${COMPARE} ${deck} ${ARGN})
  add_test(NAME ${name}_restart_np2
    COMMAND ${SUPPORT}/restart_check.sh 2 ${WORK}/${name}_np1 ${WORK}/${name}_restart_np2 1000
            $<TARGET_FILE:kerf> ${COMPARE} ${deck} ${ARGN})
  set_tests_properties(${name}_np3 ${name}_restart_np2 PROPERTIES LABELS mpi FIXTURES_REQUIRED ${name}
    FIXTURES_SETUP ${name}_ranks PROCESSORS 2 ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
endfunction()

# The same scene with cohesion, adhesion and rolling resistance (the optional contact
# parts and the 3 more history doubles of the rolling torque): bit-identical on 1 and 3
# ranks, and a restart from step 1000 on 2 ranks continues it bit-exactly.
set(CONTACT_FEATURES --set materials.grain.cohesion=2e4 --set materials.grain.adhesion=1e4
    --set materials.grain.rolling_friction=0.2)
kerf_ranks_and_restart(cohesion_rolling ${DECKS}/gas_cut.yaml ${CONTACT_FEATURES})

# Restart: an uninterrupted 2-rank run with checkpoints every 1000 steps and VTK output;
# restarts from step 1000 on 2 ranks (same count) and on 3 and 1 (N -> M) must give the
# same bits, the same series.csv and the same .pvd files.
add_test(NAME restart_reference_np2
  COMMAND ${SUPPORT}/run_compare.sh 2 ${WORK}/restart_full - $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/gas_cut.yaml
          --set output.vtk_interval=250)
set_tests_properties(restart_reference_np2 PROPERTIES LABELS mpi FIXTURES_SETUP restart PROCESSORS 2
  ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
foreach(np 2 3 1)
  add_test(NAME restart_from_np2_on_np${np}
    COMMAND ${SUPPORT}/restart_check.sh ${np} ${WORK}/restart_full ${WORK}/restart_np${np} 1000
            $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/gas_cut.yaml --set output.vtk_interval=250)
  set_tests_properties(restart_from_np2_on_np${np} PROPERTIES LABELS mpi FIXTURES_REQUIRED restart PROCESSORS 2
    ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
endforeach()

# Load balance: a bed filling the bottom 30% of the box, 4 ranks after METIS, must have
# a particle-count imbalance (max/mean over ranks) below 1.1.
add_test(NAME load_balance_bed30_np4
  COMMAND ${SUPPORT}/run_compare.sh 4 ${WORK}/balance_np4 - $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/bed30.yaml)
set_tests_properties(load_balance_bed30_np4 PROPERTIES LABELS mpi FIXTURES_SETUP balance PROCESSORS 2
  ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
add_test(NAME load_balance_bed30_np4_below_1.1
  COMMAND ${SUPPORT}/json_check.sh ${WORK}/balance_np4/run.json "j['run']['particle_count_imbalance'] < 1.1")
set_tests_properties(load_balance_bed30_np4_below_1.1 PROPERTIES LABELS mpi FIXTURES_REQUIRED balance)

# A restart whose deck reorders the materials would silently change particle materials:
# it must be refused (exit 2) before anything is read or written.
add_test(NAME restart_with_reordered_materials_refused
  COMMAND ${SUPPORT}/bad_deck_check.sh $<TARGET_FILE:kerf> ${PROJECT_SOURCE_DIR}/tests/regression/restart_swapped_materials.yaml
          ${WORK}/restart_swapped --restart ${WORK}/restart_full/checkpoint/ckpt_000000001000.h5)
set_tests_properties(restart_with_reordered_materials_refused PROPERTIES LABELS mpi FIXTURES_REQUIRED restart
  ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 60)

# Bonds: a bonded lattice cut by a blade on 1, 2, 3, 4 ranks must give the same bits,
# the same series.csv and cracks.csv, and lose exactly the bonds it records as broken
# (none vanish in migration); a restart from 2 ranks on 3 continues bit-identically.
add_test(NAME bonded_np1
  COMMAND ${SUPPORT}/run_compare.sh 1 ${WORK}/bonded_np1 - $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/bonded_cut.yaml)
set_tests_properties(bonded_np1 PROPERTIES LABELS mpi FIXTURES_SETUP bonded ENVIRONMENT "${KERF_TEST_ENV}"
  TIMEOUT 300)
foreach(np 2 3 4)
  add_test(NAME bonded_np${np}
    COMMAND ${SUPPORT}/run_compare.sh ${np} ${WORK}/bonded_np${np} ${WORK}/bonded_np1/checkpoint/ckpt_000000002000.h5
            $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/bonded_cut.yaml)
  set_tests_properties(bonded_np${np} PROPERTIES LABELS mpi FIXTURES_REQUIRED bonded FIXTURES_SETUP bonded_ranks
    PROCESSORS 2 ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
endforeach()
add_test(NAME bonded_bond_count_conserved_and_ranks_identical
  COMMAND ${KERF_PY} ${SUPPORT}/bond_count_check.py ${WORK}/bonded_np1 ${WORK}/bonded_np2 ${WORK}/bonded_np3
          ${WORK}/bonded_np4)
set_tests_properties(bonded_bond_count_conserved_and_ranks_identical PROPERTIES LABELS mpi
  FIXTURES_REQUIRED "bonded;bonded_ranks")
add_test(NAME bonded_restart_from_np2_on_np3
  COMMAND ${SUPPORT}/restart_check.sh 3 ${WORK}/bonded_np2 ${WORK}/bonded_restart_np3 1000
          $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/bonded_cut.yaml)
set_tests_properties(bonded_restart_from_np2_on_np3 PROPERTIES LABELS mpi FIXTURES_REQUIRED bonded_ranks
  PROCESSORS 2 ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
# Grain crushing on the bonded cut (sigma_c 1 MPa: 38 grains crushed by step 1000, 55 by
# 2000): the same bits on 1 and 3 ranks, a restart from step 1000 on 2 ranks continues it
# bit-exactly, and every grain is in the run, removed or crushed (crushed_check.py).
set(CRUSHING --set materials.rock.crushing_strength=1e6)
kerf_ranks_and_restart(crushed ${DECKS}/bonded_cut.yaml ${CRUSHING})
add_test(NAME crushed_count_and_ranks_identical
  COMMAND ${KERF_PY} ${SUPPORT}/crushed_check.py ${WORK}/crushed_np1 ${WORK}/crushed_np3)
set_tests_properties(crushed_count_and_ranks_identical PROPERTIES LABELS mpi
  FIXTURES_REQUIRED "crushed;crushed_ranks")
# The overlap warning (guards.warn_overlap, set low so that the gas cut passes it): the run
# goes on, run.json names the warning once with both particles, and 2 ranks record the
# same warning and deepest overlap as 1 (the culprit gathered across ranks).
foreach(np 1 2)
  add_test(NAME overlap_warning_np${np}
    COMMAND ${SUPPORT}/run_compare.sh ${np} ${WORK}/overlap_warning_np${np} - $<TARGET_FILE:kerf> ${COMPARE}
            ${DECKS}/gas_cut.yaml --set guards.warn_overlap=0.02)
  set_tests_properties(overlap_warning_np${np} PROPERTIES LABELS mpi FIXTURES_SETUP overlap_warning
    PROCESSORS ${np} ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
endforeach()
add_test(NAME overlap_warning_said_once_and_ranks_identical
  COMMAND ${KERF_PY} ${SUPPORT}/overlap_warning_check.py 0.02 ${WORK}/overlap_warning_np1 ${WORK}/overlap_warning_np2)
set_tests_properties(overlap_warning_said_once_and_ranks_identical PROPERTIES LABELS mpi
  FIXTURES_REQUIRED overlap_warning)
# The same with the bonds' dashpot (bonds.damping, formed from the velocities): 2 ranks and
# 1 give the same bits, and a restart from 2 ranks on 3 continues bit-identically.
set(BOND_DAMPING --set bonds.damping=0.1)
add_test(NAME bonded_damped_np2
  COMMAND ${SUPPORT}/run_compare.sh 2 ${WORK}/bonded_damped_np2 - $<TARGET_FILE:kerf> ${COMPARE}
          ${DECKS}/bonded_cut.yaml ${BOND_DAMPING})
set_tests_properties(bonded_damped_np2 PROPERTIES LABELS mpi FIXTURES_SETUP bonded_damped PROCESSORS 2
  ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
add_test(NAME bonded_damped_np1
  COMMAND ${SUPPORT}/run_compare.sh 1 ${WORK}/bonded_damped_np1 ${WORK}/bonded_damped_np2/checkpoint/ckpt_000000002000.h5
          $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/bonded_cut.yaml ${BOND_DAMPING})
set_tests_properties(bonded_damped_np1 PROPERTIES LABELS mpi FIXTURES_REQUIRED bonded_damped
  ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
add_test(NAME bonded_damped_restart_from_np2_on_np3
  COMMAND ${SUPPORT}/restart_check.sh 3 ${WORK}/bonded_damped_np2 ${WORK}/bonded_damped_restart_np3 1000
          $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/bonded_cut.yaml ${BOND_DAMPING})
set_tests_properties(bonded_damped_restart_from_np2_on_np3 PROPERTIES LABELS mpi FIXTURES_REQUIRED bonded_damped
  PROCESSORS 2 ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)

# Clumps: the gas_cut scene with every sphere a tetrahedral clump (members binned and
# migrated by their body's centre, across rank and periodic boundaries) is bit-identical
# on 1, 2 and 3 ranks, and a restart from 2 ranks on 3 continues it bit-exactly. In a
# closed periodic box the clumps' total momentum is conserved to round-off on 1 and 3 ranks.
set(CLUMPS --set particles.clump.shape=tetrahedron --set guards.max_overlap=0.2)
add_test(NAME clumps_np1
  COMMAND ${SUPPORT}/run_compare.sh 1 ${WORK}/clumps_np1 - $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/gas_cut.yaml
          ${CLUMPS})
set_tests_properties(clumps_np1 PROPERTIES LABELS mpi FIXTURES_SETUP clumps ENVIRONMENT "${KERF_TEST_ENV}"
  TIMEOUT 300)
foreach(np 2 3)
  add_test(NAME clumps_np${np}
    COMMAND ${SUPPORT}/run_compare.sh ${np} ${WORK}/clumps_np${np} ${WORK}/clumps_np1/checkpoint/ckpt_000000002000.h5
            $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/gas_cut.yaml ${CLUMPS})
  set_tests_properties(clumps_np${np} PROPERTIES LABELS mpi FIXTURES_REQUIRED clumps FIXTURES_SETUP clumps_ranks
    PROCESSORS 2 ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
endforeach()
add_test(NAME clumps_restart_from_np2_on_np3
  COMMAND ${SUPPORT}/restart_check.sh 3 ${WORK}/clumps_np2 ${WORK}/clumps_restart_np3 1000
          $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/gas_cut.yaml ${CLUMPS})
set_tests_properties(clumps_restart_from_np2_on_np3 PROPERTIES LABELS mpi FIXTURES_REQUIRED clumps_ranks
  PROCESSORS 2 ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
foreach(np 1 3)
  add_test(NAME clump_momentum_np${np}
    COMMAND bash -c "${SUPPORT}/run_compare.sh ${np} '${WORK}/clump_gas_np${np}' - $<TARGET_FILE:kerf> ${COMPARE} \
'${DECKS}/clump_gas.yaml' && ${KERF_PY} '${SUPPORT}/clump_momentum_check.py' \
'${WORK}/clump_gas_np${np}/checkpoint/ckpt_000000001000.h5' '${WORK}/clump_gas_np${np}/checkpoint/ckpt_000000004000.h5' 500")
  set_tests_properties(clump_momentum_np${np} PROPERTIES LABELS mpi PROCESSORS 2 ENVIRONMENT "${KERF_TEST_ENV}"
    TIMEOUT 300)
endforeach()

# Servo walls: a stack pressed by a servo lid and side wall (area_from) gives the same
# bits on 1, 2 and 3 ranks (their forces are summed in gid order). Restarts from step 300
# (mid-transient, walls still moving) continue bit-identically: on the same rank count
# with series.csv identical too, and from 1 rank on 2 in the state (series.csv columns
# that are round-off noise, e.g. 1e-35 N tangential sums of the symmetric stack, are
# summed over ranks in MPI order and may differ in their last digits there).
add_test(NAME servo_stack_np1
  COMMAND ${SUPPORT}/run_compare.sh 1 ${WORK}/servo_np1 - $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/servo_stack.yaml)
set_tests_properties(servo_stack_np1 PROPERTIES LABELS mpi FIXTURES_SETUP servo ENVIRONMENT "${KERF_TEST_ENV}"
  TIMEOUT 300)
foreach(np 2 3)
  add_test(NAME servo_stack_np${np}
    COMMAND ${SUPPORT}/run_compare.sh ${np} ${WORK}/servo_np${np} ${WORK}/servo_np1/checkpoint/ckpt_000000001200.h5
            $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/servo_stack.yaml)
endforeach()
set_tests_properties(servo_stack_np2 PROPERTIES FIXTURES_SETUP servo_np2)
foreach(np 1 2)
  add_test(NAME servo_restart_np${np}_on_np${np}
    COMMAND ${SUPPORT}/restart_check.sh ${np} ${WORK}/servo_np${np} ${WORK}/servo_restart_np${np} 300
            $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/servo_stack.yaml)
endforeach()
add_test(NAME servo_restart_np1_on_np2_state
  COMMAND bash -c "rm -rf '${WORK}/servo_restart_1to2' && cp -r '${WORK}/servo_np1' '${WORK}/servo_restart_1to2' \
&& ${MPIEXEC_EXECUTABLE} --oversubscribe -np 2 $<TARGET_FILE:kerf> run '${DECKS}/servo_stack.yaml' \
   --out '${WORK}/servo_restart_1to2' -q --restart '${WORK}/servo_restart_1to2/checkpoint/ckpt_000000000300.h5' \
&& ${COMPARE} '${WORK}/servo_np1/checkpoint/ckpt_000000001200.h5' '${WORK}/servo_restart_1to2/checkpoint/ckpt_000000001200.h5'")
set_tests_properties(servo_stack_np2 servo_stack_np3 servo_restart_np1_on_np1 servo_restart_np2_on_np2
  servo_restart_np1_on_np2_state PROPERTIES LABELS mpi FIXTURES_REQUIRED servo PROCESSORS 2
  ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
# Set after the line above, which would replace it: the 2-rank restart needs the 2-rank run.
set_tests_properties(servo_restart_np2_on_np2 PROPERTIES FIXTURES_REQUIRED "servo;servo_np2")
# Mesh tools: a saw disc turning while it is fed (rotation plus haul) and a conical pick
# through the gas_cut scene must give the same bits on 1 and 2 ranks (contacts on mesh
# faces, edges and vertices, several slots per particle); a restart from step 1000 on 2
# ranks continues them bit-exactly, with the same series.csv (work included) and VTK.
add_test(NAME mesh_tools_np1
  COMMAND ${SUPPORT}/run_compare.sh 1 ${WORK}/mesh_np1 - $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/mesh_cut.yaml
          --set output.vtk_interval=500)
set_tests_properties(mesh_tools_np1 PROPERTIES LABELS mpi FIXTURES_SETUP mesh ENVIRONMENT "${KERF_TEST_ENV}"
  TIMEOUT 300)
add_test(NAME mesh_tools_np2
  COMMAND ${SUPPORT}/run_compare.sh 2 ${WORK}/mesh_np2 ${WORK}/mesh_np1/checkpoint/ckpt_000000002000.h5
          $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/mesh_cut.yaml)
add_test(NAME mesh_tools_restart_np2
  COMMAND ${SUPPORT}/restart_check.sh 2 ${WORK}/mesh_np1 ${WORK}/mesh_restart_np2 1000
          $<TARGET_FILE:kerf> ${COMPARE} ${DECKS}/mesh_cut.yaml --set output.vtk_interval=500)
set_tests_properties(mesh_tools_np2 mesh_tools_restart_np2 PROPERTIES LABELS mpi FIXTURES_REQUIRED mesh
  PROCESSORS 2 ENVIRONMENT "${KERF_TEST_ENV}" TIMEOUT 300)
# Both tools of mesh_cut.yaml count wear: the 1-rank run's series.csv has the wear
# columns (worn, never decreasing) and its VTK surfaces the wear map. The bit-identity of
# the maps on 2 ranks and after the restart is in the two tests above (compare_states
# compares the checkpoints' /wear tables, restart_check series.csv byte for byte).
add_test(NAME mesh_tools_wear_output
  COMMAND python3 ${SUPPORT}/wear_output_check.py ${WORK}/mesh_np1 saw pick)
set_tests_properties(mesh_tools_wear_output PROPERTIES LABELS mpi FIXTURES_REQUIRED mesh TIMEOUT 60)
