cmake_minimum_required(VERSION 3.25)
project(shear3d VERSION 0.1.0 LANGUAGES C CXX)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(shear3dDependencies)  # shear3d_find_package, shear3d_pkg_check; gnuplot checked first

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -O2 without -ffast-math: results must be bitwise reproducible and NaN checks must work;
# no fused multiply-adds either (clang and GNU modes would contract and change the bits). -DNDEBUG: the
# code has no assert() (tests check with GoogleTest), so it only turns off the libraries' own asserts.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
add_compile_options(-ffp-contract=off)
# Contacts are evaluated in batches (engine/core/lanes.hpp): 8 per instruction with AVX-512, 4 with
# AVX2, 2 with the SSE2 every x86-64 has. The bits are the same either way (lane-wise IEEE arithmetic,
# never fused: -ffp-contract=off), so "auto" builds for the widest the building machine can run. Set
# sse2 (or avx2) to build for other CPUs: the binary needs the instruction set it was built for, and
# shear3d says so at start-up on a CPU without it. Only the physics library (and what tests or times its
# kernel) gets these flags: the rest, Eigen's fits included, keeps the x86-64 baseline (Eigen refuses
# AVX-512 without FMA, and the fits then give the same bits whatever SHEAR3D_SIMD is).
set(SHEAR3D_SIMD "auto" CACHE STRING "contact batches: auto, avx512, avx2 or sse2")
set_property(CACHE SHEAR3D_SIMD PROPERTY STRINGS auto avx512 avx2 sse2)
set(SHEAR3D_SIMD_FLAGS_avx512 -mavx512f -mavx512vl)
set(SHEAR3D_SIMD_FLAGS_avx2 -mavx2)  # not -mfma
set(SHEAR3D_SIMD_FLAGS_sse2 "")
if(SHEAR3D_SIMD STREQUAL "auto")
  include(CheckCXXSourceRuns)
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx512f\") && __builtin_cpu_supports(\"avx512vl\") ? 0 : 1; }"
                        SHEAR3D_CPU_HAS_AVX512)
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }" SHEAR3D_CPU_HAS_AVX2)
  if(SHEAR3D_CPU_HAS_AVX512)
    set(SHEAR3D_SIMD_RESOLVED avx512)
  elseif(SHEAR3D_CPU_HAS_AVX2)
    set(SHEAR3D_SIMD_RESOLVED avx2)
  else()
    set(SHEAR3D_SIMD_RESOLVED sse2)
  endif()
elseif(SHEAR3D_SIMD MATCHES "^(avx512|avx2|sse2)$")
  set(SHEAR3D_SIMD_RESOLVED ${SHEAR3D_SIMD})
else()
  message(FATAL_ERROR "SHEAR3D_SIMD must be auto, avx512, avx2 or sse2 (got '${SHEAR3D_SIMD}')")
endif()
set(SHEAR3D_SIMD_FLAGS ${SHEAR3D_SIMD_FLAGS_${SHEAR3D_SIMD_RESOLVED}})
message(STATUS "shear3d contact batches: ${SHEAR3D_SIMD_RESOLVED}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# AddressSanitizer + UndefinedBehaviorSanitizer for every target (.ci/run builds build-asan with it and runs
# the unit, physics and short hard-case tests there). Any UB report stops the process (no recovery).
option(SHEAR3D_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(SHEAR3D_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
option(SHEAR3D_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SHEAR3D_BUILD_BENCH "Build the benchmarks" ON)

shear3d_find_package(libhdf5-dev HDF5 COMPONENTS C)
shear3d_find_package(libtomlplusplus-dev tomlplusplus 3)
shear3d_find_package(nlohmann-json3-dev nlohmann_json 3)
shear3d_find_package(libcli11-dev CLI11)
shear3d_find_package(libfmt-dev fmt)

add_subdirectory(engine)
add_subdirectory(figures)
add_subdirectory(cli)
if(SHEAR3D_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SHEAR3D_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
include(shear3dInstall)  # cmake --install: the binary, and the engine as find_package(shear3d)
