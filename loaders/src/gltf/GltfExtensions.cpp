// The public face of the importer's extension list: forwards to
// gltf::isSupportedExtension (GltfValidate.cpp), which validation uses for
// extensionsRequired, so callers and the importer can never disagree.
#include <loaders/GltfExtensions.h>

#include "GltfContext.h"

namespace tessera::loaders {

bool isSupportedGltfExtension(const std::string& name) noexcept {
    try {
        return gltf::isSupportedExtension(name);
    } catch (...) {
        return false; // only a failed allocation of the static list could get here
    }
}

} // namespace tessera::loaders
