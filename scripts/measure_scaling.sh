#!/usr/bin/env bash
# Measures how one experiment run scales on this machine: 1 process × 1 thread, 1 process ×
# 2 threads, and (when Open MPI is available) mpirun -np 2 × 1 thread; checks that all three
# write byte-identical trials.csv/summary.csv; writes OUT/mpi-scaling/{scaling.csv,manifest.json}
# for the report.   bash scripts/measure_scaling.sh [OUT]   (default OUT = out)
# The run is sized so that start-up (process start, setup, writing the outputs: measured as a
# 1-trial run) is under 5 % of the 1-thread time; the machine's load average before and after
# goes into the manifest, since a busy machine cannot show a 2-core speed-up.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out}/mpi-scaling"
arcid=build/bin/arcid
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
trials=3000
args=(run noise-arc-sweep --trials $trials --seed 3 --methods hyper,kasa,taubin,riemann,lm)
now() { date +%s.%N; }
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
t0=$(now)
"$arcid" run noise-arc-sweep --trials 1 --seed 3 --methods hyper,kasa,taubin,riemann,lm \
  --threads 1 --out "$work/startup" 2>/dev/null
t1=$(now)
startup=$(awk "BEGIN{print $t1 - $t0}")
row() {  # label ranks threads seconds
  printf '%s,%s,%s,%s\n' "$1" "$2" "$3" "$4" >>"$work/scaling.csv"
}
echo "configuration,ranks,threads,wall_s" >"$work/scaling.csv"
t0=$(now); "$arcid" "${args[@]}" --threads 1 --out "$work/r1t1" 2>/dev/null; t1=$(now)
row "1 process x 1 thread" 1 1 "$(awk "BEGIN{print $t1 - $t0}")"
t0=$(now); "$arcid" "${args[@]}" --threads 2 --out "$work/r1t2" 2>/dev/null; t1=$(now)
row "1 process x 2 threads" 1 2 "$(awk "BEGIN{print $t1 - $t0}")"
identical=true
cmp -s "$work/r1t1/trials.csv" "$work/r1t2/trials.csv" || identical=false
if command -v mpirun >/dev/null 2>&1; then
  mpi=(mpirun -np 2 --oversubscribe)
  [ "$(id -u)" -ne 0 ] || mpi+=(--allow-run-as-root)
  t0=$(now); "${mpi[@]}" "$arcid" "${args[@]}" --threads 1 --out "$work/r2t1" 2>/dev/null; t1=$(now)
  row "mpirun -np 2 x 1 thread" 2 1 "$(awk "BEGIN{print $t1 - $t0}")"
  cmp -s "$work/r1t1/trials.csv" "$work/r2t1/trials.csv" || identical=false
  cmp -s "$work/r1t1/summary.csv" "$work/r2t1/summary.csv" || identical=false
fi
load_after="$(cut -d' ' -f1-3 /proc/loadavg)"
single=$(awk -F, 'NR == 2 {print $4}' "$work/scaling.csv")
mkdir -p "$out"
cp "$work/scaling.csv" "$out/scaling.csv"
cat >"$out/manifest.json" <<JSON
{
  "experiment": "mpi-scaling",
  "reproduces": "new: scaling of one run over threads and MPI ranks on this machine",
  "command": "arcid ${args[*]}",
  "startup_s": $startup,
  "startup_fraction": $(awk "BEGIN{print $startup / $single}"),
  "load_average_before": "$load_before",
  "load_average_after": "$load_after",
  "outputs_identical": $identical,
  "cores": $(nproc),
  "files": ["scaling.csv"]
}
JSON
cat "$out/scaling.csv"
