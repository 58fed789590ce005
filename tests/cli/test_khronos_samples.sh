#!/usr/bin/env bash
# The glTF files of Debian's assimp-testmodels (Khronos samples, the Asset
# Generator's primitive modes, and broken files), as a user renders them at
# default options, under the validation layers (synchronization validation
# too): each renders with at most 1% of its pixels clipped and no validation
# message, or fails with one line naming the file and the problem and writes
# nothing. A
# table of every file's outcome is printed. Then the files whose features
# xilight does not draw say so, the triangle strips and fans render the
# square the triangle lists render, the animated samples pose at 1 s, the
# Draco-compressed engine renders the uncompressed one, a sheen is drawn, and gltfpack's
# meshopt-compressed copies render the originals.
# Usage: test_khronos_samples.sh XILIGHT_BINARY SOURCE_DIR GOLDEN_TOLERANCE...
set -u
xilight=$1
shift 2
tolerance=("$@")
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

samples=/usr/share/assimp/models/glTF2
if [ ! -d "$samples" ]; then
  echo "FAIL: $samples is missing (Debian's assimp-testmodels; bash scripts/install-deps.sh installs it)"
  exit 1
fi
clipped() { python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["display"]["clipped_fraction"])' "$1"; }
at_most() { python3 -c 'import sys; sys.exit(0 if float(sys.argv[1]) <= float(sys.argv[2]) else 1)' "$1" "$2"; }
# within GOLDEN ACTUAL TOLERANCE...: xilight diff passes or warns (failing pixels within --failpercent).
within() {
  "$xilight" diff "$@" -q
  [ $? -le 1 ]
}

printf '%-72s %-8s %-8s %s\n' "file" "outcome" "clipped" "warnings, or the error"
mapfile -t files < <(cd "$samples" && find . \( -name '*.gltf' -o -name '*.glb' \) | sed 's|^\./||' | sort)
for file in "${files[@]}"; do
  name=${file//\//_}
  "$xilight" render "$samples/$file" -o "$work/$name.png" --size 200x200 --validate --stats "$work/$name.json" \
    >"$work/out" 2>"$work/$name.err"
  code=$?
  check "$file: no validation message" test "$code" -ne 3
  grep -v -e '^xilight: device:' -e '^xilight: wrote ' "$work/$name.err" >"$work/said"
  if [ "$code" -eq 0 ]; then
    fraction=$(clipped "$work/$name.json")
    printf '%-72s %-8s %-8s %s\n' "$file" rendered "$fraction" "$(grep -c 'warning' "$work/said")"
    check "$file: $fraction of its pixels clip (at most 0.01)" at_most "$fraction" 0.01
  else
    printf '%-72s %-8s %-8s %s\n' "$file" "exit $code" - "$(cut -c1-160 "$work/said" | sed "s|$samples/||")"
    check "$file: one line, naming the file" \
      test "$(grep -c . "$work/said")" -eq 1 -a "$(grep -cF "xilight: $samples/$file: " "$work/said")" -eq 1
    check "$file: no image is written" test ! -e "$work/$name.png"
  fi
done

# What xilight does not draw is said, not dropped.
said() {  # said FILE TEXT: FILE's render said TEXT
  has "$work/${1//\//_}.err" "$2" "$1 says what it loses"
}
check "ClearCoatTest's coat normal texture is read, not dropped with a warning" \
  test "$(grep -c 'clearcoatNormalTexture' "$work/ClearCoat-glTF_ClearCoatTest.gltf.err")" -eq 0
check "the specular-glossiness BoxTextured is converted, not dropped with a warning" \
  test "$(grep -c 'KHR_materials_pbrSpecularGlossiness' "$work/BoxTextured-glTF-pbrSpecularGlossiness_BoxTextured.gltf.err")" -eq 0
said issue_3269/texcoord_crash.gltf "reads TEXCOORD_0, which the primitive lacks"
said simple_skin/simple_skin.gltf "animations are not played: the scene is drawn at rest"
said glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf "animations are not played: the scene is drawn at rest"
said glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_00.gltf "no triangles: its 1 primitives are points or lines"
said wrongTypes/badUint.gltf "baseColorTexture.index is -1"

# Triangle strips (04, 11 indexed) and fans (05, 12) are the square of the triangle list (06).
modes=glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode
for n in 04 05 11 12; do
  check "Mesh_PrimitiveMode_$n renders the square Mesh_PrimitiveMode_06 renders" \
    within "$work/${modes//\//_}_06.gltf.png" "$work/${modes//\//_}_$n.gltf.png" "${tolerance[@]}"
done

# ClearCoatTest's coat is drawn: without the extension (the same file, the
# extension taken out) the image is another.
mkdir "$work/uncoated"
cp "$samples/ClearCoat-glTF/"* "$work/uncoated/"
python3 - "$work/uncoated/ClearCoatTest.gltf" <<'PY'
import json, sys
document = json.load(open(sys.argv[1]))
for material in document["materials"]:
    material.get("extensions", {}).pop("KHR_materials_clearcoat", None)
document["extensionsUsed"].remove("KHR_materials_clearcoat")
json.dump(document, open(sys.argv[1], "w"))
PY
expect 0 "ClearCoatTest without its coat" -- "$xilight" render "$work/uncoated/ClearCoatTest.gltf" -o "$work/uncoated.png" \
  --size 200x200
check "ClearCoatTest renders another image without its coat" \
  test "$("$xilight" diff "$work/uncoated.png" "$work/ClearCoat-glTF_ClearCoatTest.gltf.png" -q --fail 0.02 --failpercent 0.5 >/dev/null; echo $?)" -eq 2

# A sheen is drawn: the uncoated ClearCoatTest under a white sheen is another
# image, and info names it.
python3 - "$work/uncoated/ClearCoatTest.gltf" "$work/uncoated/sheen.gltf" <<'PY'
import json, sys
document = json.load(open(sys.argv[1]))
for material in document["materials"]:
    material.setdefault("extensions", {})["KHR_materials_sheen"] = {"sheenColorFactor": [1, 1, 1], "sheenRoughnessFactor": 0.5}
document.setdefault("extensionsUsed", []).append("KHR_materials_sheen")
json.dump(document, open(sys.argv[2], "w"))
PY
expect 0 "the uncoated ClearCoatTest under a sheen" -- "$xilight" render "$work/uncoated/sheen.gltf" -o "$work/sheen.png" --validate \
  --size 200x200
check "a sheen renders another image" \
  test "$("$xilight" diff "$work/uncoated.png" "$work/sheen.png" -q --fail 0.02 --failpercent 0.5 >/dev/null; echo $?)" -eq 2
expect 0 "info on a sheen" -- "$xilight" info "$work/uncoated/sheen.gltf"
has "$work/out" "sheen 1, 1, 1 of roughness 0.5" "info names a material's sheen"
# The sheen's colour texture (the sample's partial-coat texture) is read.
python3 - "$work/uncoated/sheen.gltf" "$work/uncoated/sheen_textured.gltf" <<'PY'
import json, sys
document = json.load(open(sys.argv[1]))
for material in document["materials"]:
    material["extensions"]["KHR_materials_sheen"]["sheenColorTexture"] = {"index": 0}
json.dump(document, open(sys.argv[2], "w"))
PY
expect 0 "a sheen with a colour texture" -- "$xilight" render "$work/uncoated/sheen_textured.gltf" \
  -o "$work/sheen_textured.png" --validate --size 200x200
check "a sheen's colour texture renders another image" \
  test "$("$xilight" diff "$work/sheen.png" "$work/sheen_textured.png" -q --fail 0.02 --failpercent 0.5 >/dev/null; echo $?)" -eq 2

# Cameras.gltf's orthographic camera: every view ray parallel, so the image
# is the same from ten times as far along the view; --fov and --orthographic
# together are a usage error.
cameras=$samples/cameras/Cameras.gltf
expect 0 "Cameras.gltf through its orthographic camera" -- "$xilight" render "$cameras" -o "$work/ortho.png" \
  --size 200x200 --camera 1 -v
has "$work/err" "orthographic, 2 units tall" "-v names the orthographic camera"
expect 0 "the orthographic camera ten times as far" -- "$xilight" render "$cameras" -o "$work/ortho_far.png" \
  --size 200x200 --camera 1 --camera-position 0.5,0.5,30 --camera-target 0.5,0.5,0
check "an orthographic view is the same image from ten times as far" \
  within "$work/ortho.png" "$work/ortho_far.png" "${tolerance[@]}"
expect 64 "--fov with --orthographic" -- "$xilight" render "$cameras" -o "$work/both.png" --fov 30 --orthographic 1
has "$work/err" "--fov and --orthographic exclude each other" "the usage error says why"

# The two animated samples at 1 s are another image than at rest, and say
# which pose they show.
for file in simple_skin/simple_skin.gltf glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf; do
  expect 0 "$file at 1 s" -- "$xilight" render "$samples/$file" -o "$work/posed.png" --size 200x200 --time 1 -v \
    --stats "$work/posed.json"
  has "$work/err" "pose: animation 0" "$file says its pose"
  check "$file: --stats records the pose" \
    python3 -c 'import json, sys; p = json.load(open(sys.argv[1]))["pose"]; sys.exit(0 if p["index"] == 0 and p["seconds"] == 1 else 1)' "$work/posed.json"
  check "$file at 1 s is another image than at rest" \
    test "$("$xilight" diff "$work/${file//\//_}.png" "$work/posed.png" -q --fail 0.02 --failpercent 0.5 >/dev/null; echo $?)" -eq 2
done

# EXT_meshopt_compression as gltfpack writes it (-c: meshopt-compressed
# buffers with empty fallbacks, KHR_mesh_quantization, filtered normals and
# animation keys): the compressed samples render under the validation layers
# as the originals do, as far as gltfpack's quantization (14-bit positions,
# 12-bit texture coordinates) lets them. Measured at 200x200: the textured
# box 0.25% of its pixels over 0.02 (texture edges), PSNR 42.0 dB; the morph
# cube at 1 s 0.15%, 56.8 dB; the skinned strip at 1 s 0.03%, 49.8 dB.
require_tool gltfpack "gltfpack (Debian's gltfpack)"
for file in BoxTextured-glTF-Binary/BoxTextured.glb glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf \
            simple_skin/simple_skin.gltf; do
  expect 0 "gltfpack -c $file" -- gltfpack -i "$samples/$file" -o "$work/packed.glb" -c
  check "$file packed: it uses EXT_meshopt_compression" grep -qa EXT_meshopt_compression "$work/packed.glb"
  expect 0 "$file as meshopt" -- "$xilight" render "$work/packed.glb" -o "$work/packed.png" --size 200x200 --time 1 --validate
  expect 0 "$file at 1 s" -- "$xilight" render "$samples/$file" -o "$work/unpacked.png" --size 200x200 --time 1
  check "$file compressed by gltfpack renders the original's image, within its quantization" \
    within "$work/unpacked.png" "$work/packed.png" --fail 0.02 --failpercent 1 --psnr-min 40
done

# The Draco-compressed engine is the GLB one, as far as Draco's quantized
# positions and normals let it be: they move silhouettes and shadow edges by a
# pixel here and there (measured: 3.1% of the pixels over 0.0059, PSNR 34.9 dB).
check "the Draco 2CylinderEngine renders the GLB's image, within Draco's quantization" \
  within "$work/2CylinderEngine-glTF-Binary_2CylinderEngine.glb.png" "$work/draco_2CylinderEngine.gltf.png" \
  --fail 0.0059 --failpercent 5 --psnr-min 30

finish
