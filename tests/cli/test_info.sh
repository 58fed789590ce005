#!/usr/bin/env bash
# xilight info: what a glTF file holds, as xilight reads it, with no Vulkan
# device (the runs see no driver): the Cornell box's camera, area light,
# materials and triangles; a Khronos sample's animation, morph targets and
# orthographic camera; a missing or broken file fails with one line.
# Usage: test_info.sh XILIGHT_BINARY SOURCE_DIR
set -u
xilight=$1
src=$2
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
# No Vulkan driver: info must not need one.
export VK_ICD_FILENAMES=/nonexistent.json VK_DRIVER_FILES=/nonexistent.json

expect 0 "info on the Cornell box, without a Vulkan driver" -- "$xilight" info "$src/scenes/cornell_box.gltf"
has "$work/out" "extensions used: KHR_materials_emissive_strength" "the extensions the file uses"
has "$work/out" "geometry: 32 triangles, 64 vertices in 8 primitives (from 8 meshes on 9 nodes)" "the triangle count"
has "$work/out" "bounds: 0, 0, 0 to 556, 548.8, 559.2" "the bounds, in the file's units"
has "$work/out" "0 'table_4_1' (used unless --camera picks another): at 278, 273, -800 looking along 0, 0, 1" \
  "the file's camera, with its position and direction"
has "$work/out" "0 (mesh 7 'light' primitive 0): area, 2 triangles around 278, 548.8, 279.5" "the area light"
has "$work/out" "materials: 4" "the material count"
has "$work/out" "3 'light': base colour 0.885809, 0.698859, 0.666422, metallic 0, roughness 1, emission 18.387" \
  "a material's values"
has "$work/out" "animations: 0" "no animations"
check "the Cornell box loads without a warning" test ! -s "$work/err"

samples=/usr/share/assimp/models/glTF2
if [ ! -d "$samples" ]; then
  echo "FAIL: $samples is missing (Debian's assimp-testmodels; bash scripts/install-deps.sh installs it)"
  exit 1
fi
expect 0 "info on AnimatedMorphCube" -- "$xilight" info "$samples/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf"
has "$work/out" "animation 0 'Square': 1 channel, 4.2 s" "the animation, its channels and its length"
has "$work/out" "morph targets: on 1 primitives" "the morph targets"
has "$work/out" "cameras: 0 (a default one frames the scene)" "no camera of its own"
has "$work/out" "lights: 0 (a default sun and sky light the scene)" "no light of its own"
has "$work/err" "warning: animations are not played: the scene is drawn at rest (1 animation; first: animation 0 'Square'); --time SECONDS poses it, xilight view --play plays it" \
  "the loader warns that the animation is not played"
expect 0 "info on Cameras.gltf" -- "$xilight" info "$samples/cameras/Cameras.gltf"
has "$work/out" "1: at 0.5, 0.5, 3 looking along 0, 0, -1, up 0, 1, 0, orthographic, 2 units tall" \
  "the orthographic camera is listed with its height"
expect 0 "info on ClearCoatTest" -- "$xilight" info "$samples/ClearCoat-glTF/ClearCoatTest.gltf"
has "$work/out" "1 'Simple_Coated': base colour 0.5, 0.02, 0.01, metallic 0, roughness 0.44, clear coat 1 of roughness 0.03" \
  "a material's clear coat"
python3 - "$src/scenes/cornell_box.gltf" "$work/unread.gltf" <<'PY'
import json, sys
document = json.load(open(sys.argv[1]))
document["extensionsUsed"].append("KHR_materials_transmission")
json.dump(document, open(sys.argv[2], "w"))
PY
expect 0 "info on a file using an extension xilight does not read" -- "$xilight" info "$work/unread.gltf"
has "$work/out" "extensions not read: KHR_materials_transmission" "the extensions xilight does not read"
expect 0 "info on the specular-glossiness BoxTextured" -- "$xilight" info \
  "$samples/BoxTextured-glTF-pbrSpecularGlossiness/BoxTextured.gltf"
has "$work/out" "0 'Texture': base colour 1, 1, 1, metallic 1, roughness 1; textures: baseColorTexture, metallicRoughnessTexture" \
  "its material converted to metallic-roughness textures"
expect 0 "info on the textured box" -- "$xilight" info "$src/scenes/models/textured_box.gltf"
has "$work/out" "textures: baseColorTexture" "a material's textures"

expect 66 "a missing file" -- "$xilight" info "$work/none.gltf"
check "one line naming the file" test "$(grep -c . "$work/err")" -eq 1 -a "$(grep -c "none.gltf" "$work/err")" -eq 1
check "nothing on stdout" test ! -s "$work/out"
printf '{"asset": {"version": "2.0"}, "nodes": [{"mesh": 7}]}' >"$work/broken.gltf"
expect 65 "a broken file" -- "$xilight" info "$work/broken.gltf"
check "one line naming the file" test "$(grep -c . "$work/err")" -eq 1 -a "$(grep -c "broken.gltf" "$work/err")" -eq 1
check "nothing on stdout" test ! -s "$work/out"
expect 64 "info without a file" -- "$xilight" info

finish
