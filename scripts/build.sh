#!/usr/bin/env bash
# Configures and builds one CMake preset (default: release, in build/): every target, or only
# the targets named after the preset. ARCID_WERROR=ON in the environment makes warnings errors
# (CI sets it).
#   bash scripts/build.sh [preset [target ...]]
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
[ "$#" -eq 0 ] || shift
bash scripts/deps.sh
# ccache, where installed, makes rebuilds in fresh clones and worktrees cheap; it is optional.
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake --preset "$preset" -DARCID_WERROR="${ARCID_WERROR:-OFF}" "${launcher[@]}" >/dev/null
build_args=(--preset "$preset" -j "$(nproc)")
[ "$#" -eq 0 ] || build_args+=(--target "$@")
cmake --build "${build_args[@]}"
