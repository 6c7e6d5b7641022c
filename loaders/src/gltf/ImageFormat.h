// Re-expressing a decoded image in another base format, for a texture unit's
// `format` (GLTF-MAPPING.md §3.13) and for background images of grey files.
// The rule is GL's conversion of pixel data to an internal format (OpenGL 2.1
// §3.6.5, Table 3.15): a grey image is (L, L, L) with alpha 1 when it has
// none; LUMINANCE takes R, ALPHA takes A — except that §3.13 makes ALPHA of an
// image without alpha take its grey (R) instead of the constant 1.
#pragma once

#include <engine/Image2D.h>

namespace tessera::loaders::gltf {

/// `image` itself when it already has `format`, else a new image of `format`.
Ref<Image2D> convertImage(const Ref<Image2D>& image, Image2D::Format format);

} // namespace tessera::loaders::gltf
