#!/usr/bin/env bash
# The main job: installs what is missing, builds the Release configuration and runs it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh release
build/bin/arcid list
build/bin/arcid fit2d --method hyper --input data/arc60_sigma006.csv
