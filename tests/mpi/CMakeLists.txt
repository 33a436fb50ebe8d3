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
