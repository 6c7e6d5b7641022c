// The material part of TESSERA_m3g (GLTF-MAPPING.md §2 material, §3.1, §3.4,
// §3.13): applied on top of the Appearance the default mapping made, field by
// field, so that whatever the extension leaves out keeps the default mapping.
#pragma once

#include "MaterialMapping.h"

#include <optional>

namespace tessera::loaders::gltf::m3g {

/// Whether the extension decides lighting for material `m`: false for
/// `lighting: null` (unlit), true for a `lighting` object (lit, even on a
/// KHR_materials_unlit material), nullopt when it says nothing.
std::optional<bool> lightingOverride(const Context& ctx, int m);

/// Applies material `m`'s extension to `app` (built by `mapper` for a primitive
/// under a mirroring node, flipWinding, or not). Throws ImportError
/// for what only the decoded images can show (cube-map faces of different sizes).
void applyMaterial(Context& ctx, MaterialMapper& mapper, int m, bool flipWinding, Appearance& app);

} // namespace tessera::loaders::gltf::m3g
