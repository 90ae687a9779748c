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
"$target" -seed=1 -runs="$runs" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
  -artifact_prefix="$scratch/" "$scratch" "$seeds" 2>&1 | tail -n 30
status="${PIPESTATUS[0]}"
if [ "$status" -ne 0 ]; then
  for crash in "$scratch"/crash-* "$scratch"/timeout-* "$scratch"/oom-*; do
    [ -e "$crash" ] && { echo "failing input ($crash), base64:"; base64 "$crash"; }
  done
  exit "$status"
fi
