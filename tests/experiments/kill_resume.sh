#!/usr/bin/env bash
# A run killed with SIGKILL at pseudo-random points, or stopped with SIGINT, and then finished
# with --resume writes trials.csv and summary.csv byte-identical to an uninterrupted run.
set -euo pipefail
arcid="$1"
trials="${2:-20000}"  # long enough a run to be killed in the middle (fewer under ASan)
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
args=(run fitter-comparison --trials "$trials" --seed 11 --threads 2 --methods hyper,kasa,taubin)
start=$(date +%s%N)
"$arcid" "${args[@]}" --out "$work/ref" 2>/dev/null
duration_us=$(( ($(date +%s%N) - start) / 1000 ))
RANDOM=2026  # fixed seed: the kill points are pseudo-random but reproducible
# Sleeps a pseudo-random 5..95 % of the reference run's duration.
random_sleep() { sleep "$(printf '0.%06d' $(( duration_us * (RANDOM % 91 + 5) / 100 )))"; }
[ "$duration_us" -lt 1000000 ] || random_sleep() { sleep "0.$((RANDOM % 9 + 1))"; }
for attempt in 1 2 3 4; do
  out="$work/kill$attempt"
  "$arcid" "${args[@]}" --out "$out" 2>/dev/null &
  pid=$!
  random_sleep
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  "$arcid" "${args[@]}" --out "$out" --resume 2>/dev/null
  cmp "$work/ref/trials.csv" "$out/trials.csv"
  cmp "$work/ref/summary.csv" "$out/summary.csv"
  [ ! -d "$out/.units" ] || { echo "unit files left behind in $out"; exit 1; }
done
# SIGINT: a clean stop at a unit boundary (exit 130, says how to resume), then --resume.
out="$work/sigint"
"$arcid" "${args[@]}" --out "$out" 2>"$work/sigint.err" &
pid=$!
random_sleep
kill -INT "$pid" 2>/dev/null || true
rc=0
wait "$pid" || rc=$?
if [ "$rc" -eq 130 ]; then
  grep -q -- "--resume" "$work/sigint.err" || { cat "$work/sigint.err"; exit 1; }
elif [ "$rc" -ne 0 ]; then
  echo "SIGINT run exited $rc"; cat "$work/sigint.err"; exit 1
fi  # rc 0: the run finished before the signal arrived
"$arcid" "${args[@]}" --out "$out" --resume 2>/dev/null
cmp "$work/ref/trials.csv" "$out/trials.csv"
cmp "$work/ref/summary.csv" "$out/summary.csv"
echo "kill/resume: byte-identical"
