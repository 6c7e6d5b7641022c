// Which glTF extensions the importer implements, for callers that must tell
// "refused because it requires an extension we lack" apart from other refusals
// (the corpus test, tools that list capabilities). The answer comes from the
// importer's own list (the one extensionsRequired is checked against), so it
// stays right as extensions are added.
#pragma once

#include <string>

namespace tessera::loaders {

/// True when importGltf() implements glTF extension `name` (e.g. "KHR_materials_unlit"):
/// a file that lists it in extensionsRequired is imported, not refused with
/// ImportError::Kind::UnsupportedRequiredExtension. Names are case-sensitive, as in
/// glTF. Never throws.
bool isSupportedGltfExtension(const std::string& name) noexcept;

} // namespace tessera::loaders
