# Every dependency with the Debian 12 package that provides it (scripts/install-deps installs them all):
# a missing one stops the configuration at once, naming the package to install.

# shear3d_find_package(DEBIAN_PACKAGE NAME [find_package arguments...])
macro(shear3d_find_package debian_package name)
  find_package(${name} ${ARGN} QUIET)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR "shear3d needs ${name}: install the Debian package ${debian_package} "
                        "(scripts/install-deps installs every package shear3d needs)")
  endif()
endmacro()

# shear3d_pkg_check(DEBIAN_PACKAGE PREFIX MODULE [pkg_check_modules options...])
macro(shear3d_pkg_check debian_package prefix module)
  find_package(PkgConfig QUIET)
  if(NOT PKG_CONFIG_FOUND)
    message(FATAL_ERROR "shear3d needs pkg-config: install the Debian package pkg-config")
  endif()
  pkg_check_modules(${prefix} QUIET ${ARGN} ${module})
  if(NOT ${prefix}_FOUND)
    message(FATAL_ERROR "shear3d needs ${module} (pkg-config): install the Debian package ${debian_package} "
                        "(scripts/install-deps installs every package shear3d needs)")
  endif()
endmacro()

# gnuplot draws the figures at run time (figures/plot/gnuplot.cpp runs `gnuplot` from PATH); checked here
# so that a machine without it fails now rather than after a batch of runs. It must start.
find_program(SHEAR3D_GNUPLOT gnuplot DOC "gnuplot, checked at configure time (the binary runs gnuplot from PATH)")
if(SHEAR3D_GNUPLOT AND EXISTS "${SHEAR3D_GNUPLOT}")
  execute_process(COMMAND "${SHEAR3D_GNUPLOT}" --version RESULT_VARIABLE shear3d_gnuplot_rc
                  OUTPUT_VARIABLE shear3d_gnuplot_version OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
if(NOT SHEAR3D_GNUPLOT OR NOT EXISTS "${SHEAR3D_GNUPLOT}" OR NOT shear3d_gnuplot_rc EQUAL 0)
  message(FATAL_ERROR "shear3d needs gnuplot (SHEAR3D_GNUPLOT='${SHEAR3D_GNUPLOT}' does not run): install the "
                      "Debian package gnuplot-nox (scripts/install-deps installs every package shear3d needs)")
endif()
message(STATUS "gnuplot: ${SHEAR3D_GNUPLOT} (${shear3d_gnuplot_version})")
