find_package(GTest REQUIRED)
include(GoogleTest)

# Open MPI refuses to run as root unless told; CI containers run as root.
set(KERF_TEST_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
set(KERF_BIN $<TARGET_FILE:kerf>)
# The Python with numpy, matplotlib and h5py that the checks run on (scripts/env.sh).
if(DEFINED ENV{KERF_PYTHON})
  set(KERF_PY $ENV{KERF_PYTHON})
else()
  set(KERF_PY /usr/bin/python3)
endif()

# kerf_gtest(<name> SOURCES ... DEPENDS ... [LABEL l] [TIMEOUT s] [MPI_MAIN]): a GoogleTest
# program, each TEST registered with ctest under its label (unit by default). MPI_MAIN
# links the main() that initialises MPI (for tests that drive the step loop).
function(kerf_gtest name)
  cmake_parse_arguments(ARG "MPI_MAIN" "LABEL;TIMEOUT" "SOURCES;DEPENDS" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  if(ARG_MPI_MAIN)
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/mpi_main.cpp)
    target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest)
  else()
    target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest GTest::gtest_main)
  endif()
  kerf_set_flags(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "${KERF_TEST_ENV}" DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
endfunction()

# kerf_mpi_test(<name> NP <n> COMMAND ... [LABEL l] [TIMEOUT s]): a command under
# mpirun with n ranks (oversubscribed on small machines).
function(kerf_mpi_test name)
  cmake_parse_arguments(ARG "" "NP;LABEL;TIMEOUT" "COMMAND;FIXTURES_SETUP;FIXTURES_REQUIRED" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL mpi)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_test(NAME ${name}
    COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ARG_NP} ${ARG_COMMAND}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  set(procs ${ARG_NP})
  if(procs GREATER 2)
    set(procs 2)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "${KERF_TEST_ENV}" PROCESSORS ${procs})
  if(ARG_FIXTURES_SETUP)
    set_tests_properties(${name} PROPERTIES FIXTURES_SETUP "${ARG_FIXTURES_SETUP}")
  endif()
  if(ARG_FIXTURES_REQUIRED)
    set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED "${ARG_FIXTURES_REQUIRED}")
  endif()
endfunction()

add_subdirectory(unit)
add_subdirectory(verification)
add_subdirectory(mpi)
add_subdirectory(regression)
add_subdirectory(lab)

add_executable(compare_states support/compare_states.cpp)
target_link_libraries(compare_states PRIVATE kerf_io)
kerf_set_flags(compare_states)
set_target_properties(compare_states PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_subdirectory(cases)
