cmake_minimum_required(VERSION 3.20)
project(kerf VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(KERF_NATIVE "Tune for the build machine (-march=native)" ON)
option(KERF_WERROR "Treat warnings as errors" ON)
option(KERF_BUILD_TESTS "Build the test suite" ON)
option(KERF_BUILD_BENCHMARKS "Build the micro-benchmarks" ON)

include(cmake/KerfDependencies.cmake)
include(cmake/KerfModule.cmake)

# Bit-identical results on any rank count need the same floating-point operations in the
# same order on every rank: no fused multiply-add contraction, no reassociation.
# Neither errno from sqrt nor trapping FP exceptions are used, and dropping them lets the
# contact lanes vectorise (values are unchanged: sqrt and division stay IEEE-exact).
set(KERF_FP_FLAGS -ffp-contract=off -fno-fast-math -fno-math-errno -fno-trapping-math)
set(KERF_WARN_FLAGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wconversion
    -Wno-sign-conversion)
if(KERF_WERROR)
  list(APPEND KERF_WARN_FLAGS -Werror)
endif()
if(KERF_NATIVE)
  set(KERF_ARCH_FLAGS -march=native)
endif()

include(${CMAKE_SOURCE_DIR}/cmake/git_describe.cmake)
kerf_git_describe(KERF_GIT_DESCRIBE ${CMAKE_SOURCE_DIR})

add_subdirectory(src)
add_subdirectory(solvers)

if(KERF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KERF_BUILD_BENCHMARKS)
  add_subdirectory(scripts/bench/micro)
endif()
