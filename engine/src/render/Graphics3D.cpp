// Graphics3D: target binding and render(World) — the frame compiler's driver.
// Per frame: camera and view matrix → lights in eye space → render queue →
// one rasterizer draw per item → finish → copy into the target if needed.
#include <engine/Graphics3D.h>

#include "detail/Check.h"
#include "render/AppearanceCompiler.h"
#include "render/GeometryCache.h"
#include "render/LightCollector.h"
#include "render/RastConvert.h"
#include "render/RenderQueue.h"

#include <engine/Mesh.h>

#include <rasterizer/Rasterizer.h>

#include <glm/common.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>

namespace tessera {

struct Graphics3D::Impl {
    explicit Impl(int threads) : rasterizer(threads) {}

    rast::Rasterizer rasterizer;
    render::GeometryCache geometry;
    render::RenderQueue queue;
    Image2D* target = nullptr;
    bool depthEnabled = true;
    std::vector<float> depth;
    rast::Viewport viewport;
    RenderQuality quality;
    const Fog* sceneFog = nullptr;     // the World's default fog, this frame
    RenderStats stats;
    std::vector<float> colorScratch;   // per-draw colours scaled by the alpha factor

    bool isInScene(const World& world, const Node* node) const {
        return node && &node->getRoot() == &world;
    }
    void drawItem(const render::RenderItem& item, const std::vector<render::CollectedLight>& lights,
                  const glm::mat4& projection);
    void drawBackgroundImage(const Background& bg, const rast::Surfaces& surfaces);
};

using render::toRast;

Graphics3D::Graphics3D(int threads) : impl_(std::make_unique<Impl>(threads)) {}
Graphics3D::~Graphics3D() = default;

void Graphics3D::bindTarget(Image2D& target, bool depthBuffer) {
    const char* call = "Graphics3D::bindTarget()";
    if (impl_->target) raiseError(ErrorCode::IllegalState, detail::concat(call, ": a target is already bound"));
    detail::checkArgument(target.getFormat() == Image2D::RGBA || target.getFormat() == Image2D::RGB, call,
                          "the target must be an RGBA or RGB image");
    impl_->target = &target;
    impl_->depthEnabled = depthBuffer;
    // A fresh target's depth is 1 (GLTF-MAPPING.md §3.7), whatever the Background says.
    if (depthBuffer) impl_->depth.assign(static_cast<std::size_t>(target.getWidth()) * target.getHeight(), 1.0f);
    impl_->viewport = {0, 0, target.getWidth(), target.getHeight(), impl_->viewport.depthNear,
                       impl_->viewport.depthFar};
}

void Graphics3D::releaseTarget() { impl_->target = nullptr; }
Image2D* Graphics3D::getTarget() const noexcept { return impl_->target; }

void Graphics3D::setViewport(int x, int y, int width, int height) {
    detail::checkArgument(width > 0 && height > 0, "Graphics3D::setViewport()",
                          detail::concat("viewport size ", width, "x", height, " must be positive"));
    impl_->viewport.x = x;
    impl_->viewport.y = y;
    impl_->viewport.width = width;
    impl_->viewport.height = height;
}

void Graphics3D::setDepthRange(float near, float far) {
    detail::checkRange(near, 0.0f, 1.0f, "Graphics3D::setDepthRange()", "near");
    detail::checkRange(far, 0.0f, 1.0f, "Graphics3D::setDepthRange()", "far");
    impl_->viewport.depthNear = near;
    impl_->viewport.depthFar = far;
}

void Graphics3D::setQuality(const RenderQuality& quality) noexcept { impl_->quality = quality; }
const RenderQuality& Graphics3D::getQuality() const noexcept { return impl_->quality; }

const RenderStats& Graphics3D::getStats() const noexcept { return impl_->stats; }
int Graphics3D::getThreadCount() const noexcept { return impl_->rasterizer.threadCount(); }

void Graphics3D::Impl::drawBackgroundImage(const Background& background, const rast::Surfaces& surfaces) {
    // Every viewport pixel gets a texel or, outside a BORDER axis, the colour, so
    // this replaces the colour clear; written before the frame's draws are rendered.
    const Background* bg = &background;
    const int x0 = std::max(viewport.x, 0), y0 = std::max(viewport.y, 0);
    const int x1 = std::min(viewport.x + viewport.width, surfaces.width);
    const int y1 = std::min(viewport.y + viewport.height, surfaces.height);
    const int bpp = surfaces.color.format == rast::ColorFormat::RGBA8 ? 4 : 3;
    const glm::vec4 c = glm::clamp(bg->getColor(), 0.0f, 1.0f);
    const std::uint8_t clearColor[4] = {render::toUnorm8(c.r), render::toUnorm8(c.g), render::toUnorm8(c.b),
                                        render::toUnorm8(c.a)};
    const Image2D* image = bg->getImage().get();
    const int iw = image ? image->getWidth() : 0, ih = image ? image->getHeight() : 0;
    const int ibpp = image ? Image2D::bytesPerPixel(image->getFormat()) : 0;
    // Pixel (px, py) of the viewport shows image texel floor(crop + (p + ½)·crop size / viewport size)
    // (NEAREST at the centre), wrapped (REPEAT) or the colour (BORDER) outside.
    auto texel = [](int i, int size, bool repeat, bool& inside) {
        if (repeat) return ((i % size) + size) % size;
        inside = inside && i >= 0 && i < size;
        return i;
    };
    for (int y = y0; y < y1; ++y) {
        std::uint8_t* row = surfaces.color.pixels + static_cast<std::size_t>(y) * surfaces.color.rowStride;
        for (int x = x0; x < x1; ++x) {
            std::uint8_t* dst = row + static_cast<std::size_t>(x) * static_cast<std::size_t>(bpp);
            const std::uint8_t* src = clearColor;
            std::uint8_t rgba[4];
            if (image && bg->getCropWidth() > 0 && bg->getCropHeight() > 0) {
                const double u = bg->getCropX() + (x - viewport.x + 0.5) * bg->getCropWidth() / viewport.width;
                const double v = bg->getCropY() + (y - viewport.y + 0.5) * bg->getCropHeight() / viewport.height;
                bool inside = true;
                const int ix = texel(static_cast<int>(std::floor(u)), iw, bg->getImageModeX() == Background::REPEAT, inside);
                const int iy = texel(static_cast<int>(std::floor(v)), ih, bg->getImageModeY() == Background::REPEAT, inside);
                if (inside) {
                    const std::uint8_t* p = image->pixels().data() +
                                            (static_cast<std::size_t>(iy) * iw + ix) * static_cast<std::size_t>(ibpp);
                    rgba[0] = p[0];
                    rgba[1] = p[1];
                    rgba[2] = p[2];
                    rgba[3] = ibpp == 4 ? p[3] : 255;
                    src = rgba;
                }
            }
            for (int k = 0; k < bpp; ++k) dst[k] = src[k];
        }
    }
}

void Graphics3D::Impl::drawItem(const render::RenderItem& item, const std::vector<render::CollectedLight>& lights,
                                const glm::mat4& projection) {
    const Mesh& mesh = *item.mesh;
    const Appearance& app = *mesh.getAppearance(item.submesh);
    const IndexBuffer& ib = *mesh.getIndexBuffer(item.submesh);
    const VertexBuffer& vb = *mesh.getVertexBuffer();
    const render::VertexStreams& vs = geometry.streams(vb);
    if (vs.positions.empty() || ib.getIndexCount() == 0) return;

    // Scope: a light lights a node when their scopes share a bit (M3G Node.setScope).
    std::vector<const render::CollectedLight*> inScope;
    for (const auto& l : lights)
        if (l.scope & item.scope) inScope.push_back(&l);

    render::CompiledAppearance c = render::compileAppearance(app, inScope, sceneFog, quality, geometry);
    rast::DrawCommand cmd;
    cmd.state = c.state;
    cmd.uniforms = c.uniforms;
    cmd.uniforms.modelView = toRast(item.modelView);
    cmd.uniforms.projection = toRast(projection);
    const glm::vec4 dc = vb.getDefaultColor();
    cmd.uniforms.color = {dc.r, dc.g, dc.b, dc.a * item.alphaFactor};
    // The alpha factor scales the alpha of the material's diffuse colour or of the
    // vertex colours, whichever gives the vertex its alpha (M3G Node.setAlphaFactor).
    cmd.uniforms.material.diffuse[3] *= item.alphaFactor;

    rast::VertexInput& in = cmd.vertices;
    in.vertexCount = vs.vertexCount;
    in.position = {vs.positions.data(), vs.positionComponents, 0};
    if (!vs.normals.empty()) in.normal = {vs.normals.data(), 3, 0};
    if (!vs.colors.empty()) {
        const float* colors = vs.colors.data();
        if (item.alphaFactor != 1.0f) {
            colorScratch.resize(static_cast<std::size_t>(vs.vertexCount) * 4);
            for (int v = 0; v < vs.vertexCount; ++v) {
                for (int k = 0; k < 4; ++k) {
                    const float x = k < vs.colorComponents
                                        ? vs.colors[static_cast<std::size_t>(v * vs.colorComponents + k)]
                                        : 1.0f;
                    colorScratch[static_cast<std::size_t>(v * 4 + k)] = k == 3 ? x * item.alphaFactor : x;
                }
            }
            colors = colorScratch.data();
            in.color = {colors, 4, 0};
        } else {
            in.color = {colors, vs.colorComponents, 0};
        }
    }
    for (int unit = 0; unit < rast::MAX_TEXTURE_UNITS; ++unit) {
        auto& ts = cmd.state.textureUnits[static_cast<std::size_t>(unit)];
        if (!ts.enabled) continue;
        const int set = c.coordSet[static_cast<std::size_t>(unit)];
        const bool has = set >= 0 && set < rast::MAX_TEXTURE_UNITS && !vs.texCoords[static_cast<std::size_t>(set)].empty();
        if (!has) { ts.enabled = false; continue; } // no coordinates: the unit is off (GL would use (0,0,0,1))
        in.texCoords[static_cast<std::size_t>(unit)] = {vs.texCoords[static_cast<std::size_t>(set)].data(),
                                                        vs.texCoordComponents[static_cast<std::size_t>(set)], 0};
    }
    cmd.primitive = rast::Primitive::Triangles;
    cmd.indices = ib.indices().data();
    cmd.indexCount = ib.getIndexCount();
    if (!depthEnabled) { cmd.state.depthTest = false; cmd.state.depthWrite = false; }
    rasterizer.draw(cmd); // vertex data is consumed here, so colorScratch may be reused
}

void Graphics3D::render(World& world) {
    Impl& d = *impl_;
    if (!d.target) raiseError(ErrorCode::IllegalState, "Graphics3D::render(): no target is bound");
    Camera* camera = world.getActiveCamera();
    if (!camera) raiseError(ErrorCode::IllegalState, "Graphics3D::render(): the world has no active camera");
    if (!d.isInScene(world, camera))
        raiseError(ErrorCode::IllegalState, "Graphics3D::render(): the active camera is not in the world");

    const glm::mat4 cameraToWorld = camera->getWorldTransform();
    if (glm::determinant(cameraToWorld) == 0.0f)
        raiseError(ErrorCode::Arithmetic, "Graphics3D::render(): the camera's transform is singular");
    const glm::mat4 view = glm::inverse(cameraToWorld);
    const float aspect = float(d.viewport.width) / float(d.viewport.height);
    const glm::mat4 projection = camera->getProjection(aspect);

    // The target is the image itself: RGBA8, or RGB8 (no alpha plane: the
    // destination alpha blending sees is 1, as GL has it).
    Image2D& target = *d.target;
    const int w = target.getWidth(), h = target.getHeight();
    rast::Surfaces surfaces;
    surfaces.width = w;
    surfaces.height = h;
    const bool rgba = target.getFormat() == Image2D::RGBA;
    surfaces.color = {target.editPixels().data(), static_cast<std::size_t>(w) * (rgba ? 4 : 3),
                      rgba ? rast::ColorFormat::RGBA8 : rast::ColorFormat::RGB8};
    if (d.depthEnabled) {
        d.depth.resize(static_cast<std::size_t>(w) * h, 1.0f);
        surfaces.depth = {d.depth.data(), static_cast<std::size_t>(w)};
    }
    d.sceneFog = world.getFog().get();

    // The Background's clears of the viewport (M3G; none: colour (0, 0, 0, 0) and
    // depth). An image stands in for the colour clear.
    const Background* bg = world.getBackground().get();
    const bool image = bg && bg->isColorClearEnabled() && bg->getImage();
    if (image) d.drawBackgroundImage(*bg, surfaces);
    d.rasterizer.beginFrame(surfaces, d.viewport);
    rast::ClearParams clear;
    clear.color = !bg || (bg->isColorClearEnabled() && !image);
    clear.depth = d.depthEnabled && (!bg || bg->isDepthClearEnabled());
    const glm::vec4 c = bg ? bg->getColor() : glm::vec4(0.0f);
    clear.colorValue = {c.r, c.g, c.b, c.a};
    clear.scissorTest = true;
    clear.scissor = {d.viewport.x, d.viewport.y, d.viewport.width, d.viewport.height};
    d.rasterizer.clear(clear);

    d.geometry.collectGarbage();
    const auto lights = render::collectLights(world, view);
    d.queue.build(world, view, d.geometry);
    for (const auto& item : d.queue.items()) d.drawItem(item, lights, projection);
    d.rasterizer.finish();

    const rast::FrameStats& fs = d.rasterizer.stats();
    d.stats.drawCalls = fs.drawCalls;
    d.stats.trianglesSubmitted = fs.trianglesSubmitted;
    d.stats.trianglesCulled = fs.trianglesCulled;
    d.stats.trianglesClipped = fs.trianglesClipped;
    d.stats.fragmentsShaded = fs.fragmentsShaded;
    d.stats.fragmentsWritten = fs.fragmentsWritten;
    d.stats.programs.clear();
    for (const rast::ProgramStats& p : d.rasterizer.programStats())
        d.stats.programs.push_back({p.instance, p.stages, p.draws, p.fragments});
    const auto pixels = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h);
    d.stats.planes = {{"color", rgba ? "rgba8" : "rgb8", pixels * (rgba ? 4u : 3u)}};
    if (d.depthEnabled) d.stats.planes.push_back({"depth", "d32f", pixels * 4u});
}

} // namespace tessera
