#!/usr/bin/env bash
# What the binary says and where it installs: --version (the CMake project
# version), -q and -v, the progress line (a terminal gets it, a log only
# with --progress), diff --html's report, and `cmake --install` putting
# xilight under the prefix's bin/.
# Usage: test_console.sh XILIGHT_BINARY SOURCE_DIR BUILD_DIR
set -u
xilight=$1
src=$2
build=$3
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

box=$src/scenes/cornell_box.gltf
small=(--size 32x32 --shadow-map 256)
version=$(sed -n 's/^project(xilight VERSION \([0-9.]*\) .*/\1/p' "$src/CMakeLists.txt")

expect 0 "--version" -- "$xilight" --version
check "--version prints the project version $version" test "$(cat "$work/out")" = "xilight $version"
check "the package's version file has the same version" \
  grep -q "set(PACKAGE_VERSION \"$version\")" "$build/cmake/xilightConfigVersion.cmake"

expect 0 "render -q" -- "$xilight" render "$box" -o "$work/q.png" "${small[@]}" -q
check "-q prints nothing" test ! -s "$work/err"
expect 0 "-q before the command" -- "$xilight" -q render "$box" -o "$work/q.png" "${small[@]}"
check "-q before the command prints nothing" test ! -s "$work/err"
expect 66 "-q keeps the errors" -- "$xilight" render "$work/missing.gltf" -o "$work/q.png" -q
has "$work/err" "missing.gltf: cannot open the file" "the error under -q"
expect 0 "render -v" -- "$xilight" render "$box" -o "$work/v.png" "${small[@]}" -v
has "$work/err" "xilight: settings: 32x32, soft, 16 light samples, probes" "-v prints the completed settings"
has "$work/err" "xilight: probes: " "-v prints what the probes did"
has "$work/err" "xilight: GPU forward" "-v prints the pass timings"
expect 64 "-q and -v together" -- "$xilight" render "$box" -o "$work/v.png" -q -v

# Progress. The test sets the delay (--progress-after), so what is shown
# depends on the steps of the run, never on how fast the machine renders.
expect 0 "a log, even with no delay" -- "$xilight" render "$box" -o "$work/log.png" "${small[@]}" --progress-after 0
check "a log gets no progress line unless asked" bash -c "! grep -q 'xilight: \(loading\|rendering\)' '$work/err'"
expect 0 "--progress with no delay" -- "$xilight" render "$box" -o "$work/log.png" "${small[@]}" --repeat 2 \
  --progress --progress-after 0
has "$work/err" "xilight: loading cornell_box.gltf, " "--progress names the first step"
has "$work/err" "xilight: rendering 32x32, soft, 16 light samples, probes, x2, " "--progress names each step and the time"
expect 0 "--progress before the command" -- "$xilight" --progress --progress-after 0 render "$box" -o "$work/log.png" \
  "${small[@]}"
has "$work/err" "xilight: rendering 32x32" "the global options before the command"
expect 0 "a run shorter than the delay" -- "$xilight" render "$box" -o "$work/log.png" "${small[@]}" --progress \
  --progress-after 86400
check "a run shorter than the delay shows no progress" bash -c "! grep -q 'xilight: \(loading\|rendering\)' '$work/err'"
expect 64 "--progress-after below 0" -- "$xilight" render "$box" -o "$work/log.png" --progress-after -1
has "$work/err" "--progress-after" "the bad delay's error names the option"
# A terminal (script(1), bsdutils): the line is redrawn in place, and
# cleared before the run's own lines.
require_tool script "script(1), from bsdutils"
script -qec "'$xilight' render '$box' -o '$work/tty.png' ${small[*]} --progress-after 0" /dev/null >"$work/tty" 2>&1
check "a terminal gets the progress line, redrawn in place" grep -q $'\r\x1b\\[Kxilight: rendering' "$work/tty"
check "a line written while it is shown starts clean" grep -q $'s\r\x1b\\[Kxilight: device: ' "$work/tty"
check "the terminal's line is cleared before the last line" grep -q $'s\r\x1b\\[Kxilight: wrote ' "$work/tty"
script -qec "'$xilight' render '$box' -o '$work/tty.png' ${small[*]} --progress-after 86400" /dev/null >"$work/tty" 2>&1
check "a terminal run shorter than the delay shows no line" bash -c "! grep -q 'xilight: rendering' '$work/tty'"

# diff --html DIR: one self-contained page.
"$xilight" render "$box" -o "$work/phong.png" "${small[@]}" --technique phong 2>/dev/null
"$xilight" render "$box" -o "$work/hard.png" "${small[@]}" --technique hard 2>/dev/null
expect 2 "diff --html into a new folder" -- "$xilight" diff "$work/phong.png" "$work/hard.png" --html "$work/report"
report=$work/report/report.html
check "the report exists" test -s "$report"
has "$report" ">fail</span>" "the report gives the verdict"
has "$report" "heat map scale" "the heat map has its colour scale"
check "the report inlines golden, actual, heat map and scale" test "$(grep -o 'data:image/png;base64,' "$report" | wc -l)" -eq 4
check "the report loads nothing from elsewhere" bash -c "! grep -Eq '(src|href)=\"(http|/|[.])' '$report'"
has "$report" "<!-- xilight diff section -->" "the comparison is marked for gathering"
expect 0 "a passing diff writes its report too" -- "$xilight" diff "$work/phong.png" "$work/phong.png" --html "$work/pass"
has "$work/pass/report.html" ">pass</span>" "the passing report"
touch "$work/file"
expect 4 "--html naming a file" -- "$xilight" diff "$work/phong.png" "$work/hard.png" --html "$work/file"

# Install: the binary lands in the prefix's bin/ and runs from there.
expect 0 "cmake --install" -- cmake --install "$build" --prefix "$work/prefix" --component tools
expect 0 "the installed binary runs" -- "$work/prefix/bin/xilight" --version
has "$work/out" "xilight $version" "the installed binary's version"

finish
