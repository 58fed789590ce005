#!/usr/bin/env bash
# `xilight view` in a real window under Xvfb, on the Vulkan device, with the
# validation layers: a scripted session orbits, zooms, flies, switches the
# technique, resizes the window 20 times (each recompiles the frame graph),
# edits a shader well and then badly, takes screenshots and copies what the
# window shows. It must exit 0
# with no validation message (object tracking reports anything left undestroyed
# when the device goes), and its screenshots must be bit for bit what
# `xilight render` makes of the same camera and settings; the window's own
# pixels (sRGB-encoded by the swapchain or by present.frag) must match them
# to one 8-bit step. The same flight through the box a million times its size
# from its file's origin gives the same screenshot.
# Usage: test_view_session.sh XILIGHT_BINARY SOURCE_DIR; exit 77 = skipped
# (no Vulkan device, unless XILIGHT_REQUIRE_DEVICE is set).
set -u
xilight=$1
src=$2
command -v xvfb-run >/dev/null || { echo "FAIL: xvfb-run is missing (Debian: xvfb xauth; scripts/install-deps.sh)"; exit 1; }
# shellcheck source=../no_device.sh
source "$src/tests/no_device.sh"
"$xilight" devices >/dev/null 2>&1 || no_device "no Vulkan device"
xvfb-run -a true >/dev/null 2>&1 || { echo "FAIL: Xvfb cannot start a display"; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0
check() {  # check DESCRIPTION COMMAND...
  local what=$1
  shift
  if "$@"; then passes=$((passes + 1)); else failures=$((failures + 1)); echo "FAIL: $what"; fi
}
log_has() { grep -qF -- "$1" "$work/log"; }
log_count() { grep -cF -- "$1" "$work/log"; }
# reproduce SHOT: runs SHOT.sh, the render command line the viewer saved,
# into SHOT.again.png. The line names the binary that ran the viewer by its
# absolute path, so it runs without xilight on PATH.
reproduce() {
  local line
  line=$(cat "$1.sh")
  [[ $line == "$(realpath "$xilight") render "* ]] || { echo "FAIL: $1.sh does not start with the binary: $line"; return 1; }
  line=${line/-o $1.png/-o $1.again.png}
  env PATH=/usr/bin:/bin bash -c "$line" >"$work/render.log" 2>&1 && cmp -s "$1.png" "$1.again.png"
}

box=$src/scenes/cornell_box.gltf
# The thesis's constant ambient: the window and a still render then agree from
# the first frame (the probes' indirect light converges over frames: below).
small=(--shadow-map 256 --samples 16 --indirect constant)
cp -r "$src/shaders" "$work/shaders"

{
  echo "1 orbit 35 12"
  echo "2 zoom 1.5"
  echo "3 key W"
  echo "4 key T"   # seed -> soft
  echo "5 key 2"   # soft -> hard
  for i in $(seq 0 19); do echo "$((6 + i)) resize $((96 + 8 * (i % 5))) $((80 + 4 * (i % 3)))"; done
  echo "26 resize 120 90"
  echo "27 screenshot $work/orbit.png"
  echo "28 key R"  # the scene's camera again
  echo "29 screenshot $work/scene_camera.png"
  echo "30 append forward.frag // an edit that changes no code"
  echo "32 append forward.frag this line is not GLSL"
  echo "34 key T"  # hard -> seed: rebuilt with the last good shaders
  echo "35 orbit -20 0"
  echo "36 key H"  # hide the panel, then copy what the window shows
  echo "37 capture $work/window.png"
} >"$work/script.txt"

xvfb-run -a -s "-screen 0 640x480x24" "$xilight" view "$box" "${small[@]}" --technique seed --size 128x96 --validate \
  --shaders "$work/shaders" --script "$work/script.txt" --frames 38 --screenshot "$work/final.png" >"$work/out" 2>"$work/log"
code=$?
check "the session exits 0 (got $code)" test "$code" -eq 0
check "no validation messages" test "$(log_count 'vulkan validation')" -eq 0
check "all 38 frames were drawn" log_has "done, 38 frames"
check "each of the 21 resizes recompiled the graph" test "$(log_count 'frame graph recompiled')" -eq 21
check "the technique switches were applied" log_has "hard, N 16"
check "the good shader edit was reloaded" log_has "shaders reloaded from $work/shaders"
check "the broken shader is reported with its file and line" log_has "forward.frag:"
check "the viewer says the last good shaders keep running" log_has "the last good shaders keep running"
check "the switch after the broken edit still rebuilt" log_has "seed, N 16"

# At the scene's camera the screenshot is what a plain `render` makes.
"$xilight" render "$box" -o "$work/plain.png" "${small[@]}" --technique hard --size 120x90 2>"$work/render.log"
check "the scene-camera screenshot equals xilight render of the same settings" cmp -s "$work/scene_camera.png" "$work/plain.png"
check "the orbit screenshot's command line names the camera" grep -q -- "--camera-position=" "$work/orbit.sh"
check "the orbit screenshot's command line reproduces it bit for bit" reproduce "$work/orbit"
check "the last screenshot (seed, after the broken edit) is reproduced too" reproduce "$work/final"
check "the orbit and scene-camera images differ" bash -c "! cmp -s '$work/orbit.png' '$work/scene_camera.png'"
# What the window shows (hardware sRGB encoding) is the screenshot, to one 8-bit step.
check "the window was captured" log_has "captured the window into $work/window.png"
check "the window (B8G8R8A8_SRGB) shows the screenshot within 1/255" \
  "$xilight" diff "$work/final.png" "$work/window.png" --fail 0.004

# The same through a UNORM swapchain, where present.frag encodes.
printf '0 key H\n1 capture %s\n' "$work/unorm_window.png" >"$work/unorm.txt"
xvfb-run -a -s "-screen 0 640x480x24" "$xilight" view "$box" "${small[@]}" --size 100x80 --validate --no-hot-reload \
  --swapchain unorm --script "$work/unorm.txt" --frames 3 --screenshot "$work/unorm.png" >"$work/out" 2>"$work/unorm.log"
code=$?
check "the UNORM session exits 0 (got $code)" test "$code" -eq 0
check "the UNORM session has no validation messages" test "$(grep -c 'vulkan validation' "$work/unorm.log")" -eq 0
check "the UNORM session used a UNORM swapchain" grep -q "UNORM (present.frag encodes sRGB)" "$work/unorm.log"
check "the window (UNORM, shader encoding) shows the screenshot within 1/255" \
  "$xilight" diff "$work/unorm.png" "$work/unorm_window.png" --fail 0.004

# Indirect light from the probes: one update a frame, so the window's image
# settles over frames onto what a still render converges to.
printf '0 key H\n30 capture %s\n' "$work/gi_window.png" >"$work/gi.txt"
xvfb-run -a -s "-screen 0 640x480x24" "$xilight" view "$box" --shadow-map 256 --size 100x80 --validate --no-hot-reload \
  --script "$work/gi.txt" --frames 31 --screenshot "$work/gi.png" >"$work/out" 2>"$work/gi.log"
code=$?
check "the probes' session exits 0 (got $code)" test "$code" -eq 0
check "the probes' session has no validation messages" test "$(grep -c 'vulkan validation' "$work/gi.log")" -eq 0
check "after 30 frames the window shows the converged still within 2/255 on 99% of its pixels" \
  "$xilight" diff "$work/gi.png" "$work/gi_window.png" --fail 0.008 --failpercent 1

# One and three frames in flight: the same frames, validation-clean (two is every session above).
for slots in 1 3; do
  xvfb-run -a -s "-screen 0 640x480x24" "$xilight" view "$box" --shadow-map 256 --size 100x80 --validate --no-hot-reload \
    --frames-in-flight "$slots" --frames 6 >"$work/out" 2>"$work/flight$slots.log"
  code=$?
  check "the session with $slots in flight exits 0 (got $code)" test "$code" -eq 0
  check "the session with $slots in flight has no validation messages" \
    test "$(grep -c 'vulkan validation' "$work/flight$slots.log")" -eq 0
  check "the session with $slots in flight says so" grep -q "6 frames in .*, $slots in flight)" "$work/flight$slots.log"
done

# A model without lights: the window and the screenshot show it through the
# default Khronos PBR Neutral curve (present.frag's twin of the PNG writer's),
# and the saved command line spells the curve out. Through both swapchains.
model=$src/scenes/hard/no_light.gltf
for chain in srgb unorm; do
  printf '0 key H\n1 capture %s\n' "$work/model_$chain.window.png" >"$work/model.txt"
  xvfb-run -a -s "-screen 0 640x480x24" "$xilight" view "$model" --technique hard --indirect constant --shadow-map 256 \
    --size 100x80 --validate --no-hot-reload --swapchain "$chain" --script "$work/model.txt" --frames 3 \
    --screenshot "$work/model_$chain.png" >"$work/out" 2>"$work/model.log"
  code=$?
  check "the model's session ($chain) exits 0 (got $code)" test "$code" -eq 0
  check "the model's session ($chain) has no validation messages" test "$(grep -c 'vulkan validation' "$work/model.log")" -eq 0
  check "the model's command line names its curve" grep -q -- "--tonemap=khr-neutral" "$work/model_$chain.sh"
  check "the model's screenshot ($chain) is reproduced by its command line" reproduce "$work/model_$chain"
  check "the model's window ($chain) shows the tone-mapped screenshot within 1/255" \
    "$xilight" diff "$work/model_$chain.png" "$work/model_$chain.window.png" --fail 0.004
done

# Far from the file's origin (issue 29): the Cornell box moved by 2^30 units,
# a million times its size, in a root node. The offset is a multiple of the
# power of two render space snaps its origin to (scene/render_space.hpp), so
# the box lands in render space exactly where it lies at the origin: the same
# orbit, zoom and flight give the same screenshot bit for bit, and so does its
# command line, which gives the camera in the file's coordinates. (Offsets off
# that grid move the box by a rounding: tests/hard/test_far_from_origin.cpp.)
python3 - "$box" "$work/far.gltf" <<'PY'
import json, sys
document = json.load(open(sys.argv[1]))
offset = 2.0 ** 30
roots = document["scenes"][0]["nodes"]
document["nodes"].append({"name": "far_from_origin", "translation": [offset, 0.5 * offset, -offset], "children": roots})
document["scenes"][0]["nodes"] = [len(document["nodes"]) - 1]
json.dump(document, open(sys.argv[2], "w"))
PY
for place in near far; do
  scene=$box
  [[ $place == far ]] && scene=$work/far.gltf
  printf '1 orbit 35 12\n2 zoom 1.5\n3 key W\n4 key W\n5 screenshot %s\n' "$work/$place.png" >"$work/$place.txt"
  xvfb-run -a -s "-screen 0 640x480x24" "$xilight" -v view "$scene" "${small[@]}" --size 128x96 --validate \
    --no-hot-reload --script "$work/$place.txt" --frames 6 >"$work/out" 2>"$work/$place.log"
  code=$?
  check "the $place session exits 0 (got $code)" test "$code" -eq 0
  check "the $place session has no validation messages" test "$(grep -c 'vulkan validation' "$work/$place.log")" -eq 0
done
check "the far session says where render space lies" grep -q "render space: the file's coordinates less" "$work/far.log"
check "the far screenshot is the near one bit for bit" cmp -s "$work/near.png" "$work/far.png"
check "the far screenshot's command line gives the camera in the file's coordinates" \
  grep -q -- "--camera-position=10737[0-9]\{5\}" "$work/far.sh"
check "the far screenshot's command line makes it again bit for bit" reproduce "$work/far"

# Animation (issue 27): SPACE plays the morph targets of Debian's
# AnimatedMorphCube (assimp-testmodels, which scripts/install-deps.sh installs)
# by the wall clock, each pose the file loaded again and drawn with the
# pipelines and probes of the pose before; a script's `time` event pauses at
# a set time. Whatever time playing stopped at, the screenshot's command line
# names it and renders the same image, and so does `render --time 1`.
morph=/usr/share/assimp/models/glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf
{
  echo "1 key SPACE"
  echo "12 key SPACE"
  echo "13 screenshot $work/played.png"
  echo "14 time 1"
  echo "15 screenshot $work/posed.png"
  echo "16 key SPACE"
  echo "17 capture $work/playing_window.png"
} >"$work/play.txt"
xvfb-run -a -s "-screen 0 640x480x24" "$xilight" view "$morph" "${small[@]}" --size 96x96 --validate --no-hot-reload \
  --script "$work/play.txt" --frames 20 >"$work/out" 2>"$work/play.log"
code=$?
check "the animation session exits 0 (got $code)" test "$code" -eq 0
check "the animation session has no validation messages" test "$(grep -c 'vulkan validation' "$work/play.log")" -eq 0
check "SPACE started the animation" grep -q "playing animation 0 'Square' at 0 s" "$work/play.log"
check "SPACE paused it later" grep -q "paused animation 0 'Square' at [0-9.]* s" "$work/play.log"
check "the time event paused it at 1 s" grep -q "paused the animation at 1 s" "$work/play.log"
check "the window was copied while it played" test -s "$work/playing_window.png"
check "the played screenshot's command line names the animation and a time after 0" \
  grep -q -- "--animation=0 --time=0*[.0-9]*[1-9]" "$work/played.sh"
check "the played screenshot is reproduced by its command line" reproduce "$work/played"
"$xilight" render "$morph" -o "$work/morph_1.png" "${small[@]}" --size 96x96 --time 1 \
  $(grep -o -- "--camera-[a-z]*=[^ ]*\|--fov=[^ ]*" "$work/posed.sh") 2>"$work/render.log"
check "the screenshot at the time event is render --time 1 bit for bit" cmp -s "$work/posed.png" "$work/morph_1.png"
"$xilight" render "$morph" -o "$work/morph_0.png" "${small[@]}" --size 96x96 --time 0 \
  $(grep -o -- "--camera-[a-z]*=[^ ]*\|--fov=[^ ]*" "$work/posed.sh") 2>"$work/render.log"
check "the pose at 1 s is not the one at 0 s" bash -c "! cmp -s '$work/posed.png' '$work/morph_0.png'"
printf '1 time 2\n' >"$work/still.txt"
xvfb-run -a -s "-screen 0 640x480x24" "$xilight" view "$box" "${small[@]}" --size 64x64 --no-hot-reload \
  --script "$work/still.txt" --frames 3 >"$work/out" 2>"$work/still.log"
check "a time event on a scene without animations says so" grep -q "time 2: the scene has no animation" "$work/still.log"

if [ "$failures" -ne 0 ]; then sed 's/^/    /' "$work/log" "$work/gi.log" "$work/model.log" "$work/play.log" | tail -40; fi
echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
