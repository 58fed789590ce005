#!/usr/bin/env bash
# One command: installs what is needed, builds, and runs every test.
# Usage: scripts/test.sh [PRESET]   (release, or debug-asan for the sanitizers)
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
bash scripts/build.sh "$preset"
# This script installed the device (lavapipe): a test that finds none fails
# here instead of skipping. The tools the tests need fail them when missing.
export XILIGHT_REQUIRE_DEVICE=1
ctest --preset "$preset" --parallel "$(nproc)"
