#!/usr/bin/env bash
# Where outputs go: through symbolic links (the link stays, its target gets
# the new content, replaced in its own folder), "-" as standard output for
# images and JSON, FIFOs and character devices written to directly (never
# replaced), and every image format by extension or --format.
# Standard output is reached through a private link to /proc/self/fd/1,
# never the system's /dev/stdout.
# Usage: test_outputs.sh XILIGHT_BINARY SOURCE_DIR
set -u
xilight=$1
src=$2
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

box=$src/scenes/cornell_box.gltf
small=(--size 32x32 --shadow-map 256 --technique phong --indirect constant)
magic() { od -An -tx1 -N4 "$1" | tr -d ' \n'; }  # the first four bytes, in hex

expect 0 "a reference render" -- "$xilight" render "$box" -o "$work/reference.png" "${small[@]}"

# Links: the link stays, its target is replaced, in the target's own folder.
mkdir "$work/renders" "$work/links"
echo old >"$work/renders/today.png"
ln -s ../renders/today.png "$work/links/out.png"
expect 0 "-o through a relative link" -- "$xilight" render "$box" -o "$work/links/out.png" "${small[@]}"
check "the link is still a link" test -L "$work/links/out.png"
check "the link's target has the new image" cmp -s "$work/renders/today.png" "$work/reference.png"
check "no temporary was left beside the link or its target" \
  test -z "$(find "$work/links" "$work/renders" -name '.*tmp*')"
ln -s "$work/renders/tomorrow.png" "$work/links/dangling.png"
expect 0 "-o through a link whose target does not exist yet" -- \
  "$xilight" render "$box" -o "$work/links/dangling.png" "${small[@]}"
check "the dangling link's target was created" cmp -s "$work/renders/tomorrow.png" "$work/reference.png"
ln -s out.png "$work/links/chain.png"
expect 0 "-o through a chain of links" -- "$xilight" render "$box" -o "$work/links/chain.png" "${small[@]}" --ambient 5
check "the chain's links stay" test -L "$work/links/chain.png" -a -L "$work/links/out.png"
check "the chain's end got the brighter render" bash -c "! cmp -s '$work/renders/today.png' '$work/reference.png'"
ln -s ../renders/stats.json "$work/links/stats.json"
expect 0 "--stats through a link" -- "$xilight" render "$box" -o "$work/a.png" --stats "$work/links/stats.json" "${small[@]}"
check "--stats' link stays and its target is JSON" bash -c "test -L '$work/links/stats.json' &&
  python3 -c 'import json,sys; json.load(open(sys.argv[1]))' '$work/renders/stats.json'"
expect 2 "diff --json through a link" -- "$xilight" diff "$work/reference.png" "$work/renders/today.png" \
  --json "$work/links/stats.json"
check "diff's JSON went to the link's target" grep -q '"verdict": "fail"' "$work/renders/stats.json"
expect 64 "an output through a link onto the scene is refused" -- \
  bash -c "ln -s '$(realpath "$box")' '$work/links/scene.png' && '$xilight' render '$box' -o '$work/links/scene.png' ${small[*]}"

# "-": standard output, PNG unless --format says otherwise; messages stay on stderr.
expect 0 "render -o -" -- "$xilight" render "$box" -o - "${small[@]}"
check "standard output holds the PNG, and only it" cmp -s "$work/out" "$work/reference.png"
has "$work/err" "wrote standard output" "stderr says where the image went"
expect 0 "render -o - --format exr" -- "$xilight" render "$box" -o - --format exr "${small[@]}"
check "standard output holds an EXR" test "$(magic "$work/out")" = 762f3101
expect 2 "diff --json -" -- "$xilight" diff "$work/reference.png" "$work/renders/today.png" --json -
check "standard output is the JSON alone" python3 -c "
import json, sys
assert json.load(open(sys.argv[1]))['verdict'] == 'fail'" "$work/out"
has "$work/err" "FAIL: " "the verdict line moves to stderr"
expect 2 "diff -o - --abs" -- "$xilight" diff "$work/reference.png" "$work/renders/today.png" -o - --abs
check "diff -o - writes a PNG" test "$(magic "$work/out")" = 89504e47
expect 64 "two outputs on standard output are refused" -- \
  "$xilight" render "$box" -o - --stats - "${small[@]}"
ln -s /proc/self/fd/1 "$work/stdout"
expect 64 "'-' and a link to standard output are one destination" -- \
  "$xilight" diff "$work/reference.png" "$work/reference.png" --json - -o "$work/stdout"

# A private link to /proc/self/fd/1 while standard output is a log file: the
# log gets the output after what was printed before, the link stays.
echo "earlier lines of the log" >"$work/log"
"$xilight" diff "$work/reference.png" "$work/renders/today.png" --json "$work/stdout" >>"$work/log" 2>"$work/err"
check "diff --json into the log through the link exits 2" test $? -eq 2
check "the link to standard output is still a link" test -L "$work/stdout"
check "the log kept its earlier lines" grep -q "earlier lines of the log" "$work/log"
check "the log holds the JSON" python3 -c "
import json, sys
text = open(sys.argv[1]).read()
assert json.loads(text[text.index('{'):])['verdict'] == 'fail'" "$work/log"
"$xilight" render "$box" -o "$work/stdout" "${small[@]}" 2>"$work/err" | cat >"$work/piped.png"
check "an image through the link into a pipe arrives whole" cmp -s "$work/piped.png" "$work/reference.png"

# A FIFO is written to, and stays a FIFO.
mkfifo "$work/fifo"
cat "$work/fifo" >"$work/from_fifo.json" &
reader=$!
expect 0 "render --stats into a FIFO" -- timeout 120 "$xilight" render "$box" -o "$work/a.png" --stats "$work/fifo" "${small[@]}"
wait "$reader"
check "the FIFO is still a FIFO" test -p "$work/fifo"
check "the reader got the stats" python3 -c "
import json, sys
json.load(open(sys.argv[1]))" "$work/from_fifo.json"

# A character device: a private null device made for the test (as root), so
# that a wrong rename could never touch the system's /dev/null.
if [ "$(id -u)" -eq 0 ] && mknod "$work/null" c 1 3 2>/dev/null; then
  expect 0 "render into a character device" -- "$xilight" render "$box" -o "$work/null" "${small[@]}"
  check "the device is still a character device" test -c "$work/null"
  expect 2 "diff --json into a character device" -- \
    "$xilight" diff "$work/reference.png" "$work/renders/today.png" --json "$work/null"
  check "the device is still a character device after diff" test -c "$work/null"
fi

# Formats by extension and by --format.
for ext in png jpg tif hdr exr; do
  expect 0 "render .$ext" -- "$xilight" render "$box" -o "$work/box.$ext" "${small[@]}"
done
check "the JPEG is a JPEG" test "$(magic "$work/box.jpg" | cut -c1-4)" = ffd8
check "the TIFF is a TIFF" test "$(magic "$work/box.tif")" = 49492a00
check "the HDR is Radiance HDR" test "$(head -c 10 "$work/box.hdr")" = "#?RADIANCE"
expect 0 "the float TIFF holds the EXR's radiance exactly" -- "$xilight" diff "$work/box.exr" "$work/box.tif"
expect 0 "the JPEG is the PNG to a few code values" -- "$xilight" diff "$work/box.png" "$work/box.jpg" --fail 0.25
expect 0 "--format jpeg names the format of a file without its extension" -- \
  "$xilight" render "$box" -o "$work/box.image" --format jpeg "${small[@]}"
check "--format jpeg wrote a JPEG" test "$(magic "$work/box.image" | cut -c1-4)" = ffd8
expect 64 "an unknown --format" -- "$xilight" render "$box" -o "$work/x.png" --format bmp "${small[@]}"
has "$work/err" "--format: expected png, exr, jpeg, tiff or hdr, got 'bmp'" "the bad format is named"
expect 64 "an unknown extension" -- "$xilight" render "$box" -o "$work/x.bmp" "${small[@]}"
has "$work/err" "x.bmp: unsupported image type '.bmp'" "the bad extension is named"
check "no temporary files are left behind" test -z "$(find "$work" -name '.*tmp*')"

finish
