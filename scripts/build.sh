#!/usr/bin/env bash
# Configures and builds one CMake preset (default: release, in build/). ARCID_WERROR=ON in the
# environment makes warnings errors (CI sets it).
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
bash scripts/deps.sh
# ccache, where installed, makes rebuilds in fresh clones and worktrees cheap; it is optional.
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake --preset "$preset" -DARCID_WERROR="${ARCID_WERROR:-OFF}" "${launcher[@]}" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
