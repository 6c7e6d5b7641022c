#!/usr/bin/env bash
# One command for a fresh Debian 12 machine: install what is missing, build
# (Release, warnings as errors) and run every test through CTest.
#   scripts/test.sh [ctest arguments...]      e.g.  scripts/test.sh -R rasterizer
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
build="${TESSERA_BUILD_DIR:-$root/build/release}"
cd "$build"
ctest --output-on-failure --parallel "$(nproc)" --timeout 600 "$@"
