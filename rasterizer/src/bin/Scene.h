// Scene: one frame's worth of recorded work — the frame arena and one command
// list (bin) per 64×64 tile. draw()/clear() append on the submitting thread;
// during finish() each worker reads the bins of the tiles it renders (read-only).
// Commands keep submission order inside every bin, which is what makes blending
// and the depth test exactly sequential per pixel. No pixels are touched here.
//
// | BinOp    | data                  | produced by            |
// |----------|-----------------------|------------------------|
// | Triangle | const SetupTriangle*  | Rasterizer::draw()     |
// | Clear    | const ClearCommand*   | Rasterizer::clear()    |
#pragma once

#include "bin/Arena.h"
#include "setup/TriangleSetup.h"

#include <rasterizer/Texture.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace tessera::rast {

enum class BinOp : std::uint8_t { Triangle, Clear };

/// glClear restricted to a rectangle (scissor ∩ target), with colour write mask.
struct ClearCommand {
    PixelRect rect;
    bool color = false;
    bool depth = false;
    bool colorMask[4] = {true, true, true, true};
    std::uint8_t colorValue[4] = {};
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
    /// Starts a frame for a width × height target: forgets every command and
    /// every allocation of the previous frame.
    void begin(int width, int height);
    /// Empties the bins (after finish() rendered them); allocations stay valid.
    void clearBins() noexcept;

    Arena& arena() noexcept { return mArena; }
    void keepAlive(const std::shared_ptr<const Texture>& texture) { mTextures.push_back(texture); }

    /// Appends the triangle to the bins of the tiles it may cover; returns the
    /// number of bins it went into (0: it touches no tile at all).
    int binTriangle(const SetupTriangle* tri);
    int binClear(const ClearCommand* clear);

    int tileCount() const noexcept { return mTilesX * mTilesY; }
    PixelRect tileRect(int tile) const noexcept;
    const std::vector<BinEntry>& bin(int tile) const noexcept { return mBins[static_cast<std::size_t>(tile)]; }

private:
    Arena mArena;
    std::vector<std::vector<BinEntry>> mBins; // capacity kept across frames
    std::vector<std::shared_ptr<const Texture>> mTextures;
    int mWidth = 0, mHeight = 0, mTilesX = 0, mTilesY = 0;
};

} // namespace tessera::rast
