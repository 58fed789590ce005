#!/usr/bin/env bash
# One command: installs what is needed, builds, and runs every test.
# Usage: scripts/test.sh [PRESET]   (release, or debug-asan for the sanitizers)
# Every test must run: this script installed the device (lavapipe) and the
# tools the tests need, so a test that skips is a failure here.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
bash scripts/build.sh "$preset"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
ctest --preset "$preset" --parallel "$(nproc)" 2>&1 | tee "$log" || status=$?
if grep -q '(Skipped)' "$log"; then
  echo "test.sh: these tests skipped, although this script installed what they need:"
  grep '(Skipped)' "$log" | sed 's/^/    /'
  [ "$status" -ne 0 ] || status=1
fi
exit "$status"
