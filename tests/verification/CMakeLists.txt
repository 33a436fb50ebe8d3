kerf_gtest(test_contact_impacts SOURCES test_contact_impacts.cpp DEPENDS kerf_engine
  LABEL verification MPI_MAIN TIMEOUT 300)
kerf_gtest(test_energy SOURCES test_energy.cpp DEPENDS kerf_engine
  LABEL verification MPI_MAIN TIMEOUT 600)

# The pressure grid alone: Terzaghi, undrained compression, layered steady flow (PETSc main()).
add_executable(test_fluid_grid test_fluid_grid.cpp)
target_link_libraries(test_fluid_grid PRIVATE kerf_fluid GTest::gtest)
kerf_set_flags(test_fluid_grid)
set_target_properties(test_fluid_grid PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
foreach(np 1 2)
  kerf_mpi_test(fluid_grid_np${np} NP ${np} COMMAND $<TARGET_FILE:test_fluid_grid> LABEL verification
    TIMEOUT 300)
endforeach()

# The coupling module: kernel, closures, stability map, rigid translation, packed column.
add_executable(test_coupling test_coupling.cpp)
target_link_libraries(test_coupling PRIVATE kerf_coupling GTest::gtest)
kerf_set_flags(test_coupling)
set_target_properties(test_coupling PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
foreach(np 1 2)
  kerf_mpi_test(coupling_np${np} NP ${np} COMMAND $<TARGET_FILE:test_coupling> LABEL verification TIMEOUT 300)
endforeach()
