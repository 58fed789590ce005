#!/usr/bin/env bash
# The golden workflow on a throwaway golden: bless it, break the render
# (a wrong parameter), check the failure leaves artifacts and the HTML
# report, bless again, and check it passes.
# Usage: test_golden_selftest.sh XILIGHT SOURCE_DIR GOLDEN_DRIVER_SCRIPT
set -u
xilight=$1 src=$2 driver=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passes=0 failures=0
check() {
  local what=$1
  shift
  if "$@"; then passes=$((passes + 1)); else failures=$((failures + 1)); echo "FAIL: $what"; fi
}
golden=$work/golden/box.png
mkdir -p "$work/golden" "$work/build"
run() {  # run TECHNIQUE: the golden test of box.png rendered with TECHNIQUE (bless=1: bless it)
  XILIGHT_BLESS=${bless:-0} bash "$driver" selftest "$xilight" "$src/scenes/cornell_box.gltf" "$golden" "$work/build/golden" \
    "$work/golden/DRIVER" "" sse4.1 -- --technique "$1" --size 48x48 --shadow-map 256 >"$work/log" 2>&1
}

bless=1 run hard
status=$?
if [ $status -eq 77 ]; then echo "SKIP: no Vulkan device"; exit 77; fi
check "blessing succeeds" test $status -eq 0
check "blessing writes the golden" test -s "$golden"
check "blessing records the driver" test -s "$work/golden/DRIVER"
run hard
check "the blessed render passes" test $? -eq 0

run phong  # the wrong parameter: no shadows
check "a wrong parameter fails" test $? -eq 1
for artifact in actual.png golden.png difference.png heatmap.png diff.json; do
  check "the failure leaves $artifact" test -s "$work/build/golden/selftest/$artifact"
done
report=$work/build/golden/report.html
check "the report exists" test -s "$report"
check "the report names the test" grep -q "<h2>selftest</h2>" "$report"
check "the report inlines its images" grep -q "data:image/png;base64," "$report"
check "the failure prints the bless command" grep -q "XILIGHT_BLESS=1 ctest" "$work/log"
check "the failure prints the render, with the code it was compiled for" \
  grep -q "render: *GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 $xilight render " "$work/log"

bless=1 run phong
check "re-blessing succeeds" test $? -eq 0
run phong
check "after blessing the test passes" test $? -eq 0
check "a passing test leaves the report empty" grep -q "0 failing test(s)" "$report"

echo "$passes passed, $failures failed"
[ $failures -eq 0 ]
