#!/usr/bin/env bash
# Every figure setting does what it says: on a study's finished runs (the smoke preset's: test_smoke_preset.sh
# calls this on its results, so the fits every setting acts on exist), each [analysis], [plot] and
# [paper] key of every figure (`shear3d keys --figures --json`) is set to its declared alternative value,
# the batch re-planned and that figure redrawn: its outputs (PNG, CSVs, fit JSON) must change, and no run
# may re-simulate; restoring the spec must give back the same bytes (drawing is deterministic). An unknown
# key, and a value of the wrong kind, are refused by `shear3d plan` with exit 2 and file:line:col.
# Usage: test_figure_settings.sh path/to/shear3d path/to/experiments PRESET RESULTS (RESULTS: that preset's
# finished batch; its figures are redrawn and left as they were)
set -u
bin=$1 src=$2 preset=$3 R=$4
. "$(dirname "${BASH_SOURCE[0]}")/harness.sh"
exp="$tmp/experiments"
cp -r "$src" "$exp"
plan() { "$bin" plan "$exp" --preset "$preset" --results "$R"; }
draw() { make --no-print-directory -k -f "$R/plan.mk" SHEAR3D="$bin" "$@"; }
digest() {  # the figure's drawn outputs (the PDF carries a creation date; the PNG, CSVs and JSON do not)
  cat "$R/$1".png "$R/$1"*.csv $( [ -f "$R/$1_fit.json" ] && echo "$R/$1_fit.json" ) | sha256sum | cut -c1-16
}
# set_key FILE SECTION KEY VALUE: the spec with SECTION.KEY = VALUE (replaced, or added to the section)
set_key() {
  python3 - "$@" <<'PY'
import re, sys
path, section, key, value = sys.argv[1:5]
lines = open(path).read().split('\n')
out, current, done = [], None, False
for line in lines:
    m = re.match(r'^\[([^\]]+)\]\s*$', line)
    if m:
        if current == section and not done: out.append(f'{key} = {value}'); done = True
        current = m.group(1)
    elif current == section and re.match(rf'^{re.escape(key)}\s*=', line):
        if not done: out.append(f'{key} = {value}'); done = True
        continue
    out.append(line)
if not done:
    if current != section: out.append(f'[{section}]')
    out.append(f'{key} = {value}')
open(path, 'w').write('\n'.join(out) + '\n')
PY
}

expect plan 0 plan
expect make_all 0 draw all
"$bin" keys --figures --json >"$tmp/keys.json"
python3 -c '
import json, sys
for k in json.load(open(sys.argv[1])):
    print(k["figure"], k["section"], k["key"], json.dumps(k["alternative"]))' "$tmp/keys.json" >"$tmp/keys.txt"
n=$(wc -l <"$tmp/keys.txt")
[ "$n" -ge 20 ] && ok || bad "keys: only $n figure settings listed"
runs_before=$(ls -l --time-style=+%s "$R"/runs/*/run.h5 | md5sum)
while read -r fig section key value; do
  spec="$exp/$fig.toml"
  cp "$spec" "$tmp/spec.bak"
  base=$(digest "$fig")
  set_key "$spec" "$section" "$key" "$value"
  if ! plan >"$tmp/out" 2>&1; then bad "$fig $section.$key = $value: plan refused it"; cat "$tmp/out"; cp "$tmp/spec.bak" "$spec"; continue; fi
  draw "$fig" >"$tmp/out" 2>&1 || { bad "$fig $section.$key = $value: drawing failed"; cat "$tmp/out"; }
  changed=$(digest "$fig")
  [ "$changed" != "$base" ] && ok || bad "$fig $section.$key = $value: the drawn outputs did not change"
  cp "$tmp/spec.bak" "$spec"
  plan >/dev/null 2>&1 && draw "$fig" >/dev/null 2>&1
  [ "$(digest "$fig")" = "$base" ] && ok || bad "$fig $section.$key: restoring the spec did not restore the same outputs"
done <"$tmp/keys.txt"
[ "$(ls -l --time-style=+%s "$R"/runs/*/run.h5 | md5sum)" = "$runs_before" ] && ok || bad "settings: a run was re-simulated"

# An unknown key and a wrong kind: exit 2, located.
cp "$exp/fig2.toml" "$tmp/spec.bak"
set_key "$exp/fig2.toml" plot log_z true
line=$(grep -n '^log_z' "$exp/fig2.toml" | cut -d: -f1)
expect unknown_key 2 plan
contains unknown_key_located "$tmp/err" "fig2.toml:$line:1: unknown key 'log_z' in [plot]"
cp "$tmp/spec.bak" "$exp/fig2.toml"
cp "$exp/fig3.toml" "$tmp/spec.bak"
set_key "$exp/fig3.toml" plot contours '"yes"'
line=$(grep -n '^contours' "$exp/fig3.toml" | cut -d: -f1)
expect wrong_kind 2 plan
contains wrong_kind_located "$tmp/err" "fig3.toml:$line:12: plot.contours: expected true or false"
cp "$tmp/spec.bak" "$exp/fig3.toml"
expect replan_restored 0 plan
finish
