#!/usr/bin/env bash
# The main job: installs what is missing, builds the Release configuration, measures how a run
# scales over threads and MPI ranks, runs every experiment and writes the report
# (out/report/index.html and out/report/report.md).
#   bash scripts/main.sh            # the full run (about 10 minutes on 2 cores)
#   bash scripts/main.sh --quick    # smoke-test sizes (about a minute)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh release
bash scripts/measure_scaling.sh out >/dev/null
build/bin/arcid reproduce --out out "$@"
