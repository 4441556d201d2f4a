#!/usr/bin/env bash
# The CLI's contract: exit codes, error locations, and no complete-looking output after a failure.
# Usage: test_cli.sh path/to/shear3d path/to/experiments/cell.toml
set -u
bin=$1 spec=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0 passes=0
expect() {  # expect NAME CODE COMMAND...
  local name=$1 want=$2; shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"; local got=$?
  if [ "$got" -eq "$want" ]; then passes=$((passes + 1)); else
    echo "FAIL $name: exit $got, expected $want"; cat "$tmp/err"; fails=$((fails + 1)); fi
}
contains() {  # contains NAME FILE TEXT
  if grep -qF -- "$3" "$2"; then passes=$((passes + 1)); else
    echo "FAIL $1: '$3' not in $2:"; cat "$2"; fails=$((fails + 1)); fi
}

expect help 0 "$bin" --help
expect check 0 "$bin" check "$spec"
contains check_effects "$tmp/out" "effects: gravity, hertz normal, viscous normal damping"
expect preset 0 "$bin" check "$spec" --preset "$(dirname "$spec")/presets/paper.toml"
contains preset_radius "$tmp/out" "split_radius = 29.2"
expect keys 0 "$bin" keys
contains keys_kn "$tmp/out" "contact.k_n"

printf '[contact]\nk_n = -5.0\n' >"$tmp/bad.toml"
expect bad_value 2 "$bin" check "$tmp/bad.toml"
contains bad_value_location "$tmp/err" "bad.toml:2:7: contact.k_n: must be > 0"
printf '[contact]\nk_m = 1.0\n' >"$tmp/typo.toml"
expect unknown_key 2 "$bin" check "$tmp/typo.toml"
contains unknown_key_hint "$tmp/err" "did you mean 'k_n'"
expect bad_override 2 "$bin" check "$spec" --set integration.dt=0.05
contains bad_override_reason "$tmp/err" "integration.dt"
expect missing_spec 2 "$bin" run "$tmp/nope.toml" --out "$tmp/o"
expect no_subcommand 2 "$bin"

# A run that trips the stability guard: exit 3, a diagnosis, and no run.h5 (not even a stale one).
mkdir -p "$tmp/unstable" && echo stale >"$tmp/unstable/run.h5"
expect unstable 3 "$bin" run "$spec" --out "$tmp/unstable" --quiet --set geometry.split_radius=4 \
  --set geometry.fill_height=1.5 --set guard.max_speed=0.05
contains unstable_diagnosis "$tmp/err" "run became unstable at step"
contains unstable_hint "$tmp/err" "try dt <="
[ -f "$tmp/unstable/run.h5" ] && { echo "FAIL unstable: run.h5 exists"; fails=$((fails + 1)); } || passes=$((passes + 1))
[ -f "$tmp/unstable/run.failed.txt" ] && passes=$((passes + 1)) || { echo "FAIL unstable: no run.failed.txt"; fails=$((fails + 1)); }

# kill -9 in the middle of a run, repeat the command: it resumes from the last checkpoint and its
# fields are bitwise those of an uninterrupted run.
small=(--quiet --set geometry.split_radius=4 --set geometry.fill_height=2.0 --set protocol.transient_time=0.5
       --set protocol.average_time=4.0 --set protocol.blocks=4 --set protocol.checkpoint_interval=0.1)
expect uninterrupted 0 "$bin" run "$spec" --out "$tmp/whole" "${small[@]}"
"$bin" run "$spec" --out "$tmp/killed" "${small[@]}" >/dev/null 2>&1 &
pid=$!
# Kill at the first checkpoint: ~45,000 driven steps are still ahead, seconds of work even on a busy machine.
for _ in $(seq 1200); do [ -f "$tmp/killed/checkpoint.h5" ] && break; sleep 0.05; done
kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
if [ -f "$tmp/killed/checkpoint.h5" ] && [ ! -f "$tmp/killed/run.h5" ]; then passes=$((passes + 1)); else
  echo "FAIL kill: expected a checkpoint and no run.h5 after kill -9"; fails=$((fails + 1)); fi
# The resume may change the checkpoint cadence: it does not change the run id.
expect resumed 0 "$bin" run "$spec" --out "$tmp/killed" "${small[@]}" --set protocol.checkpoint_interval=0.2
contains resumed_note "$tmp/err" "resuming from"
for d in /field/omega /field/omega_err /profiles/axial/omega /profiles/surface/omega; do
  h5dump -m %.17g -d "$d" "$tmp/whole/run.h5" | grep -v HDF5 >"$tmp/a" 2>/dev/null
  h5dump -m %.17g -d "$d" "$tmp/killed/run.h5" | grep -v HDF5 >"$tmp/b" 2>/dev/null
  if [ -s "$tmp/a" ] && cmp -s "$tmp/a" "$tmp/b"; then passes=$((passes + 1)); else
    echo "FAIL resume: $d differs from the uninterrupted run"; fails=$((fails + 1)); fi
done
[ -f "$tmp/killed/checkpoint.h5" ] && { echo "FAIL resume: checkpoint left after completion"; fails=$((fails + 1)); } || passes=$((passes + 1))

# output.energy_budget = true: run.h5 gains /energy with its terms, and the field is bitwise the one of the
# run without it (the one-contact force path gives the same forces).
expect budget 0 "$bin" run "$spec" --out "$tmp/budget" "${small[@]}" --set output.energy_budget=true
for a in drive_work damping sliding stiffness kinetic_change gravity_change elastic_change residual; do
  if h5dump -a "/energy/$a" "$tmp/budget/run.h5" >/dev/null 2>&1; then passes=$((passes + 1)); else
    echo "FAIL budget: no /energy/$a in run.h5"; fails=$((fails + 1)); fi
done
h5dump -a /energy "$tmp/whole/run.h5" >/dev/null 2>&1 && { echo "FAIL budget: /energy without the key"; fails=$((fails + 1)); } || passes=$((passes + 1))
h5dump -m %.17g -d /field/omega "$tmp/whole/run.h5" | grep -v HDF5 >"$tmp/a" 2>/dev/null
h5dump -m %.17g -d /field/omega "$tmp/budget/run.h5" | grep -v HDF5 >"$tmp/b" 2>/dev/null
if [ -s "$tmp/a" ] && cmp -s "$tmp/a" "$tmp/b"; then passes=$((passes + 1)); else
  echo "FAIL budget: /field/omega differs from the run without the budget"; fails=$((fails + 1)); fi

# Averaging to a target error (--target-error = protocol.target_error): the error reached is at most the
# target, a tighter target averages longer, an unreachable one fails (exit 1) and says so with run.h5 kept.
target=(--quiet --set geometry.split_radius=4 --set geometry.fill_height=2.0 --set protocol.transient_time=0.5
        --set protocol.average_time=2.0 --set protocol.blocks=4 --set integration.dt=5e-4)
ok() { passes=$((passes + 1)); }
bad() { echo "FAIL $1"; fails=$((fails + 1)); }
attr() { h5dump -a "/target/$2" "$1" 2>/dev/null | awk '/\(0\)/ {print $2}'; }
expect target_loose 0 "$bin" run "$spec" --out "$tmp/tl" "${target[@]}" --target-error omega0=0.25 --max-average-time 40
expect target_tight 0 "$bin" run "$spec" --out "$tmp/tt" "${target[@]}" --target-error omega0=0.15 --max-average-time 40
if awk -v a="$(attr "$tmp/tl/run.h5" reached)" -v b="$(attr "$tmp/tt/run.h5" reached)" 'BEGIN { exit !(a <= 0.25 && b <= 0.15) }'; then ok; else
  bad "target: reached $(attr "$tmp/tl/run.h5" reached), $(attr "$tmp/tt/run.h5" reached) above 0.25, 0.15"; fi
if awk -v a="$(attr "$tmp/tl/run.h5" averaged_time)" -v b="$(attr "$tmp/tt/run.h5" averaged_time)" 'BEGIN { exit !(b > a && a > 2.0) }'; then ok; else
  bad "target: the tighter target averaged $(attr "$tmp/tt/run.h5" averaged_time) tau, the looser $(attr "$tmp/tl/run.h5" averaged_time)"; fi
expect target_unreachable 1 "$bin" run "$spec" --out "$tmp/tu" "${target[@]}" --target-error omega0=0.01 --max-average-time 4
contains target_unreachable_says "$tmp/err" "was not reached within protocol.max_average_time"
[ "$(attr "$tmp/tu/run.h5" met)" = 0 ] && ok || bad "target: the unreachable run's run.h5 does not record met = 0"
expect target_bad_name 2 "$bin" run "$spec" --out "$tmp/tb" "${target[@]}" --target-error Rc=0.01
contains target_bad_name_says "$tmp/err" "protocol.target_error: expected"

# shear3d hard: a case's verdict decides the exit code (a case that fails its expectation: 1), a bad case
# spec is exit 2 with its location, and --out writes the case's JSON and the table.
hard_dir="$(dirname "$spec")/hard"
expect hard_pass 0 "$bin" hard "$hard_dir/overlapping_insertion.toml" --out "$tmp/hard"
contains hard_table "$tmp/hard/HARD.md" "| overlapping_insertion | overlapping_start | diagnosed |"
[ -f "$tmp/hard/overlapping_insertion.json" ] && ok || bad "hard: no overlapping_insertion.json"
sed 's/^expect = "diagnosed"/expect = "stable"/' "$hard_dir/overlapping_insertion.toml" >"$tmp/wrong_expectation.toml"
expect hard_fail 1 "$bin" hard "$tmp/wrong_expectation.toml"
contains hard_fail_says "$tmp/out" "FAILED: expected stable"
printf '[case]\ntitle = "t"\nscenario = "driven_cell"\nexpect = "stable"\nsteps = 1\nlong_steps = 1\n[params]\nomega_typo = 1\n' >"$tmp/bad_case.toml"
expect hard_bad_spec 2 "$bin" hard "$tmp/bad_case.toml"
contains hard_bad_spec_says "$tmp/err" "bad_case.toml:8:1: unknown key 'omega_typo'"

# shear3d bench: its JSON says what it was measured with, the CPU and the contact batches' instruction set
# and width (core/lanes.hpp: 8 lanes with AVX-512, 4 with AVX2, 2 with SSE2), and a rate.
expect bench 0 "$bin" bench "$spec" --set geometry.split_radius=4 --set geometry.fill_height=2 --steps 100 --repeats 1 --quiet
if tail -1 "$tmp/out" | python3 -c "
import json, sys
j = json.loads(sys.stdin.read())
lanes = {'avx512': 8, 'avx2': 4, 'sse2': 2}
cpu = [l.split(':', 1)[1].strip() for l in open('/proc/cpuinfo') if l.startswith('model name')][:1]
assert j['simd_lanes'] == lanes[j['simd']], (j['simd'], j['simd_lanes'])
assert j['cpu'] == (cpu[0] if cpu else ''), j['cpu']
assert j['particle_steps_per_s'] > 0 and j['particles'] > 0
"; then passes=$((passes + 1)); else echo "FAIL bench JSON: $(tail -1 "$tmp/out" | cut -c1-300)"; fails=$((fails + 1)); fi

echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
