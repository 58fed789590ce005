#!/usr/bin/env bash
# `xilight diff` as a drop-in for OpenImageIO's idiff: the command lines of
# idiff's documentation (src/doc/idiff.rst of OpenImageIO 2.4), in idiff's
# own spellings, give idiff's exit codes. The expected codes were recorded
# with idiff 2.4.7, which runs every line too (Debian's openimageio-tools,
# which scripts/install-deps.sh installs) and must still give them, so a
# change on either side shows. The lines marked "differs" are the documented differences
# (docs/diff.md, "Differences from idiff").
# Usage: test_idiff.sh XILIGHT_BINARY SOURCE_DIR
set -u
xilight=$(realpath "$1")
src=$2
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

box=$src/scenes/cornell_box.gltf
render() {  # render OUT TECHNIQUE SHADOW_MAP [SIZE]
  "$xilight" -q render "$box" -o "$work/$1" --technique "$2" --indirect constant --shadow-map "$3" --size "${4:-64x64}" ||
    { echo "FAIL: cannot render $1"; exit 1; }
}
# a.jpg and b.jpg as the documentation names them: shadows from two
# shadow-map sizes, so that a few percent of the pixels differ.
render a.jpg hard 256
render b.jpg hard 200
render phong.png phong 256
render hard.png hard 256
render small.png phong 64 16x16
require_tool idiff "OpenImageIO's idiff (Debian: openimageio-tools)"
idiff=$(command -v idiff)

# same CODE [differs IDIFF_CODE] -- ARGS...: xilight diff ARGS exits CODE,
# and so does idiff (or IDIFF_CODE, for a documented difference).
same() {
  local want=$1 idiff_want=$1
  shift
  if [ "$1" = differs ]; then idiff_want=$2; shift 2; fi
  shift
  (cd "$work" && "$xilight" diff "$@" >"$work/out" 2>"$work/err")
  local got=$?
  check "xilight diff $* exits $want (got $got)" test "$got" -eq "$want"
  (cd "$work" && "$idiff" "$@" >/dev/null 2>&1)
  got=$?
  check "idiff $* exits $idiff_want (got $got)" test "$got" -eq "$idiff_want"
}

# Using idiff: "idiff a.jpg b.jpg"
same 2 -- a.jpg b.jpg
same 0 -- a.jpg a.jpg
# Raising the thresholds
same 1 -- -fail 0.004 -failpercent 10 a.jpg b.jpg
same 2 -- -fail 0.004 -failpercent 1 a.jpg b.jpg
same 1 -- -fail 0.004 -failpercent 10 -hardfail 0.25 a.jpg b.jpg
same 2 -- -fail 0.004 -failpercent 10 -hardfail 0.1 a.jpg b.jpg
same 1 -- -fail 0.004 -failpercent 10 -hardfail 0.25 -warn 0.004 -warnpercent 3 a.jpg b.jpg
same 0 -- -fail 0.004 -failpercent 20 -hardfail 0.25 -warn 0.004 -warnpercent 20 a.jpg b.jpg
# Output a difference image: "idiff -o diff.tif -abs a.jpg b.jpg", -scale, -od
same 2 -- -o diff.tif -abs a.jpg b.jpg
check "-o diff.tif wrote a TIFF" test -s "$work/diff.tif"
same 2 -- -o scaled.tif -abs -scale 16 a.jpg b.jpg
same 0 -- -o identical.tif -od a.jpg a.jpg
check "-od writes no difference image for identical images" test ! -e "$work/identical.tif"
same 2 -- -o different.tif -od a.jpg b.jpg
check "-od writes the difference image when a value differs" test -s "$work/different.tif"
# General options: -v, -q, -a; -p; -allowfailures; the exit codes 3 and 4
same 2 -- -v phong.png hard.png
has "$work/out" "over --warn" "-v prints the details"
same 2 -- -q phong.png hard.png
check "-q prints nothing on stdout" test ! -s "$work/out"
same 0 -- -q phong.png phong.png
check "-q prints nothing for a match" test ! -s "$work/out" -a ! -s "$work/err"
same 2 -- -a phong.png hard.png
same 2 -- -fail 0.1 -p phong.png hard.png
same 0 -- -p phong.png phong.png
same 0 -- -allowfailures 1000 phong.png hard.png
same 2 -- -allowfailures 10 phong.png hard.png
same 1 -- -failpercent 50 phong.png hard.png
same 0 -- -fail 0.5 phong.png hard.png
same 4 -- phong.png missing.png
same 3 differs 2 -- phong.png small.png
same 1 differs 0 -- -fail 0.5 -warn 0.01 phong.png hard.png
same 1 differs 0 -- -fail 0.5 -hardwarn 0.1 phong.png hard.png

# idiff's spellings are only rewritten where an option may stand.
expect 4 "a file named -fail after -- is a file" -- "$xilight" diff -- "$work/phong.png" -fail
expect 64 "idiff's -failrelative is not taken for -fail" -- "$xilight" diff -failrelative 0.1 "$work/phong.png" "$work/hard.png"

finish
