#!/usr/bin/env bash
# The xilight command line: exit codes, one-line errors that name the file,
# and outputs that are complete or absent (never partial, never clobbered).
# Usage: test_cli.sh XILIGHT_BINARY SOURCE_DIR
set -u
xilight=$1
src=$2
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

box=$src/scenes/cornell_box.gltf
small=(--size 64x64 --shadow-map 256)

expect 0 "--help" -- "$xilight" --help
check "--help names the render subcommand" grep -q "render" "$work/out"
expect 0 "render --help" -- "$xilight" render --help
for option in --technique --samples --radius --shadow-map --size --stats --ambient --device --validate --light-radius; do
  check "render --help explains $option" grep -q -- "$option" "$work/out"
done
expect 64 "no subcommand" -- "$xilight"
expect 64 "unknown option" -- "$xilight" render "$box" -o "$work/a.png" --no-such-option
expect 64 "unknown technique" -- "$xilight" render "$box" -o "$work/a.png" --technique foo
expect 64 "zero samples" -- "$xilight" render "$box" -o "$work/a.png" --samples 0
expect 64 "bad size" -- "$xilight" render "$box" -o "$work/a.png" --size 10
expect 64 "negative light radius" -- "$xilight" render "$box" -o "$work/a.png" --light-radius -1
has "$work/err" "--light-radius" "the bad light radius is named"
expect 64 "unsupported output type" -- "$xilight" render "$box" -o "$work/a.bmp"
has "$work/err" "a.bmp" "the bad output names the file"

expect 66 "missing scene" -- "$xilight" render "$work/missing.gltf" -o "$work/a.png"
has "$work/err" "missing.gltf: cannot open the file" "missing scene is named"

# A malformed scene must fail before anything is written, and leave an
# existing output alone.
echo "precious" >"$work/keep.png"
expect 65 "truncated glTF" -- "$xilight" render "$src/tests/data/gltf/truncated.gltf" -o "$work/keep.png"
has "$work/err" "truncated.gltf" "the malformed scene is named"
check "an existing output survives a failed run" grep -q precious "$work/keep.png"

expect 73 "unwritable output folder" -- "$xilight" render "$box" -o "$work/no/such/dir/a.png" "${small[@]}"
has "$work/err" "does not exist" "the unwritable folder is explained"

expect 0 "render PNG with stats, validation on" -- \
  "$xilight" render "$box" -o "$work/box.png" --stats "$work/stats.json" --validate "${small[@]}"
check "the PNG exists" test -s "$work/box.png"
check "the stats are valid JSON with per-pass times" python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))
passes = set(s['pass_ms'])
# The default, soft: a pair of shadow passes from each of the area light's 16 points.
eyes = {f'shadow_{faces}_faces_culled_eye{e}' for faces in ('back', 'front') for e in range(16)}
assert eyes | {'combine', 'gi_direct', 'gi_relight_1', 'gi_gather', 'forward', 'readback'} <= passes, s['pass_ms']
assert s['settings']['technique'] == 'soft' and s['settings']['indirect'] == 'probes' and s['device']['name']
assert s['gi']['updates'] >= 1 and s['gi']['probes'] >= 8 and s['gi']['active_probes'] <= s['gi']['probes'], s['gi']
# The probes' GPU time is the time of their passes, every one named gi_ (and none else).
probe_ms = sum(ms for name, ms in s['pass_ms'].items() if name.startswith('gi_'))
assert abs(s['gi']['gpu_ms'] - probe_ms) <= 1e-6 * max(1.0, probe_ms) and probe_ms > 0, (s['gi']['gpu_ms'], probe_ms)
# Each feature's share is its passes' times, and the shares add up to the frame's passes.
f = s['feature_ms']
assert list(f) == ['shadow_maps', 'probe_gi', 'forward_shading', 'readback'], f
assert abs(f['probe_gi'] - s['gi']['gpu_ms']) <= 1e-6 * max(1.0, probe_ms), (f, s['gi'])
assert abs(f['forward_shading'] - s['pass_ms']['forward']) <= 1e-9, (f, s['pass_ms'])
total = sum(s['pass_ms'].values())
assert abs(sum(f.values()) - total) <= 1e-6 * max(1.0, total), (f, total)
" "$work/stats.json"
expect 0 "render EXR" -- "$xilight" render "$box" -o "$work/box.exr" --technique phong "${small[@]}"
check "the EXR exists" test -s "$work/box.exr"
check "no temporary files are left behind" test -z "$(find "$work" -name '.*tmp*')"

finish
