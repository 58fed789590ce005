# What a shell test does when it finds no Vulkan device (no_device.hpp is
# the GoogleTest suites'): it skips, exit 77, unless XILIGHT_REQUIRE_DEVICE
# is set (scripts/test.sh sets it), where it fails. Source it.
no_device() {  # no_device MESSAGE
  if [ "${XILIGHT_REQUIRE_DEVICE:-0}" != 0 ]; then
    echo "FAIL: $1, and XILIGHT_REQUIRE_DEVICE is set"
    exit 1
  fi
  echo "SKIP: $1"
  exit 77
}
