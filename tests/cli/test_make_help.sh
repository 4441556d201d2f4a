#!/usr/bin/env bash
# A bare `make` and `make help` print the help and do nothing else: exit 0, no apt-get, dpkg-query, cmake
# or ctest started (a PATH shim records any call), no set-up step in `make -n`;
# the help names every .PHONY target of Makefile.repro, every ?= variable and every experiments/presets/*.toml.
# Usage: test_make_help.sh SOURCE_DIR
set -u
src=$1
. "$(dirname "$0")/harness.sh"

mkdir "$tmp/shim"
for p in apt-get dpkg-query cmake ctest sudo; do
  printf '#!/bin/sh\necho "%s $*" >>"%s"\nexit 1\n' "$p" "$tmp/calls" >"$tmp/shim/$p"
  chmod +x "$tmp/shim/$p"
done
for goal in "" help; do
  PATH="$tmp/shim:$PATH" expect "make $goal" 0 make --no-print-directory -C "$src" $goal
  cp "$tmp/out" "$tmp/help$goal"
  if [ -s "$tmp/calls" ]; then bad "make $goal ran: $(cat "$tmp/calls")"; else ok; fi
done
if cmp -s "$tmp/help" "$tmp/helphelp"; then ok; else bad "make and make help differ"; fi

# make -n: no set-up step among the commands it would run.
make --no-print-directory -n -C "$src" >"$tmp/dry"
if grep -v '^echo ' "$tmp/dry" | grep -E 'install-deps|apt-get|cmake|ctest'; then bad "make -n would set up (above)"; else ok; fi

# The .PHONY targets as make expands them ($(FIGURES) included).
phony=$(make --no-print-directory -pq -C "$src" help 2>/dev/null | sed -n 's/^\.PHONY: //p')
[ -n "$phony" ] && ok || bad "no .PHONY targets read from make -p"
for t in $phony; do grep -qE "(^|[ /])$t( |$)" "$tmp/help" && ok || bad "target $t not in make help"; done
for v in $(sed -n 's/^\([A-Z_]*\) ?=.*/\1/p' "$src/Makefile.repro"); do contains "variable $v" "$tmp/help" "$v="; done
n=0
for f in "$src"/experiments/presets/*.toml; do
  grep -qE "^  $(basename "$f" .toml) " "$tmp/help" && ok || bad "preset $(basename "$f" .toml) not in make help"
  n=$((n + 1))
done
[ "$n" -gt 0 ] && ok || bad "no presets found"
finish
