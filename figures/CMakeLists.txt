# The figure pipeline: analysis (fits, theory), rendering (OSMesa), plotting (gnuplot), one unit per
# figure, the claims report and the regression. It reads runs through engine/io's run-file reader
# (shear3d_files) and never links the simulator (tests/cli/test_layers.sh checks the includes).

# Analysis: the fits and reductions of the figures. Numerics only (Eigen); no files, no specs.
shear3d_find_package(libeigen3-dev Eigen3 3.4 NO_MODULE)
add_library(shear3d_analysis STATIC analysis/least_squares.cpp analysis/profile_fits.cpp analysis/shear_band_theory.cpp
                                     analysis/ensemble.cpp analysis/onset_fit.cpp analysis/line_fit.cpp analysis/pareto.cpp
                                     analysis/steady_state.cpp)
target_include_directories(shear3d_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shear3d_analysis PRIVATE Eigen3::Eigen)
target_compile_options(shear3d_analysis PRIVATE -Wall -Wextra -Wpedantic)

# Off-screen rendering (OSMesa): the only code that includes GL headers.
shear3d_pkg_check(libosmesa6-dev OSMESA osmesa IMPORTED_TARGET)
# The steady-state check of a run's series (no drawing): its own library, so its tests need not build the
# figure pipeline (under the sanitizers, .ci/run).
add_library(shear3d_steady_check STATIC steady/steady_check.cpp)
target_include_directories(shear3d_steady_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shear3d_steady_check PUBLIC shear3d_analysis shear3d_files)
target_compile_options(shear3d_steady_check PRIVATE -Wall -Wextra -Wpedantic)

add_library(shear3d_render STATIC render/offscreen_canvas.cpp render/band_map.cpp render/slice_view.cpp
                           render/cell_schematic.cpp render/grain_scene.cpp)
target_include_directories(shear3d_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shear3d_render PRIVATE PkgConfig::OSMESA)
target_compile_options(shear3d_render PRIVATE -Wall -Wextra)

# Plotting: tables (CSV), running gnuplot (the only code that starts it), PNG text chunks and PDF
# document information (libqpdf: the only code that includes its headers, PRIVATE).
shear3d_find_package(libpng-dev PNG)
shear3d_pkg_check(libqpdf-dev QPDF libqpdf IMPORTED_TARGET GLOBAL)  # GLOBAL: tests/ read PDFs back with it
# qpdf 11 warns unless told which PointerHolder API its users expect; 4: none (it is not used here).
set_property(TARGET PkgConfig::QPDF APPEND PROPERTY INTERFACE_COMPILE_DEFINITIONS POINTERHOLDER_TRANSITION=4)
file(GLOB_RECURSE SHEAR3D_GNUPLOT_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.gp)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/gnuplot_scripts.cpp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/gnuplot_scripts.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/plot/embed_scripts.cmake
  DEPENDS ${SHEAR3D_GNUPLOT_SCRIPTS} ${CMAKE_CURRENT_SOURCE_DIR}/plot/embed_scripts.cmake)
add_library(shear3d_plot STATIC plot/table.cpp plot/gnuplot.cpp plot/gnuplot_variables.cpp plot/png_text.cpp plot/pdf_info.cpp
                                ${CMAKE_CURRENT_BINARY_DIR}/generated/gnuplot_scripts.cpp)
target_include_directories(shear3d_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shear3d_plot PUBLIC shear3d_files PRIVATE PNG::PNG PkgConfig::QPDF)
target_compile_options(shear3d_plot PRIVATE -Wall -Wextra -Wpedantic)

# The figures (one folder each), what they share (pipeline/), the claims report and the regression.
add_library(shear3d_figures STATIC
  pipeline/figure_context.cpp pipeline/registry.cpp pipeline/pooled_onset.cpp
  fig1/fig1.cpp fig2/fig2.cpp fig3/fig3.cpp fig4/fig4.cpp fig5/fig5.cpp
  report/claims_report.cpp report/steady_runs.cpp regression/regression.cpp view/state_view.cpp steady/steady_plot.cpp)
target_include_directories(shear3d_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shear3d_figures PUBLIC shear3d_analysis shear3d_steady_check shear3d_render shear3d_plot shear3d_files shear3d_revision
                                              nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
target_compile_options(shear3d_figures PRIVATE -Wall -Wextra)
