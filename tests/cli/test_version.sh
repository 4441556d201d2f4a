#!/usr/bin/env bash
# shear3d --version: exit 0, the version of project() in CMakeLists.txt and the code revision this build
# recorded (git describe, in the generated revision.cpp).
# Usage: test_version.sh path/to/shear3d SOURCE_DIR path/to/generated/revision.cpp
set -u
bin=$1 src=$2 revision_cpp=$3
. "$(dirname "$0")/harness.sh"
version=$(sed -n 's/^project(shear3d VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
revision=$(sed -n 's/.*code_revision() { return "\([^"]*\)".*/\1/p' "$revision_cpp")
[ -n "$version" ] && [ -n "$revision" ] && ok || bad "no version ('$version') or revision ('$revision') read"
expect version 0 "$bin" --version
contains version_line "$tmp/out" "shear3d $version (revision $revision)"
finish
