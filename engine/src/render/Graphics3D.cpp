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

#include <glm/gtc/matrix_inverse.hpp>

namespace tessera {

struct Graphics3D::Impl {
    explicit Impl(int threads) : rasterizer(threads) {}

    rast::Rasterizer rasterizer;
    render::GeometryCache geometry;
    render::RenderQueue queue;
    Image2D* target = nullptr;
    bool depthEnabled = true;
    std::vector<float> depth;
    std::vector<std::uint8_t> scratch; // RGBA staging for RGB targets
    rast::Viewport viewport;
    RenderStats stats;
    std::vector<float> colorScratch;   // per-draw colours scaled by the alpha factor

    bool isInScene(const World& world, const Node* node) const {
        return node && &node->getRoot() == &world;
    }
    void drawItem(const render::RenderItem& item, const std::vector<render::CollectedLight>& lights,
                  const glm::mat4& projection);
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

const RenderStats& Graphics3D::getStats() const noexcept { return impl_->stats; }
int Graphics3D::getThreadCount() const noexcept { return impl_->rasterizer.threadCount(); }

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

    render::CompiledAppearance c = render::compileAppearance(app, inScope, geometry);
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

    Image2D& target = *d.target;
    const int w = target.getWidth(), h = target.getHeight();
    rast::Surfaces surfaces;
    surfaces.width = w;
    surfaces.height = h;
    const bool rgba = target.getFormat() == Image2D::RGBA;
    if (rgba) {
        surfaces.color = {target.editPixels().data(), static_cast<std::size_t>(w) * 4};
    } else {
        d.scratch.assign(static_cast<std::size_t>(w) * h * 4, 0);
        surfaces.color = {d.scratch.data(), static_cast<std::size_t>(w) * 4};
    }
    if (d.depthEnabled) {
        d.depth.resize(static_cast<std::size_t>(w) * h);
        surfaces.depth = {d.depth.data(), static_cast<std::size_t>(w)};
    }

    d.rasterizer.beginFrame(surfaces, d.viewport);
    // GLTF-MAPPING.md §3.7: every frame starts from colour (0,0,0,0) and depth 1;
    // then the background applies (M3G's default Background clears both).
    rast::ClearParams clear;
    clear.colorValue = {0, 0, 0, 0};
    clear.depth = d.depthEnabled;
    d.rasterizer.clear(clear);
    if (const auto& bg = world.getBackground()) {
        rast::ClearParams b;
        b.color = bg->isColorClearEnabled();
        b.depth = false;
        const glm::vec4 c = bg->getColor();
        b.colorValue = {c.r, c.g, c.b, c.a};
        if (b.color) d.rasterizer.clear(b);
    }

    d.geometry.collectGarbage();
    const auto lights = render::collectLights(world, view);
    d.queue.build(world, view, d.geometry);
    for (const auto& item : d.queue.items()) d.drawItem(item, lights, projection);
    d.rasterizer.finish();

    if (!rgba) {
        auto& px = target.editPixels();
        for (std::size_t i = 0; i < static_cast<std::size_t>(w) * h; ++i)
            for (int k = 0; k < 3; ++k) px[i * 3 + k] = d.scratch[i * 4 + k];
    }

    const rast::FrameStats& fs = d.rasterizer.stats();
    d.stats.drawCalls = fs.drawCalls;
    d.stats.trianglesSubmitted = fs.trianglesSubmitted;
    d.stats.trianglesCulled = fs.trianglesCulled;
    d.stats.trianglesClipped = fs.trianglesClipped;
    d.stats.fragmentsShaded = fs.fragmentsShaded;
    d.stats.fragmentsWritten = fs.fragmentsWritten;
}

} // namespace tessera
