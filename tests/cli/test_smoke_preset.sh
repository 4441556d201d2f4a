#!/usr/bin/env bash
# The smoke preset end to end, as CI runs it: plan, then every run and figure manifest of
# experiments/presets/smoke.toml through the generated makefile; every run must finish and every figure
# gather its runs with their analysis, every height be pooled over its realisations, every claim carry
# an ensemble value, standard error and n >= 3 (or say it had nothing to judge), every figure CSV carry mean, standard error, n and
# within-run error columns, the report be written, and the figures match the committed reference
# (figures/reference/smoke). Usage: test_smoke_preset.sh path/to/shear3d path/to/experiments
set -euo pipefail
bin=$1 exp=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
start=$(date +%s)
"$bin" plan "$exp" --preset smoke --results "$tmp/smoke"
make --no-print-directory -k -j 2 -f "$tmp/smoke/plan.mk" SHEAR3D="$bin" all >"$tmp/log" 2>&1 || { tail -40 "$tmp/log"; exit 1; }
"$bin" summary "$tmp/smoke/plan.json" --since "$start" | tee "$tmp/summary"
grep -q "15 runs done, 0 reused, 0 failed, 0 missing" "$tmp/summary"
for f in fig1 fig2 fig3 fig4 fig5; do grep -q '"R_c_over_Rs"' "$tmp/smoke/$f/runs.json"; done
for f in fig1 fig2 fig4 fig5; do  # drawn, with their numbers
  [ -s "$tmp/smoke/$f.png" ] && [ -s "$tmp/smoke/$f.pdf" ] || { echo "no $f.png / $f.pdf"; exit 1; }
  ls "$tmp/smoke/$f"*.csv >/dev/null 2>&1 || { echo "no CSV for $f"; exit 1; }
done
grep -q '"claims"' "$tmp/smoke/summary.json" && grep -q "claims hold on the ensemble at this preset" "$tmp/smoke/REPORT.md" || { echo "no claims report"; exit 1; }
python3 - "$tmp/smoke" <<'PY' || { echo "the claims or the CSVs lack ensemble numbers"; exit 1; }
import glob, json, os, sys
R = sys.argv[1]
s = json.load(open(f"{R}/summary.json"))
# A claim about the heights below (or above) the study's own H* has nothing to judge when no height lies
# there (the smoke cell's H* scatters from 0.08 to 0.53 R_s between study seeds): it must say so ("no run",
# "no fit") and not hold. Every other claim carries an ensemble value, standard error and n >= 3.
judged = 0
for c in s["claims"]:
    ok = isinstance(c.get("value"), (int, float)) and isinstance(c.get("standard_error"), (int, float)) and c.get("n", 0) >= 3
    unjudgeable = c.get("value") is None and c.get("ours") in ("no run", "no fit") and not c.get("holds")
    assert ok or unjudgeable, f"claim without an ensemble value, standard error and n >= 3: {c}"
    judged += ok
assert judged >= 4, f"only {judged} of {len(s['claims'])} claims judged"
for csv in sorted(glob.glob(f"{R}/fig*.csv")):
    if csv.endswith("_theory.csv"):
        continue  # theory curves: no realisations
    header = next(l for l in open(csv) if not l.startswith("#")).strip().split(",")
    for suffix in ("_sem", "_n", "_within"):
        assert any(h.endswith(suffix) for h in header), f"{os.path.basename(csv)} has no {suffix} column: {header}"
print("every claim has an ensemble value, standard error and n >= 3; every figure CSV has mean/sem/n/within columns")
PY
[ -s "$tmp/smoke/fig3.png" ] || { echo "no fig3.png"; exit 1; }
cat "$tmp/smoke/REPORT.md"
# every figure setting changes what its figure draws, on these runs (the figures are left as they were)
"$(dirname "${BASH_SOURCE[0]}")/test_figure_settings.sh" "$bin" "$exp" smoke "$tmp/smoke"
# the figure regression against the committed reference
"$bin" regress "$tmp/smoke" "$(dirname "$exp")/figures/reference/smoke"
# ... and the check can fail: a number moved beyond its tolerance, and a figure drawn differently
ref="$(dirname "$exp")/figures/reference/smoke"
python3 - "$tmp/smoke/ensemble/H0.200Rs.json" <<'PY'
import json, sys
p = sys.argv[1]; j = json.load(open(p)); j["numbers"]["R_c_over_Rs"]["mean"] += 0.5; json.dump(j, open(p, "w"))
PY
if "$bin" regress "$tmp/smoke" "$ref" 2>"$tmp/err"; then echo "regress accepted a moved R_c"; exit 1; fi
grep -q "FAIL fig1: R_c_over_Rs@H=0.20" "$tmp/err" || { cat "$tmp/err"; exit 1; }
cp "$tmp/smoke/fig4.png" "$tmp/smoke/fig2.png"  # another picture of the same size (fig3 is taller)
if "$bin" regress "$tmp/smoke" "$ref" 2>"$tmp/err"; then echo "regress accepted another picture"; exit 1; fi
grep -q "FAIL fig2: " "$tmp/err" && [ -f "$tmp/smoke/fig2.diff.png" ] || { cat "$tmp/err"; exit 1; }
echo "smoke preset: every run and figure manifest made in $(($(date +%s) - start)) s"
