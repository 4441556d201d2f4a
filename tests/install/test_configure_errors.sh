#!/usr/bin/env bash
# Configuration stops at once, naming the Debian package to install, when a dependency is missing:
# gnuplot (SHEAR3D_GNUPLOT pointing nowhere), OSMesa (pkg-config finding no .pc files) and GoogleTest
# (find_package disabled); without Google Benchmark it goes on, saying the micro-benchmarks are skipped.
# Usage: test_configure_errors.sh SOURCE_DIR
set -u
src=$1
. "$(dirname "$0")/../cli/harness.sh"
configure() {  # configure NAME CMAKE-ARGS...: configure a scratch build dir, expecting it to fail
  local name=$1; shift
  local t0=$(date +%s)
  expect "$name" 1 cmake -S "$src" -B "$tmp/$name" -G Ninja "$@"
  cat "$tmp/out" "$tmp/err" >"$tmp/$name.log"
  echo "$name: failed configuration in $(( $(date +%s) - t0 )) s"
}
configure no_gnuplot -DSHEAR3D_GNUPLOT=/nonexistent/gnuplot
contains no_gnuplot_package "$tmp/no_gnuplot.log" "gnuplot-nox"
mkdir "$tmp/no_pc"
PKG_CONFIG_LIBDIR="$tmp/no_pc" configure no_osmesa
contains no_osmesa_package "$tmp/no_osmesa.log" "libosmesa6-dev"
configure no_gtest -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON
contains no_gtest_package "$tmp/no_gtest.log" "libgtest-dev"
contains no_benchmark_skipped "$tmp/no_gtest.log" "micro-benchmarks are not built (Debian package libbenchmark-dev)"
finish
