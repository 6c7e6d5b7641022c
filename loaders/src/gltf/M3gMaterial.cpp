// material.extensions.TESSERA_m3g onto an Appearance (GLTF-MAPPING.md §2).
//
// Order and defaults (§3.1). The default mapping has already made the
// appearance; each present field then replaces just its own value. A blender
// starts from the factors of the preset in force — the extension's `blending`
// if given, else alphaMode's — so a blender with only srcColor keeps the
// preset's other factors. The presets' factors are those the engine uses for
// them (engine/src/render/AppearanceCompiler.cpp: applyBlending), with both
// equations ADD and constant colour 0; REPLACE is ONE, ZERO.
//
// Winding (§3.4): the node's mirroring flip applies on top of an explicit winding.
//
// Texture units: `textures` replaces every default unit; unit u of the array is
// texture unit u. Its texture matrix is the Texture's Transformable transform.
// When `matrix` is given it replaces any KHR_texture_transform of the textureInfo
// (the matrix is the unit's whole texture matrix).
#include "M3gMaterial.h"

#include "ImageFormat.h"
#include "M3gExtension.h"
#include "M3gFog.h"

#include <engine/Texture2D.h>
#include <engine/TextureCube.h>

namespace tessera::loaders::gltf::m3g {

namespace {

/// The Blender equivalent of a preset (as AppearanceCompiler's applyBlending).
Ref<Blender> presetBlender(CompositingMode::Blending b) {
    Blender::Factor src = Blender::ONE, dst = Blender::ZERO;
    switch (b) {
    case CompositingMode::ALPHA: src = Blender::SRC_ALPHA; dst = Blender::ONE_MINUS_SRC_ALPHA; break;
    case CompositingMode::ALPHA_ADD: src = Blender::SRC_ALPHA; dst = Blender::ONE; break;
    case CompositingMode::MODULATE: src = Blender::DST_COLOR; dst = Blender::ZERO; break;
    case CompositingMode::MODULATE_X2: src = Blender::DST_COLOR; dst = Blender::SRC_COLOR; break;
    case CompositingMode::ADD: src = Blender::ONE; dst = Blender::ONE; break;
    case CompositingMode::ALPHA_PREMULTIPLIED: src = Blender::ONE; dst = Blender::ONE_MINUS_SRC_ALPHA; break;
    case CompositingMode::ALPHA_DARKEN: src = Blender::ZERO; dst = Blender::ONE_MINUS_SRC_ALPHA; break;
    case CompositingMode::MODULATE_INV: src = Blender::ZERO; dst = Blender::ONE_MINUS_SRC_COLOR; break;
    case CompositingMode::REPLACE: break;
    }
    auto blender = std::make_shared<Blender>();
    blender->setBlending(src, src, dst, dst);
    return blender;
}

void applyLighting(const Lighting& l, Material& m) {
    auto rgb = [&](Material::Target t, const std::optional<glm::vec3>& c) {
        if (c) m.setColor(t, glm::vec4(*c, m.getColor(t).a));
    };
    rgb(Material::AMBIENT, l.ambient);
    rgb(Material::EMISSIVE, l.emissive);
    rgb(Material::SPECULAR, l.specular);
    if (l.diffuse) m.setColor(Material::DIFFUSE, *l.diffuse);
    if (l.shininess) m.setShininess(*l.shininess);
    if (l.vertexColorTracking) m.setVertexColorTrackingEnable(*l.vertexColorTracking);
}

void applyPolygon(const Polygon& p, bool flipWinding, PolygonMode& mode) {
    if (p.culling) mode.setCulling(*p.culling);
    if (p.winding) {
        const bool cw = (*p.winding == PolygonMode::WINDING_CW) != flipWinding;
        mode.setWinding(cw ? PolygonMode::WINDING_CW : PolygonMode::WINDING_CCW);
    }
    if (p.shading) mode.setShading(*p.shading);
    if (p.twoSidedLighting) mode.setTwoSidedLightingEnable(*p.twoSidedLighting);
    if (p.localCameraLighting) mode.setLocalCameraLightingEnable(*p.localCameraLighting);
    if (p.perspectiveCorrection) mode.setPerspectiveCorrectionEnable(*p.perspectiveCorrection);
}

void applyStencilFace(const StencilFace& f, Stencil::Face face, Stencil& s) {
    const Stencil::FaceState d; // GL's defaults: ALWAYS, 0, 0xFF, 0xFF, KEEP ×3
    s.setStencilFunc(face, f.func.value_or(d.func), f.ref.value_or(d.ref),
                     std::uint8_t(f.valueMask.value_or(d.valueMask)));
    s.setStencilOps(face, f.fail.value_or(d.stencilFail), f.depthFail.value_or(d.depthFail),
                    f.depthPass.value_or(d.depthPass));
    s.setStencilWriteMask(face, std::uint8_t(f.writeMask.value_or(d.writeMask)));
}

void applyCompositing(const Compositing& c, CompositingMode& mode) {
    if (c.blending) mode.setBlending(*c.blending);
    if (c.blender) {
        const BlenderSpec& b = *c.blender;
        auto blender = presetBlender(mode.getBlending());
        blender->setBlending(b.srcColor.value_or(blender->getSourceColorFactor()),
                             b.srcAlpha.value_or(blender->getSourceAlphaFactor()),
                             b.dstColor.value_or(blender->getDestinationColorFactor()),
                             b.dstAlpha.value_or(blender->getDestinationAlphaFactor()));
        blender->setBlendEquation(b.colorEquation.value_or(blender->getColorEquation()),
                                  b.alphaEquation.value_or(blender->getAlphaEquation()));
        if (b.constant) blender->setBlendColor(*b.constant);
        mode.setBlender(blender);
    }
    if (c.logicOp) mode.setLogicOp(*c.logicOp);
    if (c.alphaTest) {
        // GEQUAL is M3G's threshold (which makes ref 0 no test at all); the rest are
        // Tessera's glAlphaFunc.
        const auto [func, ref] = *c.alphaTest;
        if (func == CompositingMode::GEQUAL) mode.setAlphaThreshold(ref);
        else mode.setAlphaTest(func, ref);
    }
    if (c.depthTest) mode.setDepthTestEnable(*c.depthTest);
    if (c.depthFunc) mode.setDepthFunc(*c.depthFunc);
    if (c.depthWrite) mode.setDepthWriteEnable(*c.depthWrite);
    if (c.depthOffset) mode.setDepthOffset(c.depthOffset->x, c.depthOffset->y);
    if (c.colorWriteMask) {
        const auto& m = *c.colorWriteMask;
        mode.setColorWriteMask(m[0], m[1], m[2], m[3]);
    }
    if (c.stencil) {
        auto stencil = std::make_shared<Stencil>();
        applyStencilFace(c.stencilFront.value_or(StencilFace{}), Stencil::FRONT, *stencil);
        applyStencilFace(c.stencilBack.value_or(StencilFace{}), Stencil::BACK, *stencil);
        mode.setStencil(stencil);
    }
    if (c.scissor) mode.setScissor(true, (*c.scissor)[0], (*c.scissor)[1], (*c.scissor)[2], (*c.scissor)[3]);
}

Ref<TextureCombiner> makeCombiner(const TextureUnit& u) {
    auto combiner = std::make_shared<TextureCombiner>();
    TextureCombiner::Channel rgb = combiner->getColor(), alpha = combiner->getAlpha();
    auto merge = [](TextureCombiner::Channel& into, const std::optional<CombineChannel>& c) {
        if (!c) return;
        if (c->function) into.function = *c->function;
        for (std::size_t i = 0; i < c->sources.size(); ++i) into.sources[i] = c->sources[i];
        for (std::size_t i = 0; i < c->operands.size(); ++i) into.operands[i] = c->operands[i];
        if (c->scale) into.scale = *c->scale;
    };
    merge(rgb, u.rgb);
    merge(alpha, u.alpha);
    combiner->setFunctions(rgb.function, alpha.function);
    for (int i = 0; i < 3; ++i) {
        combiner->setColorSource(i, rgb.sources[std::size_t(i)], rgb.operands[std::size_t(i)]);
        combiner->setAlphaSource(i, alpha.sources[std::size_t(i)], alpha.operands[std::size_t(i)]);
    }
    combiner->setScaling(rgb.scale, alpha.scale);
    return combiner;
}

/// The TextureCube of root cube map `index` for unit `u` (each unit its own
/// Texture, sharing the face images). A `render` cube starts with 1×1 placeholder
/// faces; setRenderSource replaces them once its viewpoint node exists.
Ref<Texture> cubeTexture(Context& ctx, const TextureUnit& u) {
    const CubeMap& cube = ctx.m3g->cubeMaps[std::size_t(u.cubeMap)];
    if (cube.render) {
        std::array<Ref<Image2D>, 6> placeholder;
        auto black = std::make_shared<Image2D>(Image2D::RGB, 1, 1);
        placeholder.fill(black);
        auto texture = std::make_shared<TextureCube>(placeholder);
        ctx.m3g->renderedCubes.push_back({texture.get(), cube.renderNode, cube.path + "/render/node", u.cubeMap});
        return texture;
    }
    std::array<Ref<Image2D>, 6> faces;
    for (std::size_t f = 0; f < 6; ++f) {
        faces[f] = ctx.images.at(std::size_t(cube.faces[f]));
        if (u.format) faces[f] = convertImage(faces[f], *u.format);
        const Image2D& img = *faces[f];
        const std::string fp = pointer(cube.path, "faces", f);
        if (img.getWidth() != img.getHeight())
            ctx.fail(Kind::Malformed, fp,
                     "image " + std::to_string(cube.faces[f]) + " is " + std::to_string(img.getWidth()) + "x" +
                         std::to_string(img.getHeight()) + ", a cube face must be square");
        if (img.getWidth() != faces[0]->getWidth() || img.getFormat() != faces[0]->getFormat())
            ctx.fail(Kind::Malformed, fp,
                     "image " + std::to_string(cube.faces[f]) + " differs from face 0 (image " +
                         std::to_string(cube.faces[0]) + ") in size or format");
    }
    auto texture = std::make_shared<TextureCube>(faces);
    // Sampler: as for 2D textures (magnification LINEAR, minification
    // LINEAR_MIPMAP_LINEAR unless said); wraps do not apply to cube maps.
    Texture::Filter mag = Texture::FILTER_LINEAR, min = Texture::FILTER_LINEAR_MIPMAP_LINEAR;
    if (cube.sampler >= 0) {
        const json& s = ctx.doc["samplers"][std::size_t(cube.sampler)];
        if (s.contains("magFilter") && s["magFilter"].get<int>() == 9728) mag = Texture::FILTER_NEAREST;
        if (s.contains("minFilter")) min = minFilter(s["minFilter"].get<int>());
    }
    texture->setMinMagFilter(min, mag);
    return texture;
}

Ref<Texture> unitTexture(Context& ctx, MaterialMapper& mapper, const TextureUnit& u) {
    const Texture::Function f = u.function.value_or(Texture::FUNC_MODULATE);
    Ref<Texture> texture;
    if (u.textureInfo) {
        auto t2 = mapper.texture(*u.textureInfo, u.path + "/texture", f);
        if (t2 && u.format) t2->setImage(convertImage(t2->getImage(), *u.format));
        texture = t2;
    } else {
        texture = cubeTexture(ctx, u);
    }
    if (!texture) return nullptr;
    texture->setBlending(f);
    if (u.combine) texture->setCombiner(makeCombiner(u));
    if (u.blendColor) texture->setBlendColor(*u.blendColor);
    if (u.coordinates) texture->setCoordinateGeneration(*u.coordinates);
    if (u.matrix) {
        texture->setTranslation(glm::vec3(0.0f));
        texture->setOrientation(glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
        texture->setScale(glm::vec3(1.0f));
        texture->setTransform(*u.matrix);
    }
    // Node references are bound when the whole tree exists (M3gScene.cpp).
    if (u.projectorNode >= 0) ctx.m3g->projectors.push_back({texture.get(), u.projectorNode, u.path + "/projector/node"});
    if (u.bumpLightNode >= 0) ctx.m3g->bumpLights.push_back({texture.get(), u.bumpLightNode, u.path + "/bumpLight/node"});
    return texture;
}

} // namespace

std::optional<bool> lightingOverride(const Context& ctx, int m) {
    const MaterialExt* e = materialExt(ctx, m);
    if (!e) return std::nullopt;
    if (e->lightingNull) return false;
    if (e->lighting) return true;
    return std::nullopt;
}

void applyMaterial(Context& ctx, MaterialMapper& mapper, int m, bool flipWinding, Appearance& app) {
    const MaterialExt* e = materialExt(ctx, m);
    if (!e) return;
    if (e->layer) app.setLayer(*e->layer);
    if (e->lightingNull) app.setMaterial(nullptr);
    if (e->lighting && app.getMaterial()) applyLighting(*e->lighting, *app.getMaterial());
    if (e->polygon) applyPolygon(*e->polygon, flipWinding, *app.getPolygonMode());
    if (e->compositing) applyCompositing(*e->compositing, *app.getCompositingMode());
    if (e->textures) {
        for (int u = 0; u < Appearance::MAX_TEXTURE_UNITS; ++u) app.setTexture(u, nullptr);
        for (std::size_t u = 0; u < e->textures->size(); ++u)
            app.setTexture(int(u), unitTexture(ctx, mapper, (*e->textures)[u]));
    }
    if (e->fogNull) {
        app.setFog(nullptr);
        app.setSceneFogEnable(false);
    }
    if (e->fog) app.setFog(makeFog(*e->fog));
}

} // namespace tessera::loaders::gltf::m3g
