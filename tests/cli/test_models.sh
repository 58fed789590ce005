#!/usr/bin/env bash
# glTF models as a user renders them, with default options at 400x400: each
# of scenes/models/ loads without a warning about what it uses, renders under
# the validation layers (synchronization validation too) and clips at most 1%
# of its pixels; a broken texture fails naming the file and the image, and
# writes nothing.
# Usage: test_models.sh XILIGHT_BINARY SOURCE_DIR
set -u
xilight=$1
src=$2
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

models=$src/scenes/models
clipped() { python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["display"]["clipped_fraction"])' "$1"; }
at_most() { python3 -c 'import sys; sys.exit(0 if float(sys.argv[1]) <= float(sys.argv[2]) else 1)' "$1" "$2"; }

for model in textured_box.gltf textured_box.glb textured_box_external/textured_box.gltf texcoords_box.gltf \
  texture_transform.gltf mr_spheres.gltf textured_pbr.gltf vertex_colors.gltf alpha_modes.gltf; do
  name=${model//\//_}
  expect 0 "$model" -- "$xilight" render "$models/$model" -o "$work/$name.png" --size 400x400 --validate \
    --stats "$work/$name.json"
  # The default camera and lights are announced; nothing the model uses is ignored.
  check "$model: no warning but the default camera and light" \
    test -z "$(grep 'warning' "$work/err" | grep -v -e 'no camera' -e 'no light')"
  fraction=$(clipped "$work/$name.json")
  check "$model: $fraction of its pixels clip (at most 0.01)" at_most "$fraction" 0.01
done

# A texture whose PNG is cut short: the loader names the file and the image.
python3 - "$models/textured_box.gltf" "$work/truncated.gltf" <<'PY'
import base64, json, sys
document = json.load(open(sys.argv[1]))
image = document["images"][0]
png = base64.b64decode(image["uri"].split(",", 1)[1])
image["uri"] = "data:image/png;base64," + base64.b64encode(png[: len(png) // 2]).decode()
json.dump(document, open(sys.argv[2], "w"))
PY
expect 65 "a truncated texture" -- "$xilight" render "$work/truncated.gltf" -o "$work/truncated.png"
has "$work/err" "truncated.gltf: image 0" "the error names the file and the image"
has "$work/err" "PNG" "the error says what the image is"
check "no image is written" test ! -e "$work/truncated.png"
check "one error line, no libpng lines" test "$(grep -c . "$work/err")" -eq 1

finish
