#!/usr/bin/env bash
# Builds the glTF loader's libFuzzer target with clang (build/fuzz) and runs it
# for SECONDS (default 60), seeded with every scene (textured models with
# embedded images too) and malformed file in the repository, and with two
# animated Khronos samples compressed by gltfpack (skins, morph targets,
# EXT_meshopt_compression, KHR_mesh_quantization). A crash, sanitizer report, timeout or out-of-memory input is
# copied into tests/malformed/fuzz/, where tests/malformed/test_malformed.sh
# replays it through `xilight render` from then on; the script then fails.
# It installs what it needs (scripts/install-deps.sh fuzz: clang, libFuzzer).
# Usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=build/fuzz
bash scripts/install-deps.sh
bash scripts/install-deps.sh fuzz
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DXILIGHT_BUILD_FUZZERS=ON -DXILIGHT_BUILD_TESTS=OFF -DXILIGHT_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" --target fuzz_load_gltf

corpus=$build/corpus
artifacts=$build/artifacts
mkdir -p "$corpus" "$artifacts" tests/malformed/fuzz
packed=$build/packed-seeds
mkdir -p "$packed"
samples=/usr/share/assimp/models/glTF2
gltfpack -i "$samples/simple_skin/simple_skin.gltf" -o "$packed/simple_skin.glb" -c >/dev/null
gltfpack -i "$samples/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf" -o "$packed/morph_cube.glb" -c >/dev/null
rm -f "$artifacts"/*
status=0
# The first folder collects the corpus the fuzzer grows; the others are seeds.
# scenes/models holds files with embedded PNGs (data URIs and GLB buffers).
# The image libraries' own leaks on corrupt images are suppressed (tests/fuzz/lsan.supp says why).
LSAN_OPTIONS=suppressions=tests/fuzz/lsan.supp "$build/tests/fuzz/fuzz_load_gltf" "$corpus" scenes scenes/hard scenes/models tests/data/gltf tests/malformed "$packed" \
  -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
  -dict=tests/fuzz/gltf.dict -artifact_prefix="$artifacts/" -print_final_stats=1 || status=$?

found=0
for input in "$artifacts"/*; do
  [ -f "$input" ] || continue
  cp "$input" tests/malformed/fuzz/
  echo "fuzz: kept $(basename "$input") in tests/malformed/fuzz/ as a regression input"
  found=$((found + 1))
done
if [ "$status" -ne 0 ] || [ "$found" -ne 0 ]; then
  echo "fuzz: the loader failed on $found input(s) (fuzzer exit $status)" >&2
  exit 1
fi
echo "fuzz: no failures in $seconds s"
