# The step loop and the subcommands, as a library so tests can drive the same loop.
add_library(kerf_engine STATIC engine.cpp sample_preparation.cpp run_output.cpp run_command.cpp tool_wear.cpp
            prepare_command.cpp info_command.cpp)
target_include_directories(kerf_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kerf_engine PUBLIC kerf_setup kerf_io kerf_petsc)
kerf_set_flags(kerf_engine)

# The executable carries the commit it was built from (the libraries keep configure
# time's, so that a commit relinks one binary, not every test).
set(KERF_BUILD_STAMP ${CMAKE_CURRENT_BINARY_DIR}/generated/kerf_build_git_describe.hpp)
add_custom_target(kerf_build_stamp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${KERF_BUILD_STAMP}
          -P ${CMAKE_SOURCE_DIR}/cmake/git_describe.cmake
  BYPRODUCTS ${KERF_BUILD_STAMP}
  COMMENT "git describe for the kerf executable")
add_executable(kerf kerf.cpp)
add_dependencies(kerf kerf_build_stamp)
target_include_directories(kerf PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(kerf PRIVATE kerf_engine CLI11::CLI11)
kerf_set_flags(kerf)
