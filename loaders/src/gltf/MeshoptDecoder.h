// EXT_meshopt_compression: bufferViews whose data is stored meshoptimizer-
// compressed in another buffer. Each such view is decoded (mode ATTRIBUTES,
// TRIANGLES or INDICES, then the filter NONE, OCTAHEDRAL, QUATERNION or
// EXPONENTIAL) into Context::decodedViews, which AccessorReader reads instead
// of the view's own (fallback) buffer. A fallback buffer without a URI has no
// data at all: the validator accepts it and tinygltf is shown a one-byte
// stand-in (TinyGltfInput).
// Private to the loaders.
#pragma once

#include "GltfContext.h"

namespace tessera::loaders::gltf {

/// True when buffer `index` of the raw JSON is the extension's fallback for meshopt-compressed
/// views: it has no uri, is not the GLB's BIN chunk, and is marked
/// `"fallback": true` or referenced only by bufferViews with the extension.
bool isMeshoptFallbackBuffer(const Context& ctx, std::size_t index);

/// After tinygltf parses: checks each extension object (JSON paths) and decodes
/// its view; count × byteStride is checked against the limits before allocating.
/// Throws ImportError (Malformed for bad JSON or payloads, LimitExceeded).
void decodeMeshoptViews(Context& ctx);

} // namespace tessera::loaders::gltf
