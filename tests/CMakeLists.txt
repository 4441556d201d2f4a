shear3d_find_package(libgtest-dev GTest)  # SHEAR3D_BUILD_TESTS=OFF builds without
shear3d_find_package(libxml2-dev LibXml2)  # tests/unit/test_io_xdmf_sidecars.cpp parses the XDMF sidecars
include(GoogleTest)

# shear3d_add_test(NAME LABEL [WHOLE_UNDER_SANITIZERS] SOURCES... [LIBS ...]): one GoogleTest executable,
# its cases discovered into CTest with the given label (unit | physics | io | cli); COST orders the long
# ones first. WHOLE_UNDER_SANITIZERS: with SHEAR3D_SANITIZE, one CTest entry runs all its cases in one
# process, for cases that share an expensive fixture (built once per process).
function(shear3d_add_test name label)
  cmake_parse_arguments(T "WHOLE_UNDER_SANITIZERS" "COST" "SOURCES;LIBS" ${ARGN})
  if(NOT T_COST)
    set(T_COST 0)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE shear3d_physics ${T_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  if(T_WHOLE_UNDER_SANITIZERS AND SHEAR3D_SANITIZE)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS ${label} COST ${T_COST})
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} COST ${T_COST} DISCOVERY_TIMEOUT 60)
  endif()
  if(label MATCHES "^(unit|physics|hard|fuzz)$")
    set_property(GLOBAL APPEND PROPERTY SHEAR3D_SANITIZER_TESTS ${name})
  endif()
endfunction()

shear3d_add_test(test_hertz_collision physics SOURCES physics/test_hertz_collision.cpp)
shear3d_add_test(test_restitution physics SOURCES physics/test_restitution.cpp)
shear3d_add_test(test_sliding_friction physics SOURCES physics/test_sliding_friction.cpp)
shear3d_add_test(test_tangential_spring unit SOURCES unit/test_tangential_spring.cpp)
# shear3d_add_simd_tests(NAME SOURCE [ARGS...]): NAME at this build's instruction set, and NAME_sse2 and
# (on an avx512 build) NAME_avx2 at the narrower ones that builds for older CPUs run: the same source,
# instantiated at that instruction set in a binary linked with this build's library. ARGS go to NAME.
function(shear3d_add_simd_tests name source)
  shear3d_add_test(${name} unit ${ARGN} SOURCES ${source})
  target_compile_options(${name} PRIVATE ${SHEAR3D_SIMD_FLAGS})
  shear3d_add_test(${name}_sse2 unit SOURCES ${source})
  if(SHEAR3D_SIMD_RESOLVED STREQUAL "avx512")
    shear3d_add_test(${name}_avx2 unit SOURCES ${source})
    target_compile_options(${name}_avx2 PRIVATE ${SHEAR3D_SIMD_FLAGS_avx2})
  endif()
endfunction()
# The batched kernel. Under the sanitizers its cases run in one process, which builds the driven pack
# they share once (34 s there) instead of once a case.
shear3d_add_simd_tests(test_pair_kernel unit/test_pair_kernel.cpp WHOLE_UNDER_SANITIZERS COST 100)
# The record and mask moves of the passes in lanes.
shear3d_add_simd_tests(test_lane_records unit/test_lane_records.cpp)
shear3d_add_test(test_neighbor_list unit SOURCES unit/test_neighbor_list.cpp)
shear3d_add_test(test_velocity_verlet unit SOURCES unit/test_velocity_verlet.cpp)
shear3d_add_test(test_granular_gas physics SOURCES physics/test_granular_gas.cpp)

# The I/O layer, one concept a file (file primitives; run files; their raw layout; checkpoints; H5MD snapshots).
shear3d_add_test(test_io io SOURCES unit/test_io.cpp unit/test_io_run_file.cpp unit/test_io_run_file_layout.cpp unit/test_io_checkpoint.cpp
                                    unit/test_io_snapshots.cpp unit/test_io_xdmf_sidecars.cpp LIBS shear3d_io hdf5::hdf5 LibXml2::LibXml2)
shear3d_add_test(test_lammps_data io SOURCES unit/test_lammps_data.cpp LIBS shear3d_io)
shear3d_add_test(test_omega_binning unit SOURCES unit/test_omega_binning.cpp)
shear3d_add_test(test_blocking unit SOURCES unit/test_blocking.cpp)
shear3d_add_test(test_bottom_layer unit SOURCES unit/test_bottom_layer.cpp)
shear3d_add_test(test_rotating_bottom physics SOURCES physics/test_rotating_bottom.cpp)
shear3d_add_test(test_stability physics SOURCES physics/test_stability.cpp)
shear3d_add_test(test_energy_budget physics COST 3000 SOURCES physics/test_energy_budget.cpp)
# Its no-swallow case drives 300 tau at R_s = 10 d (~10 min): started first, so ctest -j overlaps the rest.
shear3d_add_test(test_random_bottom physics COST 5000 SOURCES physics/test_random_bottom.cpp)
# The cell spec's contract, one concept a file (basics; errors; consistency; overrides, presets; identity).
shear3d_add_test(test_cell_spec unit SOURCES unit/test_cell_spec.cpp unit/test_cell_spec_errors.cpp unit/test_cell_spec_consistency.cpp
                                              unit/test_cell_spec_overrides.cpp unit/test_cell_spec_identity.cpp LIBS shear3d_spec)
shear3d_add_test(test_initial_spec unit SOURCES unit/test_initial_spec.cpp LIBS shear3d_spec)
shear3d_add_test(test_packing unit SOURCES unit/test_packing.cpp)
shear3d_add_test(test_height_profile unit SOURCES unit/test_height_profile.cpp)
shear3d_add_test(test_lammps_chunks io SOURCES unit/test_lammps_chunks.cpp LIBS shear3d_io)
shear3d_add_test(test_bisection unit SOURCES unit/test_bisection.cpp LIBS shear3d_parallel)

add_test(NAME cli_contract COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:shear3d>
                                   ${PROJECT_SOURCE_DIR}/experiments/cell.toml)
set_tests_properties(cli_contract PROPERTIES LABELS cli TIMEOUT 300)
shear3d_add_test(test_restart unit SOURCES unit/test_restart.cpp LIBS shear3d_io)
shear3d_add_test(test_observables unit SOURCES unit/test_observables.cpp)
shear3d_add_test(test_steady_state unit SOURCES unit/test_steady_state.cpp LIBS shear3d_io shear3d_steady_check)

add_test(NAME batch_runner COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_batch.sh $<TARGET_FILE:shear3d>
                                   ${PROJECT_SOURCE_DIR}/experiments)
set_tests_properties(batch_runner PROPERTIES LABELS cli TIMEOUT 600)
add_test(NAME accuracy_study COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_accuracy.sh $<TARGET_FILE:shear3d>
                                     ${PROJECT_SOURCE_DIR}/experiments)
set_tests_properties(accuracy_study PROPERTIES LABELS cli TIMEOUT 600)
shear3d_add_test(test_study unit SOURCES unit/test_study.cpp LIBS shear3d_spec)
shear3d_add_test(test_figure_settings unit SOURCES unit/test_figure_settings.cpp LIBS shear3d_spec shear3d_figures)
shear3d_add_test(test_accuracy_spec unit SOURCES unit/test_accuracy_spec.cpp LIBS shear3d_spec)
shear3d_add_test(test_accuracy_judgement unit SOURCES unit/test_accuracy_judgement.cpp LIBS shear3d_accuracy_judgement)
add_test(NAME docs_every_key COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_docs.sh $<TARGET_FILE:shear3d>
                                     ${PROJECT_SOURCE_DIR}/experiments/README.md)
set_tests_properties(docs_every_key PROPERTIES LABELS cli)
# A run you can look at: final.h5 / run.h5 XDMF sidecars and `shear3d view`'s picture of the tiny cell.
add_test(NAME view_final_state COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_view.sh $<TARGET_FILE:shear3d>
         ${PROJECT_SOURCE_DIR}/experiments/cell.toml)
set_tests_properties(view_final_state PROPERTIES LABELS cli TIMEOUT 300)
# A run's time series, steady-state check, steady.png and run.log, through the binary on the tiny cell.
add_test(NAME observables_and_steady_state COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_observables.sh $<TARGET_FILE:shear3d>
         ${CMAKE_CURRENT_SOURCE_DIR}/cli/tiny.toml)
set_tests_properties(observables_and_steady_state PROPERTIES LABELS cli TIMEOUT 300)
# The folders' dependencies: engine/ knows nothing of figures/ or cli/; figures/ never reaches the simulator.
add_test(NAME layers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_layers.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layers PROPERTIES LABELS unit)
add_test(NAME smoke_preset COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_smoke_preset.sh $<TARGET_FILE:shear3d>
                                   ${PROJECT_SOURCE_DIR}/experiments)
set_tests_properties(smoke_preset PROPERTIES LABELS pipeline TIMEOUT 600)
# The long ones first, so ctest -j keeps both cores busy to the end.
set_tests_properties(smoke_preset batch_runner cli_contract accuracy_study PROPERTIES COST 1000)
# The hard cases (experiments/hard/*.toml), each a CTest test in its short form, label hard (make hard runs
# the long form through the binary and writes results/hard/HARD.md). A new case file needs a re-configure.
shear3d_add_test(test_hard_cases hard SOURCES physics/test_hard_cases.cpp LIBS shear3d_spec shear3d_hard)
target_compile_definitions(test_hard_cases PRIVATE SHEAR3D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/experiments/hard)
shear3d_add_test(test_hard_spec unit SOURCES unit/test_hard_spec.cpp LIBS shear3d_spec shear3d_hard)

shear3d_add_test(test_analysis unit SOURCES unit/test_analysis.cpp LIBS shear3d_analysis)
shear3d_add_test(test_least_squares unit SOURCES unit/test_least_squares.cpp LIBS shear3d_analysis)
shear3d_add_test(test_plot_io io SOURCES unit/test_plot_io.cpp LIBS shear3d_plot PkgConfig::QPDF)

# The domain decomposition under mpirun with 1 to 4 processes (oversubscribed on a 2-core machine). The
# environment lets Open MPI run as root (CI containers), over shared memory, with more processes than cores.
shear3d_find_package(libopenmpi-dev MPI COMPONENTS CXX)
# plm=isolated: one machine, no ssh needed.
set(SHEAR3D_MPI_TEST_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl=self,vader;OMPI_MCA_pml=ob1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_plm=isolated")
add_executable(test_mpi_domain mpi/test_domain.cpp)
target_link_libraries(test_mpi_domain PRIVATE shear3d_physics shear3d_mpi GTest::gtest)
target_include_directories(test_mpi_domain PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(test_mpi_domain PRIVATE -Wall -Wextra)
foreach(np 1 2 3 4)
  add_test(NAME mpi_domain_np${np} COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:test_mpi_domain>)
  set_tests_properties(mpi_domain_np${np} PROPERTIES LABELS mpi ENVIRONMENT "${SHEAR3D_MPI_TEST_ENV}" PROCESSORS 2 TIMEOUT 300)
endforeach()
add_test(NAME mpi_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_mpi_cli.sh $<TARGET_FILE:shear3d>
                              ${PROJECT_SOURCE_DIR}/experiments/cell.toml ${MPIEXEC_EXECUTABLE})
set_tests_properties(mpi_cli PROPERTIES LABELS mpi ENVIRONMENT "${SHEAR3D_MPI_TEST_ENV}" PROCESSORS 2 TIMEOUT 600)

# Fuzzed inputs (issue 15, item 4): spec files, --set values, LAMMPS data files and HDF5 checkpoints,
# mutated from the project's own inputs with a fixed seed. Every case is refused as located bad input or
# accepted and valid. SHEAR3D_FUZZ_CASES=N runs N cases per format (e.g. under sanitizers); default thousands.
function(shear3d_add_fuzz_test name)
  shear3d_add_test(${name} fuzz ${ARGN})
  target_compile_definitions(${name} PRIVATE SHEAR3D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()
shear3d_add_fuzz_test(test_fuzz_specs SOURCES fuzz/test_fuzz_cell_spec.cpp fuzz/test_fuzz_overrides.cpp
                      fuzz/test_fuzz_figure_spec.cpp fuzz/test_fuzz_accuracy_spec.cpp
                      LIBS shear3d_spec shear3d_figures nlohmann_json::nlohmann_json)
shear3d_add_fuzz_test(test_fuzz_lammps SOURCES fuzz/test_fuzz_lammps.cpp LIBS shear3d_io)
shear3d_add_fuzz_test(test_fuzz_checkpoint SOURCES fuzz/test_fuzz_checkpoint.cpp LIBS shear3d_io hdf5::hdf5)
# The same through the built binary: exit code 2, the file named, no output left behind.
shear3d_add_fuzz_test(test_fuzz_cli SOURCES fuzz/test_fuzz_cli.cpp LIBS shear3d_spec shear3d_io)
target_compile_definitions(test_fuzz_cli PRIVATE SHEAR3D_BIN="$<TARGET_FILE:shear3d>")
add_dependencies(test_fuzz_cli shear3d)

# What .ci/run builds with SHEAR3D_SANITIZE: the in-process tests of the labels it runs (not the
# application, not the tests that call the binary).
# Left out to keep CI under 30 minutes (each is minutes under the sanitizers; make test runs them all): the
# fuzz tests (the same outcomes under ASan + UBSan were checked when they were written), the pair kernel's
# and the lane records' other instruction sets (the same sources as test_pair_kernel and
# test_lane_records), and the random bottom's long runs.
get_property(sanitizer_tests GLOBAL PROPERTY SHEAR3D_SANITIZER_TESTS)
list(REMOVE_ITEM sanitizer_tests test_figure_settings test_fuzz_cli test_fuzz_specs test_fuzz_lammps test_fuzz_checkpoint
                                 test_pair_kernel_sse2 test_pair_kernel_avx2 test_lane_records_sse2 test_lane_records_avx2 test_random_bottom)
add_custom_target(sanitizer_tests DEPENDS ${sanitizer_tests})

# Conventions: --version, CITATION.cff, a bare `make` printing help, scripts/install-deps without apt.
add_test(NAME cli_version COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_version.sh $<TARGET_FILE:shear3d> ${PROJECT_SOURCE_DIR}
                                  ${PROJECT_BINARY_DIR}/engine/generated/revision.cpp)
add_test(NAME citation COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_citation.sh ${PROJECT_SOURCE_DIR})
add_test(NAME make_help COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_make_help.sh ${PROJECT_SOURCE_DIR})
add_test(NAME install_deps_no_apt COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_install_deps.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_version citation make_help install_deps_no_apt PROPERTIES LABELS cli)
# cmake --install and a project outside the tree using find_package(shear3d); configurations failing with
# the package to install.
add_test(NAME install_consumer COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME configure_missing_packages COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/test_configure_errors.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(install_consumer configure_missing_packages PROPERTIES LABELS install TIMEOUT 300)
