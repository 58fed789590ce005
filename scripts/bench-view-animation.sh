#!/usr/bin/env bash
# What playing an animation costs in `xilight view` (docs/viewer.md,
# "Animations"): Debian's AnimatedMorphCube and simple_skin
# (assimp-testmodels) at 800x800 under Xvfb, 60 frames a run, paused and
# playing (--play: a new pose every frame), three runs of each in turn.
# Prints a Markdown table of the medians of the viewer's "ms a frame".
# Usage: scripts/bench-view-animation.sh [XILIGHT_BINARY]
set -eu
xilight=${1:-build/release/engine/app/xilight}
models=/usr/share/assimp/models/glTF2
[ -d "$models" ] || { echo "no $models: install assimp-testmodels (scripts/install-deps.sh)" >&2; exit 1; }
command -v xvfb-run >/dev/null || { echo "xvfb-run is missing (scripts/install-deps.sh)" >&2; exit 1; }
ms_a_frame() {  # MODEL [--play]
  xvfb-run -a -s "-screen 0 1024x768x24" "$xilight" view "$@" --size 800x800 --frames 60 --no-hot-reload 2>&1 |
    grep -o '[0-9.]* ms a frame' | cut -d' ' -f1
}
median() { printf '%s\n' "$@" | sort -g | sed -n 2p; }
echo "| model | paused | playing | a new pose costs |"
echo "|---|---|---|---|"
for model in glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf simple_skin/simple_skin.gltf; do
  paused=() playing=()
  for _ in 1 2 3; do
    paused+=("$(ms_a_frame "$models/$model")")
    playing+=("$(ms_a_frame "$models/$model" --play)")
  done
  p=$(median "${paused[@]}") q=$(median "${playing[@]}")
  awk -v m="$(basename "$model" .gltf)" -v p="$p" -v q="$q" 'BEGIN { printf "| %s | %s ms | %s ms | %.1f ms |\n", m, p, q, q - p }'
done
