#!/usr/bin/env bash
# Renders the dozen Khronos sample models shown in docs/gltf.md into
# docs/images/gltf/ (256×256, over a grey backdrop: the renders' own background is
# M3G's transparent black). Needs a release build and ../shared/gltf-corpus.
#   scripts/render-gltf-gallery.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build/release}"
render="$build/samples/tessera-render/tessera-render"
samples="$root/../shared/gltf-corpus/khronos-sample-assets"
out="$root/docs/images/gltf"
mkdir -p "$out"
# model  [tessera-render arguments]
while read -r model args; do
  file="$(ls "$samples/$model"/glTF/*.gltf 2>/dev/null | head -1 || true)"
  [ -n "$file" ] || file="$(ls "$samples/$model"/glTF-Binary/*.glb | head -1)"
  # shellcheck disable=SC2086
  "$render" "$file" -o "$out/$model.raw.png" --size 256x256 $args
  oiiotool "$out/$model.raw.png" --pattern constant:color=0.25,0.25,0.28,1 256x256 4 --over \
           --ch R,G,B -o "$out/$model.png"
  rm "$out/$model.raw.png"
  echo "render-gltf-gallery: $out/$model.png"
done <<'LIST'
CesiumMilkTruck
CesiumMan --time 0.5
Fox --time 0.7 --animation 2
AlphaBlendModeTest
MetalRoughSpheresNoTextures
TextureTransformTest
SimpleInstancing
MeshPrimitiveModes
VertexColorTest
LightsPunctualLamp
InterpolationTest --time 0.7
NegativeScaleTest
LIST
