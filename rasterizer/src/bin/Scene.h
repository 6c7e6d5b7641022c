// Scene: one frame's worth of recorded work — the frame arenas and one command
// list (bin) per tile (tileSize × tileSize pixels, 64 by default). draw()/clear()
// append on the submitting thread; during finish() each worker reads the bins of
// the tiles it renders (read-only). Commands keep submission order inside every
// bin, which is what makes blending and the depth test exactly sequential per
// pixel. No pixels are touched here.
//
// | BinOp    | data                  | produced by                              |
// |----------|-----------------------|------------------------------------------|
// | SetState | const DrawState*      | binTriangle(), only when the tile's last |
// |          |                       | state differs (llvmpipe's scene state)   |
// | Triangle | const SetupTriangle*  | Rasterizer::draw() (also points, lines)  |
// | Clear    | const ClearCommand*   | Rasterizer::clear()                      |
//
// A tile's triangles are shaded with the state of the SetState before them, so
// a draw's state reaches a tile once however many of its triangles land there.
//
// Arenas: the main one (submitting thread) and one per worker, which parallel
// setup of large draws allocates from (one thread each, no locks).
#pragma once

#include "bin/Arena.h"
#include "setup/TriangleSetup.h"

#include <rasterizer/Texture.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace tessera::rast {

enum class BinOp : std::uint8_t { SetState, Triangle, Clear };

/// glClear restricted to a rectangle (scissor ∩ target), with colour write mask.
struct ClearCommand {
    PixelRect rect;
    bool color = false;
    bool depth = false;
    bool colorMask[4] = {true, true, true, true};
    float colorValue[4] = {};        ///< converted to the colour format per tile (TileRasterizer)
    bool dither = false;
    float depthValue = 1.0f;
    bool stencil = false;            ///< D24S8 low byte / D32FS8 stencil plane
    std::uint8_t stencilValue = 0;
};

struct BinEntry {
    BinOp op;
    const void* data;
};

class Scene {
public:
    /// Starts a frame for a width × height target in tiles of tileSize (a
    /// multiple of 16): forgets every command and allocation of the last frame.
    /// workerArenas: how many per-worker arenas parallel setup may use.
    void begin(int width, int height, int tileSize, int workerArenas);
    /// Empties the bins (after finish() rendered them); allocations stay valid.
    void clearBins() noexcept;
    /// After a flush: empties the bins and forgets every allocation (textures
    /// stay alive until the next begin()).
    void restart() noexcept;

    Arena& arena() noexcept { return mArena; }
    Arena& workerArena(int i) noexcept { return mWorkerArenas[static_cast<std::size_t>(i)]; }
    /// Bytes allocated since begin()/restart() in every arena, bins included.
    std::size_t bytesUsed() const noexcept;
    /// SetState commands emitted since begin() (a statistic).
    std::uint64_t stateCommands() const noexcept;
    void keepAlive(const std::shared_ptr<const Texture>& texture) { mTextures.push_back(texture); }

    /// Appends the triangle to the bins of the tiles it may cover; returns the
    /// number of bins it went into (0: it touches no tile at all).
    int binTriangle(const SetupTriangle* tri);

    // Binning in two halves, for parallel setup (Rasterizer::draw): any thread
    // may find a triangle's tiles (read-only), collecting it into perTile[tile]
    // (an array of tileCount() lists of its own); then each tile's lists are
    // appended in submission order, one thread per tile at a time.
    int tilesOf(const SetupTriangle* tri, std::vector<const SetupTriangle*>* perTile) const;
    void appendToTile(int tile, const SetupTriangle* tri);
    /// appendToTile for each of `tris`, in order.
    void appendToTile(int tile, const std::vector<const SetupTriangle*>& tris);
    int binClear(const ClearCommand* clear);

    int tileCount() const noexcept { return mTilesX * mTilesY; }
    int tileSize() const noexcept { return mTileSize; }
    PixelRect tileRect(int tile) const noexcept;
    const std::vector<BinEntry>& bin(int tile) const noexcept { return mBins[static_cast<std::size_t>(tile)]; }

private:
    template <class F> int forEachTile(const SetupTriangle* tri, F&& f) const;

    Arena mArena;
    std::vector<Arena> mWorkerArenas;
    std::vector<std::vector<BinEntry>> mBins; // capacity kept across frames
    std::vector<const DrawState*> mTileState;       // last SetState sent to each tile
    std::vector<std::uint64_t> mTileStateCommands;  // per tile, so tiles may bin in parallel
    int mTileSize = TILE_SIZE;
    std::vector<std::shared_ptr<const Texture>> mTextures;
    int mWidth = 0, mHeight = 0, mTilesX = 0, mTilesY = 0;
};

} // namespace tessera::rast
