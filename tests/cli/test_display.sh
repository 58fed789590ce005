#!/usr/bin/env bash
# What PNG and JPEG show: --exposure and --tonemap shape 8-bit outputs only;
# a scene that brings no light of its own is tone-mapped with Khronos PBR
# Neutral by default, one in physical units (the Cornell box) is not, and EXR
# stays the radiance whatever the display options say.
# Usage: test_display.sh XILIGHT_BINARY SOURCE_DIR
set -u
xilight=$1
src=$2
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

# --validate: the layers, synchronization validation included, must stay silent (exit 3 otherwise).
quick=(--technique phong --indirect constant --size 48x48 --validate)
model=$src/scenes/hard/no_light.gltf
box=$src/scenes/cornell_box.gltf
# stat FILE KEY: settings from the display block of a --stats file
stat() { python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["display"][sys.argv[2]])' "$1" "$2"; }
less_than() { python3 -c 'import sys; sys.exit(0 if float(sys.argv[1]) < float(sys.argv[2]) else 1)' "$1" "$2"; }

expect 0 "a scene without lights" -- "$xilight" render "$model" -o "$work/model.png" "${quick[@]}" --stats "$work/model.json"
check "its default curve is khr-neutral" test "$(stat "$work/model.json" tonemap)" = khr-neutral
expect 0 "the same, clipped" -- "$xilight" render "$model" -o "$work/model_none.png" "${quick[@]}" --tonemap none \
  --stats "$work/model_none.json"
check "the curve clips fewer pixels ($(stat "$work/model.json" clipped_fraction) against $(stat "$work/model_none.json" clipped_fraction))" \
  less_than "$(stat "$work/model.json" clipped_fraction)" "$(stat "$work/model_none.json" clipped_fraction)"
check "the two PNGs differ" bash -c "! cmp -s '$work/model.png' '$work/model_none.png'"

expect 0 "the Cornell box" -- "$xilight" render "$box" -o "$work/box.png" "${quick[@]}" --stats "$work/box.json"
check "its default curve is none" test "$(stat "$work/box.json" tonemap)" = none
expect 0 "the Cornell box, --tonemap none" -- "$xilight" render "$box" -o "$work/box_none.png" "${quick[@]}" --tonemap none
check "its PNG is the clipped radiance, as before" cmp -s "$work/box.png" "$work/box_none.png"
expect 0 "the Cornell box, one stop darker" -- "$xilight" render "$box" -o "$work/box_dark.png" "${quick[@]}" \
  --exposure -1 --stats "$work/box_dark.json"
check "--exposure changes the PNG" bash -c "! cmp -s '$work/box.png' '$work/box_dark.png'"
check "the exposure is in the stats" test "$(stat "$work/box_dark.json" exposure)" = -1.0
expect 0 "ten stops darker" -- "$xilight" render "$box" -o "$work/box_black.png" "${quick[@]}" --exposure -10 \
  --stats "$work/box_black.json"
check "nothing clips ten stops down" test "$(stat "$work/box_black.json" clipped_fraction)" = 0.0

expect 0 "EXR" -- "$xilight" render "$box" -o "$work/plain.exr" "${quick[@]}"
expect 0 "EXR with display options" -- "$xilight" render "$box" -o "$work/shaped.exr" "${quick[@]}" --tonemap aces --exposure 3
# (EXR files carry their own metadata: the pixels are compared.)
expect 0 "the two EXRs compared" -- "$xilight" diff "$work/plain.exr" "$work/shaped.exr"
has "$work/out" "max 0 at" "EXR stays the radiance: the display options change no pixel"

expect 64 "an unknown curve" -- "$xilight" render "$box" -o "$work/x.png" "${quick[@]}" --tonemap reinhard
has "$work/err" "--tonemap" "the error names the option"
expect 64 "an exposure out of range" -- "$xilight" render "$box" -o "$work/x.png" "${quick[@]}" --exposure 100
check "no output was written for the bad options" test ! -e "$work/x.png"

finish
