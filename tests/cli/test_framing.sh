#!/usr/bin/env bash
# Framing: a file without a camera is seen from a three-quarter view (three
# faces of a cube, not one); --fit frames the whole scene whatever camera the
# file has; --camera-position alone aims at the centre of the bounds.
# Usage: test_framing.sh XILIGHT_BINARY SOURCE_DIR
set -u
xilight=$1
src=$2
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

scenes() { python3 "$(dirname "$0")/framing_scenes.py" "$@"; }
scenes write "$work"
# --sky 0: a black background, so that the cube's pixels are the lit ones.
light=(--technique phong --shadow-map 256 --indirect constant --ambient 0.5 --light-position 4,6,5 --sky 0)
lit=("${light[@]}" --size 64x64)

expect 0 "a cube without a camera" -- "$xilight" render "$work/cube.gltf" -o "$work/default.png" "${lit[@]}"
check "the default camera shows the red, green and blue faces (from above and to the side)" \
  test "$(scenes faces "$work/default.png")" = "red green blue"
# The default camera is framed for the image's shape, as --fit frames it.
for size in 128x32 32x128; do
  expect 0 "a cube without a camera at $size" -- "$xilight" render "$work/cube.gltf" -o "$work/default_$size.png" \
    "${light[@]}" --size "$size" --stats "$work/default_$size.json" -v
  has "$work/err" "camera: the default (the file has none)" "-v says the camera is the default one"
  check "--stats says the reframed camera is the default one" \
    python3 -c 'import json, sys; sys.exit(0 if json.load(open(sys.argv[1]))["camera"]["default"] else 1)' \
    "$work/default_$size.json"
  expect 0 "the same with --fit" -- "$xilight" render "$work/cube.gltf" -o "$work/fit_$size.png" "${light[@]}" \
    --size "$size" --fit
  check "at $size the default camera frames the cube as --fit does" cmp -s "$work/default_$size.png" "$work/fit_$size.png"
done
read -r border all <<<"$(scenes border "$work/default_32x128.png")"
check "a tall image holds the whole cube: no lit border pixel ($border)" test "$border" -eq 0
expect 0 "the camera looking straight down -z" -- "$xilight" render "$work/cube.gltf" -o "$work/front.png" \
  "${lit[@]}" --camera-position 0,0,5
check "straight down -z shows only the blue face" test "$(scenes faces "$work/front.png")" = "blue"

expect 0 "the cropping camera" -- "$xilight" render "$work/cropped.gltf" -o "$work/cropped.png" "${lit[@]}"
read -r border all <<<"$(scenes border "$work/cropped.png")"
check "the file's 18-degree camera crops the cube ($border lit border pixels)" test "$border" -gt 0
expect 0 "the cropping camera with --fit" -- "$xilight" render "$work/cropped.gltf" -o "$work/fit.png" "${lit[@]}" --fit
read -r border all <<<"$(scenes border "$work/fit.png")"
check "with --fit the cube is whole: no lit border pixel" test "$border" -eq 0
check "with --fit the cube fills a fair part of the image ($all of 4096 pixels)" test "$all" -gt 400
expect 0 "--fit keeps the file camera's view direction" -- "$xilight" render "$work/cropped.gltf" -o "$work/fit.png" \
  "${lit[@]}" --fit -v
has "$work/err" "camera: 0, 0, " "--fit moves the camera along the file's view axis"
expect 0 "--fit in a wide image" -- "$xilight" render "$work/cropped.gltf" -o "$work/wide.png" "${light[@]}" --fit --size 128x32
read -r border all <<<"$(scenes border "$work/wide.png")"
check "with --fit a wide image holds the whole cube too" test "$border" -eq 0

expect 0 "--camera-position alone" -- "$xilight" render "$work/cube.gltf" -o "$work/aimed.png" "${lit[@]}" \
  --camera-position 4,3,5
expect 0 "--camera-position with the bounds' centre as the target" -- "$xilight" render "$work/cube.gltf" \
  -o "$work/targeted.png" "${lit[@]}" --camera-position 4,3,5 --camera-target 0,0,0
check "--camera-position alone aims at the centre of the bounds" cmp -s "$work/aimed.png" "$work/targeted.png"
expect 0 "--camera-position with +y up given" -- "$xilight" render "$work/cropped.gltf" -o "$work/upright.png" "${lit[@]}" \
  --camera-position 4,3,5 --camera-up 0,1,0
expect 0 "--camera-position alone, from a file whose camera is rolled" -- "$xilight" render "$work/rolled.gltf" \
  -o "$work/unrolled.png" "${lit[@]}" --camera-position 4,3,5
check "--camera-position alone stands the camera upright, whatever the file's camera's roll" \
  cmp -s "$work/upright.png" "$work/unrolled.png"
# --camera picks one of the file's cameras, by index or by name.
expect 0 "the first camera" -- "$xilight" render "$work/two_cameras.gltf" -o "$work/first.png" "${lit[@]}"
check "the first camera shows the blue (+Z) face only" test "$(scenes faces "$work/first.png")" = "blue"
expect 0 "--camera 1" -- "$xilight" render "$work/two_cameras.gltf" -o "$work/second.png" "${lit[@]}" --camera 1
check "--camera 1 shows the red (+X) face only" test "$(scenes faces "$work/second.png")" = "red"
expect 0 "--camera side" -- "$xilight" render "$work/two_cameras.gltf" -o "$work/side.png" "${lit[@]}" --camera side
check "--camera side is --camera 1" cmp -s "$work/second.png" "$work/side.png"
expect 64 "--camera that the file lacks" -- "$xilight" render "$work/two_cameras.gltf" -o "$work/x.png" --camera top
has "$work/err" "--camera: the scene has no camera 'top'; its cameras: 0 'front', 1 'side'" "the error lists the cameras"
check "no image is written" test ! -e "$work/x.png"

# Far from the file's origin: the cube moved by 2^30 units in a root node.
# Points on the command line and in --stats are the file's; render space puts
# the cube exactly where it lies at the origin (the offset is on its
# power-of-two grid), so the image is the near one bit for bit.
python3 - "$work/cube.gltf" "$work/far_cube.gltf" <<'PY'
import json, sys
document = json.load(open(sys.argv[1]))
roots = document["scenes"][0]["nodes"]
document["nodes"].append({"name": "far", "translation": [2.0 ** 30, 2.0 ** 29, -2.0 ** 30], "children": roots})
document["scenes"][0]["nodes"] = [len(document["nodes"]) - 1]
json.dump(document, open(sys.argv[2], "w"))
PY
far_light=("${light[@]:0:8}" --light-position 1073741828,536870918,-1073741819 --sky 0 --size 64x64)
expect 0 "the far cube, camera and light given in the file's coordinates" -- "$xilight" render "$work/far_cube.gltf" \
  -o "$work/far.png" "${far_light[@]}" --camera-position 1073741828,536870915,-1073741819 --stats "$work/far.json" -v
check "the far cube renders the near one bit for bit" cmp -s "$work/aimed.png" "$work/far.png"
has "$work/err" "render space: the file's coordinates less 1073741824, 536870912, -1073741824" "-v says where render space lies"
check "--stats gives the camera in the file's coordinates" python3 -c "
import json, sys
assert json.load(open(sys.argv[1]))['camera']['position'] == [1073741828, 536870915, -1073741819]
" "$work/far.json"
expect 64 "--camera-position at the centre, alone" -- "$xilight" render "$work/cube.gltf" -o "$work/x.png" \
  "${lit[@]}" --camera-position 0,0,0
has "$work/err" "--camera-position is the centre of the scene's bounds; give --camera-target too" "the error says why"

finish
