#!/usr/bin/env bash
# shear3d under mpirun: exit codes and diagnoses from any process, the same bits from the same number
# of processes, kill -9 and resume, a checkpoint of one process count resumed with another.
# Usage: test_mpi_cli.sh path/to/shear3d path/to/experiments/cell.toml MPIEXEC
set -u
bin=$1 spec=$2 mpiexec=$3
. "$(dirname "${BASH_SOURCE[0]}")/harness.sh"
same_fields() {  # same_fields NAME RUN_A RUN_B: the averaged fields bitwise equal
  for d in /field/omega /field/omega_err /profiles/axial/omega /profiles/surface/omega; do
    h5dump -m %.17g -d "$d" "$2" | grep -v HDF5 >"$tmp/a" 2>/dev/null
    h5dump -m %.17g -d "$d" "$3" | grep -v HDF5 >"$tmp/b" 2>/dev/null
    if [ -s "$tmp/a" ] && cmp -s "$tmp/a" "$tmp/b"; then ok; else bad "$1: $d differs"; fi
  done
}
mpi() { local n=$1; shift; "$mpiexec" -n "$n" "$@"; }

small=(--quiet --set geometry.split_radius=4 --set geometry.fill_height=2.0 --set protocol.transient_time=0.5
       --set protocol.average_time=4.0 --set protocol.blocks=4 --set protocol.checkpoint_interval=0.1)

# Bad input: exit 2, said once (every process reads the same spec; the first one reports).
expect bad_input 2 mpi 2 "$bin" run "$spec" --out "$tmp/bad" --set geometry.fill_heigth=2
contains bad_input_hint "$tmp/err" "did you mean 'fill_height'"
[ "$(grep -c "did you mean" "$tmp/err")" -eq 1 ] && ok || bad "bad_input: reported $(grep -c "did you mean" "$tmp/err") times"

# A run that trips the stability guard on some process: every process stops, exit 3, the diagnosis,
# run.failed.txt and no run.h5.
expect unstable 3 mpi 2 "$bin" run "$spec" --out "$tmp/unstable" --quiet --set geometry.split_radius=4 \
  --set geometry.fill_height=1.5 --set guard.max_speed=0.05
contains unstable_diagnosis "$tmp/err" "run became unstable at step"
[ "$(grep -c "run became unstable" "$tmp/err")" -eq 1 ] && ok || bad "unstable: diagnosis printed $(grep -c "run became unstable" "$tmp/err") times"
[ -f "$tmp/unstable/run.h5" ] && bad "unstable: run.h5 exists" || ok
[ -f "$tmp/unstable/run.failed.txt" ] && ok || bad "unstable: no run.failed.txt"

# Two processes twice: the same bits. One process under mpirun and the plain serial run agree on the
# grains they were given (the same run id; run.h5 records how many processes ran it).
expect np2_a 0 mpi 2 "$bin" run "$spec" --out "$tmp/np2_a" "${small[@]}"
expect np2_b 0 mpi 2 "$bin" run "$spec" --out "$tmp/np2_b" "${small[@]}"
same_fields np2_deterministic "$tmp/np2_a/run.h5" "$tmp/np2_b/run.h5"
h5dump -a /command_line "$tmp/np2_a/run.h5" 2>/dev/null | grep -q "2 MPI processes" && ok || bad "np2: run.h5 does not record the process count"

# kill -9 the job after its first checkpoint; the same command resumes it, bit for bit.
mpi 2 "$bin" run "$spec" --out "$tmp/killed" "${small[@]}" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1200); do [ -f "$tmp/killed/checkpoint.h5" ] && break; sleep 0.05; done
kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
pkill -9 -f "$tmp/killed" 2>/dev/null; sleep 0.2  # the launcher's processes
if [ -f "$tmp/killed/checkpoint.h5" ] && [ ! -f "$tmp/killed/run.h5" ]; then ok; else
  bad "kill: expected a checkpoint and no run.h5 after kill -9"; fi
cp "$tmp/killed/checkpoint.h5" "$tmp/checkpoint_np2.h5" 2>/dev/null
expect resumed 0 mpi 2 "$bin" run "$spec" --out "$tmp/killed" "${small[@]}"
contains resumed_note "$tmp/err" "resuming from"
same_fields resume_bitwise "$tmp/killed/run.h5" "$tmp/np2_a/run.h5"

# The checkpoint written by two processes, resumed by three and by one (serial): both complete.
for n in 3 1; do
  mkdir -p "$tmp/other$n" && cp "$tmp/checkpoint_np2.h5" "$tmp/other$n/checkpoint.h5"
  if [ "$n" -eq 1 ]; then expect "resume_serial" 0 "$bin" run "$spec" --out "$tmp/other$n" "${small[@]}"
  else expect "resume_np$n" 0 mpi "$n" "$bin" run "$spec" --out "$tmp/other$n" "${small[@]}"; fi
  contains "resume_np${n}_note" "$tmp/err" "resuming from"
  [ -f "$tmp/other$n/run.h5" ] && ok || bad "resume with $n: no run.h5"
done

# A pack settled by two processes is a pack like any other: a serial run starts from it.
expect pack_np2 0 mpi 2 "$bin" pack "$spec" --out "$tmp/pack.h5" --quiet --set geometry.split_radius=4 --set initial.pack_height=2.5
expect run_from_pack 0 "$bin" run "$spec" --out "$tmp/from_pack" "${small[@]}" --set initial.source=state --set initial.file="$tmp/pack.h5"

# The cluster sweep's job scripts (scripts/slurm-sweep), run here as Slurm would run them: the pack
# job, each task of the run array, then the figures job.
root=$(cd "$(dirname "$spec")/.." && pwd)
exp="$tmp/experiments"
cp -r "$(dirname "$spec")" "$exp"
cp "$(dirname "${BASH_SOURCE[0]}")/tiny.toml" "$exp/presets/tiny.toml"
S="$tmp/sweep"
expect slurm_plan 0 env SHEAR3D="$bin" "$root/scripts/slurm-sweep" --experiments "$exp" --preset "$exp/presets/tiny.toml" \
  --results "$S" --ntasks 2 --dry-run -- --partition=test
contains slurm_array "$S/slurm/runs.sbatch" "#SBATCH --array=1-2"
contains slurm_tasks "$S/slurm/runs.sbatch" "#SBATCH --ntasks=2"
contains slurm_dependency "$tmp/err" "--dependency=afterok:"
contains slurm_options "$tmp/err" "--partition=test"
expect slurm_pack 0 env LAUNCH="$mpiexec -n 2" bash "$S/slurm/pack.sbatch"
for k in 1 2; do expect "slurm_run_$k" 0 env SLURM_ARRAY_TASK_ID=$k LAUNCH="$mpiexec -n 2" bash "$S/slurm/runs.sbatch"; done
expect slurm_no_run_3 2 env SLURM_ARRAY_TASK_ID=3 LAUNCH="$mpiexec -n 2" bash "$S/slurm/runs.sbatch"
[ "$(ls "$S"/runs/*/run.h5 2>/dev/null | wc -l)" -eq 2 ] && ok || bad "slurm: the array did not make both runs"
expect slurm_figures 0 bash "$S/slurm/figures.sbatch"
for f in fig1 fig2 fig3 fig4 fig5; do [ -f "$S/$f.png" ] && ok || bad "slurm: no $f.png"; done
contains slurm_summary "$tmp/out" "2 runs done"

finish
