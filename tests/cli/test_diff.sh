#!/usr/bin/env bash
# `xilight diff` end to end: its exit codes (0 pass, 1 warning, 2 fail,
# 3 mismatch, 4 unreadable, 64 usage), the summary line, and the JSON,
# heatmap and difference files, written for a failure too.
# The images are tiny renders by `xilight render` itself, plus constant
# grey/RGB/RGBA PNGs written with python3's standard library for the
# channel cases a render cannot produce.
# Usage: test_diff.sh XILIGHT_BINARY SOURCE_DIR
set -u
xilight=$1
src=$2
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

# png FILE WIDTH HEIGHT CHANNELS VALUE: a constant 8-bit PNG (1 grey, 3 RGB, 4 RGBA channels).
png() {
  python3 - "$@" <<'EOF'
import struct, sys, zlib
path, width, height, channels, value = sys.argv[1], *map(int, sys.argv[2:])
def chunk(kind, data):
    return struct.pack('>I', len(data)) + kind + data + struct.pack('>I', zlib.crc32(kind + data))
rows = b''.join(b'\0' + bytes([value]) * (width * channels) for _ in range(height))
header = struct.pack('>IIBBBBB', width, height, 8, {1: 0, 3: 2, 4: 6}[channels], 0, 0, 0)
with open(path, 'wb') as f:
    f.write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', header) + chunk(b'IDAT', zlib.compress(rows)) + chunk(b'IEND', b''))
EOF
}

# png_size FILE: "WIDTHxHEIGHT" from the PNG header
png_size() {
  python3 -c "
import struct, sys
data = open(sys.argv[1], 'rb').read(24)
assert data[:8] == b'\x89PNG\r\n\x1a\n', 'not a PNG'
print('%dx%d' % struct.unpack('>II', data[16:24]))" "$1"
}

box=$src/scenes/cornell_box.gltf
render() {  # render OUT SIZE TECHNIQUE
  "$xilight" render "$box" -o "$1" --size "$2" --technique "$3" --indirect constant --shadow-map 256 2>"$work/render.err" ||
    { echo "FAIL: cannot render $1: $(tail -n 1 "$work/render.err")"; exit 1; }
}
render "$work/phong.png" 32x32 phong
render "$work/hard.png" 32x32 hard
render "$work/phong.exr" 32x32 phong
render "$work/hard.exr" 32x32 hard
render "$work/small.png" 16x16 phong
cp "$work/phong.png" "$work/phong_again.png"

expect 0 "diff --help" -- "$xilight" diff --help
for option in --fail --failpercent --hardfail --warn --warnpercent --allowfailures --abs --scale -o --psnr-min \
  --heatmap --json "Exit codes" "0 pass" "1 warning" "2 fail" "3 the sizes" "4 an input" "64 bad"; do
  has "$work/out" "$option" "diff --help explains $option"
done

# 0: pass
expect 0 "identical PNGs" -- "$xilight" diff "$work/phong.png" "$work/phong_again.png"
has "$work/out" "PASS: mean 0, RMS 0, PSNR inf dB, max 0 at (0, 0) R, 0 of 1024 pixels" "the pass summary"
expect 0 "identical EXRs" -- "$xilight" diff "$work/phong.exr" "$work/phong.exr"
expect 0 "phong vs hard within --fail 0.5" -- "$xilight" diff "$work/phong.png" "$work/hard.png" --fail 0.5
expect 0 "phong vs hard, all failures allowed" -- \
  "$xilight" diff "$work/phong.png" "$work/hard.png" --allowfailures 1024

# 2: fail. The shadows differ in a few percent of the pixels.
expect 2 "phong vs hard PNG, exact" -- "$xilight" diff "$work/phong.png" "$work/hard.png" \
  --json "$work/fail.json" --heatmap "$work/fail_heatmap.png" -o "$work/fail_difference.exr"
check "the fail summary is one line with the metrics" \
  grep -qE '^FAIL: mean [0-9.e-]+, RMS [0-9.e-]+, PSNR [0-9.]+ dB, max [0-9.e-]+ at \([0-9]+, [0-9]+\) [RGB], [0-9]+ of 1024 pixels \([0-9.]+%\) over --fail 1e-06$' \
  "$work/out"
check "the summary is the only stdout line" test "$(wc -l <"$work/out")" -eq 1
check "a failing diff still writes its JSON" test -s "$work/fail.json"
check "a failing diff still writes a 32x32 PNG heatmap" test "$(png_size "$work/fail_heatmap.png")" = 32x32
check "a failing diff still writes the difference image" test -s "$work/fail_difference.exr"
check "the JSON holds the verdict, files, sizes, tolerances, metrics and worst pixel" python3 -c "
import json, sys
j = json.load(open(sys.argv[1]))
assert j['verdict'] == 'fail', j['verdict']
assert j['golden']['file'].endswith('phong.png') and j['actual']['file'].endswith('hard.png')
assert (j['golden']['width'], j['golden']['height'], j['actual']['width'], j['actual']['height']) == (32, 32, 32, 32)
assert j['compared_channels'] == ['R', 'G', 'B'] and j['alpha_compared'] is False
t = j['tolerances']
assert t['fail'] == 1e-06 and t['warn'] == 1e-06 and t['failpercent'] == 0 and t['allowfailures'] == 0, t
assert t['hardfail'] is None and t['psnr_min'] is None, t
m = j['metrics']
assert m['pixels'] == 1024 and 0 < m['failing_pixels'] < 1024, m
assert abs(m['failing_percent'] - 100.0 * m['failing_pixels'] / 1024) < 1e-9, m
assert 0 < m['mean_error'] <= m['rms_error'] <= m['max_error'] <= 1 and m['psnr'] > 0, m
w = j['worst_pixel']
assert 0 <= w['x'] < 32 and 0 <= w['y'] < 32 and w['channel'] in 'RGB', w
c = 'RGB'.index(w['channel'])
assert abs(abs(w['golden'][c] - w['actual'][c]) - m['max_error']) < 1e-6, w
" "$work/fail.json"
expect 2 "phong vs hard EXR, exact" -- "$xilight" diff "$work/phong.exr" "$work/hard.exr"
has "$work/out" "FAIL: " "the EXR fail summary"
expect 2 "--hardfail overrides --failpercent" -- \
  "$xilight" diff "$work/phong.png" "$work/hard.png" --failpercent 50 --hardfail 0.01
expect 2 "--psnr-min above the PSNR" -- "$xilight" diff "$work/phong.png" "$work/hard.png" --fail 1 --psnr-min 60
expect 0 "--psnr-min below the PSNR" -- "$xilight" diff "$work/phong.png" "$work/hard.png" --fail 1 --psnr-min 10

# 1: warning
expect 1 "--failpercent excuses the failing pixels" -- \
  "$xilight" diff "$work/phong.png" "$work/hard.png" --failpercent 50 --json "$work/warn.json"
has "$work/out" "WARNING: " "the warning summary"
check "the warning's JSON says so" python3 -c "
import json, sys
assert json.load(open(sys.argv[1]))['verdict'] == 'warning'" "$work/warn.json"
expect 1 "--warn under the differences, --fail over them" -- \
  "$xilight" diff "$work/phong.png" "$work/hard.png" --fail 0.5 --warn 0.01
expect 0 "--warnpercent allows the warning pixels" -- \
  "$xilight" diff "$work/phong.png" "$work/hard.png" --fail 0.5 --warn 0.01 --warnpercent 50

# -o, --abs, --scale
expect 2 "PNG difference, absolute and scaled" -- \
  "$xilight" diff "$work/phong.png" "$work/hard.png" -o "$work/difference.png" --abs --scale 4
check "the difference PNG is 32x32" test "$(png_size "$work/difference.png")" = 32x32

# 3: mismatch, checked before comparing
expect 3 "different sizes" -- "$xilight" diff "$work/phong.png" "$work/small.png" --json "$work/mismatch.json" \
  --heatmap "$work/mismatch_heatmap.png"
has "$work/err" "32x32" "the mismatch names the golden's size"
has "$work/err" "16x16" "the mismatch names the actual's size"
check "a mismatch writes its JSON" python3 -c "
import json, sys
j = json.load(open(sys.argv[1]))
assert j['verdict'] == 'mismatch' and j['metrics'] is None and j['actual']['width'] == 16, j" "$work/mismatch.json"
check "a mismatch writes no heatmap" test ! -e "$work/mismatch_heatmap.png"
png "$work/grey.png" 32 32 1 128
png "$work/rgb.png" 32 32 3 128
png "$work/rgba.png" 32 32 4 128
expect 3 "grey vs RGB" -- "$xilight" diff "$work/grey.png" "$work/rgb.png"
has "$work/err" "colour channel counts differ" "the channel mismatch is explained"
expect 0 "RGB vs RGBA compares RGB" -- "$xilight" diff "$work/rgb.png" "$work/rgba.png"
has "$work/err" "rgba.png: not compared: A" "the ignored alpha is noted"

# 4: unreadable
expect 4 "missing golden" -- "$xilight" diff "$work/missing.png" "$work/phong.png" --json "$work/missing.json"
has "$work/err" "missing.png" "the missing file is named"
has "$work/err" "golden" "the missing file's role is named"
check "an unreadable input writes its JSON" python3 -c "
import json, sys
assert json.load(open(sys.argv[1]))['verdict'] == 'unreadable'" "$work/missing.json"
echo "not an image" >"$work/junk.png"
expect 4 "not an image" -- "$xilight" diff "$work/phong.png" "$work/junk.png"
has "$work/err" "junk.png" "the unreadable file is named"
# A truncated PNG, inside its header or its pixels, as golden and as actual:
# stderr is xilight's one line, naming the file and the problem, and nothing
# is written. (libpng printed "libpng error: IDAT: Read error: hit end of
# file" itself, up to three times, beside xilight's line.)
size=$(stat -c %s "$work/phong.png")
for cut in 20 $((size - 20)); do
  head -c "$cut" "$work/phong.png" >"$work/cut.png"
  for role in golden actual; do
    if [ $role = golden ]; then pair=("$work/cut.png" "$work/phong.png"); else pair=("$work/phong.png" "$work/cut.png"); fi
    what="the $role cut after $cut of $size bytes"
    expect 4 "$what" -- "$xilight" diff "${pair[@]}" -o "$work/cut_d.png" --heatmap "$work/cut_h.png"
    check "$what: stderr is one line" [ "$(wc -l <"$work/err")" -eq 1 ]
    has "$work/err" "xilight: cannot read the $role image $work/cut.png: " "$what: the line names the file"
    has "$work/err" "hit end of file" "$what: the line names the problem"
    check "$what: nothing on stdout" [ ! -s "$work/out" ]
    check "$what: no output file" test ! -e "$work/cut_d.png" -a ! -e "$work/cut_h.png"
  done
done
expect 4 "an output folder that does not exist" -- \
  "$xilight" diff "$work/phong.png" "$work/hard.png" --heatmap "$work/no/such/dir/h.png"
has "$work/err" "does not exist" "the unwritable output is explained"
cp "$work/phong.png" "$work/kept.png"
expect 4 "a missing output folder is found before any output is written" -- \
  "$xilight" diff "$work/phong.png" "$work/hard.png" -o "$work/kept.png" --json "$work/no/such/dir/d.json"
check "-o is left alone when --json cannot be written" cmp -s "$work/phong.png" "$work/kept.png"
mkfifo "$work/fifo.png"
expect 4 "a FIFO as an image, at once (reading it would block)" -- \
  timeout 120 "$xilight" diff "$work/fifo.png" "$work/phong.png"
has "$work/err" "not a regular file" "the FIFO is explained"

# 64: usage
expect 64 "no images" -- "$xilight" diff
expect 64 "--json over the golden" -- "$xilight" diff "$work/kept.png" "$work/hard.png" --json "$work/kept.png"
has "$work/err" "GOLDEN and --json name the same file" "the overwrite is explained"
check "the golden is unchanged" cmp -s "$work/phong.png" "$work/kept.png"
expect 64 "-o over the actual image" -- "$xilight" diff "$work/hard.png" "$work/kept.png" -o "$work/kept.png"
expect 0 "GOLDEN and ACTUAL may be one file" -- "$xilight" diff "$work/kept.png" "$work/kept.png"
expect 64 "one image" -- "$xilight" diff "$work/phong.png"
expect 64 "unknown option" -- "$xilight" diff "$work/phong.png" "$work/hard.png" --no-such-option
expect 64 "negative --fail" -- "$xilight" diff "$work/phong.png" "$work/hard.png" --fail -0.1
expect 64 "NaN --fail" -- "$xilight" diff "$work/phong.png" "$work/hard.png" --fail nan
expect 64 "negative --hardfail" -- "$xilight" diff "$work/phong.png" "$work/hard.png" --hardfail -1
expect 64 "negative --warn" -- "$xilight" diff "$work/phong.png" "$work/hard.png" --warn -1
expect 64 "--failpercent over 100" -- "$xilight" diff "$work/phong.png" "$work/hard.png" --failpercent 101
expect 64 "negative --allowfailures" -- "$xilight" diff "$work/phong.png" "$work/hard.png" --allowfailures -1
expect 64 "zero --scale" -- "$xilight" diff "$work/phong.png" "$work/hard.png" -o "$work/d.png" --scale 0
expect 64 "--abs without -o" -- "$xilight" diff "$work/phong.png" "$work/hard.png" --abs
expect 64 "a heatmap that is not a PNG" -- "$xilight" diff "$work/phong.png" "$work/hard.png" --heatmap "$work/h.exr"
expect 64 "an unsupported difference image type" -- "$xilight" diff "$work/phong.png" "$work/hard.png" -o "$work/d.bmp"
has "$work/err" "d.bmp" "the bad output names the file"

# Outputs are replaced atomically and leave no temporary files.
echo "old" >"$work/replace.json"
expect 2 "an existing JSON is replaced" -- "$xilight" diff "$work/phong.png" "$work/hard.png" --json "$work/replace.json"
check "the replaced JSON is the new one" python3 -c "
import json, sys
json.load(open(sys.argv[1]))" "$work/replace.json"
check "no temporary files are left behind" test -z "$(find "$work" -name '.*tmp*')"

finish
