#!/usr/bin/env bash
# Measures what the golden tolerance rests on: the same render three times,
# and with LP_NUM_THREADS 1 and 4 (lavapipe's rasterizer threads), must give
# identical pixels. Pixels are compared with `xilight diff` (exact by
# default), never file hashes: PNG metadata may differ where pixels do not.
# Usage: test_determinism.sh XILIGHT SOURCE_DIR
set -u
xilight=$1 src=$2
# shellcheck source=../no_device.sh
source "$src/tests/no_device.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passes=0 failures=0
render() {  # render NAME [ENV...]
  local name=$1
  shift
  env "$@" "$xilight" render "$src/scenes/cornell_box.gltf" -o "$work/$name.exr" --technique seed \
    --size 128x128 --shadow-map 512 >"$work/$name.log" 2>&1
}
render first
status=$?
[ $status -eq 69 ] && no_device "no Vulkan device"
[ $status -eq 0 ] || { echo "FAIL: render exited $status"; cat "$work/first.log"; exit 1; }
render second
render third
render threads1 LP_NUM_THREADS=1
render threads4 LP_NUM_THREADS=4
for other in second third threads1 threads4; do
  if "$xilight" diff "$work/first.exr" "$work/$other.exr" >"$work/diff.log" 2>&1; then
    passes=$((passes + 1))
    echo "identical: first vs $other"
  else
    failures=$((failures + 1))
    echo "DIFFERENT: first vs $other: $(head -n 1 "$work/diff.log")"
  fi
done
echo "$passes passed, $failures failed"
[ $failures -eq 0 ]
