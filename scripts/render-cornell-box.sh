#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: installs what is needed, builds
# the xilight binary (not the tests: scripts/test.sh builds those), and
# renders the Cornell box.
# Usage: scripts/render-cornell-box.sh [OUTPUT.png|OUTPUT.exr] [more xilight render options]
set -euo pipefail
cd "$(dirname "$0")/.."
output=${1:-cornell_box.png}
shift || true
bash scripts/build.sh release xilight
binary=$PWD/build/release/engine/app/xilight
"$binary" render scenes/cornell_box.gltf -o "$output" "$@"
echo "xilight is $binary; to put it on PATH: cmake --install build/release --prefix ~/.local (then ~/.local/bin/xilight)"
