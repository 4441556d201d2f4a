#!/usr/bin/env bash
# cmake --install into a scratch prefix, then a project outside the tree (consumer/) finds the engine with
# find_package(shear3d), links shear3d::engine, compiles every installed header, builds and runs: a free
# fall and a Hertz collision against their closed forms. Checks the installed files, that nothing of the
# source tree is on the consumer's command lines, and the installed binary's --version.
# Usage: test_install.sh BUILD_DIR SOURCE_DIR
set -u
build=$1 src=$2
. "$src/tests/cli/harness.sh"
start=$(date +%s)
prefix=$tmp/prefix
version=$(sed -n 's/^project(shear3d VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")

expect install 0 cmake --install "$build" --prefix "$prefix"
for f in bin/shear3d include/shear3d/sim/simulation.hpp include/shear3d/core/revision.hpp \
         lib/cmake/shear3d/shear3dConfig.cmake lib/cmake/shear3d/shear3dConfigVersion.cmake \
         lib/cmake/shear3d/shear3dTargets.cmake lib/libshear3d_physics.a; do
  [ -f "$prefix/$f" ] && ok || bad "not installed: $f"
done
expect installed_version 0 "$prefix/bin/shear3d" --version
contains installed_version_line "$tmp/out" "shear3d $version (revision "

# Every installed header, each compiled on its own include path: the layout and the engine's
# interface (include directories, HDF5, toml++, JSON) are complete.
( cd "$prefix/include/shear3d" && find . -name '*.hpp' | sort | sed 's|^\./\(.*\)|#include "\1"|' ) >"$tmp/all_headers.cpp"
[ "$(wc -l <"$tmp/all_headers.cpp")" -gt 50 ] && ok || bad "few headers installed: $(wc -l <"$tmp/all_headers.cpp")"
expect consumer_configure 0 cmake -S "$src/tests/install/consumer" -B "$tmp/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCONSUMER_EXTRA_SOURCES="$tmp/all_headers.cpp"
expect consumer_build 0 cmake --build "$tmp/consumer"
grep -q all_headers.cpp "$tmp/consumer/build.ninja" && ok || bad "the headers' source was not compiled"
if grep -q -- "$src/engine" "$tmp/consumer/build.ninja"; then bad "the consumer's build uses the source tree's engine/"; else ok; fi
expect consumer_run 0 "$tmp/consumer/consumer"
cat "$tmp/out"
contains consumer_revision "$tmp/out" "revision $("$prefix/bin/shear3d" --version | sed -n 's/.*(revision \(.*\))/\1/p')"
awk '/^free_fall/ { found = 1; if ($9 > 1e-11) { print "FAIL free fall: |z - exact| = " $9; exit 1 } }
     /^hertz/ { hertz = 1; if ($7 > 0.01) { print "FAIL hertz: relative error " $7; exit 1 }
                if ($9 < 0.9999 || $9 > 1.0001) { print "FAIL hertz: parted at " $9 ", not v0 = 1"; exit 1 } }
     END { if (!found || !hertz) { print "FAIL: a result line is missing"; exit 1 } }' "$tmp/out" && ok || bad "consumer's numbers"
echo "install test: $(( $(date +%s) - start )) s"
finish
