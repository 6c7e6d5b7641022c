// The rasterizer facade: a GLES-1.1-like immediate interface over a tile-based,
// multithreaded back end. A frame is
//
//     rast.beginFrame(surfaces, viewport);
//     rast.clear(...);  rast.draw(cmd);  ...   // recorded in submission order
//     rast.finish();                          // tiles rendered by the workers
//
// draw() transforms, lights, clips and sets up the primitives on the calling
// thread and bins them into 64×64 tiles; finish() lets the worker threads render
// whole tiles, each tile by one thread in submission order, so output is the same
// for any thread count. Knows nothing of the scene graph; no third-party types.
#pragma once

#include <rasterizer/DrawCommand.h>
#include <rasterizer/Surface.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tessera::rast {

struct ClearParams {
    bool color = true;
    bool depth = true;
    bool stencil = false;             ///< D24S8: the low byte of each word; D32FS8: Surfaces::stencil
    std::array<float, 4> colorValue{0, 0, 0, 0};
    float depthValue = 1.0f;          ///< clamped to [0, 1], then quantized to the depth format
    std::uint8_t stencilValue = 0;
    std::array<bool, 4> colorWriteMask{true, true, true, true};
    bool dither = false;              ///< dither the clear colour (GL applies dithering to clears)
    bool scissorTest = false;
    std::array<int, 4> scissor{0, 0, 0, 0}; ///< x, y, width, height; origin top-left
};

/// How a Rasterizer works; none of it changes a single output bit (the
/// determinism tests render every combination and compare).
struct RasterizerOptions {
    /// 0 renders synchronously inside finish(); N > 0 starts N workers; a
    /// negative value uses std::thread::hardware_concurrency().
    int threads = -1;
    /// Tile edge in pixels: a multiple of 16 in [16, 256].
    int tileSize = TILE_SIZE;
    /// Soft budget of one frame's recorded work (set-up primitives, states, bin
    /// entries). When it is exceeded between primitives, what is binned is
    /// rendered and the memory reused ("flush and restart", as llvmpipe does).
    std::size_t arenaBytes = std::size_t{64} << 20;
    /// Triangle draws at least this large are transformed and set up on the
    /// worker threads (merged in submission order); smaller ones on the caller's.
    int parallelSetupMinTriangles = 2048;
    /// Fragment programs: each draw's SIMD chain (the best instruction set the
    /// CPU has: AVX-512, AVX2, SSE4 or portable, chosen at run time), else the
    /// scalar generic program. false runs the generic program for every draw
    /// (to measure the chains, and to test that they are bit-identical).
    bool fastFragmentPrograms = true;
};

/// Counters of the last frame (reset by beginFrame()).
struct FrameStats {
    std::uint64_t drawCalls = 0;
    std::uint64_t trianglesSubmitted = 0;
    std::uint64_t pointsSubmitted = 0;    ///< points assembled (Primitive::Points)
    std::uint64_t linesSubmitted = 0;     ///< line segments assembled (Lines, LineStrip, LineLoop)
    std::uint64_t pointsDrawn = 0;        ///< points that survived clipping and were binned
    std::uint64_t linesDrawn = 0;         ///< segments that survived clipping and were binned
    std::uint64_t trianglesClipped = 0;   ///< needed clipping
    std::uint64_t trianglesCulled = 0;    ///< back-face, zero-area or outside
    std::uint64_t trianglesDropped = 0;   ///< bad index or non-finite vertex
    std::uint64_t trianglesBinned = 0;
    std::uint64_t binEntries = 0;         ///< (triangle, tile) pairs; a point or line segment is two triangles
    std::uint64_t fragmentsShaded = 0;    ///< covered pixels that reached the fragment stage
    std::uint64_t fragmentsWritten = 0;   ///< passed every test
    std::uint64_t stateCommands = 0;      ///< SetState bin commands (a state reaches a tile once per change)
    std::uint64_t flushes = 0;            ///< times the scene exceeded arenaBytes and was rendered early
    std::uint64_t parallelDraws = 0;      ///< draws set up on the worker threads
};

/// One fragment program's share of the last frame (Rasterizer::programStats()).
struct ProgramStats {
    std::string instance;        ///< "generic" or the fast instance's name
    std::string stages;          ///< the stages it runs, in order, e.g. "interpolate depth depthwrite colorwrite:rgba8"
    std::uint64_t draws = 0;     ///< draws that selected it
    std::uint64_t fragments = 0; ///< fragments it shaded
};

class Rasterizer {
public:
    /// threads = 0 renders synchronously inside finish(); N > 0 starts N workers;
    /// a negative value uses std::thread::hardware_concurrency().
    explicit Rasterizer(int threads = -1);
    /// Expects a valid tile size (see RasterizerOptions); throws std::invalid_argument.
    explicit Rasterizer(const RasterizerOptions& options);
    ~Rasterizer();
    Rasterizer(const Rasterizer&) = delete;
    Rasterizer& operator=(const Rasterizer&) = delete;

    /// Starts a frame on `surfaces` (which must stay valid until finish()).
    /// Expects 1 ≤ width, height ≤ MAX_TARGET_SIZE and 1 or MAX_SAMPLES samples
    /// (throws std::invalid_argument).
    void beginFrame(const Surfaces& surfaces, const Viewport& viewport);
    void setViewport(const Viewport& viewport);
    void clear(const ClearParams& params);
    void draw(const DrawCommand& command);
    /// Renders everything recorded since beginFrame(); returns when the surfaces hold it.
    void finish();

    int threadCount() const noexcept;
    const FrameStats& stats() const noexcept;
    /// The fragment programs the last frame used (after finish()), in order of
    /// their first use ever; each draw's state picks one by its canonical key.
    std::vector<ProgramStats> programStats() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace tessera::rast
