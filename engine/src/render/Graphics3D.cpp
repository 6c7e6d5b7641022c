// Graphics3D: target binding and the render calls — the frame compiler's driver.
// Per call: camera and view matrix → lights in eye space → render queue (cull,
// sort) → one prepared draw per item → the planes those draws need → clear →
// draws → finish → resolve samples into the target. render(World) first renders
// the cube maps its drawn appearances ask the engine to render (RenderedCubes.h);
// prepare() recomputes projector matrices and bump colours for the units that
// have them (ProjectorMatrix.h, BumpColors.h). A scene without either runs none
// of that code (a pointer test per unit).
#include <engine/Graphics3D.h>

#include "detail/Check.h"
#include "render/AppearanceCompiler.h"
#include "render/BumpColors.h"
#include "render/Deformer.h"
#include "render/FramePlanes.h"
#include "render/GeometryCache.h"
#include "render/LightCollector.h"
#include "render/PlaneTraffic.h"
#include "render/ProjectorMatrix.h"
#include "render/RastConvert.h"
#include "render/RenderQueue.h"
#include "render/RenderedCubes.h"
#include "render/SpriteGeometry.h"

#include <engine/Mesh.h>

#include <rasterizer/Rasterizer.h>
#include <rasterizer/Resolve.h>

#include <glm/common.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>
#include <deque>

namespace tessera {
namespace {

/// One draw call ready for the rasterizer, with the storage its pointers use.
struct PreparedDraw {
    rast::DrawCommand command;
    DrawRecord record;
    std::vector<float> vertexData; // what the command points to: colours scaled by the alpha factor, a sprite's corners
};

/// What one render call draws and clears, before any plane is chosen.
struct FramePlan {
    std::deque<PreparedDraw> draws; // a deque: commands point into their own element
    bool clearColor = false, clearDepth = false, clearStencil = false;
    glm::vec4 clearValue{0.0f};
    const Background* backgroundImage = nullptr; // stands in for the colour clear
};

/// The clears a Background asks for (null: colour (0, 0, 0, 0) and depth, M3G's
/// default), and the stencil plane to 0 (GLTF-MAPPING.md §3.7). An image stands in
/// for the colour clear.
void planClears(FramePlan& plan, const Background* bg, bool depthBuffer) {
    plan.clearColor = !bg || bg->isColorClearEnabled();
    plan.clearDepth = depthBuffer && (!bg || bg->isDepthClearEnabled());
    plan.clearStencil = true;
    plan.clearValue = bg ? bg->getColor() : glm::vec4(0.0f);
    if (bg && bg->isColorClearEnabled() && bg->getImage()) plan.backgroundImage = bg;
}

struct ImmediateLight {
    Light* light = nullptr;
    glm::mat4 toWorld{1.0f};
};

} // namespace

struct Graphics3D::Impl {
    explicit Impl(int threads) : rasterizer(threads) {}

    rast::Rasterizer rasterizer;
    render::GeometryCache geometry;
    render::Deformer deformer;
    render::RenderQueue queue;
    render::FramePlanes planes;
    DrawRecorder* recorder = nullptr;
    Image2D* target = nullptr;
    bool depthEnabled = true;
    int hints = 0;
    rast::Viewport viewport;
    RenderQuality quality;
    RenderStats stats;
    Camera* camera = nullptr;           // immediate mode and render(Node)
    glm::mat4 cameraToWorld{1.0f};
    std::vector<ImmediateLight> immediate; // addLight()'s lights, in index order
    // Per-frame texture inputs (projectors, bump lights, rendered cubes).
    render::BumpColors bump;
    render::CubeRenderState cubeState;
    render::RenderQueue cubeQueue;   // the cube passes' queue (the main one is kept meanwhile)
    render::FramePlanes cubePlanes;  // the cube passes' planes
    glm::mat4 frameCameraToWorld{1.0f}; // the current pass's camera → world
    bool worldPass = false;             // the pass draws a World: a node's world transform is M_ow
    const TextureCube* excludedCube = nullptr; // a cube pass: meshes sampling it are not drawn
    std::uint64_t cubeFaces = 0;        // faces rendered by the current render call

    int samples() const noexcept { return (hints & ANTIALIAS) ? rast::MAX_SAMPLES : 1; }
    int colorBpp() const noexcept { return target->getFormat() == Image2D::RGBA ? 4 : 3; }

    void requireTarget(const char* call) const {
        if (!target) raiseError(ErrorCode::IllegalState, detail::concat(call, ": no target is bound"));
    }
    glm::mat4 viewFrom(const glm::mat4& camToWorld, const char* call) const {
        if (!(std::isfinite(glm::determinant(camToWorld)) && glm::determinant(camToWorld) != 0.0f))
            raiseError(ErrorCode::Arithmetic, detail::concat(call, ": the camera's transform is singular"));
        return glm::inverse(camToWorld);
    }
    glm::mat4 projectionOf(const Camera& cam) const {
        return cam.getProjection(float(viewport.width) / float(viewport.height));
    }
    std::vector<render::CollectedLight> immediateLights(const glm::mat4& view) const;

    void prepare(FramePlan& plan, const VertexBuffer& vb, const render::VertexStreams& vs, const IndexBuffer& ib,
                 const Appearance& app,
                 const glm::mat4& modelView, float alphaFactor, int scope,
                 const std::vector<render::CollectedLight>& lights, const glm::mat4& projection,
                 const Fog* sceneFog, DrawRecord record);
    void prepareSprite(FramePlan& plan, const render::RenderItem& item, const glm::mat4& projection,
                       const Fog* sceneFog);
    void prepareQueue(FramePlan& plan, const std::vector<render::CollectedLight>& lights,
                      const glm::mat4& projection, const Fog* sceneFog);
    /// Projector matrices into `c` and the bump colours (returned; null: none) of the
    /// units of `app` that have them.
    const std::vector<float>* applyFrameTextures(render::CompiledAppearance& c, const Appearance& app,
                                                 const VertexBuffer& vb, const render::VertexStreams& vs,
                                                 const IndexBuffer& ib, const glm::mat4& modelView,
                                                 const Node* node);
    /// The stale rendered cubes among `cubes` (RenderedCubes.h), before the main pass.
    void renderCubes(World& world, const Camera& viewer, const std::vector<TextureCube*>& cubes);
    void renderCube(World& world, TextureCube& cube, const glm::vec3& eye);
    /// Starts a render call's per-frame texture state.
    void beginCall(const glm::mat4& camToWorld, bool world) {
        frameCameraToWorld = camToWorld;
        worldPass = world;
        cubeFaces = 0;
        bump.beginFrame();
    }
    void execute(FramePlan& plan);
    /// The traversal's counters into stats (after execute); `deformedBefore` is the
    /// Deformer's count when the queue was built.
    void countQueue(std::uint64_t deformedBefore) {
        stats.nodesVisited = queue.counters().nodesVisited;
        stats.nodesCulled = queue.counters().nodesCulled;
        stats.meshesDeformed = deformer.recomputations() - deformedBefore;
    }
    /// The per-frame texture counters into stats; `bumpBefore` as at the call's start.
    void countFrameTextures(std::uint64_t bumpBefore) {
        stats.bumpColorsComputed = bump.computations() - bumpBefore;
        stats.cubeFacesRendered = cubeFaces;
    }
    void drawBackgroundImage(const Background& bg, const rast::Surfaces& surfaces);
};

using render::toRast;

Graphics3D::Graphics3D(int threads) : impl_(std::make_unique<Impl>(threads)) {}
Graphics3D::~Graphics3D() = default;

void Graphics3D::bindTarget(Image2D& target, bool depthBuffer, int hints) {
    const char* call = "Graphics3D::bindTarget()";
    if (impl_->target) raiseError(ErrorCode::IllegalState, detail::concat(call, ": a target is already bound"));
    detail::checkArgument(target.getFormat() == Image2D::RGBA || target.getFormat() == Image2D::RGB, call,
                          "the target must be an RGBA or RGB image");
    detail::checkArgument((hints & ~(ANTIALIAS | DITHER | TRUE_COLOR | OVERWRITE)) == 0, call,
                          detail::concat("hints ", hints, " contain bits other than ANTIALIAS, DITHER, TRUE_COLOR and OVERWRITE"));
    Impl& d = *impl_;
    d.target = &target;
    d.depthEnabled = depthBuffer;
    d.hints = hints;
    // Fresh planes: depth 1, stencil 0 (GLTF-MAPPING.md §3.7), allocated when first needed.
    d.planes.reset(target.getWidth(), target.getHeight(), d.samples(), d.colorBpp());
    d.viewport = {0, 0, target.getWidth(), target.getHeight(), d.viewport.depthNear, d.viewport.depthFar};
}

void Graphics3D::releaseTarget() { impl_->target = nullptr; }
Image2D* Graphics3D::getTarget() const noexcept { return impl_->target; }
int Graphics3D::getHints() const noexcept { return impl_->hints; }
bool Graphics3D::isDepthBufferEnabled() const noexcept { return impl_->depthEnabled; }

void Graphics3D::setViewport(int x, int y, int width, int height) {
    detail::checkArgument(width > 0 && height > 0, "Graphics3D::setViewport()",
                          detail::concat("viewport size ", width, "x", height, " must be positive"));
    detail::checkArgument(width <= rast::MAX_TARGET_SIZE && height <= rast::MAX_TARGET_SIZE, "Graphics3D::setViewport()",
                          detail::concat("viewport size ", width, "x", height, " exceeds ", rast::MAX_TARGET_SIZE));
    impl_->viewport.x = x;
    impl_->viewport.y = y;
    impl_->viewport.width = width;
    impl_->viewport.height = height;
}
int Graphics3D::getViewportX() const noexcept { return impl_->viewport.x; }
int Graphics3D::getViewportY() const noexcept { return impl_->viewport.y; }
int Graphics3D::getViewportWidth() const noexcept { return impl_->viewport.width; }
int Graphics3D::getViewportHeight() const noexcept { return impl_->viewport.height; }

void Graphics3D::setDepthRange(float near, float far) {
    detail::checkRange(near, 0.0f, 1.0f, "Graphics3D::setDepthRange()", "near");
    detail::checkRange(far, 0.0f, 1.0f, "Graphics3D::setDepthRange()", "far");
    impl_->viewport.depthNear = near;
    impl_->viewport.depthFar = far;
}
float Graphics3D::getDepthRangeNear() const noexcept { return impl_->viewport.depthNear; }
float Graphics3D::getDepthRangeFar() const noexcept { return impl_->viewport.depthFar; }

void Graphics3D::setQuality(const RenderQuality& quality) noexcept { impl_->quality = quality; }
const RenderQuality& Graphics3D::getQuality() const noexcept { return impl_->quality; }
void Graphics3D::setRecorder(DrawRecorder* recorder) noexcept { impl_->recorder = recorder; }

const RenderStats& Graphics3D::getStats() const noexcept { return impl_->stats; }
int Graphics3D::getThreadCount() const noexcept { return impl_->rasterizer.threadCount(); }

std::map<std::string, int> Graphics3D::getProperties() {
    return {{"supportAntialiasing", 1},     {"supportTrueColor", 1},
            {"supportDithering", 1},        {"supportMipmapping", 1},
            {"supportPerspectiveCorrection", 1}, {"supportLocalCameraLighting", 1},
            {"maxLights", rast::MAX_LIGHTS}, {"maxViewportWidth", rast::MAX_TARGET_SIZE},
            {"maxViewportHeight", rast::MAX_TARGET_SIZE}, {"maxViewportDimension", rast::MAX_TARGET_SIZE},
            {"maxTextureDimension", rast::MAX_TEXTURE_SIZE}, {"maxSpriteCropDimension", rast::MAX_TEXTURE_SIZE},
            {"maxTransformsPerVertex", 4},   {"numTextureUnits", rast::MAX_TEXTURE_UNITS}};
}

// --- camera and lights for render(Node) and immediate mode -------------------

void Graphics3D::setCamera(Camera* camera, const Transform* transform) {
    impl_->camera = camera;
    impl_->cameraToWorld = transform ? transform->matrix() : glm::mat4(1.0f);
}

Camera* Graphics3D::getCamera(Transform* transform) const {
    if (transform) transform->setMatrix(impl_->cameraToWorld);
    return impl_->camera;
}

int Graphics3D::addLight(Light* light, const Transform* transform) {
    detail::checkNotNull(light, "Graphics3D::addLight()", "light");
    impl_->immediate.push_back({light, transform ? transform->matrix() : glm::mat4(1.0f)});
    return static_cast<int>(impl_->immediate.size()) - 1;
}

void Graphics3D::setLight(int index, Light* light, const Transform* transform) {
    detail::checkIndex(index, static_cast<long long>(impl_->immediate.size()), "Graphics3D::setLight()");
    impl_->immediate[static_cast<std::size_t>(index)] = {light, transform ? transform->matrix() : glm::mat4(1.0f)};
}

void Graphics3D::resetLights() noexcept { impl_->immediate.clear(); }
int Graphics3D::getLightCount() const noexcept { return static_cast<int>(impl_->immediate.size()); }

Light* Graphics3D::getLight(int index, Transform* transform) const {
    detail::checkIndex(index, static_cast<long long>(impl_->immediate.size()), "Graphics3D::getLight()");
    const ImmediateLight& l = impl_->immediate[static_cast<std::size_t>(index)];
    if (transform) transform->setMatrix(l.toWorld);
    return l.light;
}

std::vector<render::CollectedLight> Graphics3D::Impl::immediateLights(const glm::mat4& view) const {
    std::vector<render::CollectedLight> out;
    int slots = 0;
    for (const ImmediateLight& l : immediate) {
        if (!l.light) continue;
        const bool ambient = l.light->getMode() == Light::AMBIENT;
        if (!ambient && slots == rast::MAX_LIGHTS) continue;
        out.push_back(render::collectLight(*l.light, view * l.toWorld));
        if (!ambient) ++slots;
    }
    return out;
}

// --- preparing draws -------------------------------------------------------------

void Graphics3D::Impl::prepare(FramePlan& plan, const VertexBuffer& vb, const render::VertexStreams& vs,
                               const IndexBuffer& ib, const Appearance& app, const glm::mat4& modelView,
                               float alphaFactor, int scope, const std::vector<render::CollectedLight>& lights,
                               const glm::mat4& projection, const Fog* sceneFog, DrawRecord record) {
    if (vs.positions.empty() || ib.getIndexCount() == 0) return;

    // Scope: a light lights a node when their scopes share a bit (M3G Node.setScope).
    std::vector<const render::CollectedLight*> inScope;
    for (const auto& l : lights)
        if (l.scope & scope) inScope.push_back(&l);

    render::CompiledAppearance c = render::compileAppearance(app, inScope, sceneFog, quality, geometry);
    const std::vector<float>* bumpColors = applyFrameTextures(c, app, vb, vs, ib, modelView, record.node);
    PreparedDraw& draw = plan.draws.emplace_back();
    rast::DrawCommand& cmd = draw.command;
    cmd.state = c.state;
    cmd.uniforms = c.uniforms;
    cmd.uniforms.modelView = toRast(modelView);
    cmd.uniforms.projection = toRast(projection);
    const glm::vec4 dc = vb.getDefaultColor();
    cmd.uniforms.color = {dc.r, dc.g, dc.b, dc.a * alphaFactor};
    // The alpha factor scales the alpha of the material's diffuse colour or of the
    // vertex colours, whichever gives the vertex its alpha (M3G Node.setAlphaFactor).
    cmd.uniforms.material.diffuse[3] *= alphaFactor;
    if (hints & DITHER) cmd.state.dither = true;

    rast::VertexInput& in = cmd.vertices;
    in.vertexCount = vs.vertexCount;
    in.position = {vs.positions.data(), vs.positionComponents, 0};
    if (!vs.normals.empty()) in.normal = {vs.normals.data(), 3, 0};
    // The colour stream: the vertex colours, or a bump light's (RGBA).
    const std::vector<float>& colors = bumpColors ? *bumpColors : vs.colors;
    const int colorComponents = bumpColors ? 4 : vs.colorComponents;
    if (!colors.empty()) {
        if (alphaFactor != 1.0f) {
            draw.vertexData.resize(static_cast<std::size_t>(vs.vertexCount) * 4);
            for (int v = 0; v < vs.vertexCount; ++v) {
                for (int k = 0; k < 4; ++k) {
                    const float x = k < colorComponents
                                        ? colors[static_cast<std::size_t>(v * colorComponents + k)]
                                        : 1.0f;
                    draw.vertexData[static_cast<std::size_t>(v * 4 + k)] = k == 3 ? x * alphaFactor : x;
                }
            }
            in.color = {draw.vertexData.data(), 4, 0};
        } else {
            in.color = {colors.data(), colorComponents, 0};
        }
    }
    for (int unit = 0; unit < rast::MAX_TEXTURE_UNITS; ++unit) {
        auto& ts = cmd.state.textureUnits[static_cast<std::size_t>(unit)];
        if (!ts.enabled || ts.texGen != rast::TexGenMode::None) continue; // generated: no stream needed
        const int set = c.coordSet[static_cast<std::size_t>(unit)];
        const bool has = set >= 0 && set < rast::MAX_TEXTURE_UNITS && !vs.texCoords[static_cast<std::size_t>(set)].empty();
        if (!has) { ts.enabled = false; continue; } // no coordinates: the unit is off (GL would use (0,0,0,1))
        in.texCoords[static_cast<std::size_t>(unit)] = {vs.texCoords[static_cast<std::size_t>(set)].data(),
                                                        vs.texCoordComponents[static_cast<std::size_t>(set)], 0};
    }
    // The IndexBuffer's primitive type, as lists (strips and loops are expanded).
    cmd.primitive = ib.getPrimitiveType() == IndexBuffer::LINES    ? rast::Primitive::Lines
                    : ib.getPrimitiveType() == IndexBuffer::POINTS ? rast::Primitive::Points
                                                                   : rast::Primitive::Triangles;
    cmd.indices = ib.indices().data();
    cmd.indexCount = ib.getIndexCount();
    if (!depthEnabled) { cmd.state.depthTest = false; cmd.state.depthWrite = false; }
    record.layer = app.getLayer();
    record.blended = render::isBlended(app);
    record.command = &cmd;
    draw.record = record;
}

void Graphics3D::Impl::prepareQueue(FramePlan& plan, const std::vector<render::CollectedLight>& lights,
                                    const glm::mat4& projection, const Fog* sceneFog) {
    for (const render::RenderItem& item : queue.items()) {
        if (item.sprite) {
            prepareSprite(plan, item, projection, sceneFog);
            continue;
        }
        const Mesh& mesh = *item.mesh;
        if (excludedCube && render::samplesCube(*mesh.getAppearance(item.submesh), excludedCube)) continue;
        DrawRecord record;
        record.node = item.mesh;
        record.submesh = item.submesh;
        record.sortKey = item.sortKey;
        prepare(plan, *mesh.getVertexBuffer(), deformer.streams(mesh, geometry), *mesh.getIndexBuffer(item.submesh),
                *mesh.getAppearance(item.submesh), item.modelView, item.alphaFactor, item.scope, lights, projection,
                sceneFog, record);
    }
}

const std::vector<float>* Graphics3D::Impl::applyFrameTextures(render::CompiledAppearance& c, const Appearance& app,
                                                             const VertexBuffer& vb, const render::VertexStreams& vs,
                                                             const IndexBuffer& ib, const glm::mat4& modelView,
                                                             const Node* node) {
    const std::vector<float>* colors = nullptr;
    for (int unit = 0; unit < Appearance::MAX_TEXTURE_UNITS; ++unit) {
        const Texture* t = app.getTexture(unit).get();
        if (!t || (!t->getProjector() && !t->getBumpLight())) continue;
        const auto u = static_cast<std::size_t>(unit);
        rast::TextureUnitState& ts = c.state.textureUnits[u];
        if (!ts.enabled) continue;
        // M_ow exactly from the node in a World pass (so a moving camera leaves the
        // bump cache's light vector bit-identical), else through the camera.
        const glm::mat4 objectToWorld =
            worldPass && node ? node->getWorldTransform() : frameCameraToWorld * modelView;
        if (const Camera* projector = t->getProjector()) {
            const auto matrix = render::projectorMatrix(*projector, objectToWorld);
            if (!matrix) {
                ts.enabled = false; // a singular projector: documented in Texture.h
                continue;
            }
            // The object-space position (x, y, z, 1), as POSITION generates it.
            ts.texGen = rast::TexGenMode::ObjectLinear;
            c.uniforms.texGenPlanes[u] = {rast::Vec4{1, 0, 0, 0}, rast::Vec4{0, 1, 0, 0}, rast::Vec4{0, 0, 1, 0},
                                          rast::Vec4{0, 0, 0, 1}};
            c.uniforms.textureMatrices[u] = toRast(*matrix);
            ts.projectiveClip = true;
        }
        if (const Light* light = t->getBumpLight(); light && !colors) {
            const float det = glm::determinant(objectToWorld);
            if (!(std::isfinite(det) && det != 0.0f)) continue; // no object space: the vertex colours stay
            const glm::vec4 l = render::bumpLightInObjectSpace(*light, glm::inverse(objectToWorld));
            colors = &bump.colors(vs, ib, c.coordSet[u], l, vb.getDefaultColor().a);
        }
    }
    return colors;
}

void Graphics3D::Impl::renderCubes(World& world, const Camera& viewer, const std::vector<TextureCube*>& cubes) {
    cubeState.collectGarbage();
    const render::SceneSignature signature = render::sceneSignature(world, &viewer);
    for (TextureCube* cube : cubes) {
        const glm::vec4 p = cube->getRenderViewpoint()->getWorldTransform()[3];
        const glm::vec3 eye = glm::vec3(p) / p.w;
        if (!cubeState.stale(*cube, signature, eye)) continue;
        renderCube(world, *cube, eye);
        cubeState.rendered(*cube, signature, eye);
        cubeFaces += 6;
    }
}

void Graphics3D::Impl::renderCube(World& world, TextureCube& cube, const glm::vec3& eye) {
    // The six passes run the main pipeline on the face images; what the main pass
    // uses is set aside and restored (also when a pass throws).
    struct Saved {
        Impl& d;
        Image2D* target;
        rast::Viewport viewport;
        int hints;
        bool depthEnabled;
        DrawRecorder* recorder;
        glm::mat4 cameraToWorld;
        ~Saved() {
            d.target = target;
            d.viewport = viewport;
            d.hints = hints;
            d.depthEnabled = depthEnabled;
            d.recorder = recorder;
            d.frameCameraToWorld = cameraToWorld;
            d.excludedCube = nullptr;
            std::swap(d.planes, d.cubePlanes);
            std::swap(d.queue, d.cubeQueue);
        }
    } saved{*this, target, viewport, hints, depthEnabled, recorder, frameCameraToWorld};
    std::swap(planes, cubePlanes);
    std::swap(queue, cubeQueue);
    const int size = cube.getSize();
    planes.reset(size, size, 1, 3);
    viewport = {0, 0, size, size, 0.0f, 1.0f};
    hints = 0;
    depthEnabled = true;
    recorder = nullptr; // a recorder sees the frames it asked for, not these
    excludedCube = &cube;
    Camera lens;
    lens.setPerspective(90.0f, 1.0f, cube.getRenderNear(), cube.getRenderFar());
    const glm::mat4 projection = lens.getProjection(1.0f);
    for (int f = 0; f < 6; ++f) {
        Image2D& face = *cube.getFace(static_cast<TextureCube::Face>(f));
        target = &face;
        const glm::mat4 view = render::cubeFaceView(f, eye);
        frameCameraToWorld = glm::inverse(view);
        FramePlan plan;
        planClears(plan, world.getBackground().get(), true);
        const auto lights = render::collectLights(world, view);
        queue.build(world, view, false, projection, deformer, geometry, {quality.culling, quality.sortOpaque, -1});
        prepareQueue(plan, lights, projection, world.getFog().get());
        execute(plan);
        // The picture's rows run top-down, GL's faces bottom-up (t = 0 first).
        std::vector<std::uint8_t>& px = face.editPixels();
        const std::size_t row = static_cast<std::size_t>(size) * 3;
        for (int y = 0; y < size / 2; ++y)
            std::swap_ranges(px.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * row),
                             px.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y + 1) * row),
                             px.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(size - 1 - y) * row));
    }
}

void Graphics3D::Impl::prepareSprite(FramePlan& plan, const render::RenderItem& item, const glm::mat4& projection,
                                     const Fog* sceneFog) {
    const Sprite3D& sprite = *item.sprite;
    const render::SpriteQuad quad = render::makeSpriteQuad(
        sprite, item.modelView, projection, glm::ivec4(viewport.x, viewport.y, viewport.width, viewport.height));
    if (!quad.visible) return;
    // M3G 1.1 Sprite3D: of the Appearance only the layer, CompositingMode and Fog
    // count; the image is the texture (unit 0, MODULATE with white · alpha factor),
    // unlit, never culled, point-sampled like the Background's image.
    Appearance look;
    look.setCompositingMode(sprite.getAppearance()->getCompositingMode());
    look.setFog(sprite.getAppearance()->getFog());
    look.setSceneFogEnable(sprite.getAppearance()->isSceneFogEnabled());
    render::CompiledAppearance c = render::compileAppearance(look, {}, sceneFog, quality, geometry);
    c.state.cull = rast::CullMode::None;
    rast::TextureUnitState& unit = c.state.textureUnits[0];
    unit.enabled = true;
    unit.envMode = rast::TexEnvMode::Modulate;
    unit.minFilter = unit.magFilter = rast::TexFilter::Nearest;
    unit.wrapS = unit.wrapT = rast::TexWrap::ClampToEdge;
    c.uniforms.textures[0] = geometry.texture(*sprite.getImage(), false);

    PreparedDraw& draw = plan.draws.emplace_back();
    rast::DrawCommand& cmd = draw.command;
    cmd.state = c.state;
    cmd.uniforms = c.uniforms;
    if (hints & DITHER) cmd.state.dither = true;
    if (!depthEnabled) { cmd.state.depthTest = false; cmd.state.depthWrite = false; }
    // The corners go in in eye space (P⁻¹ of their clip positions), so fog sees the
    // reference point's eye distance; the rasterizer projects them back.
    const glm::mat4 inverseProjection = glm::inverse(projection);
    draw.vertexData.resize(4 * 4 + 4 * 2); // 4 eye positions, then 4 texture coordinates
    for (int i = 0; i < 4; ++i) {
        const glm::vec4 eye = inverseProjection * quad.positions[static_cast<std::size_t>(i)];
        for (int k = 0; k < 4; ++k) draw.vertexData[static_cast<std::size_t>(i * 4 + k)] = eye[k];
        draw.vertexData[static_cast<std::size_t>(16 + i * 2)] = quad.texCoords[static_cast<std::size_t>(i)].x;
        draw.vertexData[static_cast<std::size_t>(16 + i * 2 + 1)] = quad.texCoords[static_cast<std::size_t>(i)].y;
    }
    cmd.uniforms.modelView = rast::IDENTITY;
    cmd.uniforms.projection = toRast(projection);
    cmd.uniforms.color = {1, 1, 1, item.alphaFactor};
    cmd.vertices.vertexCount = 4;
    cmd.vertices.position = {draw.vertexData.data(), 4, 0};
    cmd.vertices.texCoords[0] = {draw.vertexData.data() + 16, 2, 0};
    cmd.primitive = rast::Primitive::TriangleStrip;
    cmd.indices = nullptr;
    cmd.indexCount = 4;
    DrawRecord& record = draw.record;
    record.node = item.sprite;
    record.sortKey = item.sortKey;
    record.layer = sprite.getAppearance()->getLayer();
    record.blended = render::isBlended(*sprite.getAppearance());
    record.command = &cmd;
}

// --- executing a frame --------------------------------------------------------------

void Graphics3D::Impl::drawBackgroundImage(const Background& bg, const rast::Surfaces& surfaces) {
    // Every viewport pixel gets a texel or, outside a BORDER axis, the colour, so
    // this replaces the colour clear; written before the frame's draws are rendered,
    // into every sample of the pixel.
    const int x0 = std::max(viewport.x, 0), y0 = std::max(viewport.y, 0);
    const int x1 = std::min(viewport.x + viewport.width, surfaces.width);
    const int y1 = std::min(viewport.y + viewport.height, surfaces.height);
    const int bpp = surfaces.color.format == rast::ColorFormat::RGBA8 ? 4 : 3;
    const int spp = surfaces.samples;
    const glm::vec4 c = glm::clamp(bg.getColor(), 0.0f, 1.0f);
    const std::uint8_t clearColor[4] = {render::toUnorm8(c.r), render::toUnorm8(c.g), render::toUnorm8(c.b),
                                        render::toUnorm8(c.a)};
    const Image2D* image = bg.getImage().get();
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
            const std::uint8_t* src = clearColor;
            std::uint8_t rgba[4];
            if (image && bg.getCropWidth() > 0 && bg.getCropHeight() > 0) {
                const double u = bg.getCropX() + (x - viewport.x + 0.5) * bg.getCropWidth() / viewport.width;
                const double v = bg.getCropY() + (y - viewport.y + 0.5) * bg.getCropHeight() / viewport.height;
                bool inside = true;
                const int ix = texel(static_cast<int>(std::floor(u)), iw, bg.getImageModeX() == Background::REPEAT, inside);
                const int iy = texel(static_cast<int>(std::floor(v)), ih, bg.getImageModeY() == Background::REPEAT, inside);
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
            for (int s = 0; s < spp; ++s) {
                std::uint8_t* dst = row + static_cast<std::size_t>(x * spp + s) * static_cast<std::size_t>(bpp);
                for (int k = 0; k < bpp; ++k) dst[k] = src[k];
            }
        }
    }
}

void Graphics3D::Impl::execute(FramePlan& plan) {
    Image2D& image = *target;
    const int w = image.getWidth(), h = image.getHeight(), spp = samples(), bpp = colorBpp();
    const bool rgba = image.getFormat() == Image2D::RGBA;
    const bool draw = !recorder || recorder->rasterize();

    // The planes this call needs (only the effects the frame calls for).
    bool needDepth = false, needStencil = false;
    for (const PreparedDraw& d : plan.draws) {
        needDepth = needDepth || d.command.state.depthTest || d.command.state.depthWrite;
        needStencil = needStencil || d.command.state.stencil.enabled;
    }
    needDepth = needDepth && depthEnabled;
    // A clear of a plane nobody uses is deferred: the plane becomes invalid and is
    // filled fresh when first needed — the same values — if the clear covers it all.
    const bool fullViewport = viewport.x <= 0 && viewport.y <= 0 && viewport.x + viewport.width >= w &&
                              viewport.y + viewport.height >= h;
    if (plan.clearDepth && !needDepth && depthEnabled && planes.depthValid()) {
        if (fullViewport) planes.invalidateDepth();
        else needDepth = true; // keep what lies outside the viewport
    }
    if (plan.clearStencil && !needStencil && planes.stencilValid()) planes.invalidateStencil();

    std::uint64_t colorTouched = 0, depthTouched = 0, stencilTouched = 0;
    rast::Surfaces surfaces;
    surfaces.width = w;
    surfaces.height = h;
    surfaces.samples = spp;
    const rast::ColorFormat format = rgba ? rast::ColorFormat::RGBA8 : rast::ColorFormat::RGB8;
    if (spp == 1) {
        surfaces.color = {image.editPixels().data(), static_cast<std::size_t>(w) * static_cast<std::size_t>(bpp), format};
    } else {
        // OVERWRITE: the caller repaints everything, so the image need not be loaded.
        colorTouched += planes.ensureSamples((hints & OVERWRITE) ? nullptr : image.pixels().data());
        surfaces.color = {planes.samples(), static_cast<std::size_t>(w * spp * bpp), format};
    }
    bool depthFresh = false, stencilFresh = false;
    if (needDepth) {
        depthFresh = !planes.depthValid();
        depthTouched += planes.ensureDepth();
        surfaces.depth = {planes.depth(), static_cast<std::size_t>(w * spp),
                          needStencil ? rast::DepthFormat::D32FS8 : rast::DepthFormat::D32F};
    }
    if (needStencil) {
        stencilFresh = !planes.stencilValid();
        stencilTouched += planes.ensureStencil();
        if (!needDepth) {
            // The stencil plane rides with a D32FS8 depth plane; a frame without depth
            // gets one that nothing tests or writes.
            depthTouched += planes.ensureDepth();
            surfaces.depth = {planes.depth(), static_cast<std::size_t>(w * spp), rast::DepthFormat::D32FS8};
        }
        surfaces.stencil = {planes.stencil(), static_cast<std::size_t>(w * spp)};
    }

    if (recorder) recorder->onBeginFrame(surfaces, viewport);
    if (plan.backgroundImage && draw) drawBackgroundImage(*plan.backgroundImage, surfaces);
    if (draw) rasterizer.beginFrame(surfaces, viewport);

    rast::ClearParams clear;
    clear.color = plan.clearColor && !plan.backgroundImage;
    clear.depth = plan.clearDepth && needDepth && !depthFresh;   // a freshly filled plane is already clear
    clear.stencil = plan.clearStencil && needStencil && !stencilFresh;
    clear.colorValue = {plan.clearValue.r, plan.clearValue.g, plan.clearValue.b, plan.clearValue.a};
    clear.dither = (hints & DITHER) != 0;
    clear.scissorTest = true;
    clear.scissor = {viewport.x, viewport.y, viewport.width, viewport.height};
    const std::uint64_t clearedPixels =
        static_cast<std::uint64_t>(std::max(0, std::min(viewport.x + viewport.width, w) - std::max(viewport.x, 0))) *
        static_cast<std::uint64_t>(std::max(0, std::min(viewport.y + viewport.height, h) - std::max(viewport.y, 0))) *
        static_cast<std::uint64_t>(spp);
    if (clear.color || plan.backgroundImage) colorTouched += clearedPixels * static_cast<std::uint64_t>(bpp);
    if (clear.depth) depthTouched += clearedPixels * 4;
    if (clear.stencil) stencilTouched += clearedPixels;
    if (clear.color || clear.depth || clear.stencil) {
        if (recorder) recorder->onClear(clear);
        if (draw) rasterizer.clear(clear);
    }

    for (PreparedDraw& d : plan.draws) {
        if (recorder) recorder->onDraw(d.record);
        if (draw) rasterizer.draw(d.command);
    }
    if (draw) {
        rasterizer.finish();
        if (spp > 1) {
            rast::ColorSurface out{image.editPixels().data(), static_cast<std::size_t>(w) * static_cast<std::size_t>(bpp), format};
            rast::resolveSamples(surfaces, out);
            colorTouched += static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h) *
                            static_cast<std::uint64_t>(bpp) * static_cast<std::uint64_t>(spp + 1);
        }
    }

    // Counters.
    const rast::FrameStats& fs = rasterizer.stats();
    stats.drawCalls = draw ? fs.drawCalls : 0;
    stats.trianglesSubmitted = draw ? fs.trianglesSubmitted : 0;
    stats.trianglesCulled = draw ? fs.trianglesCulled : 0;
    stats.trianglesClipped = draw ? fs.trianglesClipped : 0;
    stats.fragmentsShaded = draw ? fs.fragmentsShaded : 0;
    stats.fragmentsWritten = draw ? fs.fragmentsWritten : 0;
    stats.samples = spp;
    stats.colorBufferRead = false;
    stats.programs.clear();
    if (draw) {
        for (const rast::ProgramStats& p : rasterizer.programStats()) {
            if (p.draws == 0) continue; // a program of an earlier frame
            stats.programs.push_back({p.instance, p.stages, p.draws, p.fragments});
            stats.colorBufferRead = stats.colorBufferRead || render::readsColor(p.stages);
            const render::Traffic t = render::programTraffic(p.stages, p.fragments, bpp);
            colorTouched += t.color;
            depthTouched += t.depth;
            stencilTouched += t.stencil;
        }
    }
    const auto pixels = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h);
    const char* fmt = rgba ? "rgba8" : "rgb8";
    stats.planes.clear();
    if (spp == 1) {
        stats.planes.push_back({"color", fmt, pixels * static_cast<std::uint64_t>(bpp), colorTouched});
    } else {
        stats.planes.push_back({"color", fmt, pixels * static_cast<std::uint64_t>(bpp), 0});
        stats.planes.push_back({"color-samples", std::string(fmt) + "x4", planes.sampleBytes(), colorTouched});
    }
    if (surfaces.depth.values)
        stats.planes.push_back({"depth", spp > 1 ? "d32fx4" : "d32f", planes.depthBytes(), depthTouched});
    if (surfaces.stencil.values)
        stats.planes.push_back({"stencil", spp > 1 ? "s8x4" : "s8", planes.stencilBytes(), stencilTouched});
}

// --- the render calls -------------------------------------------------------------------

void Graphics3D::clear(const Background* bg) {
    Impl& d = *impl_;
    d.requireTarget("Graphics3D::clear()");
    FramePlan plan;
    planClears(plan, bg, d.depthEnabled);
    d.execute(plan);
    d.stats.bumpColorsComputed = d.stats.cubeFacesRendered = 0;
}

void Graphics3D::render(World& world) {
    Impl& d = *impl_;
    d.requireTarget("Graphics3D::render()");
    Camera* camera = world.getActiveCamera();
    if (!camera) raiseError(ErrorCode::IllegalState, "Graphics3D::render(): the world has no active camera");
    if (&camera->getRoot() != &world)
        raiseError(ErrorCode::IllegalState, "Graphics3D::render(): the active camera is not in the world");

    const glm::mat4 view = d.viewFrom(camera->getWorldTransform(), "Graphics3D::render()");
    const glm::mat4 projection = d.projectionOf(*camera);

    FramePlan plan;
    planClears(plan, world.getBackground().get(), d.depthEnabled);

    d.geometry.collectGarbage();
    d.deformer.collectGarbage();
    const std::uint64_t deformed = d.deformer.recomputations(), bumped = d.bump.computations();
    d.beginCall(camera->getWorldTransform(), true);
    const auto lights = render::collectLights(world, view);
    d.queue.build(world, view, false, projection, d.deformer, d.geometry,
                  {d.quality.culling, d.quality.sortOpaque, camera->getScope()});
    if (const auto cubes = render::renderedCubesOf(d.queue); !cubes.empty()) {
        d.renderCubes(world, *camera, cubes);
        d.frameCameraToWorld = camera->getWorldTransform();
    }
    d.prepareQueue(plan, lights, projection, world.getFog().get());
    d.execute(plan);
    d.countQueue(deformed);
    d.countFrameTextures(bumped);
}

void Graphics3D::render(Node& node, const Transform& transform) {
    Impl& d = *impl_;
    const char* call = "Graphics3D::render(Node)";
    d.requireTarget(call);
    detail::checkArgument(dynamic_cast<Mesh*>(&node) || dynamic_cast<Group*>(&node) || dynamic_cast<Sprite3D*>(&node),
                          call, "the node must be a Mesh, a Sprite3D or a Group");
    if (!d.camera) raiseError(ErrorCode::IllegalState, detail::concat(call, ": no camera is set"));
    const glm::mat4 view = d.viewFrom(d.cameraToWorld, call);
    const glm::mat4 projection = d.projectionOf(*d.camera);
    FramePlan plan;
    d.geometry.collectGarbage();
    d.deformer.collectGarbage();
    const std::uint64_t deformed = d.deformer.recomputations(), bumped = d.bump.computations();
    d.beginCall(d.cameraToWorld, false);
    const auto lights = d.immediateLights(view);
    d.queue.build(node, view * transform.matrix(), true, projection, d.deformer, d.geometry,
                  {d.quality.culling, d.quality.sortOpaque, d.camera->getScope()});
    d.prepareQueue(plan, lights, projection, nullptr);
    d.execute(plan);
    d.countQueue(deformed);
    d.countFrameTextures(bumped);
}

void Graphics3D::render(const VertexBuffer& vertices, const IndexBuffer& triangles, const Appearance& appearance,
                        const Transform& transform, int scope) {
    Impl& d = *impl_;
    const char* call = "Graphics3D::render(VertexBuffer)";
    d.requireTarget(call);
    if (!d.camera) raiseError(ErrorCode::IllegalState, detail::concat(call, ": no camera is set"));
    detail::checkArgument(triangles.requiredVertexCount() <= static_cast<std::uint32_t>(vertices.getVertexCount()), call,
                          detail::concat("index ", triangles.requiredVertexCount() - 1, " is beyond the ",
                                         vertices.getVertexCount(), " vertices"));
    const glm::mat4 view = d.viewFrom(d.cameraToWorld, call);
    const glm::mat4 projection = d.projectionOf(*d.camera);
    FramePlan plan;
    const std::uint64_t bumped = d.bump.computations();
    d.beginCall(d.cameraToWorld, false);
    const auto lights = d.immediateLights(view);
    d.prepare(plan, vertices, d.geometry.streams(vertices), triangles, appearance, view * transform.matrix(), 1.0f,
              scope, lights, projection, nullptr, DrawRecord{});
    d.execute(plan);
    d.stats.nodesVisited = d.stats.nodesCulled = d.stats.meshesDeformed = 0;
    d.countFrameTextures(bumped);
}

} // namespace tessera
