#!/usr/bin/env bash
# Installs what is missing, builds a preset (default: release) and runs its whole test suite.
#   bash scripts/test.sh            # Release build in build/
#   bash scripts/test.sh sanitize   # ASan + UBSan build in build-sanitize/
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
bash scripts/build.sh "$preset"
ctest --preset "$preset"
