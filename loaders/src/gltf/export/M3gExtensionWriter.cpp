// The TESSERA_m3g extension (GLTF-MAPPING.md §2): the enum spellings and the
// material, scene, node, light and fog blocks. A material's block is complete —
// every field the engine has is written — so a reader of the extension rebuilds
// the Appearance exactly whatever the core material says; scene, node and light
// blocks hold only what differs from the default mapping (null when nothing does).
#include "ExportState.h"

#include <glm/gtc/type_ptr.hpp>

namespace tessera::loaders::gltf::exporter {

namespace {

const char* compareName(int f) { // CompositingMode::DepthFunc and Stencil::Func share GL's order
    static const char* names[] = {"NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS"};
    return names[(f - 512) & 7];
}
const char* stencilOpName(Stencil::Operation o) {
    static const char* names[] = {"KEEP", "ZERO", "REPLACE", "INCR", "DECR", "INCR_WRAP", "DECR_WRAP", "INVERT"};
    return names[int(o) & 7];
}
const char* factorName(Blender::Factor f) {
    static const char* names[] = {"ZERO", "ONE", "SRC_COLOR", "ONE_MINUS_SRC_COLOR", "DST_COLOR",
                                  "ONE_MINUS_DST_COLOR", "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA", "DST_ALPHA",
                                  "ONE_MINUS_DST_ALPHA", "CONSTANT_COLOR", "ONE_MINUS_CONSTANT_COLOR",
                                  "CONSTANT_ALPHA", "ONE_MINUS_CONSTANT_ALPHA", "SRC_ALPHA_SATURATE"};
    return names[int(f) % 15];
}
const char* equationName(Blender::Equation e) {
    static const char* names[] = {"ADD", "SUBTRACT", "REVERSE_SUBTRACT", "MIN", "MAX"};
    return names[int(e) % 5];
}
const char* logicOpName(CompositingMode::LogicOp op) {
    static const char* names[] = {"CLEAR", "AND", "AND_REVERSE", "COPY", "AND_INVERTED", "NOOP",
                                  "XOR", "OR", "NOR", "EQUIV", "INVERT", "OR_REVERSE",
                                  "COPY_INVERTED", "OR_INVERTED", "NAND", "SET"};
    return names[int(op) & 15];
}
const char* presetName(CompositingMode::Blending b) {
    switch (b) {
    case CompositingMode::ALPHA: return "ALPHA";
    case CompositingMode::ALPHA_ADD: return "ALPHA_ADD";
    case CompositingMode::MODULATE: return "MODULATE";
    case CompositingMode::MODULATE_X2: return "MODULATE_X2";
    case CompositingMode::ADD: return "ADD";
    case CompositingMode::ALPHA_PREMULTIPLIED: return "ALPHA_PREMULTIPLIED";
    default: return "REPLACE";
    }
}
const char* functionName(Texture::Function f) {
    switch (f) {
    case Texture::FUNC_ADD: return "ADD";
    case Texture::FUNC_BLEND: return "BLEND";
    case Texture::FUNC_DECAL: return "DECAL";
    case Texture::FUNC_REPLACE: return "REPLACE";
    default: return "MODULATE";
    }
}
const char* coordinatesName(Texture::Coordinates c) {
    static const char* names[] = {"TEXCOORD", "POSITION", "OBJECT_LINEAR", "EYE_LINEAR",
                                  "SPHERE_MAP", "REFLECTION_MAP", "NORMAL_MAP"};
    return names[int(c) % 7];
}
const char* formatName(Image2D::Format f) {
    switch (f) {
    case Image2D::ALPHA: return "ALPHA";
    case Image2D::LUMINANCE: return "LUMINANCE";
    case Image2D::LUMINANCE_ALPHA: return "LUMINANCE_ALPHA";
    case Image2D::RGB: return "RGB";
    default: return "RGBA";
    }
}
json combinerChannel(const TextureCombiner::Channel& c) {
    static const char* functions[] = {"REPLACE", "MODULATE", "ADD", "ADD_SIGNED",
                                      "INTERPOLATE", "SUBTRACT", "DOT3_RGB", "DOT3_RGBA"};
    static const char* sources[] = {"TEXTURE", "CONSTANT", "PRIMARY", "PREVIOUS"};
    static const char* operands[] = {"SRC_COLOR", "ONE_MINUS_SRC_COLOR", "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA"};
    json s = json::array(), o = json::array();
    for (int i = 0; i < 3; ++i) {
        s.push_back(sources[int(c.sources[std::size_t(i)]) & 3]);
        o.push_back(operands[int(c.operands[std::size_t(i)]) & 3]);
    }
    return {{"function", functions[int(c.function) & 7]}, {"sources", s}, {"operands", o}, {"scale", c.scale}};
}
json vec(State&, const float* v, int n, const std::string& what) {
    return numbers(std::span<const float>(v, std::size_t(n)), what);
}

json lighting(State& s, const Material& m, const std::string& who) {
    const glm::vec4 a = m.getColor(Material::AMBIENT), d = m.getColor(Material::DIFFUSE);
    const glm::vec4 e = m.getColor(Material::EMISSIVE), sp = m.getColor(Material::SPECULAR);
    return {{"ambient", vec(s, &a[0], 3, who)},
            {"diffuse", vec(s, &d[0], 4, who)},
            {"emissive", vec(s, &e[0], 3, who)},
            {"specular", vec(s, &sp[0], 3, who)},
            {"shininess", number(m.getShininess(), who)},
            {"vertexColorTracking", m.isVertexColorTrackingEnabled()}};
}

json polygonMode(const PolygonMode& p, bool flip) {
    // The importer flips the winding under a mirroring node on top of this one
    // (§3.4), so the winding written is the one before that flip.
    const bool cw = (p.getWinding() == PolygonMode::WINDING_CW) != flip;
    const char* culling = p.getCulling() == PolygonMode::CULL_BACK    ? "BACK"
                          : p.getCulling() == PolygonMode::CULL_FRONT ? "FRONT"
                                                                      : "NONE";
    return {{"culling", culling},
            {"winding", cw ? "CW" : "CCW"},
            {"shading", p.getShading() == PolygonMode::SHADE_FLAT ? "FLAT" : "SMOOTH"},
            {"twoSidedLighting", p.isTwoSidedLightingEnabled()},
            {"localCameraLighting", p.isLocalCameraLightingEnabled()},
            {"perspectiveCorrection", p.isPerspectiveCorrectionEnabled()}};
}

json stencilFace(const Stencil::FaceState& f) {
    return {{"func", compareName(f.func)},          {"ref", f.ref},
            {"valueMask", int(f.valueMask)},        {"writeMask", int(f.writeMask)},
            {"fail", stencilOpName(f.stencilFail)}, {"depthFail", stencilOpName(f.depthFail)},
            {"depthPass", stencilOpName(f.depthPass)}};
}

json compositing(State& s, const CompositingMode& c, const std::string& who) {
    json out = json::object();
    out["blending"] = presetName(c.getBlending());
    const Blender* b = c.getBlender().get();
    Blender preset; // M3G 2.0's two presets §2 has no name for, as their factors
    if (!b && (c.getBlending() == CompositingMode::ALPHA_DARKEN || c.getBlending() == CompositingMode::MODULATE_INV)) {
        const auto dst = c.getBlending() == CompositingMode::ALPHA_DARKEN ? Blender::ONE_MINUS_SRC_ALPHA
                                                                          : Blender::ONE_MINUS_SRC_COLOR;
        preset.setBlending(Blender::ZERO, Blender::ZERO, dst, dst);
        b = &preset;
    }
    if (b) {
        const glm::vec4& k = b->getBlendColor();
        out["blender"] = {{"srcColor", factorName(b->getSourceColorFactor())},
                          {"dstColor", factorName(b->getDestinationColorFactor())},
                          {"srcAlpha", factorName(b->getSourceAlphaFactor())},
                          {"dstAlpha", factorName(b->getDestinationAlphaFactor())},
                          {"colorEquation", equationName(b->getColorEquation())},
                          {"alphaEquation", equationName(b->getAlphaEquation())},
                          {"constant", vec(s, &k[0], 4, who)}};
    }
    if (c.getLogicOp() != CompositingMode::LOGIC_NONE) out["logicOp"] = logicOpName(c.getLogicOp());
    out["alphaTest"] = {{"func", compareName(c.getAlphaFunc())}, {"ref", number(c.getAlphaThreshold(), who)}};
    out["depthTest"] = c.isDepthTestEnabled();
    out["depthFunc"] = compareName(c.getDepthFunc());
    out["depthWrite"] = c.isDepthWriteEnabled();
    out["depthOffset"] = {number(c.getDepthOffsetFactor(), who), number(c.getDepthOffsetUnits(), who)};
    const auto& mask = c.getColorWriteMask();
    out["colorWriteMask"] = {mask[0], mask[1], mask[2], mask[3]};
    if (const Stencil* st = c.getStencil().get())
        out["stencil"] = {{"front", stencilFace(st->getFace(Stencil::FRONT))},
                          {"back", stencilFace(st->getFace(Stencil::BACK))}};
    if (c.isScissorEnabled()) {
        const auto& r = c.getScissor();
        out["scissor"] = {r[0], r[1], r[2], r[3]};
    }
    return out;
}

json textureUnit(State& s, const Texture& t, int unit, const std::string& who) {
    json u = json::object();
    if (auto* t2 = dynamic_cast<const Texture2D*>(&t)) {
        u["texture"] = {{"index", writeTexture2D(s, *t2)},
                        {"texCoord", t.getCoordinateSet() < 0 ? unit : t.getCoordinateSet()}};
        u["format"] = formatName(t2->getImage()->getFormat());
    } else if (auto* cube = dynamic_cast<const TextureCube*>(&t)) {
        u["cubeMap"] = writeCubeMap(s, *cube);
    } else {
        s.fail(who + ": texture unit " + std::to_string(unit) + " holds a texture of unknown kind");
    }
    if (const TextureCombiner* c = t.getCombiner().get())
        u["function"] = {{"combine", {{"rgb", combinerChannel(c->getColor())}, {"alpha", combinerChannel(c->getAlpha())}}}};
    else
        u["function"] = functionName(t.getBlending());
    const glm::vec4& bc = t.getBlendColor();
    u["blendColor"] = vec(s, &bc[0], 4, who);
    u["coordinates"] = coordinatesName(t.getCoordinateGeneration());
    const glm::mat4 m = t.getCompositeTransform();
    u["matrix"] = numbers(std::span<const float>(glm::value_ptr(m), 16), who + " texture matrix");
    return u;
}

} // namespace

json m3gFog(State& s, const Fog& fog) {
    const std::string who = describe(fog);
    const char* mode = fog.getMode() == Fog::LINEAR ? "LINEAR" : fog.getMode() == Fog::EXPONENTIAL ? "EXP" : "EXP2";
    const glm::vec3& c = fog.getColor();
    return {{"mode", mode},
            {"color", vec(s, &c[0], 3, who)},
            {"density", number(fog.getDensity(), who)},
            {"near", number(fog.getNearDistance(), who)},
            {"far", number(fog.getFarDistance(), who)}};
}

json m3gMaterial(State& s, const Appearance* app, bool flip, const Mesh& owner) {
    const std::string who = describe(*app) + " (of " + describe(owner) + ")";
    json e = json::object();
    e["layer"] = app->getLayer();
    e["lighting"] = app->getMaterial() ? lighting(s, *app->getMaterial(), who) : json(nullptr);
    static const PolygonMode defaultPolygon;
    static const CompositingMode defaultCompositing;
    e["polygonMode"] = polygonMode(app->getPolygonMode() ? *app->getPolygonMode() : defaultPolygon, flip);
    e["compositingMode"] =
        compositing(s, app->getCompositingMode() ? *app->getCompositingMode() : defaultCompositing, who);
    json units = json::array();
    int last = -1;
    for (int u = 0; u < Appearance::MAX_TEXTURE_UNITS; ++u)
        if (app->getTexture(u)) last = u;
    for (int u = 0; u <= last; ++u) {
        const Texture* t = app->getTexture(u).get();
        if (!t)
            s.fail(who + ": texture unit " + std::to_string(u) +
                   " is empty below a used one; TESSERA_m3g's units are consecutive");
        units.push_back(textureUnit(s, *t, u, who));
    }
    e["textures"] = std::move(units);
    if (app->getFog()) e["fog"] = m3gFog(s, *app->getFog());
    else if (!app->isSceneFogEnabled()) e["fog"] = nullptr;
    return e;
}

json m3gSceneOrNull(State& s, const World& world) {
    json e = json::object();
    if (const Camera* active = world.getActiveCamera()) {
        auto it = s.nodeIndex.find(active);
        if (it != s.nodeIndex.end() && (s.cameraOrder.empty() || s.cameraOrder.front() != active))
            e["activeCamera"] = it->second;
    }
    if (const Background* bg = world.getBackground().get()) {
        const std::string who = describe(*bg);
        const bool plain = bg->getColor() == glm::vec4(0.0f) && bg->isColorClearEnabled() &&
                           bg->isDepthClearEnabled() && !bg->getImage();
        if (!plain) {
            const glm::vec4& c = bg->getColor();
            json b = {{"color", vec(s, &c[0], 4, who)},
                      {"colorClear", bg->isColorClearEnabled()},
                      {"depthClear", bg->isDepthClearEnabled()}};
            if (const Image2D* image = bg->getImage().get()) {
                b["image"] = writeImage(s, *image);
                auto mode = [](Background::ImageMode m) { return m == Background::REPEAT ? "REPEAT" : "BORDER"; };
                b["imageMode"] = {mode(bg->getImageModeX()), mode(bg->getImageModeY())};
                b["crop"] = {bg->getCropX(), bg->getCropY(), bg->getCropWidth(), bg->getCropHeight()};
            }
            e["background"] = std::move(b);
        }
    }
    if (const Fog* fog = world.getFog().get()) e["fog"] = m3gFog(s, *fog);
    return e.empty() ? json(nullptr) : e;
}

json m3gNodeOrNull(const Node& n) {
    json e = json::object();
    if (n.getAlphaFactor() != 1.0f) e["alphaFactor"] = number(n.getAlphaFactor(), describe(n) + " alpha factor");
    if (!n.isRenderingEnabled()) e["renderingEnabled"] = false;
    if (!n.isPickingEnabled()) e["pickingEnabled"] = false;
    if (n.getScope() != -1) e["scope"] = n.getScope();
    return e.empty() ? json(nullptr) : e;
}

json m3gLightOrNull(const Light& light) {
    const std::string who = describe(light);
    json e = json::object();
    const Light::Mode mode = light.getMode();
    if (mode == Light::AMBIENT) e["mode"] = "AMBIENT";
    if (mode == Light::OMNI || mode == Light::SPOT) {
        const float a[3] = {light.getConstantAttenuation(), light.getLinearAttenuation(),
                            light.getQuadraticAttenuation()};
        if (a[0] != 0.0f || a[1] != 0.0f || a[2] != 1.0f) e["attenuation"] = numbers(a, who + " attenuation");
    }
    if (mode == Light::SPOT && light.getSpotExponent() != 0.0f)
        e["spotExponent"] = number(light.getSpotExponent(), who + " spot exponent");
    if (light.getScope() != -1) e["scope"] = light.getScope();
    return e.empty() ? json(nullptr) : e;
}

} // namespace tessera::loaders::gltf::exporter
