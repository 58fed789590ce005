#!/usr/bin/env bash
# Measures what the golden tolerance rests on (docs/ci.md): how far the
# golden images move when lavapipe generates code for another CPU. lavapipe
# compiles every shader for the CPU it runs on; the golden tests pin it to
# the code of an SSE4.1 CPU (GALLIUM_OVERRIDE_CPU_CAPS=sse4.1, what every
# x86-64 CPU runs). Its environment variables stand in for other CPUs: this
# CPU's own code (AVX2 and FMA here; GALLIUM_OVERRIDE_CPU_CAPS empty), no
# SSE4.1 (=ssse3), one rasterizer thread (LP_NUM_THREADS=1). It runs the
# golden tests under each setting and prints, per golden and setting, the
# pixels whose largest channel difference from the committed golden is 1, 2,
# and 3 or more 8-bit code values, the largest difference, the PSNR, and
# the verdict of the default tolerance. With a folder of renders made
# elsewhere (NAME.png, e.g. on arm64), it compares those too.
# Usage: scripts/golden-variance.sh [BUILD_DIR [OTHER_RENDERS_DIR...]]
#   BUILD_DIR: default build/release, built
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
shift || true
xilight=$build/engine/app/xilight
[ -x "$xilight" ] || { echo "golden-variance: no $xilight; build first (bash scripts/build.sh release)" >&2; exit 1; }
out=$build/golden-variance
rm -rf "$out"
mkdir -p "$out"

settings=(
  "pinned GALLIUM_OVERRIDE_CPU_CAPS=sse4.1"
  "this-cpu GALLIUM_OVERRIDE_CPU_CAPS="
  "ssse3 GALLIUM_OVERRIDE_CPU_CAPS=ssse3"
  "threads-1 GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 LP_NUM_THREADS=1"
)
# XilightGoldenTest.cmake's default tolerance, as the tests apply it.
tolerance=$(sed -n 's/^set(XILIGHT_GOLDEN_TOLERANCE \(.*\))$/\1/p' cmake/XilightGoldenTest.cmake)
echo "device: $("$xilight" devices | head -n 1)"
echo "cpu: $(sed -n 's/^model name[^:]*: //p' /proc/cpuinfo | head -n 1)"
for setting in "${settings[@]}"; do
  read -r name variables <<<"$setting"
  # The goldens' own tests render them, with their own arguments; a test that
  # fails still leaves its render (actual.png) behind.
  env $variables ctest --test-dir "$build" -R '^golden[.]' --parallel "$(nproc)" >"$out/$name.log" 2>&1 || true
  mkdir -p "$out/$name"
  for dir in "$build"/golden/*/; do
    [ -f "$dir/actual.png" ] && cp "$dir/actual.png" "$out/$name/$(basename "$dir").png"
  done
done

# Pixels over k - 1/2 code values are the pixels k or more values away.
over() {  # over GOLDEN ACTUAL THRESHOLD -> failing pixels, max error, psnr
  "$xilight" diff "$1" "$2" --fail "$3" --json - 2>/dev/null |
    python3 -c 'import json,sys; m=json.load(sys.stdin)["metrics"]; p=m["psnr"]
print(m["failing_pixels"], m["max_error"], "inf" if p is None else "%.1f" % p)'
}
others=()
for dir in "$@"; do
  others+=("$dir")
done
printf '%-26s %-12s %7s %5s %5s %7s %7s  %s\n' golden setting "1 value" "2" "3+" "max" "PSNR" "default tolerance"
for golden in tests/golden/*.png; do
  test_name=$(basename "$golden" .png)
  for source in "${settings[@]}" "${others[@]}"; do
    read -r name _ <<<"$source"
    actual=$out/$name/$test_name.png
    [ -d "$source" ] && { name=$(basename "$source"); actual=$source/$test_name.png; }
    [ -f "$actual" ] || continue
    read -r ge1 max psnr <<<"$(over "$golden" "$actual" 0.00196)"
    read -r ge2 _ _ <<<"$(over "$golden" "$actual" 0.00588)"
    read -r ge3 _ _ <<<"$(over "$golden" "$actual" 0.00980)"
    # shellcheck disable=SC2086 # the tolerance is a list of options
    case $("$xilight" diff "$golden" "$actual" $tolerance -q >/dev/null 2>&1; echo $?) in
      0|1) verdict=passes ;; *) verdict=FAILS ;;
    esac
    printf '%-26s %-12s %7d %5d %5d %7.4f %7s  %s\n' "$test_name" "$name" $((ge1 - ge2)) $((ge2 - ge3)) "$ge3" \
      "$max" "$psnr" "$verdict"
  done
done
