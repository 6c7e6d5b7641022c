// Rasterizer facade and its Impl: owns the workers (TileExecutor), the frame
// (Scene), the vertex stage and the statistics, and drives one draw through
// vertex processing → primitive assembly → clipping → setup → binning on the
// calling thread. finish() renders the bins on the workers. API misuse that is
// not a hot path (bad target size) throws std::invalid_argument.
#include <rasterizer/Rasterizer.h>

#include "bin/Scene.h"
#include "detail/FloatMode.h"
#include "fragment/stages/ColorConvert.h"
#include "raster/TileExecutor.h"
#include "raster/TileRasterizer.h"
#include "setup/TriangleSetup.h"
#include "vertex/Clipper.h"
#include "vertex/VertexProcessor.h"
#include "primitive/PointLineSetup.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace tessera::rast {

struct Rasterizer::Impl {
    explicit Impl(int threads) : executor(threads) {
        counters.resize(static_cast<std::size_t>(executor.threadCount() > 0 ? executor.threadCount() : 1));
    }

    TileExecutor executor;
    Scene scene;
    VertexProcessor vertexProcessor;
    std::vector<FragmentCounters> counters; // one per worker (index 0 when synchronous)
    Surfaces surfaces{};
    Viewport viewport{};
    ViewportTransform transform{};
    PixelRect viewportRect{};
    FrameStats stats{};
    bool inFrame = false;

    void draw(const DrawCommand& cmd);
    DrawState* makeDrawState(const DrawCommand& cmd);
    void drawTriangle(const DrawState& ds, const PixelRect& clipRect, const ShadedVertex* verts,
                      const std::uint32_t idx[3]);
    static void renderTask(void* self, int tile, int thread) noexcept;
};

namespace {

bool finiteClip(const ShadedVertex& v) noexcept {
    return std::isfinite(v.clip[0]) && std::isfinite(v.clip[1]) && std::isfinite(v.clip[2]) &&
           std::isfinite(v.clip[3]);
}

void copyClamped(float dst[4], const Vec4& src) noexcept {
    for (int i = 0; i < 4; ++i) dst[i] = saturate(src[static_cast<std::size_t>(i)]);
}

} // namespace

DrawState* Rasterizer::Impl::makeDrawState(const DrawCommand& cmd) {
    DrawState* ds = scene.arena().make<DrawState>();
    ds->state = cmd.state;
    const PipelineState& st = cmd.state;
    const Uniforms& u = cmd.uniforms;

    // Varying layout: only what this draw's fragment stage will read.
    int n = 0;
    if (st.shadeModel == ShadeModel::Smooth) {
        ds->colorOffset = n;
        n += 4;
    }
    for (int t = 0; t < MAX_TEXTURE_UNITS; ++t) {
        const auto tu = static_cast<std::size_t>(t);
        // A unit without a texture is incomplete, which GL treats as texturing
        // disabled for that unit (§3.7.10).
        if (!st.textureUnits[tu].enabled || !u.textures[tu]) continue;
        ds->textures[t] = u.textures[tu].get();
        scene.keepAlive(u.textures[tu]);
        copyClamped(ds->envColor[t], u.envColors[tu]);
        ds->texOffset[t] = n;
        n += 3;
        ++ds->activeUnits;
    }
    if (st.fog != FogMode::None) {
        ds->fogOffset = n;
        n += 1;
    }
    ds->varyingCount = n;

    copyClamped(ds->fogColor, u.fogColor);
    ds->fogStart = u.fogStart;
    ds->fogEnd = u.fogEnd;
    ds->fogDensity = u.fogDensity;
    ds->alphaRef = toUnorm8(u.alphaRef);
    copyClamped(ds->blendColor, u.blendColor);
    const bool hasDepth = surfaces.depth.values != nullptr;
    ds->depthTest = hasDepth && st.depthTest;
    ds->depthWrite = hasDepth && st.depthWrite;
    ds->depthFormat = surfaces.depth.format;
    // User clip planes (§2.11), eye space, only the enabled ones.
    ds->clipPlanes.mask = st.clipPlaneMask & ((1u << MAX_CLIP_PLANES) - 1);
    for (int i = 0; i < MAX_CLIP_PLANES; ++i)
        for (int k = 0; k < 4; ++k)
            ds->clipPlanes.plane[i][k] = u.clipPlanes[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
    return ds;
}

void Rasterizer::Impl::drawTriangle(const DrawState& ds, const PixelRect& clipRect,
                                    const ShadedVertex* verts, const std::uint32_t idx[3]) {
    const ShadedVertex& a = verts[idx[0]];
    const ShadedVertex& b = verts[idx[1]];
    const ShadedVertex& c = verts[idx[2]];
    // GL's provoking vertex for FLAT shading is the last vertex of the triangle
    // (§2.13.7, table 2.9), whatever clipping does to the polygon.
    const float* provoking = c.attr + ATTR_COLOR; // front (4) then back (4)

    // A non-finite position makes this triangle meaningless; drop it alone.
    if (!finiteClip(a) || !finiteClip(b) || !finiteClip(c)) {
        ++stats.trianglesDropped;
        return;
    }
    if (transform.empty) {
        ++stats.trianglesCulled;
        return;
    }

    ShadedVertex poly[MAX_CLIP_VERTICES];
    int count = 0;
    const ClipResult clip = clipTriangle(a, b, c, transform.guardX, transform.guardY, poly, count, &ds.clipPlanes);
    int entries = 0;
    if (clip == ClipResult::Inside) {
        if (const SetupTriangle* t = setupTriangle(transform, clipRect, ds, a, b, c, provoking, scene.arena()))
            entries += scene.binTriangle(t);
    } else if (clip == ClipResult::Clipped) {
        ++stats.trianglesClipped;
        for (int i = 1; i + 1 < count; ++i)
            if (const SetupTriangle* t = setupTriangle(transform, clipRect, ds, poly[0], poly[i], poly[i + 1],
                                                       provoking, scene.arena()))
                entries += scene.binTriangle(t);
    }
    stats.binEntries += static_cast<std::uint64_t>(entries);
    if (entries > 0) {
        ++stats.trianglesBinned;
    } else {
        ++stats.trianglesCulled;
    }
}

void Rasterizer::Impl::draw(const DrawCommand& cmd) {
    ++stats.drawCalls;
    const int vertexCount = cmd.vertices.vertexCount;
    const int n = cmd.indexCount > 0 ? cmd.indexCount : 0;
    const int minIndices = cmd.primitive == Primitive::Points ? 1 : (isPointOrLine(cmd.primitive) ? 2 : 3);
    if (!inFrame || !cmd.vertices.position.data || vertexCount <= 0 || n < minIndices) return;

    DrawState* ds = makeDrawState(cmd);
    bool active[MAX_TEXTURE_UNITS];
    for (int t = 0; t < MAX_TEXTURE_UNITS; ++t) active[t] = ds->textures[t] != nullptr;
    const ShadedVertex* verts = vertexProcessor.process(cmd, active);

    // Pixels outside the viewport are outside GL's view volume (§2.11); with a
    // guard band instead of side clipping they are removed here, with the scissor.
    const PixelRect clipRect = intersect(
        scissorRect(cmd.state.scissorTest, cmd.uniforms.scissor.data(), surfaces.width, surfaces.height),
        viewportRect);
    if (isPointOrLine(cmd.primitive)) { // primitive/PointLineSetup.h
        drawPointsAndLines(cmd, *ds, verts, transform, clipRect, scene, stats);
        return;
    }

    auto index = [&](int i) -> std::uint32_t {
        return cmd.indices ? cmd.indices[i] : static_cast<std::uint32_t>(i);
    };
    const int triangles = cmd.primitive == Primitive::Triangles ? n / 3 : n - 2;
    const auto limit = static_cast<std::uint32_t>(vertexCount);
    for (int k = 0; k < triangles; ++k) {
        std::uint32_t idx[3];
        switch (cmd.primitive) {
        case Primitive::Triangles:
            idx[0] = index(3 * k);
            idx[1] = index(3 * k + 1);
            idx[2] = index(3 * k + 2);
            break;
        case Primitive::TriangleStrip:
            // §2.6.1: odd triangles swap their first two vertices so every
            // triangle of the strip has the same winding.
            idx[0] = index(k % 2 == 0 ? k : k + 1);
            idx[1] = index(k % 2 == 0 ? k + 1 : k);
            idx[2] = index(k + 2);
            break;
        case Primitive::TriangleFan:
        default:
            idx[0] = index(0);
            idx[1] = index(k + 1);
            idx[2] = index(k + 2);
            break;
        }
        ++stats.trianglesSubmitted;
        if (idx[0] >= limit || idx[1] >= limit || idx[2] >= limit) {
            ++stats.trianglesDropped; // never read out of range
            continue;
        }
        drawTriangle(*ds, clipRect, verts, idx);
    }
}

void Rasterizer::Impl::renderTask(void* self, int tile, int thread) noexcept {
    Impl& impl = *static_cast<Impl*>(self);
    renderTile(impl.scene, tile, impl.surfaces, impl.counters[static_cast<std::size_t>(thread)]);
}

Rasterizer::Rasterizer(int threads) : impl_(std::make_unique<Impl>(threads)) {}
Rasterizer::~Rasterizer() = default;

void Rasterizer::beginFrame(const Surfaces& surfaces, const Viewport& viewport) {
    if (surfaces.width < 1 || surfaces.height < 1 || surfaces.width > MAX_TARGET_SIZE ||
        surfaces.height > MAX_TARGET_SIZE)
        throw std::invalid_argument("Rasterizer::beginFrame(): target size " + std::to_string(surfaces.width) +
                                    "x" + std::to_string(surfaces.height) + " out of range [1, " +
                                    std::to_string(MAX_TARGET_SIZE) + "]");
    Impl& d = *impl_;
    d.surfaces = surfaces;
    d.stats = FrameStats{};
    for (FragmentCounters& c : d.counters) c = FragmentCounters{};
    d.scene.begin(surfaces.width, surfaces.height);
    d.inFrame = true;
    setViewport(viewport);
}

void Rasterizer::setViewport(const Viewport& viewport) {
    Impl& d = *impl_;
    d.viewport = viewport;
    d.transform = makeViewportTransform(viewport);
    const int box[4] = {viewport.x, viewport.y, viewport.width, viewport.height};
    d.viewportRect = scissorRect(true, box, d.surfaces.width, d.surfaces.height);
}

void Rasterizer::clear(const ClearParams& params) {
    Impl& d = *impl_;
    if (!d.inFrame || (!params.color && !params.depth && !params.stencil)) return;
    ClearCommand* cmd = d.scene.arena().make<ClearCommand>();
    cmd->rect = scissorRect(params.scissorTest, params.scissor.data(), d.surfaces.width, d.surfaces.height);
    cmd->color = params.color;
    cmd->depth = params.depth;
    for (int c = 0; c < 4; ++c) {
        cmd->colorMask[c] = params.colorWriteMask[static_cast<std::size_t>(c)];
        cmd->colorValue[c] = toUnorm8(params.colorValue[static_cast<std::size_t>(c)]);
    }
    const float z = params.depthValue;
    cmd->depthValue = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f; // glClearDepthf clamps
    cmd->stencil = params.stencil;
    cmd->stencilValue = params.stencilValue;
    d.scene.binClear(cmd);
}

void Rasterizer::draw(const DrawCommand& command) {
    const ScopedFlushDenormals ftz; // vertex processing and setup; the caller's mode is restored
    impl_->draw(command);
}

void Rasterizer::finish() {
    Impl& d = *impl_;
    if (!d.inFrame) return;
    d.executor.run(d.scene.tileCount(), &Impl::renderTask, &d);
    // Per-thread counters are merged once here — no atomics in the pixel path.
    for (FragmentCounters& c : d.counters) {
        d.stats.fragmentsShaded += c.shaded;
        d.stats.fragmentsWritten += c.written;
        c = FragmentCounters{};
    }
    // Everything recorded so far is on the surfaces; later draws in the same
    // frame start from empty bins (allocations stay valid until beginFrame()).
    d.scene.clearBins();
}

int Rasterizer::threadCount() const noexcept { return impl_->executor.threadCount(); }
const FrameStats& Rasterizer::stats() const noexcept { return impl_->stats; }

} // namespace tessera::rast
