# The code revision, regenerated on every build (written only when it changes).
add_custom_target(shear3d_revision_file
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/revision.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/core/write_revision.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/revision.cpp)

# Where the headers are, here and installed (cmake/shear3dInstall.cmake): #include "sim/simulation.hpp".
set(SHEAR3D_ENGINE_INCLUDE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/shear3d>)

# Physics: particles, contact laws, neighbour lists, integration, the step loop. No I/O, no specs.
add_library(shear3d_physics STATIC
  particles/particle_store.cpp
  neighbor/cell_grid.cpp
  neighbor/neighbor_list.cpp
  integrate/velocity_verlet.cpp
  integrate/rotating_drive.cpp
  sim/force_registry.cpp
  sim/stability_guard.cpp
  sim/energy_budget.cpp
  sim/simulation.cpp
  measure/block_average.cpp
  measure/blocking.cpp
  measure/height_profile.cpp
  measure/omega_field.cpp
  measure/observables.cpp
  scene/bottom_layer.cpp
  scene/cell_bottom.cpp
  scene/layer_clearance.cpp
  scene/random_bottom.cpp
  scene/insertion.cpp
  scene/packing.cpp
  scene/cell_run.cpp
)
target_include_directories(shear3d_physics PUBLIC ${SHEAR3D_ENGINE_INCLUDE})
# -fno-math-errno: sqrt without the errno branch, so batched square roots vectorise (values unchanged).
target_compile_options(shear3d_physics PUBLIC -fno-math-errno -Wno-psabi PRIVATE ${SHEAR3D_SIMD_FLAGS} -Wall -Wextra -Wpedantic)

# Sharing a run among processes, transport-free: the bisection of space and grains as flat records.
add_library(shear3d_parallel STATIC parallel/bisection.cpp parallel/grain_records.cpp)
target_link_libraries(shear3d_parallel PUBLIC shear3d_physics)
target_compile_options(shear3d_parallel PRIVATE -Wall -Wextra -Wpedantic)

# MPI: the session and the domain decomposition over MPI_COMM_WORLD. The only code that includes mpi.h
# (PRIVATE: MPI's flags do not reach the users of its headers).
shear3d_find_package(libopenmpi-dev MPI COMPONENTS CXX)
add_library(shear3d_mpi STATIC mpi/mpi_session.cpp mpi/mpi_domain.cpp)
target_link_libraries(shear3d_mpi PUBLIC shear3d_parallel PRIVATE MPI::MPI_CXX)
target_compile_options(shear3d_mpi PRIVATE -Wall -Wextra)

# Files: atomic writes, text, HDF5, and reading run files and checkpoints' grains back as plain numbers.
# Links nothing of the simulator: the figure pipeline (figures/) reads runs through it alone. HDF5 is
# PRIVATE (the only code that includes hdf5.h is here and in shear3d_io).
add_library(shear3d_files STATIC
  io/h5_file.cpp
  io/atomic_file.cpp
  io/text_file.cpp
  io/packing_attributes.cpp
  io/run_file_reader.cpp
  io/checkpoint_grains.cpp
  io/observables_file.cpp
  io/h5md_root.cpp
  io/grain_frame.cpp
  io/field_xdmf.cpp
)
target_include_directories(shear3d_files PUBLIC ${SHEAR3D_ENGINE_INCLUDE})
target_link_libraries(shear3d_files PRIVATE hdf5::hdf5)
target_compile_options(shear3d_files PRIVATE -Wall -Wextra -Wpedantic)

# I/O of the simulator's state: run files (writing), H5MD snapshots, checkpoints, LAMMPS data files.
add_library(shear3d_io STATIC
  io/run_file.cpp
  io/snapshot_writer.cpp
  io/checkpoint.cpp
  io/lammps_data.cpp
  io/lammps_chunks.cpp
)
target_link_libraries(shear3d_io PUBLIC shear3d_physics shear3d_files shear3d_revision PRIVATE hdf5::hdf5 nlohmann_json::nlohmann_json)
target_compile_options(shear3d_io PRIVATE -Wall -Wextra -Wpedantic)

# Spec parsing: the only library that includes the TOML parser.
add_library(shear3d_spec STATIC spec/toml_support.cpp spec/cell_keys.cpp spec/cell_layers.cpp spec/cell_consistency.cpp
            spec/cell_identity.cpp spec/cell_spec.cpp spec/figure_spec.cpp spec/study.cpp
                                 spec/accuracy_spec.cpp spec/hard_spec.cpp)
target_link_libraries(shear3d_spec PUBLIC shear3d_physics PRIVATE tomlplusplus::tomlplusplus)
target_compile_options(shear3d_spec PRIVATE -Wall -Wextra)

# Hard cases: the scenarios of experiments/hard/*.toml (physics; the NaN-injection one checks a
# checkpoint on disk, hence io).
add_library(shear3d_hard STATIC hard/hard_case.cpp hard/scene_tools.cpp hard/split_cases.cpp hard/pack_cases.cpp
                                hard/driven_cell_cases.cpp hard/time_step_cases.cpp hard/impact_cases.cpp
                                hard/axis_cases.cpp hard/injection_cases.cpp)
target_link_libraries(shear3d_hard PUBLIC shear3d_physics PRIVATE shear3d_io)
target_compile_options(shear3d_hard PRIVATE -Wall -Wextra)

# The code revision as a tiny library, so only it recompiles when the revision changes.
add_library(shear3d_revision STATIC ${CMAKE_CURRENT_BINARY_DIR}/generated/revision.cpp)
target_include_directories(shear3d_revision PUBLIC ${SHEAR3D_ENGINE_INCLUDE})
add_dependencies(shear3d_revision shear3d_revision_file)

