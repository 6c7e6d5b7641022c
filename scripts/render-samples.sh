#!/usr/bin/env bash
# One command for a fresh Debian 12 machine: install what is missing, build
# (Release) and render the sample scenes into out/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
build="${TESSERA_BUILD_DIR:-$root/build/release}"
out="$root/out"
mkdir -p "$out"
render="$build/samples/tessera-render/tessera-render"
for scene in "$root"/assets/scenes/*.gltf; do
  name="$(basename "$scene" .gltf)"
  "$render" "$scene" -o "$out/$name.png" --size 800x600
  echo "render-samples: wrote $out/$name.png"
done
