#!/usr/bin/env bash
# The command-line side of issue 7 that needs no window: the camera and light
# options `render` gained, and the errors `view` reports before it opens one.
# Usage: test_view_options.sh XILIGHT_BINARY SOURCE_DIR
set -u
xilight=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0
expect() {  # expect CODE DESCRIPTION -- COMMAND...; stderr is kept in $work/err
  local want=$1 what=$2
  shift 3
  "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [ "$got" -eq "$want" ]; then passes=$((passes + 1)); else
    failures=$((failures + 1)); echo "FAIL: $what: exit $got, expected $want"; sed 's/^/    /' "$work/err" | head -5; fi
}
has() {  # has FILE TEXT DESCRIPTION
  if grep -qF -- "$2" "$1"; then passes=$((passes + 1)); else failures=$((failures + 1)); echo "FAIL: $3"; fi
}

box=$src/scenes/cornell_box.gltf
small=(--size 48x48 --shadow-map 128 --technique hard)

expect 0 "render --help" -- "$xilight" render --help
for option in --camera-position --camera-target --camera-up --fov --light-position; do
  has "$work/out" "$option" "render --help explains $option"
done
expect 0 "view --help" -- "$xilight" view --help
for option in --frames --screenshot --script --shaders --no-hot-reload --swapchain --play --camera-position --technique; do
  has "$work/out" "$option" "view --help explains $option"
done

expect 0 "a camera position alone aims at the scene's centre (tests/cli/test_framing.sh)" -- \
  "$xilight" render "$box" -o "$work/a.png" --camera-position 1,2,3 --size 16x16 --shadow-map 64
expect 64 "a camera position has three numbers" -- \
  "$xilight" render "$box" -o "$work/a.png" --camera-position 1,2 --camera-target 0,0,0
expect 64 "the target must differ from the position" -- \
  "$xilight" render "$box" -o "$work/a.png" --camera-position 1,2,3 --camera-target 1,2,3
expect 64 "up must not be parallel to the view" -- \
  "$xilight" render "$box" -o "$work/a.png" --camera-position 0,0,0 --camera-target 0,5,0 --camera-up 0,1,0
expect 64 "a light position has three numbers" -- "$xilight" render "$box" -o "$work/a.png" --light-position up
expect 64 "the field of view is in (0, 179]" -- "$xilight" render "$box" -o "$work/a.png" --fov 200

expect 0 "plain render" -- "$xilight" render "$box" -o "$work/plain.png" "${small[@]}"
expect 0 "render from another camera (negative coordinates after '=')" -- "$xilight" render "$box" -o \
  "$work/camera.png" "${small[@]}" --camera-position=-300,400,-700 --camera-target=278,273,280 --fov=50
expect 0 "render with the light moved" -- "$xilight" render "$box" -o "$work/light.png" "${small[@]}" \
  --light-position 150,500,200
if ! cmp -s "$work/plain.png" "$work/camera.png"; then passes=$((passes + 1)); else
  failures=$((failures + 1)); echo "FAIL: the camera options change the image"; fi
if ! cmp -s "$work/plain.png" "$work/light.png"; then passes=$((passes + 1)); else
  failures=$((failures + 1)); echo "FAIL: the light option changes the image"; fi

printf '1 key NOPE\n' >"$work/bad.txt"
expect 64 "a bad script" -- "$xilight" view "$box" --script "$work/bad.txt" --frames 1
has "$work/err" "bad.txt:1: no key is named 'NOPE'" "the script error names file and line"
printf '1 append forward.frag x\n' >"$work/append.txt"
expect 64 "append events need --shaders" -- "$xilight" view "$box" --script "$work/append.txt" --frames 1
expect 66 "a missing script" -- "$xilight" view "$box" --script "$work/none.txt"
expect 66 "a missing scene" -- "$xilight" view "$work/none.gltf" --no-hot-reload
expect 64 "a screenshot needs .png or .exr" -- "$xilight" view "$box" --screenshot "$work/a.bmp"
expect 64 "--play needs a file with an animation" -- "$xilight" view "$box" --play --no-hot-reload
has "$work/err" "cornell_box.gltf: --play: the file has no animations" "the --play error names the file"
printf '1 time -1\n' >"$work/time.txt"
expect 64 "a script's time is a number >= 0" -- "$xilight" view "$box" --script "$work/time.txt" --frames 1
has "$work/err" "time.txt:1: 'time' takes the seconds to pose the animation at, a number >= 0; got '-1'" \
  "the time error names file and line"

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
