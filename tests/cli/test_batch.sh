#!/usr/bin/env bash
# The batch runner's contract, on a tiny study (R_s = 4 d, two fill heights, seconds of simulation):
# plan -> shared pack -> runs -> figure manifests through the generated makefile; finished runs are
# reused; a plot-only change re-renders without re-simulating; every output (picture, table, manifest,
# report) is a make target, remade alone when deleted, and new drawing code (RESULTS/figures.rev) redraws
# every figure; a physics change re-runs only the runs it
# touches (and keeps the pack when the pack's physics did not change); a failed run does not stop the
# others (-k); stale plans are refused; runs start from a pack, an earlier run's state or a LAMMPS file;
# several realisations per height are pooled into ensembles.
# Usage: test_batch.sh path/to/shear3d path/to/experiments
set -u
bin=$1 src=$2
. "$(dirname "${BASH_SOURCE[0]}")/harness.sh"
dataset_same() {  # dataset_same DATASET FILE_A FILE_B: exit 0 if the dataset is bitwise equal in both
  h5dump -m %.17g -d "$1" "$2" | grep -v HDF5 >"$tmp/fa" 2>/dev/null
  h5dump -m %.17g -d "$1" "$3" | grep -v HDF5 >"$tmp/fb" 2>/dev/null
  [ -s "$tmp/fa" ] && cmp -s "$tmp/fa" "$tmp/fb"
}
same_field() {  # same_field NAME FILE_A FILE_B: /field/omega bitwise equal
  if dataset_same /field/omega "$2" "$3"; then ok; else bad "$1: /field/omega differs"; fi
}
ids() { grep -o '"id": "[0-9a-f]*"' "$1/plan.json" | sort -u; }
mtime() { stat -c %Y.%y "$1"; }

exp="$tmp/experiments"
cp -r "$src" "$exp"
cp "$(dirname "${BASH_SOURCE[0]}")/tiny.toml" "$exp/presets/tiny.toml"
R="$tmp/results"
make_graph() { make --no-print-directory -k -f "$R/plan.mk" SHEAR3D="$bin" "$@"; }

# 1. plan, then the whole graph
expect plan 0 "$bin" plan "$exp" --preset tiny --results "$R"
contains plan_counts "$tmp/out" "plan: 2 runs (0 done already), 1 shared pack(s), 5 figures"
start=$(date +%s)
expect make_all 0 make_graph all
n_runs=$(ls "$R"/runs/*/run.h5 2>/dev/null | wc -l)
[ "$n_runs" -eq 2 ] && ok || bad "make_all: $n_runs run files, expected 2"
[ "$(ls "$R"/packs/*.h5 | wc -l)" -eq 1 ] && ok || bad "make_all: expected one shared pack"
for f in fig1 fig2 fig3 fig4 fig5; do [ -f "$R/$f/runs.json" ] && ok || bad "make_all: no $f/runs.json"; done
contains started_from_pack "$tmp/out" "started from: pack"
# The batch's overall ETA after each run, from the speed of the runs finished so far.
contains batch_eta "$tmp/out" "batch: 1 of 2 runs done; ETA about "
contains batch_eta_rate "$tmp/out" "particle-steps/s per job, median of the 1 finished runs"
contains batch_eta_end "$tmp/out" "batch: all 2 runs done"
[ "$(ls "$R"/runs/*/steady.png | wc -l)" -eq 2 ] && ok || bad "make_all: expected a steady.png per run"
[ "$(ls "$R"/runs/*/analysis.json | wc -l)" -eq 2 ] && ok || bad "make_all: expected an analysis.json per run"
contains figure_has_analysis "$R/fig1/runs.json" '"R_c_over_Rs"'
ls "$R"/runs/*/state.h5 >/dev/null 2>&1 && ok || bad "make_all: runs leave no state.h5"
expect summary 0 "$bin" summary "$R/plan.json" --since "$start"
contains summary_done "$tmp/out" "2 runs done, 0 reused, 0 failed, 0 missing"

# 2. nothing to do the second time; the summary calls the runs reused
sleep 1; start=$(date +%s)
expect replan 0 "$bin" plan "$exp" --preset tiny --results "$R"
contains replan_counts "$tmp/out" "(2 done already)"
expect make_again 0 make_graph all
contains nothing_to_do "$tmp/out" "Nothing to be done"
expect summary_again 0 "$bin" summary "$R/plan.json" --since "$start"
contains summary_reused "$tmp/out" "0 runs done, 2 reused"

# 3. a plot-only change: same run ids, only that figure is re-rendered
ids "$R" >"$tmp/ids_before"
run_file=$(ls "$R"/runs/*/run.h5 | head -1); t_run=$(mtime "$run_file")
t_fig1=$(mtime "$R/fig1/runs.json"); t_fig2=$(mtime "$R/fig2/runs.json")
sed -i 's/^log_y = true\( .*\)\?$/log_y = false\1/' "$exp/fig2.toml"
grep -q '^log_y = false\b' "$exp/fig2.toml" && ok || bad "plot change: could not restyle fig2.toml"
expect plot_replan 0 "$bin" plan "$exp" --preset tiny --results "$R"
ids "$R" >"$tmp/ids_after"
cmp -s "$tmp/ids_before" "$tmp/ids_after" && ok || bad "plot change: run ids changed"
sleep 1
expect plot_make 0 make_graph all
[ "$(mtime "$run_file")" = "$t_run" ] && ok || bad "plot change: a run was re-simulated"
[ "$(mtime "$R/fig1/runs.json")" = "$t_fig1" ] && ok || bad "plot change: fig1 was rebuilt"
[ "$(mtime "$R/fig2/runs.json")" != "$t_fig2" ] && ok || bad "plot change: fig2 was not rebuilt"

# 3b. every output is a make target: each file a figure draws (and its runs.json), REPORT.md and summary.json,
# deleted in turn, comes back with its figure's (or the report's) make target, which runs that one command
# and re-simulates nothing; then `all` has nothing left to do. A new drawing code revision (RESULTS/figures.rev)
# redraws every figure and the report; a re-plan writes the binary's revision back, and only when it changed;
# deleted, make writes it back.
t3b=$(date +%s%N)
computed() { for f in "$R"/runs/*/run.h5 "$R"/runs/*/analysis.json "$R"/ensemble/*.json; do echo "$f $(mtime "$f")"; done; }
computed >"$tmp/computed_before"
commands() { grep "^$bin " "$tmp/out"; }  # the recipe lines make ran
targets_of() { sed -n "s|^$1: ||p" "$R/plan.mk"; }
all_targets=""
for f in fig1 fig2 fig3 fig4 fig5; do
  t=$(targets_of $f)
  for want in "$R/$f.png" "$R/$f.pdf" "$R/$f/runs.json"; do
    case " $t " in *" $want "*) ok ;; *) bad "targets: $want is not a target of $f: $t" ;; esac
  done
  all_targets="$all_targets $t"
done
for file in "$R"/fig[0-9]*.*; do  # every file the figures wrote beside the report is some figure's target
  case " $all_targets " in *" $file "*) ok ;; *) bad "targets: $file is drawn but is no target" ;; esac
done
for f in fig1 fig2 fig3 fig4 fig5 report; do
  if [ $f = report ]; then outs="$R/REPORT.md $R/summary.json" cmd="$bin report $R/plan.json"
  else outs=$(targets_of $f) cmd="$bin figure $R/$f/plan.json"; fi
  for out in $outs; do
    rm -f "$out"
    expect "remake_${f}_$(basename "$out")" 0 make_graph $f
    [ -f "$out" ] && ok || bad "make $f did not bring back $(basename "$out")"
    [ "$(commands)" = "$cmd" ] && ok || bad "make $f after deleting $(basename "$out") ran: $(commands)"
  done
done
computed | cmp -s - "$tmp/computed_before" && ok || bad "remaking outputs redid a run, an analysis or an ensemble"
expect all_up_to_date 0 make_graph -q all
rev=$(cat "$R/figures.rev")
[[ $rev =~ ^[0-9a-f]{64}$ ]] && ok || bad "figures.rev: not a SHA-256: $rev"
# the same hash from the source tree (sorted relative paths and contents of figures/**/*.{cpp,hpp,gp,cmake})
own_rev=$(cd "$src/../figures" && find . -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.gp' -o -name '*.cmake' \) |
  sed 's|^\./||' | LC_ALL=C sort | while read -r f; do echo "$f $(sha256sum "$f" | cut -d' ' -f1)"; done | sha256sum | cut -d' ' -f1)
[ "$rev" = "$own_rev" ] && ok || bad "figures.rev $rev is not the hash of figures/ ($own_rev; rebuild if figures/ changed since)"
declare -A drawn
for f in fig1 fig2 fig3 fig4 fig5; do drawn[$f]="$(mtime "$R/$f.png") $(mtime "$R/$f/runs.json")"; done
echo "new drawing code" >"$R/figures.rev"
expect new_drawing_code 0 make_graph all
[ "$(commands | grep -c " figure ")" -eq 5 ] && [ "$(commands | grep -c " report ")" -eq 1 ] && [ "$(commands | wc -l)" -eq 6 ] && ok ||
  bad "new drawing code: expected 5 figure commands and the report, ran: $(commands)"
for f in fig1 fig2 fig3 fig4 fig5; do
  read -r png_was json_was <<<"${drawn[$f]}"
  [ "$(mtime "$R/$f.png")" != "$png_was" ] && [ "$(mtime "$R/$f/runs.json")" != "$json_was" ] && ok || bad "new drawing code: $f was not redrawn"
done
computed | cmp -s - "$tmp/computed_before" && ok || bad "new drawing code: a run, analysis or ensemble was redone"
expect rev_replan 0 "$bin" plan "$exp" --preset tiny --results "$R"
[ "$(cat "$R/figures.rev")" = "$rev" ] && ok || bad "re-plan: figures.rev is not the binary's revision again"
t_rev=$(mtime "$R/figures.rev")
expect rev_replan_again 0 "$bin" plan "$exp" --preset tiny --results "$R"
[ "$(mtime "$R/figures.rev")" = "$t_rev" ] && ok || bad "re-plan: an unchanged figures.rev was rewritten"
rm "$R/figures.rev"
expect rev_back 0 make_graph "$R/figures.rev"
[ "$(cat "$R/figures.rev")" = "$rev" ] && ok || bad "deleted figures.rev: make did not write the revision back"
echo "every output a target: $(( ($(date +%s%N) - t3b) / 1000000 )) ms"

# 4. a new height re-runs only that run; a drive change re-runs every run but keeps the shared pack
sed -i 's/fill_heights = \["0.5R_s", "0.8R_s"\]/fill_heights = ["0.5R_s", "0.8R_s", "0.65R_s"]/' "$exp/presets/tiny.toml"
expect add_height_plan 0 "$bin" plan "$exp" --preset tiny --results "$R"
contains add_height_counts "$tmp/out" "3 runs (2 done already)"
expect add_height_make 0 make_graph runs
[ "$(mtime "$run_file")" = "$t_run" ] && ok || bad "new height: an old run was re-simulated"
pack=$(ls "$R"/packs/*.h5); t_pack=$(mtime "$pack")
expect omega_plan 0 "$bin" plan "$exp" --preset tiny --set drive.omega=0.02 --results "$R"
contains omega_counts "$tmp/out" "3 runs (0 done already), 1 shared pack(s)"
expect omega_make 0 make_graph runs
[ "$(ls "$R"/packs/*.h5 | wc -l)" -eq 1 ] && [ "$(mtime "$pack")" = "$t_pack" ] && ok || bad "drive change: the pack was rebuilt"
[ "$(ls "$R"/runs/*/run.h5 | wc -l)" -eq 6 ] && ok || bad "drive change: expected 3 new runs beside the 3 old"

# 5. -k: a run that cannot be made does not stop the others; the summary says which
expect seed_plan 0 "$bin" plan "$exp" --preset tiny --set run.seed=7 --results "$R"
victim=$(grep -o '"dir": "[^"]*"' "$R/plan.json" | head -1 | cut -d'"' -f4)
mkdir -p "$(dirname "$victim")" && echo "not a directory" >"$victim"
start=$(date +%s)
expect keep_going 2 make_graph runs
expect summary_failed 0 "$bin" summary "$R/plan.json" --since "$start"
contains summary_missing "$tmp/out" "2 runs done, 0 reused, 0 failed, 1 missing"
rm -f "$victim"

# 6. a stale plan is refused: the spec no longer resolves to the id the plan named (any run's id but
# the one H = 2.0 d resolves to; which run sorts first depends on the hashes)
own_id=$("$bin" check "$exp/cell.toml" --preset "$exp/sweep.toml" --preset "$exp/presets/tiny.toml" \
  --set geometry.fill_height=2.0 | sed -n 's/^run id: //p')
id=$(ls "$R"/runs/ | grep -v -x "$own_id" | head -1)
expect stale_plan 2 "$bin" run "$exp/cell.toml" --preset "$exp/sweep.toml" --preset "$exp/presets/tiny.toml" \
  --set geometry.fill_height=2.0 --expect-id "$id" --out "$tmp/stale" --quiet
contains stale_reason "$tmp/err" "the plan is stale"

# 7. starts: the same run outside the batch, building its own pack, is bitwise the batch's run
tiny=(--preset "$exp/sweep.toml" --preset "$exp/presets/tiny.toml" --quiet)
expect own_pack 0 "$bin" run "$exp/cell.toml" "${tiny[@]}" --set geometry.fill_height=2.0 --packs "$tmp/own_packs" --out "$tmp/own"
contains own_pack_note "$tmp/err" "settling the shared pack"
expect run_id_match 0 "$bin" check "$exp/cell.toml" --preset "$exp/sweep.toml" --preset "$exp/presets/tiny.toml" --set geometry.fill_height=2.0
own_id=$(grep -o 'run id: [0-9a-f]*' "$tmp/out" | cut -d' ' -f3)
[ -f "$R/runs/$own_id/run.h5" ] && ok || bad "own pack: no batch run with id $own_id"
same_field own_pack_bitwise "$R/runs/$own_id/run.h5" "$tmp/own/run.h5"

# ... from an earlier run's final state (the id follows the state file's content)
state="$R/runs/$own_id/state.h5"
expect from_state 0 "$bin" run "$exp/cell.toml" "${tiny[@]}" --set geometry.fill_height=2.0 --set initial.source=state \
  --set "initial.file=$state" --out "$tmp/from_state"
contains from_state_note "$tmp/out" "started from: state"

# ... from a LAMMPS data file written from the pack (export, then import: the same grains)
expect export 0 "$bin" export-lammps "$pack" --out "$tmp/pack.data"
contains export_types "$tmp/out" "types 1 mobile, 2 frozen rotating, 3 frozen static"
lmp=(--set initial.source=lammps --set "initial.file=$tmp/pack.data"
     --set 'initial.types={1="mobile",2="frozen_rotating",3="frozen_static"}')
expect from_lammps 0 "$bin" run "$exp/cell.toml" "${tiny[@]}" --set geometry.fill_height=2.0 "${lmp[@]}" --out "$tmp/from_lammps"
contains from_lammps_note "$tmp/out" "started from: lammps"
layers=(--preset "$exp/sweep.toml" --preset "$exp/presets/tiny.toml")
expect lammps_no_types 2 "$bin" check "$exp/cell.toml" "${layers[@]}" --set initial.source=lammps --set "initial.file=$tmp/pack.data"
contains lammps_no_types_msg "$tmp/err" "needs initial.types"
expect lammps_missing 2 "$bin" check "$exp/cell.toml" "${layers[@]}" --set initial.source=lammps --set initial.file=nope.data \
  --set 'initial.types={1="mobile"}'
contains lammps_missing_msg "$tmp/err" "initial.file: cannot read 'nope.data'"

# ... and a start that does not fit is bad input (exit 2), and loses nothing of an earlier result
expect state_other_cell 2 "$bin" run "$exp/cell.toml" "${tiny[@]}" --set geometry.split_radius=6 --set geometry.fill_height=2.0 \
  --set initial.source=state --set "initial.file=$state" --out "$tmp/other_cell"
contains state_other_cell_msg "$tmp/err" "the file was made for another cell"
expect state_not_a_state 2 "$bin" run "$exp/cell.toml" "${tiny[@]}" --set geometry.fill_height=2.0 --set initial.source=state \
  --set "initial.file=$R/runs/$own_id/run.h5" --out "$tmp/from_state"
contains state_not_a_state_msg "$tmp/err" "not a pack, state.h5 or checkpoint"
[ -f "$tmp/from_state/run.h5" ] && [ -f "$tmp/from_state/state.h5" ] && ok || bad "bad start: the earlier run.h5/state.h5 were removed"
printf 'LAMMPS\n\n1 atoms\n\nAtoms # sphere\n\n1 1 1.0 1.9 0 0 1 junk\n' >"$tmp/bad.data"
expect lammps_bad 2 "$bin" run "$exp/cell.toml" "${tiny[@]}" --set geometry.fill_height=2.0 --set initial.source=lammps \
  --set "initial.file=$tmp/bad.data" --set 'initial.types={1="mobile"}' --out "$tmp/from_lammps"
contains lammps_bad_line "$tmp/err" "bad.data:7:"
[ -f "$tmp/from_lammps/run.h5" ] && ok || bad "bad LAMMPS start: the earlier run.h5 was removed"

# protocol.blocks sets only the fixed-block error kept for comparison: with the same samples (20 in 4 or in
# 2 blocks) the blocking errors are bitwise the same and the means the same to round-off (they are summed
# block by block), the fixed-block errors are not
expect blocks_4 0 "$bin" run "$exp/cell.toml" "${tiny[@]}" --set geometry.fill_height=2.0 --set protocol.blocks=4 --packs "$tmp/own_packs" --out "$tmp/blocks4"
expect blocks_2 0 "$bin" run "$exp/cell.toml" "${tiny[@]}" --set geometry.fill_height=2.0 --set protocol.blocks=2 --packs "$tmp/own_packs" --out "$tmp/blocks2"
h5diff -p 1e-12 "$tmp/blocks4/run.h5" "$tmp/blocks2/run.h5" /field/omega >/dev/null && ok || bad "protocol.blocks moved the mean beyond round-off"
dataset_same /field/omega_err "$tmp/blocks4/run.h5" "$tmp/blocks2/run.h5" && ok || bad "protocol.blocks moved the blocking error"
dataset_same /field/omega_err_fixed "$tmp/blocks4/run.h5" "$tmp/blocks2/run.h5" && bad "protocol.blocks did not change the fixed-block error" || ok

# k_t follows k_n unless set (2/7 k_n, as the paper's law)
expect kt_follows 0 "$bin" check "$exp/cell.toml" --set contact.k_n=2e4
contains kt_follows_value "$tmp/out" "k_t = 5714.285714285715"

# the generated makefile finds the binary when plan was run from PATH
mkdir -p "$tmp/pathbin" && ln -sf "$(readlink -f "$bin")" "$tmp/pathbin/shear3d"
(cd "$tmp" && PATH="$tmp/pathbin:$PATH" shear3d plan "$exp" --preset tiny --results "$tmp/from_path" >/dev/null)
grep -q "^SHEAR3D ?= /" "$tmp/from_path/plan.mk" && ok || bad "plan from PATH: SHEAR3D is not an absolute path"

# 8. kill -9 a whole batch mid-run, repeat it: it completes, and the interrupted run is bitwise the run made
# without interruption (checkpoints every 0.1 tau here, so the kill lands between checkpoints)
K="$tmp/killed_results"
ck=(--set protocol.checkpoint_interval=0.1 --set protocol.average_time=6.0)
expect kill_plan 0 "$bin" plan "$exp" --preset tiny "${ck[@]}" --results "$K"
setsid make --no-print-directory -k -f "$K/plan.mk" SHEAR3D="$bin" runs >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1200); do ls "$K"/runs/*/checkpoint.h5 >/dev/null 2>&1 && break; sleep 0.05; done
kill -9 -- -"$pid" 2>/dev/null; wait "$pid" 2>/dev/null
killed=$(ls -d "$K"/runs/*/ 2>/dev/null | while read -r d; do [ -f "$d/checkpoint.h5" ] && [ ! -f "$d/run.h5" ] && echo "$d"; done | head -1)
[ -n "$killed" ] && ok || bad "kill: no run was caught between a checkpoint and its end"
expect kill_resume 0 make --no-print-directory -k -f "$K/plan.mk" SHEAR3D="$bin" runs
contains kill_resumed "$tmp/err" "resuming from"
[ "$(ls "$K"/runs/*/run.h5 | wc -l)" -eq 3 ] && ok || bad "kill: the repeated batch did not complete"
if [ -n "$killed" ]; then
  kid=$(basename "$killed")
  h=$(grep -B3 "\"id\": \"$kid\"" "$K/plan.json" | grep -o '"H": [0-9.e+-]*' | head -1 | cut -d' ' -f2)
  expect uninterrupted 0 "$bin" run "$exp/cell.toml" "${tiny[@]}" "${ck[@]}" --set "geometry.fill_height=$h" \
    --expect-id "$kid" --packs "$K/packs" --out "$tmp/uninterrupted"
  same_field kill_bitwise "$K/runs/$kid/run.h5" "$tmp/uninterrupted/run.h5"
fi

# 9. realisations: study.realisations = 3 runs every height from 3 packs (seeds derived from run.seed);
# realisation 0 is the one-realisation study's run (reused, not redone); the pooled ensembles hold the
# mean over the three, its standard error and n, and the claims report says how often each claim held
expect real_plan 0 "$bin" plan "$exp" --preset tiny --set study.realisations=3 --results "$R"
contains real_counts "$tmp/out" "plan: 9 runs (3 done already), 3 shared pack(s), 5 figures"
contains real_axes "$tmp/out" "3 fill heights x 3 realisation(s)"
[ "$(grep -c '"realisation": 2' "$R/plan.json")" -ge 3 ] && ok || bad "realisations: no realisation 2 in the plan"
[ "$(grep -o '"seed": [0-9]*' "$R/plan.json" | sort -u | wc -l)" -eq 3 ] && ok || bad "realisations: expected 3 distinct seeds"
expect real_make 0 make_graph all
packs=$(grep -o '"pack": "[^"]*"' "$R/plan.json" | sort -u | cut -d'"' -f4)
[ "$(echo "$packs" | wc -l)" -eq 3 ] && ok || bad "realisations: expected 3 packs in the plan (one per seed)"
for p in $packs; do [ -f "$p" ] && ok || bad "realisations: pack $p not made"; done
e=$(ls "$R"/ensemble/H0.500Rs.json)
python3 - "$e" "$R" >"$tmp/pool_check" 2>&1 <<'PY' && ok || { bad "realisations: pooled numbers"; cat "$tmp/pool_check"; }
import json, math, statistics, sys
e = json.load(open(sys.argv[1])); R = sys.argv[2]
assert e["realisations"] == 3 and len(e["runs"]) == 3, e["runs"]
assert len({r["seed"] for r in e["runs"]}) == 3
# an independent recomputation of one pooled number from the runs' analysis.json
vals = [json.load(open(f"{R}/runs/{r['id']}/analysis.json"))["omega0_over_Omega"] for r in e["runs"]]
q = e["numbers"]["omega0_over_Omega"]
assert q["n"] == 3 and abs(q["mean"] - statistics.mean(vals)) < 1e-12, (q, vals)
assert abs(q["sem"] - statistics.stdev(vals) / math.sqrt(3)) < 1e-12, (q, vals)
assert q["within"] > 0 and q["within_fixed"] > 0
PY
python3 - "$R/summary.json" >"$tmp/claims_check" 2>&1 <<'PY' && ok || { bad "realisations: claims report"; cat "$tmp/claims_check"; }
import json, sys
s = json.load(open(sys.argv[1]))
assert s["realisations"] == 3
for c in s["claims"]:
    assert c["n"] == 3 and c["realisations"] == 3 and 0 <= c["held_in"] <= 3, c
    assert "value" in c and "standard_error" in c, c
PY
contains real_report "$R/REPORT.md" "| held in |"
contains real_fig_csv "$R/fig1.csv" "omega0_over_Omega_sem"
contains real_fig_note "$R/fig1.csv" "_sem its standard error"

# 10. a study's target error (make reproduce TARGET=...): shear3d target compares each height's standard
# error over realisations with the target and asks for more realisations, from their spread, where it is not
# met; a loose target is met (0), a tight one asks for more than the study has, a bad one is refused (2)
expect target_loose 0 "$bin" target "$R/plan.json" omega0=1000 --needed
[ "$(cat "$tmp/out")" = 0 ] && ok || bad "target: a loose target is not met: $(cat "$tmp/out")"
expect target_tight 0 "$bin" target "$R/plan.json" omega0=1e-6 --needed
[ "$(cat "$tmp/out")" -gt 3 ] && ok || bad "target: a tight target does not ask for more than 3 realisations: $(cat "$tmp/out")"
expect target_says 0 "$bin" target "$R/plan.json" omega0=1e-6
contains target_verdict "$tmp/out" "not met (3 realisations)"
expect target_bad 2 "$bin" target "$R/plan.json" omega_0=0.1

finish
