// Rasterizer facade and its Impl: owns the workers (TileExecutor), the frame
// (Scene), the vertex stage and the statistics, and drives one draw through
// vertex processing → primitive assembly → clipping → setup → binning on the
// calling thread. finish() renders the bins on the workers. API misuse that is
// not a hot path (bad target size) throws std::invalid_argument.
#include <rasterizer/Rasterizer.h>

#include "bin/Scene.h"
#include "detail/FloatMode.h"
#include "format/ColorPixel.h"
#include "fragment/ProgramCache.h"
#include "fragment/stages/ColorConvert.h"
#include "raster/SamplePattern.h"
#include "raster/TileExecutor.h"
#include "raster/TileRasterizer.h"
#include "setup/TriangleSetup.h"
#include "vertex/Clipper.h"
#include "vertex/VertexProcessor.h"
#include "primitive/PointLineSetup.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace tessera::rast {

namespace {

/// One set-up triangle and the submitted triangle it came from (clipping may
/// turn one submitted triangle into several set-up ones).
struct SetupItem {
    const SetupTriangle* tri;
    int source;
};

/// Counters of one range of triangles, merged in submission order.
struct SetupCounts {
    std::uint64_t submitted = 0, dropped = 0, clipped = 0, culledEarly = 0;
    // Parallel binning only: filled where the tiles are found (setupTask).
    std::uint64_t binEntries = 0, binned = 0, culledLate = 0;
};

/// Everything setupRange() reads; all of it is read-only while tasks run.
struct SetupJob {
    const DrawCommand* cmd;
    const DrawState* ds;
    const ShadedVertex* verts;
    const ViewportTransform* transform;
    PixelRect clipRect;
};

} // namespace

struct Rasterizer::Impl {
    explicit Impl(const RasterizerOptions& o)
        : options(o), executor(o.threads), programs(o.fastFragmentPrograms) {
        counters.resize(static_cast<std::size_t>(executor.threadCount() > 0 ? executor.threadCount() : 1));
    }

    /// Triangles set up per group on the submitting thread between budget checks.
    static constexpr int SERIAL_GROUP = 1024;
    /// Triangles set up per group on the workers between budget checks (some 4 MB of set-up triangles).
    static constexpr int PARALLEL_GROUP = 16384;

    RasterizerOptions options;
    TileExecutor executor;
    ProgramCache programs; // lives as long as the draw states that point into it
    Scene scene;
    VertexProcessor vertexProcessor;
    std::vector<FragmentCounters> counters; // one per worker (index 0 when synchronous)
    Surfaces surfaces{};
    Viewport viewport{};
    ViewportTransform transform{};
    PixelRect viewportRect{};
    FrameStats stats{};
    // Per program id (ProgramCache) this frame: draws that used it, fragments shaded.
    std::vector<std::uint64_t> programDraws, programShaded;
    bool inFrame = false;

    // Parallel setup of one draw (see draw()): the job, the current group of
    // triangles [groupFirst, groupEnd) in chunks of chunkTriangles, and each
    // chunk's results, binned in chunk order.
    SetupJob job{};
    int parallelTasks = 1, chunkTriangles = 1, groupFirst = 0, groupEnd = 0;
    std::vector<std::vector<SetupItem>> chunkItems;
    std::vector<SetupCounts> chunkCounts;
    /// chunkTiles[chunk · tileCount + tile]: the chunk's triangles for that tile,
    /// in submission order; merged into the bins tile by tile (mergeTask).
    std::vector<std::vector<const SetupTriangle*>> chunkTiles;

    void draw(const DrawCommand& cmd);
    DrawState* makeDrawState(const DrawCommand& cmd);
    void binItems(const std::vector<SetupItem>& items, const SetupCounts& counts);
    void flush();
    void renderBins();
    static void renderTask(void* self, int tile, int thread) noexcept;
    static void vertexTask(void* self, int task, int thread) noexcept;
    static void setupTask(void* self, int task, int thread) noexcept;
    static void mergeTask(void* self, int tile, int thread) noexcept;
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
        // So is one whose texture is of the other target (2D vs cube map).
        if (!st.textureUnits[tu].enabled || !u.textures[tu]) continue;
        const bool cube = st.textureUnits[tu].target == TexTarget::CubeMap;
        if (u.textures[tu]->isCube() != cube) continue;
        ds->textures[t] = u.textures[tu].get();
        scene.keepAlive(u.textures[tu]);
        copyClamped(ds->envColor[t], u.envColors[tu]);
        ds->texOffset[t] = n;
        n += cube ? 4 : 3; // (s, t, q), and r for a cube map
        ++ds->activeUnits;
    }
    // Fog: the interpolated |z_eye| or per-vertex factor; radial per fragment
    // reads the eye position instead (exact: it is linear over the triangle).
    const bool radialFog = st.fog != FogMode::None && !st.fogPerVertex && st.fogDistance == FogDistance::Radial;
    if (st.fog != FogMode::None && !radialFog) {
        ds->fogOffset = n;
        n += 1;
    }
    const bool perPixel = perPixelLighting(st);
    if (radialFog || perPixel) {
        ds->eyeOffset = n;
        n += 3;
    }
    if (perPixel) {
        ds->normalOffset = n;
        n += 3;
        LightingSetup* lighting = scene.arena().make<LightingSetup>();
        prepareLighting(st, u, *lighting);
        ds->lighting = lighting;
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
    // §4.1.5: without a stencil buffer the stencil test always passes (is off).
    const DepthFormat df = surfaces.depth.format;
    const bool hasStencil = hasDepth && (df == DepthFormat::D24S8 ||
                                         (df == DepthFormat::D32FS8 && surfaces.stencil.values != nullptr));
    ds->stencilTest = hasStencil && st.stencil.enabled;
    for (int f = 0; f < 2; ++f) {
        const Uniforms::StencilValues& v = u.stencil[static_cast<std::size_t>(f)];
        ds->stencilRef[f] = static_cast<std::uint8_t>(v.ref < 0 ? 0 : (v.ref > 255 ? 255 : v.ref));
        ds->stencilValueMask[f] = v.valueMask;
        ds->stencilWriteMask[f] = v.writeMask;
    }
    ds->depthFormat = surfaces.depth.format;
    // Multisampling (Surface.h, §4.1.3): the sample coverage mask, first n samples.
    ds->samples = surfaces.samples;
    ds->sampleCoverage = surfaces.samples > 1 && st.multisample;
    {
        const int kept = static_cast<int>(saturate(u.sampleCoverageValue) * static_cast<float>(MAX_SAMPLES) + 0.5f);
        const unsigned m = firstSamples(kept);
        ds->sampleCoverageMask = static_cast<std::uint8_t>(u.sampleCoverageInvert ? ~m & firstSamples(MAX_SAMPLES) : m);
    }
    // User clip planes (§2.11), eye space, only the enabled ones.
    ds->clipPlanes.mask = st.clipPlaneMask & ((1u << MAX_CLIP_PLANES) - 1);
    for (int i = 0; i < MAX_CLIP_PLANES; ++i)
        for (int k = 0; k < 4; ++k)
            ds->clipPlanes.plane[i][k] = u.clipPlanes[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];

    // The fragment program: canonical key → cached program (fragment/ProgramCache.h).
    ds->key = makeFragmentKey(*ds, surfaces);
    ds->program = &programs.get(ds->key);
    bool mask[4];
    for (int c = 0; c < 4; ++c) mask[c] = st.colorWriteMask[static_cast<std::size_t>(c)];
    ds->colorWriteBits = writeBits(colorLayout(surfaces.color.format), mask);
    return ds;
}

namespace {

/// Indices of triangle k of the draw (GLES 1.1 §2.6.1).
void triangleIndices(const DrawCommand& cmd, int k, std::uint32_t idx[3]) noexcept {
    auto index = [&](int i) -> std::uint32_t {
        return cmd.indices ? cmd.indices[i] : static_cast<std::uint32_t>(i);
    };
    switch (cmd.primitive) {
    case Primitive::Triangles:
        idx[0] = index(3 * k);
        idx[1] = index(3 * k + 1);
        idx[2] = index(3 * k + 2);
        break;
    case Primitive::TriangleStrip:
        // Odd triangles swap their first two vertices so every triangle of the
        // strip has the same winding; the provoking vertex stays last.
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
}

/// Assembly, clipping and setup of triangles [k0, k1): a pure function of the
/// job but for the allocations in `arena`, so ranges may run on any thread; the
/// results are binned afterwards, in submission order, by the submitting thread.
void setupRange(const SetupJob& job, int k0, int k1, Arena& arena, std::vector<SetupItem>& out,
                SetupCounts& counts) noexcept {
    const DrawState& ds = *job.ds;
    const ViewportTransform& vt = *job.transform;
    const auto limit = static_cast<std::uint32_t>(job.cmd->vertices.vertexCount);
    for (int k = k0; k < k1; ++k) {
        std::uint32_t idx[3];
        triangleIndices(*job.cmd, k, idx);
        ++counts.submitted;
        if (idx[0] >= limit || idx[1] >= limit || idx[2] >= limit) {
            ++counts.dropped; // never read out of range
            continue;
        }
        const ShadedVertex& a = job.verts[idx[0]];
        const ShadedVertex& b = job.verts[idx[1]];
        const ShadedVertex& c = job.verts[idx[2]];
        // A non-finite position makes this triangle meaningless; drop it alone.
        if (!finiteClip(a) || !finiteClip(b) || !finiteClip(c)) {
            ++counts.dropped;
            continue;
        }
        // GL's provoking vertex for FLAT shading is the last vertex of the
        // triangle (§2.13.7, table 2.9), whatever clipping does to the polygon.
        const float* provoking = c.attr + ATTR_COLOR; // front (4) then back (4)
        const std::size_t before = out.size();
        if (!vt.empty) {
            ShadedVertex poly[MAX_CLIP_VERTICES];
            int count = 0;
            const ClipResult clip = clipTriangle(a, b, c, vt.guardX, vt.guardY, poly, count, &ds.clipPlanes);
            if (clip == ClipResult::Inside) {
                if (const SetupTriangle* t = setupTriangle(vt, job.clipRect, ds, a, b, c, provoking, arena))
                    out.push_back({t, k});
            } else if (clip == ClipResult::Clipped) {
                ++counts.clipped;
                for (int i = 1; i + 1 < count; ++i)
                    if (const SetupTriangle* t = setupTriangle(vt, job.clipRect, ds, poly[0], poly[i], poly[i + 1],
                                                               provoking, arena))
                        out.push_back({t, k});
            }
        }
        if (out.size() == before) ++counts.culledEarly;
    }
}

} // namespace

void Rasterizer::Impl::binItems(const std::vector<SetupItem>& items, const SetupCounts& counts) {
    stats.trianglesSubmitted += counts.submitted;
    stats.trianglesDropped += counts.dropped;
    stats.trianglesClipped += counts.clipped;
    stats.trianglesCulled += counts.culledEarly;
    for (std::size_t i = 0; i < items.size();) {
        // All set-up pieces of one submitted triangle: binned if any landed in a tile.
        const int source = items[i].source;
        int entries = 0;
        for (; i < items.size() && items[i].source == source; ++i) entries += scene.binTriangle(items[i].tri);
        stats.binEntries += static_cast<std::uint64_t>(entries);
        if (entries > 0) ++stats.trianglesBinned;
        else ++stats.trianglesCulled;
    }
}

void Rasterizer::Impl::flush() {
    // The scene is over its budget: render what is binned (in order, so the
    // result is exactly as if nothing had happened) and start empty arenas.
    renderBins();
    scene.restart();
    ++stats.flushes;
}

void Rasterizer::Impl::renderBins() {
    for (FragmentCounters& c : counters) c.programShaded.assign(programs.size(), 0);
    executor.run(scene.tileCount(), &Impl::renderTask, this);
    // Per-thread counters are merged once here — no atomics in the pixel path.
    programShaded.resize(programs.size(), 0);
    for (FragmentCounters& c : counters) {
        stats.fragmentsShaded += c.shaded;
        stats.fragmentsWritten += c.written;
        for (std::size_t i = 0; i < c.programShaded.size(); ++i) programShaded[i] += c.programShaded[i];
        c = FragmentCounters{};
    }
}

void Rasterizer::Impl::vertexTask(void* self, int task, int) noexcept {
    Impl& impl = *static_cast<Impl*>(self);
    const int n = impl.vertexProcessor.vertexCount();
    const int per = (n + impl.parallelTasks - 1) / impl.parallelTasks;
    impl.vertexProcessor.run(task * per, std::min(n, (task + 1) * per));
}

void Rasterizer::Impl::setupTask(void* self, int task, int thread) noexcept {
    Impl& impl = *static_cast<Impl*>(self);
    const int k0 = impl.groupFirst + task * impl.chunkTriangles;
    const int k1 = std::min(impl.groupEnd, k0 + impl.chunkTriangles);
    // The chunk's list and counts are worked on here and stored back at the end:
    // the chunks' vector headers and counts sit side by side, and a worker
    // writing them per triangle would share cache lines with the others.
    std::vector<SetupItem> out = std::move(impl.chunkItems[static_cast<std::size_t>(task)]);
    out.clear();
    out.reserve(static_cast<std::size_t>(impl.chunkTriangles)); // kept from draw to draw: no allocation once warm
    SetupCounts counts;
    if (k0 < k1) setupRange(impl.job, k0, k1, impl.scene.workerArena(thread), out, counts);
    // The binning half that needs no shared state: which tiles each triangle
    // touches, collected per tile for this chunk (see Scene::tilesOf).
    auto* perTile = impl.chunkTiles.data() + static_cast<std::size_t>(task) * impl.scene.tileCount();
    for (std::size_t i = 0; i < out.size();) {
        const int source = out[i].source;
        int entries = 0;
        for (; i < out.size() && out[i].source == source; ++i) entries += impl.scene.tilesOf(out[i].tri, perTile);
        counts.binEntries += static_cast<std::uint64_t>(entries);
        if (entries > 0) ++counts.binned;
        else ++counts.culledLate;
    }
    impl.chunkItems[static_cast<std::size_t>(task)] = std::move(out);
    impl.chunkCounts[static_cast<std::size_t>(task)] = counts;
}

void Rasterizer::Impl::mergeTask(void* self, int tile, int) noexcept {
    // One tile, one thread: the chunks' lists in chunk (= submission) order.
    Impl& impl = *static_cast<Impl*>(self);
    const int tiles = impl.scene.tileCount();
    for (int c = 0; c < impl.parallelTasks; ++c) {
        auto& list = impl.chunkTiles[static_cast<std::size_t>(c) * tiles + tile];
        impl.scene.appendToTile(tile, list);
        list.clear();
    }
}

void Rasterizer::Impl::draw(const DrawCommand& cmd) {
    ++stats.drawCalls;
    const int vertexCount = cmd.vertices.vertexCount;
    const int n = cmd.indexCount > 0 ? cmd.indexCount : 0;
    const int minIndices = cmd.primitive == Primitive::Points ? 1 : (isPointOrLine(cmd.primitive) ? 2 : 3);
    if (!inFrame || !cmd.vertices.position.data || vertexCount <= 0 || n < minIndices) return;
    if (scene.bytesUsed() > options.arenaBytes) flush();

    DrawState* ds = makeDrawState(cmd);
    programDraws.resize(programs.size(), 0);
    ++programDraws[static_cast<std::size_t>(ds->program->id)];
    bool active[MAX_TEXTURE_UNITS];
    for (int t = 0; t < MAX_TEXTURE_UNITS; ++t) active[t] = ds->textures[t] != nullptr;
    const int triangles = isPointOrLine(cmd.primitive) ? 0
                          : cmd.primitive == Primitive::Triangles ? n / 3 : n - 2;
    // Large draws are transformed, set up and binned on the workers; small ones
    // are not worth waking them (the threshold is an option, RasterizerOptions).
    const bool parallel = executor.threadCount() >= 2 && triangles >= options.parallelSetupMinTriangles;
    vertexProcessor.begin(cmd, active);
    if (parallel) {
        parallelTasks = 4 * executor.threadCount();
        executor.run(parallelTasks, &Impl::vertexTask, this);
        ++stats.parallelDraws;
    } else {
        vertexProcessor.run(0, vertexCount);
    }
    const ShadedVertex* verts = vertexProcessor.vertices();

    // Pixels outside the viewport are outside GL's view volume (§2.11); with a
    // guard band instead of side clipping they are removed here, with the scissor.
    const PixelRect clipRect = intersect(
        scissorRect(cmd.state.scissorTest, cmd.uniforms.scissor.data(), surfaces.width, surfaces.height),
        viewportRect);
    if (isPointOrLine(cmd.primitive)) { // primitive/PointLineSetup.h
        drawPointsAndLines(cmd, *ds, verts, transform, clipRect, scene, stats);
        return;
    }

    // Triangles in groups: set up (in parallel, or here), bin in submission
    // order, then check the scene's budget. A flush renders the bins and frees
    // the arenas, so the draw's state is copied into the fresh arena again.
    job = {&cmd, ds, verts, &transform, clipRect};
    const int tasks = parallel ? 4 * executor.threadCount() : 1;
    parallelTasks = tasks;
    // A parallel group costs two trips through the workers (setup, merge), so
    // groups are as large as the budget check between them allows: up to
    // PARALLEL_GROUP triangles (more with many workers), split evenly over the tasks.
    chunkTriangles = parallel ? std::min(std::max(256, PARALLEL_GROUP / tasks), (triangles + tasks - 1) / tasks)
                              : SERIAL_GROUP;
    chunkItems.resize(static_cast<std::size_t>(tasks));
    chunkCounts.resize(static_cast<std::size_t>(tasks));
    if (parallel) chunkTiles.resize(static_cast<std::size_t>(tasks) * static_cast<std::size_t>(scene.tileCount()));
    for (int k = 0; k < triangles; k += tasks * chunkTriangles) {
        groupFirst = k;
        groupEnd = std::min(triangles, k + tasks * chunkTriangles);
        if (parallel) {
            // Setup and tile finding per chunk, then the bins per tile: both on
            // the workers, in an order that equals binning one by one.
            executor.run(tasks, &Impl::setupTask, this);
            for (const SetupCounts& c : chunkCounts) {
                stats.trianglesSubmitted += c.submitted;
                stats.trianglesDropped += c.dropped;
                stats.trianglesClipped += c.clipped;
                stats.trianglesCulled += c.culledEarly + c.culledLate;
                stats.trianglesBinned += c.binned;
                stats.binEntries += c.binEntries;
            }
            executor.run(scene.tileCount(), &Impl::mergeTask, this);
        } else {
            chunkItems[0].clear();
            chunkCounts[0] = SetupCounts{};
            setupRange(job, groupFirst, groupEnd, scene.arena(), chunkItems[0], chunkCounts[0]);
            binItems(chunkItems[0], chunkCounts[0]);
        }
        if (groupEnd < triangles && scene.bytesUsed() > options.arenaBytes) {
            flush();
            job.ds = makeDrawState(cmd);
        }
    }
}

void Rasterizer::Impl::renderTask(void* self, int tile, int thread) noexcept {
    Impl& impl = *static_cast<Impl*>(self);
    renderTile(impl.scene, tile, impl.surfaces, impl.counters[static_cast<std::size_t>(thread)]);
}

namespace {
RasterizerOptions checked(RasterizerOptions o) {
    if (o.tileSize < 16 || o.tileSize > 256 || o.tileSize % 16 != 0)
        throw std::invalid_argument("Rasterizer::Rasterizer(): tile size " + std::to_string(o.tileSize) +
                                    " is not a multiple of 16 in [16, 256]");
    if (o.parallelSetupMinTriangles < 1) o.parallelSetupMinTriangles = 1;
    return o;
}
RasterizerOptions withThreads(int threads) {
    RasterizerOptions o;
    o.threads = threads;
    return o;
}
} // namespace

Rasterizer::Rasterizer(int threads) : Rasterizer(withThreads(threads)) {}
Rasterizer::Rasterizer(const RasterizerOptions& options) : impl_(std::make_unique<Impl>(checked(options))) {}
Rasterizer::~Rasterizer() = default;

void Rasterizer::beginFrame(const Surfaces& surfaces, const Viewport& viewport) {
    if (surfaces.width < 1 || surfaces.height < 1 || surfaces.width > MAX_TARGET_SIZE ||
        surfaces.height > MAX_TARGET_SIZE)
        throw std::invalid_argument("Rasterizer::beginFrame(): target size " + std::to_string(surfaces.width) +
                                    "x" + std::to_string(surfaces.height) + " out of range [1, " +
                                    std::to_string(MAX_TARGET_SIZE) + "]");
    if (surfaces.samples != 1 && surfaces.samples != MAX_SAMPLES)
        throw std::invalid_argument("Rasterizer::beginFrame(): " + std::to_string(surfaces.samples) +
                                    " samples per pixel; expected 1 or " + std::to_string(MAX_SAMPLES));
    Impl& d = *impl_;
    d.surfaces = surfaces;
    d.stats = FrameStats{};
    d.programDraws.clear();
    d.programShaded.clear();
    for (FragmentCounters& c : d.counters) c = FragmentCounters{};
    d.scene.begin(surfaces.width, surfaces.height, d.options.tileSize, std::max(1, d.executor.threadCount()));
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
    if (d.scene.bytesUsed() > d.options.arenaBytes) d.flush();
    ClearCommand* cmd = d.scene.arena().make<ClearCommand>();
    cmd->rect = scissorRect(params.scissorTest, params.scissor.data(), d.surfaces.width, d.surfaces.height);
    cmd->color = params.color;
    cmd->depth = params.depth;
    for (int c = 0; c < 4; ++c) {
        cmd->colorMask[c] = params.colorWriteMask[static_cast<std::size_t>(c)];
        cmd->colorValue[c] = params.colorValue[static_cast<std::size_t>(c)];
    }
    const float z = params.depthValue;
    cmd->depthValue = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f; // glClearDepthf clamps
    cmd->stencil = params.stencil;
    cmd->stencilValue = params.stencilValue;
    cmd->dither = params.dither;
    d.scene.binClear(cmd);
}

void Rasterizer::draw(const DrawCommand& command) {
    const ScopedFlushDenormals ftz; // vertex processing and setup; the caller's mode is restored
    impl_->draw(command);
}

void Rasterizer::finish() {
    Impl& d = *impl_;
    if (!d.inFrame) return;
    d.renderBins();
    // Everything recorded so far is on the surfaces; later draws in the same
    // frame start from empty bins (allocations stay valid until beginFrame()).
    d.scene.clearBins();
    d.stats.stateCommands = d.scene.stateCommands();
}

int Rasterizer::threadCount() const noexcept { return impl_->executor.threadCount(); }
const FrameStats& Rasterizer::stats() const noexcept { return impl_->stats; }

std::vector<ProgramStats> Rasterizer::programStats() const {
    const Impl& d = *impl_;
    std::vector<ProgramStats> out;
    for (std::size_t i = 0; i < d.programDraws.size(); ++i) {
        const std::uint64_t shaded = i < d.programShaded.size() ? d.programShaded[i] : 0;
        if (d.programDraws[i] == 0 && shaded == 0) continue;
        const FragmentProgram& p = d.programs.byId(static_cast<int>(i));
        out.push_back({p.instance, stageList(p.key), d.programDraws[i], shaded});
    }
    return out;
}

} // namespace tessera::rast
