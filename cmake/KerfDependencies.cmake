# Every third-party library kerf uses, found the way its Debian package installs it.
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)

# PETSc's vector reductions call whichever BLAS libblas.so.3 resolves to, and installing
# another package can switch that (Yade, a benchmark peer, makes it OpenBLAS). Another
# summation order changes a dot product in its last bit, and the DEM carries such a bit
# into another trajectory: the demo's mean force moved by 4%. kerf links Debian's
# reference BLAS and LAPACK by path (their folders join the executables' run path, which
# the loader searches before the system's folders), so that a result does not depend on
# what else the machine has installed. run.json names the BLAS a run loaded.
add_library(kerf_petsc INTERFACE)
target_link_libraries(kerf_petsc INTERFACE PkgConfig::PETSC)
find_library(KERF_REFERENCE_BLAS NAMES libblas.so.3
             PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/blas NO_DEFAULT_PATH)
find_library(KERF_REFERENCE_LAPACK NAMES liblapack.so.3
             PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/lapack NO_DEFAULT_PATH)
if(KERF_REFERENCE_BLAS AND KERF_REFERENCE_LAPACK)
  target_link_libraries(kerf_petsc INTERFACE -Wl,--push-state,--no-as-needed ${KERF_REFERENCE_BLAS}
                        ${KERF_REFERENCE_LAPACK} -Wl,--pop-state)
else()
  message(WARNING "Debian's reference BLAS/LAPACK (libblas3, liblapack3) not found: PETSc uses "
                  "whichever libblas.so.3 the system selects, and results may change with it")
endif()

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
