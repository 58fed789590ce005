#!/usr/bin/env bash
# One golden-image test (see XilightGoldenTest.cmake). Exit 0 pass, 1 fail, 77 skip.
# Usage: xilight-golden-test.sh NAME XILIGHT SCENE GOLDEN OUT_ROOT DRIVER_FILE TOLERANCE CPU_CAPS -- RENDER_ARGS...
#        xilight-golden-test.sh --driver-check XILIGHT DRIVER_FILE
set -u

# No Vulkan device: a skip, or a failure where XILIGHT_REQUIRE_DEVICE is set
# (a CI machine that installed one: there a skip would read as a pass). The
# tree's own shell tests share tests/no_device.sh; this script is installed
# alone, so it has its own.
no_device() {
  if [ "${XILIGHT_REQUIRE_DEVICE:-0}" != 0 ]; then
    echo "FAIL: $1, and XILIGHT_REQUIRE_DEVICE is set"
    exit 1
  fi
  echo "SKIP: $1"
  exit 77
}

# The one test that fails, with one message, when the goldens' driver differs.
if [ "$1" = "--driver-check" ]; then
  current=$("$2" devices --driver 2>&1) || no_device "no Vulkan device: $current"
  recorded=$(cat "$3" 2>/dev/null) || { echo "FAIL: no driver file $3; bless the goldens to record it"; exit 1; }
  if [ "$current" != "$recorded" ]; then
    echo "FAIL: the golden images were recorded with '$recorded', this device runs '$current'."
    echo "  Pixel-exact goldens are only promised on the recorded driver, so the golden tests skip."
    echo "  Run them on that driver, or re-bless them all on purpose (XILIGHT_BLESS=1 ctest -L golden)."
    exit 1
  fi
  echo "PASS: goldens and device share the driver '$current'"
  exit 0
fi
name=$1 xilight=$2 scene=$3 golden=$4 root=$5 driver_file=$6 tolerance=$7 cpu_caps=$8
shift 8
[ "${1:-}" = "--" ] && shift
# The code lavapipe compiles for (XilightGoldenTest.cmake): the same on every
# x86-64 CPU, unless the environment already chose.
export GALLIUM_OVERRIDE_CPU_CAPS=${GALLIUM_OVERRIDE_CPU_CAPS-$cpu_caps}
render_line="GALLIUM_OVERRIDE_CPU_CAPS=$GALLIUM_OVERRIDE_CPU_CAPS $xilight render $scene -o $root/$name/actual.png $*"
out=$root/$name
mkdir -p "$out" "$root/fragments"
rm -f "$out"/actual.png "$out"/golden.png "$out"/difference.png "$out"/heatmap.png "$out"/diff.json "$out"/report.html
bless="XILIGHT_BLESS=1 ctest --test-dir $(dirname "$root") -R '^golden[.]$name\$'"

# Rebuilds report.html from the fragments of the tests that fail now.
write_report() {
  (
    flock 9
    local tmp
    tmp=$(mktemp "$root/.report.XXXXXX")
    {
      echo '<!doctype html><html><head><meta charset="utf-8"><title>xilight golden failures</title>'
      echo '<style>body{font-family:sans-serif} img{image-rendering:pixelated;width:256px;margin:4px}'
      echo 'figure{display:inline-block;margin:0} code{background:#eee;padding:2px}</style></head><body>'
      echo "<h1>Golden-image failures</h1>"
      local count
      count=$(find "$root/fragments" -name '*.html' | wc -l)
      echo "<p>$count failing test(s). Re-bless a test with the command under it.</p>"
      find "$root/fragments" -name '*.html' | sort | xargs -r cat
      echo '</body></html>'
    } >"$tmp"
    mv "$tmp" "$root/report.html"
  ) 9>"$root/.report.lock"
}

image_tag() {  # image_tag FILE CAPTION
  [ -f "$1" ] || return 0
  printf '<figure><img alt="%s" src="data:image/png;base64,%s"><figcaption>%s</figcaption></figure>\n' \
    "$2" "$(base64 -w0 "$1")" "$2"
}

fail() {
  [ -f "$golden" ] && cp "$golden" "$out/golden.png"
  {
    echo "<section><h2>$name</h2><p>$1</p><p>bless: <code>$bless</code></p>"
    image_tag "$out/golden.png" golden
    image_tag "$out/actual.png" actual
    image_tag "$out/difference.png" difference
    image_tag "$out/heatmap.png" heatmap
    echo "</section>"
  } >"$root/fragments/$name.html"
  write_report
  echo "FAIL golden.$name: $1"
  echo "  artifacts: $out/ (actual.png golden.png difference.png heatmap.png diff.json report.html)"
  echo "  report:    $root/report.html"
  echo "  render:    $render_line"
  echo "  re-bless:  $bless"
  exit 1
}

pass() {
  rm -f "$root/fragments/$name.html"
  write_report
  echo "$1"
  exit 0
}

"$xilight" render "$scene" -o "$out/actual.png" --stats "$out/stats.json" "$@" >"$out/render.log" 2>&1
rc=$?
[ $rc -eq 69 ] && no_device "golden.$name: no Vulkan device: $(tail -n 1 "$out/render.log")"
[ $rc -eq 0 ] || fail "xilight render exited $rc: $(tail -n 1 "$out/render.log")"
driver=$(sed -n 's/^ *"driver": "\(.*\)",\{0,1\}$/\1/p' "$out/stats.json" | head -n 1)

if [ "${XILIGHT_BLESS:-0}" = 1 ]; then
  cp "$out/actual.png" "$golden"
  [ -n "$driver_file" ] && echo "$driver" >"$driver_file"
  pass "BLESSED golden.$name: $golden (driver: $driver)"
fi
if [ -n "$driver_file" ] && [ -f "$driver_file" ] && [ "$(cat "$driver_file")" != "$driver" ]; then
  echo "SKIP golden.$name: the goldens were recorded with '$(cat "$driver_file")' but this device runs '$driver';"
  echo "  their pixels are only promised on that driver. Re-bless on purpose with: $bless"
  exit 77
fi
[ -f "$golden" ] || fail "there is no golden image $golden yet"

# shellcheck disable=SC2086 # the tolerance is a list of options
"$xilight" diff "$golden" "$out/actual.png" $tolerance --json "$out/diff.json" --heatmap "$out/heatmap.png" \
  -o "$out/difference.png" --abs --scale 16 --html "$out" >"$out/diff.log" 2>&1
verdict=$?
summary=$(head -n 1 "$out/diff.log")
case $verdict in
  0) pass "PASS golden.$name: $summary" ;;
  1) pass "WARN golden.$name: $summary" ;;
  *) fail "xilight diff exited $verdict: $summary" ;;
esac
