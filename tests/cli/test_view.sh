#!/usr/bin/env bash
# A run you can look at: every run leaves final.h5 (+ .xdmf) and run.h5.xdmf, and `shear3d view` draws
# the final state, cut open at the axis and coloured by omega/Omega. On the tiny cell (tests/cli/tiny.toml,
# R_s = 4 d, seconds): the files exist and are complete XDMF; the picture has the asked size; in the
# 3-D rendering the cut face above the disk (the middle of the picture, lower half) is mostly grains
# turning with the disk (omega/Omega near 1: yellow) and the sides by the outer wall hold grains at
# rest (near 0: purple) - without the cut the middle would show the outer wall's resting grains, and
# without the colouring neither colour would appear. Bad input exits 2.
# Usage: test_view.sh path/to/shear3d path/to/experiments/cell.toml
set -u
bin=$1 spec=$2
here=$(dirname "${BASH_SOURCE[0]}")
source "$here/harness.sh"

run=(--quiet --preset "$here/tiny.toml" --set geometry.fill_height=0.5R_s --set protocol.average_time=3.0)
expect run 0 "$bin" run "$spec" --out "$tmp/r" "${run[@]}"
for f in run.h5 state.h5 final.h5 final.h5.xdmf run.h5.xdmf; do [ -s "$tmp/r/$f" ] && ok || bad "no $f"; done
contains final_xdmf "$tmp/r/final.h5.xdmf" 'final.h5:/particles/all/position/value'
contains field_xdmf "$tmp/r/run.h5.xdmf" 'TopologyType="2DRectMesh"'
contains field_ratio "$tmp/r/run.h5.xdmf" 'Name="omega_over_Omega"'
xmllint --noout "$tmp/r/final.h5.xdmf" "$tmp/r/run.h5.xdmf" && ok || bad "XDMF is not well-formed XML (xmllint: libxml2-utils)"

expect view 0 "$bin" view "$tmp/r" --width 640 --height 400
contains view_wrote "$tmp/out" "view.png"
read -r w h < <(python3 "$here/png_colours.py" "$tmp/r/view.png")
[ "$w x $h" = "640 x 400" ] && ok || bad "view.png is $w x $h, expected 640 x 400"
python3 "$here/png_colours.py" "$tmp/r/view.scene.png" --regions >"$tmp/regions" || bad "cannot read view.scene.png"
cat "$tmp/regions"
# region  mobile-grain pixels  yellow fraction  purple fraction
awk '$1 == "all" { exit !($2 > 5000 && $3 > 0.02 && $4 > 0.02) }' "$tmp/regions" && ok || bad "both omega/Omega ~ 1 and ~ 0 colours should appear"
awk '$1 == "axis_low" { y = $3; p = $4 } $1 ~ /^sides/ { sy = sy > $3 ? sy : $3; sp = (sp == "" || $4 < sp) ? $4 : sp }
     END { exit !(y > 0.1 && y > 4 * sy && sp > 0.25 && sp > 1.5 * p) }' "$tmp/regions" && ok ||
  bad "the cut face at the axis should turn with the disk (yellow) and the grains by the outer wall rest (purple)"

# A state file may be named directly; --out places the picture.
expect view_file 0 "$bin" view "$tmp/r/state.h5" --out "$tmp/state.png" --width 320 --height 200
[ -s "$tmp/state.png" ] && ok || bad "no state.png"

expect view_missing 2 "$bin" view "$tmp/nope"
contains view_missing_msg "$tmp/err" "no such run directory"
mkdir -p "$tmp/empty"
expect view_empty 2 "$bin" view "$tmp/empty"
contains view_empty_msg "$tmp/err" "no final.h5 or state.h5"
echo "not hdf5" >"$tmp/bad.h5"
expect view_unreadable 2 "$bin" view "$tmp/bad.h5"
contains view_unreadable_msg "$tmp/err" "cannot read the grains"
cp "$tmp/r/final.h5" "$tmp/empty/final.h5"
expect view_no_run_file 2 "$bin" view "$tmp/empty"
contains view_no_run_file_msg "$tmp/err" "run.h5: missing"
expect view_bad_size 2 "$bin" view "$tmp/r" --width 10
finish
