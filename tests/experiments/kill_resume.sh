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
"$arcid" "${args[@]}" --out "$work/ref" 2>"$work/ref.err" ||
  { echo "reference run failed"; cat "$work/ref.err"; exit 1; }
duration_us=$(( ($(date +%s%N) - start) / 1000 ))
RANDOM=2026  # fixed seed: the kill points are pseudo-random but reproducible
# Sleeps a pseudo-random 5..95 % of the reference run's duration.
random_sleep() { sleep "$(printf '0.%06d' $(( duration_us * (RANDOM % 91 + 5) / 100 )))"; }
[ "$duration_us" -lt 1000000 ] || random_sleep() { sleep "0.$((RANDOM % 9 + 1))"; }
partial=0
for attempt in 1 2 3 4; do
  out="$work/kill$attempt"
  "$arcid" "${args[@]}" --out "$out" 2>/dev/null &
  pid=$!
  random_sleep
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  # A kill that left a partial run: saved units, no manifest; the resume must reuse them.
  # (No .units yet, or already cleaned up by a run that finished first: zero saved units. find
  # fails on a missing directory, which under pipefail would end the script without a word.)
  saved=0
  [ ! -d "$out/.units" ] || saved=$(find "$out/.units" -name 'unit-*.bin' | wc -l)
  if [ ! -f "$out/manifest.json" ] && [ "$saved" -gt 0 ]; then
    partial=$((partial + 1))
    # Resuming with another seed or method list refuses the units (exit 2, says what differs).
    rc=0
    "$arcid" "${args[@]/#11/12}" --out "$out" --resume >/dev/null 2>"$work/refused.err" || rc=$?
    [ "$rc" -eq 2 ] && grep -q "seed 11 there, 12 here" "$work/refused.err" ||
      { echo "resume with another seed: exit $rc"; cat "$work/refused.err"; exit 1; }
    rc=0
    "$arcid" "${args[@]/%hyper,kasa,taubin/hyper,kasa}" --out "$out" --resume >/dev/null \
      2>"$work/refused.err" || rc=$?
    [ "$rc" -eq 2 ] && grep -q "methods" "$work/refused.err" ||
      { echo "resume with other methods: exit $rc"; cat "$work/refused.err"; exit 1; }
  fi
  "$arcid" "${args[@]}" --out "$out" --resume 2>"$work/resume.err" ||
    { echo "resume failed"; cat "$work/resume.err"; exit 1; }
  if [ "$saved" -gt 0 ]; then
    reused=$(sed -n 's/.*: \([0-9]*\) of [0-9]* work units reused.*/\1/p' "$work/resume.err")
    [ "${reused:-0}" -ge "$saved" ] || { echo "resume reused ${reused:-no} of $saved saved units"; exit 1; }
  fi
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
[ "$partial" -gt 0 ] || { echo "no kill left a partial run to resume"; exit 1; }
echo "kill/resume: byte-identical"
