// scene / node / light extensions of TESSERA_m3g: see M3gScene.h.
//
// Background (§3.7, §3.14). The engine's Background draws its image NEAREST and
// unblended, and only when the colour clear is on, as the page asks. It takes RGB
// or RGBA images only, so a grey file is expanded (L → L, L, L; see
// ImageFormat.h); setImage() resets the crop to the whole image, so `crop` is
// applied after it.
#include "M3gScene.h"

#include "ImageFormat.h"
#include "M3gExtension.h"
#include "M3gFog.h"

#include <engine/TextureCube.h>

namespace tessera::loaders::gltf::m3g {

bool wantsImplicitAmbient(const Context& ctx) { return !(ctx.m3g && ctx.m3g->anyAmbientLight); }

namespace {

const LightExt* lightExt(const Context& ctx, int light) {
    if (!ctx.m3g) return nullptr;
    auto it = ctx.m3g->lights.find(light);
    return it == ctx.m3g->lights.end() ? nullptr : &it->second;
}

} // namespace

bool isAmbientLight(const Context& ctx, int light) {
    const LightExt* e = lightExt(ctx, light);
    return e && e->mode == Light::AMBIENT;
}

void applyLight(const Context& ctx, int light, Light& target) {
    const LightExt* e = lightExt(ctx, light);
    if (!e) return;
    if (e->mode) target.setMode(*e->mode);
    if (e->attenuation) target.setAttenuation(e->attenuation->x, e->attenuation->y, e->attenuation->z);
    if (e->spotExponent) target.setSpotExponent(*e->spotExponent);
    if (e->scope) target.setScope(*e->scope);
}

void applyNode(const Context& ctx, int node, Group& group) {
    if (!ctx.m3g) return;
    auto it = ctx.m3g->nodes.find(node);
    if (it == ctx.m3g->nodes.end()) return;
    const NodeExt& e = it->second;
    if (e.alphaFactor) group.setAlphaFactor(*e.alphaFactor);
    if (e.renderingEnabled) group.setRenderingEnable(group.isRenderingEnabled() && *e.renderingEnabled);
    if (e.pickingEnabled) group.setPickingEnable(*e.pickingEnabled);
    if (e.scope) {
        group.setScope(group.getScope() & *e.scope);
        for (const auto& child : group.children()) child->setScope(child->getScope() & *e.scope);
    }
}

void applyScene(Context& ctx, int scene, World& world, const NodeObjects& nodes) {
    const auto& cameras = nodes.cameras;
    if (!ctx.m3g) return;
    auto it = ctx.m3g->scenes.find(scene);
    if (it == ctx.m3g->scenes.end()) return;
    const SceneExt& e = it->second;
    const std::string path = pointer("/scenes", scene, "extensions", NAME);
    if (e.activeCamera >= 0) {
        auto c = cameras.find(e.activeCamera);
        if (c == cameras.end())
            ctx.fail(Kind::Malformed, path + "/activeCamera",
                     "node " + std::to_string(e.activeCamera) + " is not in scene " + std::to_string(scene));
        world.setActiveCamera(c->second);
    }
    if (e.fog) world.setFog(makeFog(*e.fog));
    if (e.background) {
        const BackgroundSpec& b = *e.background;
        const auto& bg = world.getBackground();
        if (b.color) bg->setColor(*b.color);
        if (b.image >= 0) {
            Ref<Image2D> image = ctx.images.at(std::size_t(b.image));
            const auto f = image->getFormat();
            if (f == Image2D::LUMINANCE) image = convertImage(image, Image2D::RGB);
            else if (f == Image2D::LUMINANCE_ALPHA || f == Image2D::ALPHA) image = convertImage(image, Image2D::RGBA);
            bg->setImage(image);
        }
        if (b.imageMode) bg->setImageMode((*b.imageMode)[0], (*b.imageMode)[1]);
        if (b.crop) bg->setCrop((*b.crop)[0], (*b.crop)[1], (*b.crop)[2], (*b.crop)[3]);
        if (b.colorClear) bg->setColorClearEnable(*b.colorClear);
        if (b.depthClear) bg->setDepthClearEnable(*b.depthClear);
    }
}

void bindNodeReferences(Context& ctx, const NodeObjects& nodes) {
    if (!ctx.m3g) return;
    auto find = [&](const auto& map, const Document::Binding& b, const char* what) {
        auto it = map.find(b.node);
        if (it == map.end())
            ctx.fail(Kind::Malformed, b.path,
                     "node " + std::to_string(b.node) + " is not in the imported scene" +
                         (std::string(what).empty() ? "" : " or its " + std::string(what) + " was not imported"));
        return it->second;
    };
    for (const auto& b : ctx.m3g->projectors) b.texture->setProjector(find(nodes.cameras, b, ""));
    for (const auto& b : ctx.m3g->bumpLights) b.texture->setBumpLight(find(nodes.lights, b, "light"));
    for (const auto& b : ctx.m3g->renderedCubes) {
        const CubeMap& cube = ctx.m3g->cubeMaps[std::size_t(b.cubeMap)];
        static_cast<TextureCube*>(b.texture)
            ->setRenderSource(find(nodes.groups, b, ""), cube.renderSize, cube.renderNear, cube.renderFar);
    }
}

} // namespace tessera::loaders::gltf::m3g
