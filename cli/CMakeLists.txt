# The command-line application, build/bin/shear3d: one file per command; it joins the engine (specs,
# runs, hard cases, MPI) and the figure pipeline (figures/).

# The accuracy study's judgement (deviations, verdicts against the tolerance, what refining buys): plain
# numbers, no JSON or files, so tests/unit/test_accuracy_judgement.cpp checks it directly.
add_library(shear3d_accuracy_judgement STATIC accuracy/judgement.cpp)
target_include_directories(shear3d_accuracy_judgement PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shear3d_accuracy_judgement PRIVATE fmt::fmt)
target_compile_options(shear3d_accuracy_judgement PRIVATE -Wall -Wextra -Wpedantic)

add_executable(shear3d run_log.cpp shear3d.cpp commands.cpp progress.cpp start_state.cpp cost_estimate.cpp bottom_command.cpp
                       import_lammps_command.cpp plan_command.cpp plan_rules.cpp accuracy_plan_command.cpp accuracy_command.cpp
                       accuracy/rows.cpp accuracy/results.cpp accuracy/knob_verdicts.cpp accuracy/names.cpp
                       accuracy/markdown.cpp accuracy/plot.cpp target_command.cpp figure_command.cpp summary_command.cpp
                       analyze_command.cpp eta_command.cpp pool_command.cpp hard_command.cpp view_command.cpp)
target_include_directories(shear3d PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(shear3d PRIVATE shear3d_accuracy_judgement shear3d_spec shear3d_hard shear3d_io shear3d_mpi shear3d_figures
                                      shear3d_revision CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(shear3d PRIVATE -Wall -Wextra)
target_compile_definitions(shear3d PRIVATE SHEAR3D_SIMD_NAME="${SHEAR3D_SIMD_RESOLVED}" SHEAR3D_VERSION="${PROJECT_VERSION}")
