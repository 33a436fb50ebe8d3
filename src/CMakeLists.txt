# One static library per module; DEPENDS mirrors the module DAG of doc/architecture.md.
kerf_add_module(core
  SOURCES core/log.cpp core/box.cpp core/schema.cpp core/deck.cpp core/version.cpp core/loaded_libraries.cpp
  DEPENDS Eigen3::Eigen yaml-cpp)
target_compile_definitions(kerf_core PRIVATE
  KERF_VERSION="${PROJECT_VERSION}" KERF_GIT_DESCRIBE="${KERF_GIT_DESCRIBE}"
  KERF_BUILD_TYPE="${CMAKE_BUILD_TYPE}" KERF_CXX_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")

kerf_add_module(particles
  SOURCES particles/particle_store.cpp particles/history_records.cpp particles/integrator.cpp particles/pack.cpp
          particles/clump_shape.cpp particles/clump_motion.cpp
  DEPENDS kerf_core)

kerf_add_module(contact
  SOURCES contact/material.cpp contact/pair_coeffs.cpp contact/contact_models.cpp contact/bond_model.cpp
          contact/bond_forces.cpp
  DEPENDS kerf_particles)

kerf_add_module(parallel
  SOURCES parallel/comm.cpp parallel/owner_map.cpp parallel/partitioner.cpp parallel/halo.cpp
          parallel/decomposition.cpp
  DEPENDS kerf_particles MPI::MPI_CXX kerf_metis)

kerf_add_module(neighbor
  SOURCES neighbor/pair_list_builder.cpp
  DEPENDS kerf_particles)

kerf_add_module(geometry
  SOURCES geometry/surface.cpp geometry/surface_contacts.cpp geometry/servo_wall.cpp geometry/triangle_mesh.cpp
          geometry/stl_io.cpp geometry/tool_generators.cpp geometry/mesh_wear.cpp geometry/triangle_bvh.cpp
          geometry/grain_crushing.cpp
  DEPENDS kerf_contact)

kerf_add_module(io
  SOURCES io/checkpoint.cpp io/series_writer.cpp io/vtk_output.cpp io/run_info.cpp
  DEPENDS kerf_parallel kerf_hdf5 nlohmann_json::nlohmann_json ${VTK_LIBRARIES})

kerf_add_module(setup
  SOURCES setup/deck_schema.cpp setup/build_simulation.cpp setup/particle_input.cpp
          setup/sample_generator.cpp setup/fluid_setup.cpp setup/bond_setup.cpp setup/clump_setup.cpp
          setup/particle_hold.cpp
          setup/servo_setup.cpp
  DEPENDS kerf_geometry kerf_neighbor kerf_parallel kerf_io kerf_coupling)
vtk_module_autoinit(TARGETS kerf_io MODULES ${VTK_LIBRARIES})

# Pore pressure on a PETSc DMDA grid; knows nothing of particles.
kerf_add_module(fluid
  SOURCES fluid/pressure_grid.cpp
  DEPENDS kerf_core kerf_petsc MPI::MPI_CXX)

# Particles <-> pore-pressure grid: coarse-graining, drag closures, held forces.
kerf_add_module(coupling
  SOURCES coupling/oscillation_watch.cpp coupling/pore_coupling.cpp coupling/tool_cells.cpp
  DEPENDS kerf_particles kerf_fluid)
