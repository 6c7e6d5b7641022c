// MaterialMapping: glTF material → Appearance (GLTF-MAPPING.md §1, §3.8).
//
// Lighting. GLES 1.1 (§2.12.1) lights with ambient, diffuse, specular, emission
// and a specular exponent. The mapping fixes: diffuse = baseColorFactor (its alpha
// is the lit alpha), ambient = baseColor.rgb, emission = emissiveFactor ×
// emissiveStrength, specular = mix(0.04, baseColor.rgb, metallic) × (1 − roughness),
// shininess = clamp(2/α² − 2, 0, 128) with α = roughness² (the Blinn-Phong exponent
// that matches the GGX lobe's width).
//
// Alpha. glTF MASK passes a fragment when alpha ≥ alphaCutoff (glTF 2.0 §3.9.4),
// which is M3G's alpha threshold (CompositingMode.setAlphaThreshold: "fragments
// with alpha below the threshold are discarded", a GEQUAL test), so the cutoff maps
// onto it. BLEND is M3G's ALPHA blending with depth writes off; the engine sorts.
#include "MaterialMapping.h"
#include "M3gMaterial.h"

#include "Extras.h"

#include <engine/VertexBuffer.h>

#include <glm/common.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>

namespace tessera::loaders::gltf {

namespace {

glm::vec4 vec4Of(const json& o, const char* key, glm::vec4 fallback) {
    auto it = o.find(key);
    if (it == o.end() || !it->is_array() || it->size() != 4) return fallback;
    return {(*it)[0].get<float>(), (*it)[1].get<float>(), (*it)[2].get<float>(), (*it)[3].get<float>()};
}
glm::vec3 vec3Of(const json& o, const char* key, glm::vec3 fallback) {
    auto it = o.find(key);
    if (it == o.end() || !it->is_array() || it->size() != 3) return fallback;
    return {(*it)[0].get<float>(), (*it)[1].get<float>(), (*it)[2].get<float>()};
}
float floatOf(const json& o, const char* key, float fallback) {
    auto it = o.find(key);
    return it == o.end() || !it->is_number() ? fallback : it->get<float>();
}
const json* find(const json& o, const char* key) {
    if (!o.is_object()) return nullptr;
    auto it = o.find(key);
    return it == o.end() ? nullptr : &*it;
}
const json* extension(const json& o, const char* name) {
    const json* ext = find(o, "extensions");
    return ext ? find(*ext, name) : nullptr;
}
const json& materialJson(const Context& ctx, int material) {
    static const json empty = json::object();
    if (material < 0) return empty;
    return ctx.doc["materials"][std::size_t(material)];
}

} // namespace

Texture2D::Filter minFilter(int gl) {
    switch (gl) {
    case 9728: return Texture2D::FILTER_NEAREST;
    case 9729: return Texture2D::FILTER_LINEAR;
    case 9984: return Texture2D::FILTER_NEAREST_MIPMAP_NEAREST;
    case 9985: return Texture2D::FILTER_LINEAR_MIPMAP_NEAREST;
    case 9986: return Texture2D::FILTER_NEAREST_MIPMAP_LINEAR;
    default: return Texture2D::FILTER_LINEAR_MIPMAP_LINEAR;
    }
}

namespace {

Texture2D::Wrap wrap(int gl) {
    switch (gl) {
    case 33071: return Texture2D::WRAP_CLAMP;
    case 33648: return Texture2D::WRAP_MIRROR;
    default: return Texture2D::WRAP_REPEAT;
    }
}

} // namespace

MaterialInfo materialInfo(const Context& ctx, int material) {
    MaterialInfo info;
    const json& m = materialJson(ctx, material);
    if (const json* pbr = find(m, "pbrMetallicRoughness"))
        info.baseColor = vec4Of(*pbr, "baseColorFactor", glm::vec4(1.0f));
    info.unlit = extension(m, "KHR_materials_unlit") != nullptr;
    if (const auto lit = m3g::lightingOverride(ctx, material)) info.unlit = !*lit;
    return info;
}

PbrColors pbrToMaterial(const glm::vec4& baseColor, float metallic, float roughness,
                        const glm::vec3& emissive) {
    PbrColors c;
    c.diffuse = baseColor;
    c.ambient = glm::vec4(glm::vec3(baseColor), 1.0f);
    c.emissive = glm::vec4(emissive, 1.0f);
    c.specular = glm::vec4(glm::mix(glm::vec3(0.04f), glm::vec3(baseColor), metallic) * (1.0f - roughness), 1.0f);
    const float alpha = roughness * roughness;
    // α = 0 (a perfect mirror) is the limit of the formula: the largest exponent.
    c.shininess = alpha <= 0.0f ? 128.0f : std::clamp(2.0f / (alpha * alpha) - 2.0f, 0.0f, 128.0f);
    return c;
}

Ref<Texture2D> MaterialMapper::texture(const json& info, const std::string& path,
                                       Texture2D::Function function) {
    const int t = info["index"].get<int>();
    const json& tex = ctx_.doc["textures"][std::size_t(t)];
    const json* source = find(tex, "source");
    if (!source) {
        ctx_.warn(pointer("/textures", t), "texture has no source image (or only an extension's); ignored");
        return nullptr;
    }
    const auto image = ctx_.images.at(source->get<std::size_t>());
    if (!image) return nullptr;
    auto texture = std::make_shared<Texture2D>(image);
    if (const json* n = find(tex, "name"); n && n->is_string()) texture->setName(n->get<std::string>());
    setExtras(*texture, tex);
    texture->setBlending(function);
    // Sampler defaults: magnification LINEAR, minification LINEAR_MIPMAP_LINEAR, REPEAT.
    Texture2D::Filter mag = Texture2D::FILTER_LINEAR, min = Texture2D::FILTER_LINEAR_MIPMAP_LINEAR;
    Texture2D::Wrap s = Texture2D::WRAP_REPEAT, tw = Texture2D::WRAP_REPEAT;
    if (const json* sampler = find(tex, "sampler")) {
        const json& smp = ctx_.doc["samplers"][sampler->get<std::size_t>()];
        if (const json* f = find(smp, "magFilter"))
            mag = f->get<int>() == 9728 ? Texture2D::FILTER_NEAREST : Texture2D::FILTER_LINEAR;
        if (const json* f = find(smp, "minFilter")) min = minFilter(f->get<int>());
        if (const json* w = find(smp, "wrapS")) s = wrap(w->get<int>());
        if (const json* w = find(smp, "wrapT")) tw = wrap(w->get<int>());
    }
    texture->setMinMagFilter(min, mag);
    texture->setWrapping(s, tw);
    int texCoord = find(info, "texCoord") ? info["texCoord"].get<int>() : 0;
    // KHR_texture_transform: uv' = T(offset) · R · S(scale) · uv, where the
    // extension's R turns by −rotation about z (its matrix is [cos sin; −sin cos]).
    if (const json* tt = extension(info, "KHR_texture_transform")) {
        const glm::vec4 os = {0, 0, 1, 1};
        glm::vec2 offset(os.x, os.y), scale(os.z, os.w);
        if (const json* o = find(*tt, "offset")) offset = {(*o)[0].get<float>(), (*o)[1].get<float>()};
        if (const json* sc = find(*tt, "scale")) scale = {(*sc)[0].get<float>(), (*sc)[1].get<float>()};
        const float rotation = floatOf(*tt, "rotation", 0.0f);
        texture->setTranslation(glm::vec3(offset, 0.0f));
        texture->setOrientation(-glm::degrees(rotation), glm::vec3(0.0f, 0.0f, 1.0f));
        texture->setScale(glm::vec3(scale, 1.0f));
        if (const json* tc = find(*tt, "texCoord")) texCoord = tc->get<int>();
    }
    if (texCoord >= VertexBuffer::MAX_TEXTURE_UNITS) {
        ctx_.warn(path, "texCoord " + std::to_string(texCoord) + " is beyond the " +
                            std::to_string(VertexBuffer::MAX_TEXTURE_UNITS) +
                            " texture coordinate sets supported; texture ignored");
        return nullptr;
    }
    texture->setCoordinateSet(texCoord);
    return texture;
}

Ref<Appearance> MaterialMapper::appearance(int material, bool vertexColors, bool flipWinding) {
    const auto key = std::make_tuple(material, vertexColors, flipWinding);
    if (auto it = cache_.find(key); it != cache_.end()) return it->second;

    const json& m = materialJson(ctx_, material);
    const std::string path = material >= 0 ? pointer("/materials", material) : std::string();
    const json* pbr = find(m, "pbrMetallicRoughness");
    static const json emptyObject = json::object();
    const json& p = pbr ? *pbr : emptyObject;
    const MaterialInfo info = materialInfo(ctx_, material);

    auto app = std::make_shared<Appearance>();
    app->setName(find(m, "name") && m["name"].is_string() ? m["name"].get<std::string>() : std::string());

    if (!info.unlit) {
        float strength = 1.0f;
        if (const json* es = extension(m, "KHR_materials_emissive_strength"))
            strength = floatOf(*es, "emissiveStrength", 1.0f);
        const PbrColors c = pbrToMaterial(info.baseColor, floatOf(p, "metallicFactor", 1.0f),
                                          floatOf(p, "roughnessFactor", 1.0f),
                                          vec3Of(m, "emissiveFactor", glm::vec3(0.0f)) * strength);
        auto mat = std::make_shared<Material>();
        mat->setColor(Material::DIFFUSE, c.diffuse);
        mat->setColor(Material::AMBIENT, c.ambient);
        mat->setColor(Material::EMISSIVE, c.emissive);
        mat->setColor(Material::SPECULAR, c.specular);
        mat->setShininess(c.shininess);
        mat->setVertexColorTrackingEnable(vertexColors);
        app->setMaterial(mat);
    }

    // Texture units in order: base colour, occlusion, emission (§3.8).
    int unit = 0;
    auto addUnit = [&](const json* infoJson, const std::string& infoPath, Texture2D::Function f) {
        if (!infoJson) return;
        if (unit >= Appearance::MAX_TEXTURE_UNITS) {
            ctx_.warn(infoPath, "no free texture unit; texture ignored");
            return;
        }
        if (auto tex = texture(*infoJson, infoPath, f)) app->setTexture(unit++, std::move(tex));
    };
    addUnit(find(p, "baseColorTexture"), path + "/pbrMetallicRoughness/baseColorTexture",
            Texture2D::FUNC_MODULATE);
    addUnit(find(m, "occlusionTexture"), path + "/occlusionTexture", Texture2D::FUNC_MODULATE);
    addUnit(find(m, "emissiveTexture"), path + "/emissiveTexture", Texture2D::FUNC_ADD);

    auto compositing = std::make_shared<CompositingMode>();
    const std::string alphaMode = find(m, "alphaMode") ? m["alphaMode"].get<std::string>() : "OPAQUE";
    compositing->setBlending(CompositingMode::REPLACE);
    if (alphaMode == "MASK") {
        compositing->setAlphaThreshold(std::clamp(floatOf(m, "alphaCutoff", 0.5f), 0.0f, 1.0f));
    } else if (alphaMode == "BLEND") {
        compositing->setBlending(CompositingMode::ALPHA);
        compositing->setDepthWriteEnable(false);
    }
    app->setCompositingMode(compositing);

    auto polygon = std::make_shared<PolygonMode>();
    const bool doubleSided = find(m, "doubleSided") && m["doubleSided"].get<bool>();
    polygon->setCulling(doubleSided ? PolygonMode::CULL_NONE : PolygonMode::CULL_BACK);
    polygon->setTwoSidedLightingEnable(doubleSided);
    polygon->setWinding(flipWinding ? PolygonMode::WINDING_CW : PolygonMode::WINDING_CCW);
    app->setPolygonMode(polygon);

    m3g::applyMaterial(ctx_, *this, material, flipWinding, *app);
    cache_.emplace(key, app);
    return app;
}

} // namespace tessera::loaders::gltf
