#!/usr/bin/env bash
# Vulkan errors from a device that fails (issue 6), made on lavapipe by the
# test layer VK_LAYER_XILIGHT_fault_injection (fault_layer.cpp): a lost device
# at the first and at a later submission, device memory running out at every
# allocation in turn, a device without the features xilight needs, and a lost
# device under `xilight view` (when Xvfb can start). Each
# run must end with one error line that names the Vulkan result and what was
# being done, the documented exit code, no crash, and an existing output file
# untouched.
# Usage: test_vulkan_faults.sh XILIGHT_BINARY SOURCE_DIR LAYER_FOLDER
set -u
xilight=$1
src=$2
source "$src/tests/cli/lib.sh"
# Added to the loader's search path, so the validation layers stay found:
# every render runs with --validate, and any message is an extra error line.
export VK_ADD_LAYER_PATH=$3
box=$src/scenes/cornell_box.gltf
small=(--size 32x32 --shadow-map 64 --samples 8)
mkdir "$work/images"
printf 'an existing image\n' >"$work/existing"

# The lines of stderr that are errors: not the device, a warning or a note.
error_lines() { grep -v -e '^xilight: device: ' -e '^xilight: warning: ' -e '^xilight: note: ' "$work/err"; }

# faulty CODE FAULT AFTER TEXT...: renders through the layer with XILIGHT_FAULT=FAULT
# and XILIGHT_FAULT_AFTER=AFTER over an existing output; expects exit CODE and,
# for a failure, one error line containing every TEXT and the output unchanged.
faulty() {
  local want=$1 fault=$2 after=$3
  shift 3
  local what="$fault after $after"
  cp "$work/existing" "$work/images/keep.png"
  expect "$want" "$what" -- env VK_INSTANCE_LAYERS=VK_LAYER_XILIGHT_fault_injection XILIGHT_FAULT="$fault" \
    XILIGHT_FAULT_AFTER="$after" timeout 300 "$xilight" render "$box" "${small[@]}" --repeat 3 --validate \
    -o "$work/images/keep.png"
  [ "$want" -eq 0 ] && return
  check "$what: one error line" [ "$(error_lines | grep -c .)" -eq 1 ]
  for text in "$@"; do has "$work/err" "$text" "$what"; done
  check "$what: the existing output is unchanged" cmp -s "$work/existing" "$work/images/keep.png"
  check "$what: no temporary file is left" [ -z "$(find "$work/images" -name '.*tmp*')" ]
  echo "  $what: $(error_lines)"
}

# The layer is on the path and harmless when asked for no fault.
expect 0 "the layer with no fault" -- env VK_INSTANCE_LAYERS=VK_LAYER_XILIGHT_fault_injection \
  "$xilight" render "$box" "${small[@]}" --validate -o "$work/images/clean.png"

echo "device lost"
# The first submission uploads the materials' blank texture, the second the
# probes' depth moments; then the frames.
faulty 70 device-lost 0 "Vulkan error: " "submitting the frame failed: VK_ERROR_DEVICE_LOST" "the device was lost"
faulty 70 device-lost 3 "submitting the frame failed: VK_ERROR_DEVICE_LOST"  # the third of --repeat 3
faulty 0 device-lost 5

echo "out of device memory, at each allocation in turn"
sites=0
for after in $(seq 0 63); do
  cp "$work/existing" "$work/images/keep.png"
  env VK_INSTANCE_LAYERS=VK_LAYER_XILIGHT_fault_injection XILIGHT_FAULT=out-of-device-memory XILIGHT_FAULT_AFTER="$after" \
    timeout 300 "$xilight" render "$box" "${small[@]}" --validate -o "$work/images/keep.png" >"$work/out.log" \
    2>"$work/err"
  code=$?
  [ "$code" -eq 0 ] && break
  what="allocation $after"
  check "$what: exit $code, expected 70" [ "$code" -eq 70 ]
  check "$what: one error line" [ "$(error_lines | grep -c .)" -eq 1 ]
  has "$work/err" "failed: VK_ERROR_OUT_OF_DEVICE_MEMORY (the device is out of memory" "$what"
  check "$what: the existing output is unchanged" cmp -s "$work/existing" "$work/images/keep.png"
  echo "  allocation $after fails: $(error_lines | sed 's/ (the device is out of memory.*//')"
  sites=$((sites + 1))
done
check "a render that allocates device memory at least 3 times (scene, graph, readback): $sites" [ "$sites" -ge 3 ]
check "a render with all allocations allowed succeeds (after $sites)" [ "$code" -eq 0 ]

echo "missing features"
faulty 69 missing-features 0 "lacks Vulkan 1.3 features xilight needs: synchronization2, dynamicRendering"
faulty 69 feature-not-present 0 "creating the Vulkan device failed: VK_ERROR_FEATURE_NOT_PRESENT"

echo "the viewer: device lost while frames are in flight"
require_tool xvfb-run "Xvfb (Debian: xvfb xauth)"
if xvfb-run -a true >/dev/null 2>&1; then
  # xilight's own exit code goes to a file: xvfb-run's clean-up can fail on
  # its own (exit 5) after the command has finished.
  rm -f "$work/view_code"
  VIEW_CODE=$work/view_code VK_INSTANCE_LAYERS=VK_LAYER_XILIGHT_fault_injection XILIGHT_FAULT=device-lost \
    XILIGHT_FAULT_AFTER=2 timeout 300 xvfb-run -a bash -c '"$@"; echo $? >"$VIEW_CODE"' view "$xilight" view "$box" \
    --size 64x64 --shadow-map 64 --frames 5 --no-hot-reload --validate >"$work/out" 2>"$work/err"
  check "view: device-lost after 2 exits 70 (got $(cat "$work/view_code" 2>/dev/null))" \
    [ "$(cat "$work/view_code" 2>/dev/null)" = 70 ]
  has "$work/err" "submitting the frame failed: VK_ERROR_DEVICE_LOST" "view: device lost"
  check "view: no validation message" [ "$(grep -c "^vulkan validation:" "$work/err")" -eq 0 ]
else
  check "Xvfb starts a display for the viewer" false
fi

finish
