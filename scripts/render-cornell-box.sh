#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: installs what is needed, builds,
# and renders the Cornell box with the thesis's technique.
# Usage: scripts/render-cornell-box.sh [OUTPUT.png|OUTPUT.exr] [more xilight render options]
set -euo pipefail
cd "$(dirname "$0")/.."
output=${1:-cornell_box.png}
shift || true
bash scripts/build.sh release
binary=$PWD/build/release/engine/app/xilight
"$binary" render scenes/cornell_box.gltf -o "$output" "$@"
echo "xilight is $binary; to put it on PATH: cmake --install build/release --prefix ~/.local (then ~/.local/bin/xilight)"
