// Materials, textures, samplers, images and cube maps. The core glTF material is
// chosen so that the default mapping (GLTF-MAPPING.md §1, MaterialMapping.cpp)
// reads it back as the same Appearance where it can: baseColorFactor = diffuse,
// metallic and roughness solved from specular and shininess (then nudged by
// ulps until pbrToMaterial() gives back exactly the stored floats), the texture
// units in the order base colour (MODULATE), occlusion (MODULATE), emission
// (ADD), alphaMode from blending and the alpha threshold. Everything else — and
// all of it again, exactly — is in the material's TESSERA_m3g block.
#include "ExportState.h"

#include "gltf/MaterialMapping.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace tessera::loaders::gltf::exporter {

namespace {

int glFilter(Texture::Filter f) {
    switch (f) {
    case Texture::FILTER_NEAREST: return 9728;
    case Texture::FILTER_LINEAR: return 9729;
    case Texture::FILTER_NEAREST_MIPMAP_NEAREST: return 9984;
    case Texture::FILTER_LINEAR_MIPMAP_NEAREST: return 9985;
    case Texture::FILTER_NEAREST_MIPMAP_LINEAR: return 9986;
    case Texture::FILTER_LINEAR_MIPMAP_LINEAR: return 9987;
    default: return 9729; // BASE_LEVEL is never stored (setFiltering maps it)
    }
}
int glWrap(Texture::Wrap w) {
    switch (w) {
    case Texture::WRAP_CLAMP: return 33071;
    case Texture::WRAP_MIRROR: return 33648;
    default: return 10497;
    }
}

json sampler(const Texture& t) {
    return {{"magFilter", glFilter(t.getMagFilter())},
            {"minFilter", glFilter(t.getMinFilter())},
            {"wrapS", glWrap(t.getWrappingS())},
            {"wrapT", glWrap(t.getWrappingT())}};
}

struct Pbr {
    float metallic = 0.0f, roughness = 1.0f;
};

/// metallic and roughness for which pbrToMaterial(diffuse, m, r, emissive) gives
/// the material's specular and shininess, as nearly as a search of a few ulps
/// around closed-form solutions finds. Two starting points: roughness from the
/// shininess (shininess = 2/α² − 2, α = roughness²), metallic from the specular
/// channel that says most; and, since shininess is clamped to 128 (roughness
/// below 0.35 all give 128), both from the specular alone — it is linear in
/// A = 1 − roughness and B = A·metallic: s_c = 0.04·A + (base_c − 0.04)·B, solved
/// by least squares over the three channels.
Pbr solvePbr(const Material& mat) {
    const glm::vec4 base = mat.getColor(Material::DIFFUSE);
    const glm::vec3 spec(mat.getColor(Material::SPECULAR));
    const float shininess = mat.getShininess();
    auto error = [&](float m, float r) {
        const PbrColors c = pbrToMaterial(base, m, r, glm::vec3(0.0f));
        return std::fabs(c.shininess - shininess) + std::fabs(c.specular.r - spec.r) +
               std::fabs(c.specular.g - spec.g) + std::fabs(c.specular.b - spec.b);
    };
    std::vector<Pbr> starts;
    Pbr p;
    p.roughness = std::clamp(float(std::pow(2.0 / (double(shininess) + 2.0), 0.25)), 0.0f, 1.0f);
    if (p.roughness < 1.0f) {
        int c = 0;
        for (int i = 1; i < 3; ++i)
            if (std::fabs(base[i] - 0.04f) > std::fabs(base[c] - 0.04f)) c = i;
        const float d = base[c] - 0.04f;
        if (std::fabs(d) > 1e-6f)
            p.metallic = std::clamp((spec[c] / (1.0f - p.roughness) - 0.04f) / d, 0.0f, 1.0f);
    }
    starts.push_back(p);
    double saa = 0, sab = 0, sbb = 0, sas = 0, sbs = 0;
    for (int c = 0; c < 3; ++c) {
        const double a = 0.04, b = double(base[c]) - 0.04, sc = double(spec[c]);
        saa += a * a, sab += a * b, sbb += b * b, sas += a * sc, sbs += b * sc;
    }
    const double det = saa * sbb - sab * sab;
    if (std::fabs(det) > 1e-12) {
        const double A = (sas * sbb - sbs * sab) / det, B = (saa * sbs - sab * sas) / det;
        if (A > 0.0)
            starts.push_back({std::clamp(float(B / A), 0.0f, 1.0f), std::clamp(float(1.0 - A), 0.0f, 1.0f)});
    }
    Pbr best = p;
    float bestError = error(p.metallic, p.roughness);
    for (const Pbr& start : starts) {
        float r = start.roughness;
        for (int i = 0; i < 8; ++i) r = std::nextafter(r, -1.0f);
        for (int i = 0; i < 17 && bestError > 0.0f; ++i, r = std::nextafter(r, 2.0f)) {
            if (r < 0.0f || r > 1.0f) continue;
            float m = start.metallic;
            for (int j = 0; j < 8; ++j) m = std::nextafter(m, -1.0f);
            for (int j = 0; j < 17 && bestError > 0.0f; ++j, m = std::nextafter(m, 2.0f)) {
                if (m < 0.0f || m > 1.0f) continue;
                if (const float e = error(m, r); e < bestError) best = {m, r}, bestError = e;
            }
        }
    }
    return best;
}

bool plainUnit(const Texture* t, Texture::Function f) {
    return t && dynamic_cast<const Texture2D*>(t) && !t->getCombiner() && t->getBlending() == f &&
           t->getCoordinateGeneration() == Texture::TEXCOORD;
}

/// textureInfo for `unit`'s Texture2D, with KHR_texture_transform when its matrix
/// is the 2D offset · rotation · scale the importer builds from one.
json textureInfo(State& s, const Texture2D& t, int unit) {
    json info = {{"index", writeTexture2D(s, t)}};
    const int set = t.getCoordinateSet() < 0 ? unit : t.getCoordinateSet();
    if (set != 0) info["texCoord"] = set;
    const glm::vec3 tr = t.getTranslation(), sc = t.getScale();
    const glm::quat q = t.getOrientationQuat();
    const bool identity = tr == glm::vec3(0.0f) && sc == glm::vec3(1.0f) && q == glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    const bool planar = t.getTransform() == glm::mat4(1.0f) && tr.z == 0.0f && sc.z == 1.0f && q.x == 0.0f &&
                        q.y == 0.0f;
    if (!identity && planar) {
        // The importer turns by −rotation about z: rotation = −(2·atan2(qz, qw)).
        const float rotation = -2.0f * std::atan2(q.z, q.w);
        json tt = json::object();
        if (tr != glm::vec3(0.0f)) tt["offset"] = {number(tr.x, "texture offset"), number(tr.y, "texture offset")};
        if (rotation != 0.0f) tt["rotation"] = number(rotation, "texture rotation");
        if (sc != glm::vec3(1.0f)) tt["scale"] = {number(sc.x, "texture scale"), number(sc.y, "texture scale")};
        info["extensions"]["KHR_texture_transform"] = std::move(tt);
        s.extensionsUsed.insert("KHR_texture_transform");
    }
    return info;
}

} // namespace

int writeImage(State& s, const Image2D& image) {
    if (auto it = s.images.find(&image); it != s.images.end()) return it->second;
    const int index = s.append("images", json::object()); // filled in by writeFiles
    s.images.emplace(&image, index);
    s.imageList.push_back(&image);
    return index;
}

int writeTexture2D(State& s, const Texture2D& texture) {
    const int smp = s.appendUnique("samplers", sampler(texture));
    return s.appendUnique("textures", {{"sampler", smp}, {"source", writeImage(s, *texture.getImage())}});
}

int writeCubeMap(State& s, const TextureCube& cube) {
    if (auto it = s.cubeMaps.find(&cube); it != s.cubeMaps.end()) return it->second;
    json faces = json::array();
    for (int f = 0; f < 6; ++f) faces.push_back(writeImage(s, *cube.getFace(TextureCube::Face(f))));
    json& list = s.doc["extensions"]["TESSERA_m3g"]["cubeMaps"];
    if (!list.is_array()) list = json::array();
    list.push_back({{"faces", std::move(faces)}, {"sampler", s.appendUnique("samplers", sampler(cube))}});
    s.extensionsUsed.insert("TESSERA_m3g");
    const int index = int(list.size()) - 1;
    s.cubeMaps.emplace(&cube, index);
    return index;
}

int writeMaterial(State& s, const Appearance* app, const VertexBuffer& vb, bool flip, const Mesh& owner,
                  bool& writeColors) {
    const std::string who = describe(*app);
    json m = json::object();
    if (!app->getName().empty()) m["name"] = app->getName();
    const Material* mat = app->getMaterial().get();
    const bool hasColors = vb.getColors() != nullptr;
    json pbr = json::object();
    glm::vec4 base(1.0f);
    if (!mat) {
        // Unlit: the importer uses COLOR_0 × baseColorFactor, or baseColorFactor alone.
        m["extensions"]["KHR_materials_unlit"] = json::object();
        s.extensionsUsed.insert("KHR_materials_unlit");
        writeColors = hasColors;
        base = hasColors ? glm::vec4(1.0f) : vb.getDefaultColor();
        pbr["metallicFactor"] = 0;
    } else {
        base = mat->getColor(Material::DIFFUSE);
        writeColors = hasColors && mat->isVertexColorTrackingEnabled();
        // Tracked vertex colours replace the diffuse (and ambient) colour, so the
        // factor COLOR_0 is multiplied with is written as 1: COLOR_0 keeps the
        // engine's colours, within glTF's [0, 1] (a colour divided by a darker
        // diffuse would leave it), and the diffuse itself is in TESSERA_m3g's lighting.
        if (writeColors) base = glm::vec4(1.0f);
        const Pbr p = solvePbr(*mat);
        pbr["metallicFactor"] = number(p.metallic, who + " metallic");
        pbr["roughnessFactor"] = number(p.roughness, who + " roughness");
        const glm::vec3 e(mat->getColor(Material::EMISSIVE));
        const float peak = std::max({e.r, e.g, e.b});
        if (peak > 1.0f) {
            const float f[3] = {e.r / peak, e.g / peak, e.b / peak};
            m["emissiveFactor"] = numbers(f, who + " emissive");
            m["extensions"]["KHR_materials_emissive_strength"] = {{"emissiveStrength", number(peak, who)}};
            s.extensionsUsed.insert("KHR_materials_emissive_strength");
        } else if (e != glm::vec3(0.0f)) {
            m["emissiveFactor"] = numbers(std::span<const float>(&e[0], 3), who + " emissive");
        }
    }
    pbr["baseColorFactor"] = numbers(std::span<const float>(&base[0], 4), who + " colour");

    // The default texture units, as far as the units follow the importer's order.
    int unit = 0;
    auto at = [&](int u) { return u < Appearance::MAX_TEXTURE_UNITS ? app->getTexture(u).get() : nullptr; };
    if (plainUnit(at(unit), Texture::FUNC_MODULATE)) {
        pbr["baseColorTexture"] = textureInfo(s, static_cast<const Texture2D&>(*at(unit)), unit);
        ++unit;
        if (plainUnit(at(unit), Texture::FUNC_MODULATE)) {
            m["occlusionTexture"] = textureInfo(s, static_cast<const Texture2D&>(*at(unit)), unit);
            ++unit;
        }
    }
    if (plainUnit(at(unit), Texture::FUNC_ADD))
        m["emissiveTexture"] = textureInfo(s, static_cast<const Texture2D&>(*at(unit)), unit);
    m["pbrMetallicRoughness"] = std::move(pbr);

    static const CompositingMode defaultCompositing;
    const CompositingMode& cm = app->getCompositingMode() ? *app->getCompositingMode() : defaultCompositing;
    const CompositingMode::Blending b = cm.getBlending();
    if (!cm.getBlender() && cm.getLogicOp() == CompositingMode::LOGIC_NONE &&
        (b == CompositingMode::ALPHA || b == CompositingMode::ALPHA_PREMULTIPLIED)) {
        m["alphaMode"] = "BLEND";
    } else if (cm.getAlphaFunc() == CompositingMode::GEQUAL && cm.getAlphaThreshold() > 0.0f) {
        // glTF's MASK is GEQUAL; other alpha functions exist only in the extension.
        m["alphaMode"] = "MASK";
        m["alphaCutoff"] = number(cm.getAlphaThreshold(), who + " alpha threshold");
    }
    const PolygonMode* pm = app->getPolygonMode().get();
    if (pm && pm->getCulling() == PolygonMode::CULL_NONE) m["doubleSided"] = true;

    m["extensions"]["TESSERA_m3g"] = m3gMaterial(s, app, flip, owner);
    s.extensionsUsed.insert("TESSERA_m3g");
    return s.appendUnique("materials", std::move(m));
}

} // namespace tessera::loaders::gltf::exporter
