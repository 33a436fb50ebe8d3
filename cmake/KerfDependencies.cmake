# Every third-party library kerf uses, found the way its Debian package installs it.
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)

set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "kerf needs a parallel (MPI) HDF5 build: install libhdf5-openmpi-dev")
endif()

find_package(VTK 9 REQUIRED COMPONENTS IOXML IOParallelXML CommonCore CommonDataModel)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
add_library(kerf_metis INTERFACE)
target_include_directories(kerf_metis SYSTEM INTERFACE ${METIS_INCLUDE_DIR})
target_link_libraries(kerf_metis INTERFACE ${METIS_LIBRARY})

add_library(kerf_hdf5 INTERFACE)
target_include_directories(kerf_hdf5 SYSTEM INTERFACE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(kerf_hdf5 INTERFACE ${HDF5_C_LIBRARIES})
target_compile_definitions(kerf_hdf5 INTERFACE ${HDF5_C_DEFINITIONS})
