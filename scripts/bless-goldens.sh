#!/usr/bin/env bash
# Re-renders golden images and replaces them (and tests/golden/DRIVER).
# Usage: scripts/bless-goldens.sh [NAME...]   e.g. cornell_box_seed; none: all
# Review the new images (git diff shows which changed) before committing.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh release
regex='^golden[.]'
if [ $# -gt 0 ]; then
  regex="^golden[.]($(IFS='|'; echo "$*"))\$"
fi
XILIGHT_BLESS=1 ctest --test-dir build/release -R "$regex" --output-on-failure
