#!/usr/bin/env bash
# Bad input through `xilight render`: every malformed scene in this folder
# (expected.tsv), every input the fuzzer ever crashed (fuzz/), bad files made
# here (FIFOs, folders, a nesting bomb, an instancing bomb), unwritable outputs,
# an interrupted run and bad options. Each must give one error line naming the
# file (or the option) and its problem, the documented exit code, no crash and
# no hang, and must leave an existing output file untouched.
# Usage: test_malformed.sh XILIGHT_BINARY SOURCE_DIR
set -u
xilight=$1
src=$2
here=$src/tests/malformed
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0
small=(--size 8x8 --shadow-map 16)
box=$src/scenes/cornell_box.gltf

fail() {
  failures=$((failures + 1))
  echo "FAIL: $1"
  sed 's/^/    /' "$work/err" | head -5
}

check() {  # check DESCRIPTION COMMAND...: a condition that must hold
  local what=$1
  shift
  if "$@"; then passes=$((passes + 1)); else failures=$((failures + 1)); echo "FAIL: $what"; fi
}

# The lines of stderr that are errors: not the device, a warning or a note.
error_lines() { grep -v -e '^xilight: device: ' -e '^xilight: warning: ' -e '^xilight: note: ' "$work/err"; }

# check_run CODE NAME TEXT -- COMMAND...: runs COMMAND (20 s at most) with an
# existing output file, then checks the exit code; for a failure, that there
# is exactly one error line, naming NAME and containing TEXT, and that the
# output file and the folder are as before.
check_run() {
  local want=$1 name=$2 text=$3
  shift 4
  cp "$work/existing" "$work/out/keep.png"
  timeout 120 "$@" >"$work/stdout" 2>"$work/err"
  local got=$?
  if [ "$got" -eq 124 ]; then fail "$name: hung (killed after 20 s)"; return; fi
  if [ "$got" -ge 128 ]; then fail "$name: killed by signal $((got - 128))"; return; fi
  if [ "$got" -ne "$want" ]; then fail "$name: exit $got, expected $want"; return; fi
  if [ "$want" -eq 0 ]; then
    grep -qF -- "$text" "$work/err" || { fail "$name: stderr lacks '$text'"; return; }
    passes=$((passes + 1))
    return
  fi
  local lines
  lines=$(error_lines)
  if [ "$(printf '%s\n' "$lines" | grep -c .)" -ne 1 ]; then fail "$name: expected one error line"; return; fi
  case "$lines" in
    *"$name"*"$text"*) ;;
    *) fail "$name: the error does not name '$name' and '$text'"; return ;;
  esac
  if ! cmp -s "$work/existing" "$work/out/keep.png"; then fail "$name: the existing output was changed"; return; fi
  if ! no_temporary_files; then fail "$name: a temporary file was left behind"; return; fi
  passes=$((passes + 1))
}

# AtomicFile writes ".NAME.tmpPID.EXT" beside the target.
no_temporary_files() { [ -z "$(find "$work/out" -name '.*tmp*')" ]; }

render() { check_run "$1" "$2" "$3" -- "$xilight" render "$2" -o "$work/out/keep.png" "${small[@]}"; }

mkdir -p "$work/out"
printf 'an existing output\n' >"$work/existing"

# The hand-made corpus. The files are copied so that their errors name a path
# without surprises and external URIs resolve beside them.
cp -r "$here" "$work/corpus"
while IFS=$'\t' read -r file code text _; do
  case "$file" in '#'* | '') continue ;; esac
  render "$code" "$work/corpus/$file" "$text"
done <"$here/expected.tsv"
listed=$(grep -vc '^#' "$here/expected.tsv")
present=$(find "$here" -maxdepth 1 \( -name '*.gltf' -o -name '*.glb' \) | wc -l)
[ "$listed" -eq "$present" ] && passes=$((passes + 1)) || { failures=$((failures + 1)); echo "FAIL: expected.tsv lists $listed files, the folder has $present"; }

# Inputs the fuzzer found (scripts/fuzz.sh): each is malformed, whatever it is.
for input in "$here"/fuzz/*; do
  [ -f "$input" ] || continue
  cp "$input" "$work/fuzz-input"
  timeout 120 "$xilight" render "$work/fuzz-input" -o "$work/out/keep.png" "${small[@]}" >"$work/stdout" 2>"$work/err"
  got=$?
  case "$got" in
    0 | 65 | 66) [ "$(error_lines | grep -c .)" -le 1 ] && passes=$((passes + 1)) || fail "fuzz/$(basename "$input"): several error lines" ;;
    *) fail "fuzz/$(basename "$input"): exit $got, expected 0, 65 or 66" ;;
  esac
done

# Made here: what a repository cannot hold, or should not.
python3 - "$work" "$src/tests/data/gltf/triangle.gltf" <<'EOF'
import json, sys
work, triangle = sys.argv[1], json.load(open(sys.argv[2]))
def write(name, doc):
    open(f"{work}/{name}", "w").write(json.dumps(doc) if not isinstance(doc, str) else doc)
deep = dict(triangle, extras="NEST")
write("nesting_bomb.gltf", json.dumps(deep).replace('"NEST"', "[" * 100000 + "]" * 100000))
write("fifo_buffer.gltf", dict(triangle, buffers=[dict(triangle["buffers"][0], uri="fifo.bin")]))
write("fifo_image.gltf", dict(triangle, images=[{"uri": "fifo.bin"}]))
# 40000 nodes instancing a 1000-vertex mesh: 40 million vertices from a small file.
import base64, struct
positions = b"".join(struct.pack("<3f", i, i % 7, 0) for i in range(1000))
bomb = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": list(range(40000))}],
        "nodes": [{"mesh": 0}] * 40000, "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 999, "type": "VEC3"}],
        "bufferViews": [{"buffer": 0, "byteLength": len(positions)}],
        "buffers": [{"byteLength": len(positions),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(positions).decode()}]}
write("instancing_bomb.gltf", bomb)
# Bytes that are not UTF-8: in a name (the JSON parser's error quotes them) and,
# %-encoded, in a buffer URI (tinygltf decodes it and names the file).
named = json.dumps(dict(triangle, nodes=[dict(triangle["nodes"][0], name="NAME")]))
open(f"{work}/latin1_name.gltf", "wb").write(named.encode().replace(b'"NAME"', b'"caf\xe9 \xff"'))
write("uri_not_utf8.gltf", dict(triangle, buffers=[dict(triangle["buffers"][0], uri="missing%FF%E9.bin")]))
EOF
mkfifo "$work/fifo.bin" "$work/fifo.gltf"
mkdir "$work/folder.gltf"
render 65 "$work/nesting_bomb.gltf" "nests deeper than 256 levels"
render 65 "$work/fifo_buffer.gltf" "not a regular file"
render 0 "$work/fifo_image.gltf" "warning: File read error"
render 65 "$work/instancing_bomb.gltf" "vertices once its nodes are instanced"
render 66 "$work/missing.gltf" "cannot open the file"
render 66 "$work/folder.gltf" "cannot open the file"
render 66 "$work/fifo.gltf" "cannot open the file"
if [ "$(id -u)" -ne 0 ]; then  # root reads any file
  cp "$box" "$work/unreadable.gltf" && chmod 000 "$work/unreadable.gltf"
  render 66 "$work/unreadable.gltf" "cannot open the file"
fi

# Outputs that cannot be written: nothing may be replaced.
mkdir "$work/out/folder.png"
check_run 73 "$work/out/folder.png" "is a folder" -- \
  "$xilight" render "$box" -o "$work/out/folder.png" "${small[@]}"
rmdir "$work/out/folder.png"
check_run 73 "$work/no/such/folder/a.png" "does not exist" -- "$xilight" render "$box" -o "$work/no/such/folder/a.png" "${small[@]}"
check_run 73 "$work/no/stats.json" "does not exist" -- \
  "$xilight" render "$box" -o "$work/out/keep.png" --stats "$work/no/stats.json" "${small[@]}"
check_run 73 "$work/no/frame.dot" "does not exist" -- \
  "$xilight" render "$box" -o "$work/out/keep.png" --dot "$work/no/frame.dot" "${small[@]}"

# An output that is a folder or a loop of links, or that names the scene or
# another output, is refused before rendering; the image named by -o is kept.
# (FIFOs and devices are written to: tests/cli/test_outputs.sh.)
mkdir "$work/out/adir"
check_run 73 "$work/out/adir" "is a folder" -- \
  "$xilight" render "$box" -o "$work/out/keep.png" --stats "$work/out/adir" "${small[@]}"
ln -s loop_b.json "$work/out/loop_a.json" && ln -s loop_a.json "$work/out/loop_b.json"
check_run 73 "$work/out/loop_a.json" "too many levels of symbolic links" -- \
  "$xilight" render "$box" -o "$work/out/keep.png" --stats "$work/out/loop_a.json" "${small[@]}"
check_run 64 "-o and --stats name the same file" "keep.png" -- \
  "$xilight" render "$box" -o "$work/out/keep.png" --stats "$work/out/../out/keep.png" "${small[@]}"
cp "$box" "$work/out/scene.gltf"
check_run 64 "the scene and --dot name the same file" "scene.gltf" -- \
  "$xilight" render "$work/out/scene.gltf" -o "$work/out/keep.png" --dot "$work/out/scene.gltf" "${small[@]}"
check "the links are still links" [ -L "$work/out/loop_a.json" ] && [ -L "$work/out/loop_b.json" ]
check "the scene is unchanged" cmp -s "$box" "$work/out/scene.gltf"
rm -r "$work/out/adir" "$work/out/loop_a.json" "$work/out/loop_b.json" "$work/out/scene.gltf"

# A newline in a file name is escaped, so the error stays one line.
check_run 66 'no\nsuch.gltf' "no such file" -- "$xilight" render "$work/no"$'\n'"such.gltf" -o "$work/out/keep.png"

# Bytes that are not UTF-8, and a C1 control (U+009B, a CSI to some
# terminals), from a file name, a glTF name and a URI: each appears as \xNN
# and stderr stays valid UTF-8.
stderr_is_utf8() { python3 -c 'import sys; sys.stdin.buffer.read().decode("utf-8")' <"$work/err" 2>/dev/null; }
check_run 66 'no\xffsuch\xc2\x9b.gltf' "no such file" -- \
  "$xilight" render "$work/no"$'\xff'"such"$'\xc2\x9b'".gltf" -o "$work/out/keep.png"
check "a file name not in UTF-8: stderr is UTF-8" stderr_is_utf8
render 65 "$work/latin1_name.gltf" "ill-formed UTF-8 byte; last read: '\"caf\\xe9 '"
check "a name not in UTF-8: stderr is UTF-8" stderr_is_utf8
render 65 "$work/uri_not_utf8.gltf" 'missing\xff\xe9.bin'
check "a URI not in UTF-8: stderr is UTF-8" stderr_is_utf8

# A run killed while it writes the image removes its temporary file (the
# signal handler of engine/image/atomic_file.cpp) and keeps the old output.
cp "$work/existing" "$work/out/big.exr"
"$xilight" render "$box" -o "$work/out/big.exr" --technique phong --size 3000x3000 --shadow-map 16 >/dev/null 2>&1 &
writer=$!
caught=no
for _ in $(seq 1 6000); do
  if [ -n "$(find "$work/out" -name '.big.tmp*')" ]; then kill -TERM $writer; caught=yes; break; fi
  sleep 0.005
done
wait $writer 2>/dev/null
status=$?
check "killed while writing: no temporary file is left" no_temporary_files
if [ $caught = yes ] && [ $status -eq 143 ]; then
  check "killed while writing: the old output is kept" cmp -s "$work/existing" "$work/out/big.exr"
else
  echo "note: the render finished (exit $status) before the signal came; the old-output check did not run"
fi
rm -f "$work/out/big.exr"

# An interrupted run leaves the existing output and no temporary file. It is
# interrupted once its progress line says it renders (not after a guessed
# time, which a fast device would outrun).
cp "$work/existing" "$work/out/keep.png"
"$xilight" render "$box" -o "$work/out/keep.png" --size 1024x1024 --technique seed --samples 4096 --progress \
  --progress-after 0 >/dev/null 2>"$work/interrupted.log" &
renderer=$!
for _ in $(seq 1 12000); do
  grep -q "xilight: rendering" "$work/interrupted.log" && break
  kill -0 $renderer 2>/dev/null || break
  sleep 0.005
done
kill -TERM $renderer 2>/dev/null
wait $renderer 2>/dev/null
if cmp -s "$work/existing" "$work/out/keep.png" && no_temporary_files; then
  passes=$((passes + 1))
else
  failures=$((failures + 1)); echo "FAIL: an interrupted run changed the output folder"
fi

# Bad options: exit 64, and one "xilight: " line that names the option and
# prints no 20-digit number (CLI11's own checks print DBL_MAX in full). The
# other sizes are small, so that an option wrongly accepted costs little.
option() {
  local name=$1
  shift
  local others=()
  [ "$name" != --size ] && others+=(--size 8x8)
  [ "$name" != --shadow-map ] && others+=(--shadow-map 16)
  timeout 120 "$xilight" render "$box" -o "$work/out/keep.png" "${others[@]}" "$@" >"$work/stdout" 2>"$work/err"
  local got=$?
  if [ "$got" -ne 64 ]; then fail "render $*: exit $got, expected 64"; return; fi
  if [ "$(error_lines | grep -c .)" -ne 1 ]; then fail "render $*: expected one error line"; return; fi
  if ! error_lines | grep -q '^xilight: '; then fail "render $*: the line does not start with 'xilight: '"; return; fi
  if grep -qE '[0-9]{20}' "$work/err"; then fail "render $*: the message prints a huge number"; return; fi
  grep -qF -- "$name" "$work/err" && passes=$((passes + 1)) || fail "render $*: the message does not name $name"
}
option --samples --samples 0
option --samples --samples 5000
option --radius --radius -1
option --radius --radius nan
option --ambient --ambient nan
option --ambient --ambient -1
option --ambient --ambient 1,inf,1
option --ambient --ambient 1,2
option --size --size 0x0
option --size --size 10
option --size --size -5x10
option --size --size 4294967297x4
option --size --size 99999x99999
option --shadow-map --shadow-map 0
option --shadow-map --shadow-map -1
option --repeat --repeat 0
option --technique --technique blurry
option --tonemap --tonemap reinhard
option --exposure --exposure 100
option --pcf-size --pcf-size 4
option --light-samples --light-samples 0
option --light-samples --light-samples 65
option --shadow-map --shadow-map 1.5
option --shadow-map --shadow-map abc
option --fov --fov 200
option --radius --radius abc
option --bogus --bogus
option --samples --samples
option --msaa --msaa 0
option --msaa --msaa 3
option --msaa --msaa 16
option --msaa --msaa 4.5
option --msaa --msaa abc

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
