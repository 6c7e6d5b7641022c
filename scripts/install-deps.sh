#!/usr/bin/env bash
# Installs, from Debian 12's packages, whatever the build and the tests need
# and this machine lacks. Safe to run again: it installs only what is missing.
# Needs root (or sudo) when something is missing.
set -euo pipefail

packages=(
  build-essential g++ cmake ninja-build pkg-config
  libtinygltf-dev nlohmann-json3-dev libglm-dev libopenimageio-dev catch2
  # OpenImageIO's CMake package names its command-line tools as imported targets and
  # find_package fails when they are absent; --no-install-recommends leaves them out.
  openimageio-tools
  libosmesa6-dev
  # Highway: the rasterizer's SIMD fragment chains (one source, AVX-512 / AVX2 / SSE4 / portable).
  libhwy-dev
  libdraco-dev libmeshoptimizer-dev
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
