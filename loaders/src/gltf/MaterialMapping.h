// MaterialMapping: a glTF material → a Tessera Appearance, per GLTF-MAPPING.md §1
// (pbrMetallicRoughness → Material, unlit, textures and their units, alphaMode,
// doubleSided and the winding flip under mirroring nodes) and §3.8. Appearances
// are shared between primitives that need the same one.
#pragma once

#include "GltfContext.h"

#include <engine/Appearance.h>

#include <glm/vec4.hpp>

#include <map>
#include <tuple>

namespace tessera::loaders::gltf {

/// What vertex data building needs to know about a material (-1 = glTF's default).
struct MaterialInfo {
    glm::vec4 baseColor{1.0f};
    bool unlit = false;
};
MaterialInfo materialInfo(const Context& ctx, int material);

/// The Material colours of GLTF-MAPPING.md §1, exposed for tests of the formula.
struct PbrColors {
    glm::vec4 diffuse, ambient, emissive, specular;
    float shininess;
};
PbrColors pbrToMaterial(const glm::vec4& baseColor, float metallic, float roughness,
                        const glm::vec3& emissive);

/// A glTF sampler's minFilter (GL enum) as the engine's filter.
Texture2D::Filter minFilter(int gl);

class MaterialMapper {
public:
    explicit MaterialMapper(Context& ctx) : ctx_(ctx) {}
    /// The appearance of `material` for a primitive with (or without) COLOR_0, under
    /// a node whose world matrix has a negative determinant (flipWinding) or not.
    Ref<Appearance> appearance(int material, bool vertexColors, bool flipWinding);

    /// A Texture2D for glTF textureInfo `info` (at `path`) with its sampler,
    /// KHR_texture_transform and texCoord; null (with a warning) when unusable.
    Ref<Texture2D> texture(const json& info, const std::string& path, Texture2D::Function function);

private:
    Context& ctx_;
    std::map<std::tuple<int, bool, bool>, Ref<Appearance>> cache_;
};

} // namespace tessera::loaders::gltf
