#!/usr/bin/env bash
# Installs the Debian 12 packages xilight needs to build, render and test;
# with "fuzz", also clang and its libFuzzer runtime (scripts/fuzz.sh).
# Does nothing when they are all present already.
# Usage: scripts/install-deps.sh [fuzz]
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config python3
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools
  libglm-dev libtinygltf-dev libdraco-dev libmeshoptimizer-dev nlohmann-json3-dev libopenimageio-dev libcli11-dev libgtest-dev
  libglfw3-dev glslang-dev libimgui-dev xvfb xauth
  python3-venv libllvm19
  openimageio-tools  # idiff: tests/cli/test_idiff.sh runs the same command lines through it
  git                # the evaluation's clean-tree check and the docs test read the checkout with it
  assimp-testmodels  # the Khronos glTF samples tests/cli/test_khronos_samples.sh renders
  gltfpack           # it also renders them compressed by gltfpack (EXT_meshopt_compression)
)
case "${1:-}" in
  "") ;;
  fuzz) packages+=(clang libclang-rt-14-dev) ;;
  *) echo "install-deps: unknown group '$1' (expected: fuzz)" >&2; exit 64 ;;
esac

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "installing: ${missing[*]}"
sudo=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: run as root or install sudo" >&2; exit 1; }
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -q
"${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
