// AppearanceCompiler: see AppearanceCompiler.h.
#include "render/AppearanceCompiler.h"

#include "render/RastConvert.h"

namespace tessera::render {
namespace {

using rast::BlendFactor;

// M3G 1.1 CompositingMode blending presets as GLES blend functions (as Nokia's
// core maps them), and M3G 2.0's four: ADD, ALPHA_PREMULTIPLIED, and the two
// that darken the destination, ALPHA_DARKEN C = Cd·(1 − As) and MODULATE_INV
// C = Cd·(1 − Cs) — the inverses of ALPHA's weight and of MODULATE.
void applyBlending(CompositingMode::Blending b, rast::BlendState& s) {
    auto set = [&](BlendFactor src, BlendFactor dst) {
        s.enabled = true;
        s.srcColor = s.srcAlpha = src;
        s.dstColor = s.dstAlpha = dst;
    };
    switch (b) {
    case CompositingMode::REPLACE: s = {}; break;
    case CompositingMode::ALPHA: set(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha); break;
    case CompositingMode::ALPHA_ADD: set(BlendFactor::SrcAlpha, BlendFactor::One); break;
    case CompositingMode::MODULATE: set(BlendFactor::DstColor, BlendFactor::Zero); break;
    case CompositingMode::MODULATE_X2: set(BlendFactor::DstColor, BlendFactor::SrcColor); break;
    case CompositingMode::ADD: set(BlendFactor::One, BlendFactor::One); break;
    case CompositingMode::ALPHA_PREMULTIPLIED: set(BlendFactor::One, BlendFactor::OneMinusSrcAlpha); break;
    case CompositingMode::ALPHA_DARKEN: set(BlendFactor::Zero, BlendFactor::OneMinusSrcAlpha); break;
    case CompositingMode::MODULATE_INV: set(BlendFactor::Zero, BlendFactor::OneMinusSrcColor); break;
    }
}

// A Blender's factors and equations: the enums list GL's values in rast's order.
void applyBlender(const Blender& b, rast::BlendState& s, rast::Vec4& blendColor) {
    static_assert(Blender::SRC_ALPHA_SATURATE == int(BlendFactor::SrcAlphaSaturate) &&
                      Blender::MAX == int(rast::BlendEquation::Max),
                  "Blender's enums must list the factors and equations in rast's order");
    s.enabled = true;
    s.srcColor = static_cast<BlendFactor>(b.getSourceColorFactor());
    s.srcAlpha = static_cast<BlendFactor>(b.getSourceAlphaFactor());
    s.dstColor = static_cast<BlendFactor>(b.getDestinationColorFactor());
    s.dstAlpha = static_cast<BlendFactor>(b.getDestinationAlphaFactor());
    s.colorEquation = static_cast<rast::BlendEquation>(b.getColorEquation());
    s.alphaEquation = static_cast<rast::BlendEquation>(b.getAlphaEquation());
    blendColor = toRast(b.getBlendColor());
}

void applyStencil(const Stencil& st, rast::StencilState& s, std::array<rast::Uniforms::StencilValues, 2>& values) {
    static_assert(Stencil::INVERT == int(rast::StencilOp::Invert) &&
                      Stencil::ALWAYS - Stencil::NEVER == int(rast::CompareFunc::Always),
                  "Stencil's enums must list the functions and operations in rast's order");
    s.enabled = true;
    for (int i = 0; i < 2; ++i) {
        const Stencil::FaceState& f = st.getFace(i == 0 ? Stencil::FRONT : Stencil::BACK);
        rast::StencilFaceState& out = i == 0 ? s.front : s.back;
        out.func = static_cast<rast::CompareFunc>(f.func - Stencil::NEVER);
        out.fail = static_cast<rast::StencilOp>(f.stencilFail);
        out.depthFail = static_cast<rast::StencilOp>(f.depthFail);
        out.depthPass = static_cast<rast::StencilOp>(f.depthPass);
        values[static_cast<std::size_t>(i)] = {f.ref, f.valueMask, f.writeMask};
    }
}

rast::TexFilter filter(Texture::Filter f) {
    switch (f) {
    case Texture::FILTER_NEAREST: return rast::TexFilter::Nearest;
    case Texture::FILTER_LINEAR: return rast::TexFilter::Linear;
    case Texture::FILTER_NEAREST_MIPMAP_NEAREST: return rast::TexFilter::NearestMipmapNearest;
    case Texture::FILTER_LINEAR_MIPMAP_NEAREST: return rast::TexFilter::LinearMipmapNearest;
    case Texture::FILTER_NEAREST_MIPMAP_LINEAR: return rast::TexFilter::NearestMipmapLinear;
    case Texture::FILTER_LINEAR_MIPMAP_LINEAR: return rast::TexFilter::LinearMipmapLinear;
    case Texture::FILTER_BASE_LEVEL: break;
    }
    return rast::TexFilter::Linear;
}

bool usesMipmaps(rast::TexFilter f) { return f != rast::TexFilter::Nearest && f != rast::TexFilter::Linear; }

rast::TexWrap wrap(Texture::Wrap w) {
    switch (w) {
    case Texture::WRAP_CLAMP: return rast::TexWrap::ClampToEdge;
    case Texture::WRAP_REPEAT: return rast::TexWrap::Repeat;
    case Texture::WRAP_MIRROR: return rast::TexWrap::MirroredRepeat;
    }
    return rast::TexWrap::Repeat;
}

rast::TexEnvMode envMode(Texture::Function f) {
    switch (f) {
    case Texture::FUNC_ADD: return rast::TexEnvMode::Add;
    case Texture::FUNC_BLEND: return rast::TexEnvMode::Blend;
    case Texture::FUNC_DECAL: return rast::TexEnvMode::Decal;
    case Texture::FUNC_MODULATE: return rast::TexEnvMode::Modulate;
    case Texture::FUNC_REPLACE: return rast::TexEnvMode::Replace;
    }
    return rast::TexEnvMode::Modulate;
}

// A TextureCombiner's channel: the enums list GL's values in rast's order.
rast::TexCombine combine(const TextureCombiner::Channel& c) {
    static_assert(TextureCombiner::DOT3_RGBA == int(rast::CombineFunc::Dot3Rgba) &&
                      TextureCombiner::PREVIOUS == int(rast::CombineSource::Previous) &&
                      TextureCombiner::ONE_MINUS_SRC_ALPHA == int(rast::CombineOperand::OneMinusSrcAlpha),
                  "TextureCombiner's enums must list GL_COMBINE's values in rast's order");
    rast::TexCombine out;
    out.func = static_cast<rast::CombineFunc>(c.function);
    for (std::size_t i = 0; i < 3; ++i) {
        out.source[i] = static_cast<rast::CombineSource>(c.sources[i]);
        out.operand[i] = static_cast<rast::CombineOperand>(c.operands[i]);
    }
    out.scale = static_cast<std::uint8_t>(c.scale);
    return out;
}

// Texture-coordinate generation: POSITION is OBJECT_LINEAR with the identity planes.
void applyCoordinates(const Texture& t, rast::TextureUnitState& ts, std::array<rast::Vec4, 4>& planes) {
    switch (t.getCoordinateGeneration()) {
    case Texture::TEXCOORD: ts.texGen = rast::TexGenMode::None; return;
    case Texture::POSITION:
        ts.texGen = rast::TexGenMode::ObjectLinear;
        planes = {rast::Vec4{1, 0, 0, 0}, rast::Vec4{0, 1, 0, 0}, rast::Vec4{0, 0, 1, 0}, rast::Vec4{0, 0, 0, 1}};
        return;
    case Texture::OBJECT_LINEAR: ts.texGen = rast::TexGenMode::ObjectLinear; break;
    case Texture::EYE_LINEAR: ts.texGen = rast::TexGenMode::EyeLinear; break;
    case Texture::SPHERE_MAP: ts.texGen = rast::TexGenMode::SphereMap; return;
    case Texture::REFLECTION_MAP: ts.texGen = rast::TexGenMode::ReflectionMap; return;
    case Texture::NORMAL_MAP: ts.texGen = rast::TexGenMode::NormalMap; return;
    }
    for (std::size_t i = 0; i < 4; ++i) planes[i] = toRast(t.getGenerationPlanes()[i]);
}

} // namespace

CompiledAppearance compileAppearance(const Appearance& app, const std::vector<const CollectedLight*>& lights,
                                     const Fog* sceneFog, const RenderQuality& quality, GeometryCache& geometry) {
    CompiledAppearance out;
    rast::PipelineState& s = out.state;
    rast::Uniforms& u = out.uniforms;

    // PolygonMode (null: M3G's defaults, which PolygonMode's own defaults are).
    static const PolygonMode defaultPolygon;
    const PolygonMode& pm = app.getPolygonMode() ? *app.getPolygonMode() : defaultPolygon;
    switch (pm.getCulling()) {
    case PolygonMode::CULL_BACK: s.cull = rast::CullMode::Back; break;
    case PolygonMode::CULL_FRONT: s.cull = rast::CullMode::Front; break;
    case PolygonMode::CULL_NONE: s.cull = rast::CullMode::None; break;
    }
    s.frontFace = pm.getWinding() == PolygonMode::WINDING_CW ? rast::FrontFace::CW : rast::FrontFace::CCW;
    s.shadeModel = pm.getShading() == PolygonMode::SHADE_FLAT ? rast::ShadeModel::Flat : rast::ShadeModel::Smooth;
    s.perspectiveCorrection = pm.isPerspectiveCorrectionEnabled();

    // Material: lighting on, with the M3G light set. M3G has no global ambient of
    // its own: the light-model ambient is the sum of the AMBIENT lights in scope
    // (see LightCollector.h), the other lights take GL light slots.
    if (const auto& m = app.getMaterial()) {
        s.lighting = true;
        s.perPixelLighting = quality.perPixelLighting;
        s.twoSidedLighting = pm.isTwoSidedLightingEnabled();
        s.localViewer = pm.isLocalCameraLightingEnabled();
        s.colorMaterial = m->isVertexColorTrackingEnabled();
        u.material.ambient = toRast(m->getColor(Material::AMBIENT));
        u.material.diffuse = toRast(m->getColor(Material::DIFFUSE));
        u.material.emission = toRast(m->getColor(Material::EMISSIVE));
        u.material.specular = toRast(m->getColor(Material::SPECULAR));
        u.material.shininess = m->getShininess();
        u.lightModelAmbient = {0, 0, 0, 1};
        s.lightCount = 0;
        for (const CollectedLight* l : lights) {
            if (l->ambient) {
                for (int k = 0; k < 3; ++k)
                    u.lightModelAmbient[static_cast<std::size_t>(k)] += l->params.ambient[static_cast<std::size_t>(k)];
            } else if (s.lightCount < rast::MAX_LIGHTS) {
                u.lights[static_cast<std::size_t>(s.lightCount++)] = l->params;
            }
        }
    }

    // Texture units.
    for (int unit = 0; unit < Appearance::MAX_TEXTURE_UNITS; ++unit) {
        const auto& t = app.getTexture(unit);
        const auto i = static_cast<std::size_t>(unit);
        out.coordSet[i] = unit;
        if (!t) continue;
        rast::TextureUnitState& ts = s.textureUnits[i];
        ts.enabled = true;
        ts.envMode = envMode(t->getBlending());
        ts.minFilter = filter(t->getMinFilter());
        ts.magFilter = filter(t->getMagFilter());
        ts.wrapS = wrap(t->getWrappingS());
        ts.wrapT = wrap(t->getWrappingT());
        if (const auto* cube = dynamic_cast<const TextureCube*>(t.get())) {
            ts.target = rast::TexTarget::CubeMap;
            u.textures[i] = geometry.cubeTexture(*cube, usesMipmaps(ts.minFilter));
        } else if (const auto* t2 = dynamic_cast<const Texture2D*>(t.get())) {
            u.textures[i] = geometry.texture(*t2->getImage(), usesMipmaps(ts.minFilter));
        } else {
            ts.enabled = false; // a Texture of a kind this compiler does not know
            continue;
        }
        if (const auto& c = t->getCombiner()) {
            ts.envMode = rast::TexEnvMode::Combine;
            ts.combineRgb = combine(c->getColor());
            ts.combineAlpha = combine(c->getAlpha());
        }
        applyCoordinates(*t, ts, u.texGenPlanes[i]);
        u.textureMatrices[i] = toRast(t->getCompositeTransform());
        u.envColors[i] = toRast(t->getBlendColor());
        if (t->getCoordinateSet() >= 0) out.coordSet[i] = t->getCoordinateSet();
    }

    // Fog (GLES 1.1 §3.8): the appearance's own, else the scene's unless it opts out.
    const Fog* fog = app.getFog() ? app.getFog().get() : (app.isSceneFogEnabled() ? sceneFog : nullptr);
    if (const Fog* f = fog) {
        switch (f->getMode()) {
        case Fog::LINEAR: s.fog = rast::FogMode::Linear; break;
        case Fog::EXPONENTIAL: s.fog = rast::FogMode::Exp; break;
        case Fog::EXPONENTIAL_SQUARED: s.fog = rast::FogMode::Exp2; break;
        }
        u.fogColor = {f->getColor().r, f->getColor().g, f->getColor().b, 1.0f};
        u.fogStart = f->getNearDistance();
        u.fogEnd = f->getFarDistance();
        u.fogDensity = f->getDensity();
        s.fogDistance = quality.fogDistance == RenderQuality::RADIAL ? rast::FogDistance::Radial
                                                                      : rast::FogDistance::EyeZ;
        s.fogPerVertex = quality.perVertexFog;
    }

    // CompositingMode (null: M3G's defaults).
    static const CompositingMode defaultCompositing;
    const CompositingMode& cm = app.getCompositingMode() ? *app.getCompositingMode() : defaultCompositing;
    if (cm.getBlender()) applyBlender(*cm.getBlender(), s.blend, u.blendColor);
    else applyBlending(cm.getBlending(), s.blend);
    if (cm.getLogicOp() != CompositingMode::LOGIC_NONE) {
        static_assert(CompositingMode::LOGIC_SET == int(rast::LogicOp::Set), "LogicOp order must be rast's");
        s.logicOpEnabled = true;
        s.logicOp = static_cast<rast::LogicOp>(cm.getLogicOp());
    }
    if (cm.getStencil()) applyStencil(*cm.getStencil(), s.stencil, u.stencil);
    if (cm.isScissorEnabled()) {
        s.scissorTest = true;
        u.scissor = cm.getScissor();
    }
    static_assert(CompositingMode::ALWAYS - CompositingMode::NEVER == int(rast::CompareFunc::Always),
                  "CompositingMode::CompareFunc must list the functions in rast::CompareFunc order");
    // The alpha test (M3G's threshold is GEQUAL, or ALWAYS for 0: CompositingMode
    // keeps that). ALWAYS stays rast's Always, so the fragment key has no test.
    if (cm.getAlphaFunc() != CompositingMode::ALWAYS) {
        s.alphaFunc = static_cast<rast::CompareFunc>(cm.getAlphaFunc() - CompositingMode::NEVER);
        u.alphaRef = cm.getAlphaThreshold();
    }
    s.depthTest = cm.isDepthTestEnabled();
    s.depthFunc = static_cast<rast::CompareFunc>(cm.getDepthFunc() - CompositingMode::NEVER);
    s.depthWrite = cm.isDepthWriteEnabled();
    s.depthOffsetFactor = cm.getDepthOffsetFactor();
    s.depthOffsetUnits = cm.getDepthOffsetUnits();
    s.colorWriteMask = cm.getColorWriteMask();
    return out;
}

} // namespace tessera::render
