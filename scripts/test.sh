#!/usr/bin/env bash
# One command: installs what is needed, builds, and runs every test.
# Usage: scripts/test.sh [PRESET]   (release, or debug-asan for the sanitizers)
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
bash scripts/build.sh "$preset"
ctest --preset "$preset" --parallel "$(nproc)"
