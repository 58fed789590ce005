#!/usr/bin/env bash
# Configures and builds xilight with a CMake preset (default: release).
# Without targets it builds everything (tests, benchmarks); with targets, only
# those and what they need (scripts/render-cornell-box.sh builds `xilight`).
# Usage: scripts/build.sh [PRESET [TARGET...]]
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
shift || true
bash scripts/install-deps.sh
cmake --preset "$preset" >/dev/null
targets=()
[ $# -eq 0 ] || targets=(--target "$@")
cmake --build --preset "$preset" --parallel "$(nproc)" "${targets[@]}"
