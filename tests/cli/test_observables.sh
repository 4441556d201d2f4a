#!/usr/bin/env bash
# A run's time series and steady-state check through the binary, on the tiny cell: run.h5 /observables in
# H5MD's layout (h5ls), output.observables_interval's effect, analysis.json's verdict and the one-line
# verdict of `shear3d analyze`, steady.png (also for a run without series), and run.log (spec, stages,
# the guard's verdict; a run the guard stops leaves its diagnosis there).
# Usage: test_observables.sh path/to/shear3d path/to/tiny.toml
set -u
bin=$1 spec=$2
. "$(dirname "${BASH_SOURCE[0]}")/harness.sh"
png_size() { python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); print(*struct.unpack('>II', d[16:24]) if d[:8]==b'\x89PNG\r\n\x1a\n' else 'not a png')" "$1"; }
json() { python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print(eval(sys.argv[2], {'j': j}))" "$1" "$2"; }

# 1. A run records every observable, one row per 0.05 tau of its 2.5 tau driven stages.
expect run 0 "$bin" run "$spec" --quiet --set output.observables_interval=0.05 --out "$tmp/a"
h5ls -r "$tmp/a/run.h5" >"$tmp/ls"
for name in ke_translational ke_rotational contacts overlap_mean overlap_max coordination drive_torque omega_0 omega_0_moment; do
  contains "h5ls_$name" "$tmp/ls" "/observables/$name/value Dataset {50}"
done
contains h5ls_surface "$tmp/ls" "/observables/surface_omega/value Dataset {50, 3}"
contains h5ls_shared_step "$tmp/ls" "/observables/coordination/step Dataset, same as /observables/contacts/step"
contains h5md_root "$tmp/ls" "/h5md/creator"
# The key does what it says: half the interval, twice the rows.
expect run_b 0 "$bin" run "$spec" --quiet --set output.observables_interval=0.025 --out "$tmp/b"
h5ls -r "$tmp/b/run.h5" | grep -qF "/observables/contacts/value Dataset {100}" && ok || bad "observables_interval = 0.025: not 100 rows"

# 2. The check: tested on the 40 samples of the 2 tau window, a verdict, its line on stderr; steady.png.
expect analyze 0 "$bin" analyze "$tmp/a/run.h5" --out "$tmp/a/analysis.json" --steady-plot "$tmp/a/steady.png"
contains analyze_line "$tmp/err" "steady state: "
contains analyze_line_t "$tmp/err" "drive_torque trend t = "
[ "$(json "$tmp/a/analysis.json" "j['steady_state']['series']['drive_torque']['samples']")" = 40 ] && ok || bad "the check does not see the window's 40 samples"
verdict=$(json "$tmp/a/analysis.json" "j['steady_state']['verdict']")
case "$verdict" in steady|"not steady") ok ;; *) bad "verdict '$verdict'" ;; esac
[ "$(png_size "$tmp/a/steady.png")" = "1500 1100" ] && ok || bad "steady.png: $(png_size "$tmp/a/steady.png")"
[ -s "$tmp/a/steady.csv" ] && [ "$(grep -vc '^#' "$tmp/a/steady.csv")" -eq 51 ] && ok || bad "steady.csv: not a header and 50 rows"

# 3. Without series: no /observables, "untested" with the reason, and a steady.png that says so.
expect run_none 0 "$bin" run "$spec" --quiet --set output.observables_interval=0 --out "$tmp/c"
h5ls -r "$tmp/c/run.h5" | grep -q "/observables" && bad "observables_interval = 0 still wrote /observables" || ok
expect analyze_none 0 "$bin" analyze "$tmp/c/run.h5" --out "$tmp/c/analysis.json" --steady-plot "$tmp/c/steady.png"
contains analyze_none_line "$tmp/err" "untested"
[ "$(json "$tmp/c/analysis.json" "j['steady_state']['verdict']")" = untested ] && ok || bad "no series: not untested"
[ -s "$tmp/c/steady.png" ] && ok || bad "no steady.png for a run without series"

# 4. run.log: what the run was, its stages, the guard's verdict and the steady line.
for text in "# shear3d run " "# resolved spec" "[geometry]" "# stages" "transient" "average" "# stability guard" "passed: no grain above" \
            "# steady state" "finished: "; do
  contains "run_log: $text" "$tmp/a/run.log" "$text"
done
# A run the guard stops: its diagnosis is in run.log as in run.failed.txt.
expect run_unstable 3 "$bin" run "$spec" --quiet --set guard.max_speed=1e-6 --out "$tmp/d"
contains unstable_log "$tmp/d/run.log" "# FAILED"
contains unstable_log_guard "$tmp/d/run.log" "stability guard: "
contains unstable_log_same "$tmp/d/run.log" "$(head -c 60 "$tmp/d/run.failed.txt")"
finish
