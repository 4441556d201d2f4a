# The code revision, regenerated on every build (written only when it changes).
add_custom_target(shear3d_revision_file
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/revision.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/core/write_revision.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/revision.cpp)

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
  scene/bottom_layer.cpp
  scene/cell_bottom.cpp
  scene/layer_clearance.cpp
  scene/random_bottom.cpp
  scene/insertion.cpp
  scene/packing.cpp
  scene/cell_run.cpp
)
target_include_directories(shear3d_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# -fno-math-errno: sqrt without the errno branch, so batched square roots vectorise (values unchanged).
target_compile_options(shear3d_physics PUBLIC -fno-math-errno -Wno-psabi PRIVATE ${SHEAR3D_SIMD_FLAGS} -Wall -Wextra -Wpedantic)

# Sharing a run among processes, transport-free: the bisection of space and grains as flat records.
add_library(shear3d_parallel STATIC parallel/bisection.cpp parallel/grain_records.cpp)
target_link_libraries(shear3d_parallel PUBLIC shear3d_physics)
target_compile_options(shear3d_parallel PRIVATE -Wall -Wextra -Wpedantic)

# MPI: the session and the domain decomposition over MPI_COMM_WORLD. The only code that includes mpi.h
# (PRIVATE: MPI's flags do not reach the users of its headers).
find_package(MPI REQUIRED COMPONENTS CXX)
add_library(shear3d_mpi STATIC mpi/mpi_session.cpp mpi/mpi_domain.cpp)
target_link_libraries(shear3d_mpi PUBLIC shear3d_parallel PRIVATE MPI::MPI_CXX)
target_compile_options(shear3d_mpi PRIVATE -Wall -Wextra)

# I/O: HDF5 run files and H5MD snapshots, and LAMMPS data files (text). The only code that includes
# hdf5.h or qpdf's headers (PDF metadata): both are PRIVATE, so their include directories do not reach
# users of the io headers.
add_library(shear3d_io STATIC
  io/h5_file.cpp
  io/atomic_file.cpp
  io/run_file.cpp
  io/snapshot_writer.cpp
  io/checkpoint.cpp
  io/lammps_data.cpp
  io/lammps_chunks.cpp
  io/text_file.cpp
  io/packing_attributes.cpp
  io/gnuplot.cpp
  io/png_text.cpp
  io/pdf_info.cpp
)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(QPDF REQUIRED IMPORTED_TARGET GLOBAL libqpdf)  # GLOBAL: tests/ read PDFs back with it
# qpdf 11 warns unless told which PointerHolder API its users expect; 4: none (it is not used here).
set_property(TARGET PkgConfig::QPDF APPEND PROPERTY INTERFACE_COMPILE_DEFINITIONS POINTERHOLDER_TRANSITION=4)
target_link_libraries(shear3d_io PUBLIC shear3d_physics shear3d_revision PRIVATE hdf5::hdf5 nlohmann_json::nlohmann_json PNG::PNG
                                 PkgConfig::QPDF)
target_compile_options(shear3d_io PRIVATE -Wall -Wextra -Wpedantic)

# Analysis: the fits and reductions of the figures. Numerics only (Eigen); no files, no specs.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Off-screen rendering (OSMesa): the only code that includes GL headers.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(shear3d_render STATIC render/offscreen_canvas.cpp render/band_map.cpp render/slice_view.cpp
                           render/cell_schematic.cpp)
target_include_directories(shear3d_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shear3d_render PRIVATE PkgConfig::OSMESA)
target_compile_options(shear3d_render PRIVATE -Wall -Wextra)

# Tables behind the figures (numbers only; writing and plotting them is io/'s).
add_library(shear3d_plot STATIC plot/table.cpp)
target_include_directories(shear3d_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(shear3d_plot PRIVATE -Wall -Wextra -Wpedantic)

add_library(shear3d_analysis STATIC analysis/least_squares.cpp analysis/profile_fits.cpp analysis/shear_band_theory.cpp
                                     analysis/ensemble.cpp analysis/onset_fit.cpp analysis/line_fit.cpp analysis/pareto.cpp)
target_include_directories(shear3d_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shear3d_analysis PRIVATE Eigen3::Eigen)
target_compile_options(shear3d_analysis PRIVATE -Wall -Wextra -Wpedantic)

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
target_include_directories(shear3d_revision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(shear3d_revision shear3d_revision_file)

# The accuracy study's judgement (deviations, verdicts against the tolerance, what refining buys): plain
# numbers, no JSON or files, so tests/unit/test_accuracy_judgement.cpp checks it directly.
add_library(shear3d_accuracy_judgement STATIC apps/accuracy/judgement.cpp)
target_include_directories(shear3d_accuracy_judgement PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shear3d_accuracy_judgement PRIVATE fmt::fmt)
target_compile_options(shear3d_accuracy_judgement PRIVATE -Wall -Wextra -Wpedantic)

# The command-line application: build/bin/shear3d.
add_executable(shear3d apps/shear3d.cpp apps/commands.cpp apps/progress.cpp apps/start_state.cpp apps/cost_estimate.cpp apps/bottom_command.cpp apps/import_lammps_command.cpp
                       apps/plan_command.cpp apps/plan_rules.cpp apps/accuracy_plan_command.cpp apps/accuracy_command.cpp
                       apps/accuracy/rows.cpp apps/accuracy/results.cpp apps/accuracy/knob_verdicts.cpp apps/accuracy/names.cpp
                       apps/accuracy/markdown.cpp apps/accuracy/plot.cpp apps/target_command.cpp apps/pooled_onset.cpp apps/figure_command.cpp apps/summary_command.cpp apps/analyze_command.cpp apps/report_command.cpp apps/regress_command.cpp apps/pool_command.cpp apps/hard_command.cpp
                       apps/figures/figure_context.cpp apps/figures/builders.cpp apps/figures/fig1.cpp
                       apps/figures/fig2.cpp apps/figures/fig3.cpp apps/figures/fig4.cpp apps/figures/fig5.cpp)
target_link_libraries(shear3d PRIVATE shear3d_accuracy_judgement shear3d_spec shear3d_hard shear3d_io shear3d_mpi shear3d_analysis shear3d_plot shear3d_render shear3d_revision CLI11::CLI11 fmt::fmt
                                      nlohmann_json::nlohmann_json)
target_compile_options(shear3d PRIVATE -Wall -Wextra)
target_compile_definitions(shear3d PRIVATE SHEAR3D_SIMD_NAME="${SHEAR3D_SIMD_RESOLVED}")
