#!/usr/bin/env bash
# scripts/install-deps on a machine without apt (PATH without dpkg-query and apt-get): it says so and exits
# 0, so `make test` goes on to CMake, which names what is missing; `make deps` succeeds the same way.
# With apt (fakes recording their calls, reporting nothing installed) it does call apt-get.
# Usage: test_install_deps.sh SOURCE_DIR
set -u
src=$1
. "$(dirname "$0")/harness.sh"

mkdir "$tmp/noapt" "$tmp/apt"
for p in bash env id grep cat; do
  [ -n "$(command -v $p)" ] && ln -s "$(command -v $p)" "$tmp/noapt/$p" && ln -s "$(command -v $p)" "$tmp/apt/$p"
done
make=$(command -v make)

PATH="$tmp/noapt" expect no_apt 0 bash "$src/scripts/install-deps"
contains no_apt_message "$tmp/out" "no apt: not installing; configure will say what is missing"
PATH="$tmp/noapt" expect make_deps_no_apt 0 "$make" --no-print-directory -C "$src" deps
contains make_deps_message "$tmp/out" "no apt: not installing"

# With apt: every package missing, so it runs apt-get (the fake fails: the script stops with its code).
printf '#!/bin/sh\necho "dpkg-query $*" >>"%s"\nexit 1\n' "$tmp/calls" >"$tmp/apt/dpkg-query"
printf '#!/bin/sh\necho "apt-get $*" >>"%s"\nexit 1\n' "$tmp/calls" >"$tmp/apt/apt-get"
printf '#!/bin/sh\nexec "$@"\n' >"$tmp/apt/sudo"  # not root: the script prefixes sudo
chmod +x "$tmp/apt/dpkg-query" "$tmp/apt/apt-get" "$tmp/apt/sudo"
PATH="$tmp/apt" expect with_apt 1 bash "$src/scripts/install-deps"
touch "$tmp/calls"
contains with_apt_calls_apt_get "$tmp/calls" "apt-get update"
finish
