#!/usr/bin/env bash
# Runs one libFuzzer target for a fixed number of inputs, starting from the committed seed
# corpus (read-only: new inputs go to a scratch directory that is removed afterwards).
#   run_fuzz.sh TARGET SEED_CORPUS_DIR RUNS
# -seed fixes libFuzzer's mutation sequence so a CTest failure reproduces; -timeout makes a
# hang (one input taking over 10 s) a reported failure rather than a stuck test.
set -euo pipefail
target="$1" seeds="$2" runs="$3"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
rc=0
"$target" -seed=1 -runs="$runs" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
  -artifact_prefix="$scratch/" "$scratch" "$seeds" >"$scratch/log" 2>&1 || rc=$?
tail -n 30 "$scratch/log"
# The pass rule is the fuzzer's exit code (a crash, a timeout, a leak at exit or a sanitizer
# report is non-zero) AND its completion line; CTest then honours this script's exit code.
if [ "$rc" -eq 0 ] && ! grep -Eq "^Done [0-9]+ runs" "$scratch/log"; then
  echo "fuzzer exited 0 without completing its runs"
  rc=1
fi
if [ "$rc" -ne 0 ]; then
  for crash in "$scratch"/crash-* "$scratch"/timeout-* "$scratch"/oom-* "$scratch"/leak-*; do
    [ -e "$crash" ] && { echo "failing input ($crash), base64:"; base64 "$crash"; }
  done
  exit "$rc"
fi
