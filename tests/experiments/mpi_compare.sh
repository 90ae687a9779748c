#!/usr/bin/env bash
# `mpirun -np 2` shares a run between two ranks and writes trials.csv/summary.csv byte-identical
# to the single-process run; a rank killed mid-run makes the job fail loudly, and --resume under
# mpirun then completes it, again byte-identical.
set -euo pipefail
arcid="$1"
mpirun_cmd=(mpirun -np 2 --oversubscribe)
[ "$(id -u)" -ne 0 ] || mpirun_cmd+=(--allow-run-as-root)
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
args=(run fitter-comparison --trials 6000 --seed 5 --threads 1 --methods hyper,kasa,taubin)
"$arcid" "${args[@]}" --out "$work/single" 2>/dev/null
"${mpirun_cmd[@]}" "$arcid" "${args[@]}" --out "$work/mpi" 2>/dev/null
cmp "$work/single/trials.csv" "$work/mpi/trials.csv"
cmp "$work/single/summary.csv" "$work/mpi/summary.csv"
grep -q '"ranks": 2' "$work/mpi/manifest.json"

# Kill rank 1 while the job runs.
"${mpirun_cmd[@]}" "$arcid" run fitter-comparison --trials 60000 --seed 5 --threads 1 --methods hyper,kasa \
  --out "$work/fail" >/dev/null 2>"$work/fail.err" &
job=$!
killed=0
for _ in $(seq 1 100); do
  for pid in $(pgrep -f "out $work/fail" || true); do
    if tr '\0' '\n' <"/proc/$pid/environ" 2>/dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=1'; then
      sleep 0.3
      kill -KILL "$pid" 2>/dev/null && killed=1
      break 2
    fi
  done
  sleep 0.05
done
rc=0
wait "$job" || rc=$?
[ "$killed" -eq 1 ] || { echo "could not find rank 1 to kill"; exit 1; }
[ "$rc" -ne 0 ] || { echo "job with a killed rank exited 0"; exit 1; }
"${mpirun_cmd[@]}" "$arcid" run fitter-comparison --trials 60000 --seed 5 --threads 1 --methods hyper,kasa \
  --out "$work/fail" --resume 2>/dev/null
"$arcid" run fitter-comparison --trials 60000 --seed 5 --threads 2 --methods hyper,kasa --out "$work/single_long" 2>/dev/null
cmp "$work/single_long/trials.csv" "$work/fail/trials.csv"
cmp "$work/single_long/summary.csv" "$work/fail/summary.csv"
echo "mpi: byte-identical"
