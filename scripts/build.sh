#!/usr/bin/env bash
# Configures and builds Tessera (Release, warnings as errors) into
# ${TESSERA_BUILD_DIR:-build/release}.   scripts/build.sh [extra cmake arguments...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TESSERA_BUILD_DIR:-$root/build/release}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DTESSERA_WARNINGS_AS_ERRORS=ON "$@"
cmake --build "$build" --parallel "$(nproc)"
