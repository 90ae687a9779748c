#!/usr/bin/env bash
# The main job: installs what is missing, builds the Release configuration, measures how a run
# scales over threads and MPI ranks, times every fitter (arcid-bench), runs every experiment and
# writes the report (out/report/index.html and out/report/report.md).
#   bash scripts/main.sh            # the full run (about 11 minutes on 2 cores, build included)
#   bash scripts/main.sh --quick    # smoke-test sizes, shortened benchmarks
set -euo pipefail
cd "$(dirname "$0")/.."
# Only the two programs it runs: the tests are the test command's to build.
bash scripts/build.sh release arcid arcid-bench
mkdir -p out
bash scripts/measure_scaling.sh out >/dev/null
bench=(--benchmark_out=out/bench.json --summary=out/bench.md --report_dir=out/benchmarks)
[ "${1:-}" != "--quick" ] || bench+=(--benchmark_min_time=0.01)
build/bin/arcid-bench "${bench[@]}" >/dev/null
build/bin/arcid reproduce --out out "$@"
