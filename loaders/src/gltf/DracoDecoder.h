// KHR_draco_mesh_compression: each compressed primitive's bufferView is decoded
// with Google's draco, and the decoded attributes and faces replace the data of
// the primitive's own accessors (Context::decodedAccessors), which AccessorReader
// then reads like any other. The accessors still describe the result: their
// count, type and componentType must match what draco decoded, else the file is
// refused with the accessor's JSON path. Runs after tinygltf's parse (it needs
// the buffers) and before the scene is built. Private to the loaders.
#pragma once

#include "GltfContext.h"

namespace tessera::loaders::gltf {

/// Decodes every primitive with the extension; throws ImportError (Malformed for
/// bad payloads and mismatches, LimitExceeded above ImportOptions::maxVertices).
void decodeDracoPrimitives(Context& ctx);

} // namespace tessera::loaders::gltf
