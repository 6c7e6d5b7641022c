// What tinygltf is given to parse. tinygltf 2.7 refuses two things the glTF
// extensions this loader implements allow: a buffer without data (an
// EXT_meshopt_compression fallback buffer) and a primitive whose `indices`
// accessor has no bufferView (every KHR_draco_mesh_compression primitive). So,
// only for files that have them, tinygltf parses a rewritten copy of the file —
// the placeholder buffers given a one-byte data URI, those `indices` removed —
// and restoreIndices() puts the indices back into tinygltf's model afterwards.
// Validation has seen the original file; the rewrite changes nothing else.
// Private to the loaders.
#pragma once

#include "GltfContext.h"

namespace tessera::loaders::gltf {

/// Before parseWithTinyGltf(): rewrites ctx.bytes (JSON, or the whole GLB) when needed.
void rewriteForTinyGltf(Context& ctx);

/// After parseWithTinyGltf(): every primitive's `indices` as the original file has them.
void restoreIndices(Context& ctx);

} // namespace tessera::loaders::gltf
