#!/usr/bin/env bash
# The accuracy study end to end on the tiny preset (R_s = 4 d, seconds of simulation): plan -> packs -> runs
# -> ensembles -> accuracy.json, ACCURACY.md, accuracy.png/.pdf. Checks the JSON's shape (a row per
# value of every knob, costs and observables with errors), that a time step far beyond the stability edge
# is reported as unstable with the guard's diagnosis and no numbers, that no NaN passes for a number,
# that a run shared by rows is made once and a finished run in another tree is linked, not re-run, and
# that a bad row names its place in the spec (file:line:col, exit 2), and that --knob plans one knob alone.
# Usage: test_accuracy.sh path/to/shear3d path/to/experiments
set -u
bin=$1 src=$2
. "$(dirname "${BASH_SOURCE[0]}")/harness.sh"
exp="$tmp/experiments"
cp -r "$src" "$exp"
cp "$(dirname "${BASH_SOURCE[0]}")/tiny.toml" "$exp/presets/tiny.toml"
cat >"$tmp/acc.toml" <<'TOML'
[accuracy]
title = "tiny"
base = "tiny"
realisations = 2
presets = ["tiny"]
tolerance = { R_c_over_Rs = 10.0 }
[[observable]]
name = "R_c_over_Rs"
H = "0.5R_s"
[[observable]]
name = "omega0_over_Omega"
H = "0.8R_s"
[[knob]]
name = "size"
title = "R_s"
key = "geometry.split_radius"
values = [4, 5]
reference = 5
extrapolate_to = 29.2
[[knob]]
name = "dt"
title = "dt"
key = "integration.dt"
values = [2.5e-4, 5e-4, { value = 0.05, set = ["integration.check_dt=false"] }]
reference = 2.5e-4
[[knob]]
name = "effects"
title = "effects"
values = [{ label = "all" }, { label = "no tangential history", set = ["contact.tangential=viscous", "contact.gamma_t=25"] }]
reference = "all"
claim = "dropping the history changes little"
claim_tolerance = 0.5
TOML
R="$tmp/R"
expect plan 0 "$bin" plan "$exp" --study "$tmp/acc.toml" --results "$R"
contains plan_rows "$tmp/out" "7 rows, 20 distinct runs"   # the base row (size 4, dt 5e-4, effects all) made once
# --knob: only that knob's rows (make accuracy KNOBS=...); an unknown knob, or --knob without --study, is refused.
expect plan_one_knob 0 "$bin" plan "$exp" --study "$tmp/acc.toml" --results "$tmp/Rk" --knob effects
contains plan_one_knob_rows "$tmp/out" "2 rows, 8 distinct runs"
python3 -c 'import json,sys; k=[x["name"] for x in json.load(open(sys.argv[1]))["knobs"]]; sys.exit(k != ["effects"])' "$tmp/Rk/plan.json" \
  && ok || bad "plan --knob effects: plan.json holds other knobs"
expect unknown_knob 2 "$bin" plan "$exp" --study "$tmp/acc.toml" --results "$tmp/Rk2" --knob nope
contains unknown_knob_named "$tmp/err" "--knob nope: $tmp/acc.toml has no such knob (size, dt, effects)"
expect knob_without_study 2 "$bin" plan "$exp" --knob effects
make -s -k -j2 -f "$R/plan.mk" packs >"$tmp/packs.log" 2>&1
make -s -k -j2 -f "$R/plan.mk" ensembles >"$tmp/ens.log" 2>&1
expect accuracy 0 "$bin" accuracy "$R/plan.json"
# A repeated make does not redo what the guard stopped (the same physics fails again): it says so.
make -k -f "$R/plan.mk" ensembles >"$tmp/again.log" 2>&1
contains failure_not_redone "$tmp/again.log" "failed before, the same physics fails again"
for f in accuracy.json ACCURACY.md accuracy.png accuracy.pdf; do [ -s "$R/$f" ] && ok || bad "no $f"; done
if python3 - "$R/accuracy.json" >"$tmp/py" 2>&1 <<'PY'
import json, math, sys
raw = open(sys.argv[1]).read()
assert "NaN" not in raw and "Infinity" not in raw, "a NaN written as a number"
j = json.loads(raw)
rows = j["rows"]
assert [(r["knob"], r["value"]) for r in rows] == [("size", "4"), ("size", "5"), ("dt", "0.00025"), ("dt", "5e-4"),
    ("dt", "0.05"), ("effects", "all"), ("effects", "no tangential history")], rows
for r in rows:
    for k in ("knob", "value", "realisations", "status", "cpu_s", "wall_s", "cpu_s_per_realisation", "particle_steps", "observables"):
        assert k in r, (k, r)
    if r["status"] == "ok":
        assert r["cpu_s"] > 0 and r["particle_steps"] > 0, r
        for name, o in r["observables"].items():
            for k in ("mean", "sem", "n", "deviation", "deviation_err"):
                assert k in o, (name, k)
            if r["reference"]:
                assert o["deviation"] in (0, None), o
unstable = [r for r in rows if r["value"] == "0.05"][0]
assert unstable["status"] == "unstable" and unstable["diagnosis"], unstable
assert all(o["mean"] is None for o in unstable["observables"].values()), unstable
assert unstable["cpu_s"] is None
assert j["finite_size"][0]["knob"] == "size" and "R_c_over_Rs" in j["finite_size"][0]["observables"]
assert j["claims"][0]["verdict"] in ("holds", "fails"), j["claims"]
assert "fronts" in j and "presets" in j
st = j["study"]
assert st["runs"] >= st["runs_done"] > 0 and st["cpu_s"] > 0 and st["packs"] > 0, st
ref = {r["knob"]: r for r in j["refinement"]}
assert "dt" in ref and ref["dt"]["from"] == "5e-4" and ref["dt"]["extra_cpu_h"] > 0 and "most_accuracy_per_cpu_hour" in j, j["refinement"]
assert j["most_accuracy_per_cpu_hour_any"] is None or j["most_accuracy_per_cpu_hour_any"]["gain_per_cpu_hour"] >= (j["most_accuracy_per_cpu_hour"] or {"gain_per_cpu_hour": 0})["gain_per_cpu_hour"], j
# a tolerance no row can miss: every row with numbers and errors is within it, the cheapest is named
sup = {k["knob"]: k for k in j["supported"]}
assert set(sup) == {"size", "dt", "effects"}, sup
assert sup["dt"]["base"] == "5e-4" and "0.05" not in sup["dt"]["within"], sup["dt"]
assert not sup["dt"]["outside"] and "0.05" not in sup["dt"]["consistent"] and sup["dt"]["cheapest_consistent"], sup["dt"]
print("accuracy.json shape ok")
PY
then ok; else bad "accuracy.json: $(cat "$tmp/py")"; fi
if grep -qi "nan" "$R/ACCURACY.md"; then bad "ACCURACY.md shows nan"; else ok; fi
contains md_unstable "$R/ACCURACY.md" "**unstable**"
# Another tree with a shared row: its finished runs are linked, not re-run.
# (the first spec's head and its size knob, without a tolerance)
sed -n '1,/^extrapolate_to/p' "$tmp/acc.toml" | grep -v -e '^tolerance' -e '^extrapolate_to' >"$tmp/acc2.toml"
expect reuse 0 "$bin" plan "$exp" --study "$tmp/acc2.toml" --results "$tmp/R2" --reuse "$R"
contains reuse_linked "$tmp/out" "(8 done, 8 linked from"
run=$(ls "$tmp/R2/runs" | head -1)
[ "$(stat -c %i "$tmp/R2/runs/$run/run.h5")" = "$(stat -c %i "$R/runs/$run/run.h5")" ] && ok || bad "reuse: not a hard link"
# A bad override in a row is located at its value.
sed -e "s/values = \\[4, 5\\]/values = [4, -5]/" -e "s/reference = 5/reference = -5/" "$tmp/acc2.toml" >"$tmp/bad.toml"
expect bad_row 2 "$bin" plan "$exp" --study "$tmp/bad.toml" --results "$tmp/R3"
contains bad_row_where "$tmp/err" "bad.toml:16:14: knob 'size', value '-5'"
finish
