#!/usr/bin/env bash
# experiments/README.md documents every spec key: its key list is exactly `shear3d keys`, its figure
# settings exactly `shear3d keys --figures`.
# Usage: test_docs.sh path/to/shear3d path/to/experiments/README.md
set -u
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$1" keys >"$tmp/keys"
awk '/^## Every key/{on=1} on && /^```$/{n++; next} on && n==1' "$2" >"$tmp/readme"
"$1" keys --figures >"$tmp/figure_keys"
awk '/^## Every figure setting/{on=1} on && /^```$/{n++; next} on && n==1' "$2" >"$tmp/figure_readme"
rc=0
if cmp -s "$tmp/keys" "$tmp/readme"; then echo "README key list matches shear3d keys"; else
  echo "experiments/README.md's key list differs from 'shear3d keys' (regenerate it):"
  diff "$tmp/readme" "$tmp/keys"
  rc=1
fi
if cmp -s "$tmp/figure_keys" "$tmp/figure_readme"; then echo "README figure settings match shear3d keys --figures"; else
  echo "experiments/README.md's figure settings differ from 'shear3d keys --figures' (regenerate them):"
  diff "$tmp/figure_readme" "$tmp/figure_keys"
  rc=1
fi
exit $rc
