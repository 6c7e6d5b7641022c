// Scene: bins (see Scene.h).
#include "bin/Scene.h"

#include <algorithm>

namespace tessera::rast {

void Scene::begin(int width, int height, int tileSize, int workerArenas) {
    mTextures.clear();
    mWidth = width;
    mHeight = height;
    mTileSize = tileSize;
    mTilesX = (width + tileSize - 1) / tileSize;
    mTilesY = (height + tileSize - 1) / tileSize;
    mBins.resize(static_cast<std::size_t>(tileCount()));
    mTileState.resize(static_cast<std::size_t>(tileCount()));
    mWorkerArenas.resize(static_cast<std::size_t>(workerArenas));
    mStateCommands = 0;
    restart();
}

void Scene::clearBins() noexcept {
    for (std::vector<BinEntry>& b : mBins) b.clear();
    // A tile's state lives in its bin: an empty bin has none, so the next
    // triangle there must be preceded by a SetState again.
    std::fill(mTileState.begin(), mTileState.end(), nullptr);
    mBinBytes = 0;
}

void Scene::restart() noexcept {
    clearBins();
    mArena.reset();
    for (Arena& a : mWorkerArenas) a.reset();
}

std::size_t Scene::bytesUsed() const noexcept {
    std::size_t total = mArena.bytesUsed() + mBinBytes;
    for (const Arena& a : mWorkerArenas) total += a.bytesUsed();
    return total;
}

PixelRect Scene::tileRect(int tile) const noexcept {
    const int tx = tile % mTilesX, ty = tile / mTilesX;
    return {tx * mTileSize, ty * mTileSize, std::min((tx + 1) * mTileSize, mWidth) - 1,
            std::min((ty + 1) * mTileSize, mHeight) - 1};
}

int Scene::binTriangle(const SetupTriangle* tri) {
    const PixelRect& r = tri->bounds;
    const int tx0 = r.x0 / mTileSize, tx1 = r.x1 / mTileSize;
    const int ty0 = r.y0 / mTileSize, ty1 = r.y1 / mTileSize;
    const bool single = tx0 == tx1 && ty0 == ty1;
    int entries = 0;
    for (int ty = ty0; ty <= ty1; ++ty) {
        for (int tx = tx0; tx <= tx1; ++tx) {
            const int tile = ty * mTilesX + tx;
            if (!single) {
                // Reject tiles entirely outside one edge: the largest value of a
                // linear E over the tile's pixel centres is at one of its corners.
                const PixelRect t = intersect(tileRect(tile), r);
                bool outside = false;
                for (const EdgeFunction& e : tri->edge) {
                    const std::int64_t ex = std::max(e.a * t.x0, e.a * t.x1);
                    const std::int64_t ey = std::max(e.b * t.y0, e.b * t.y1);
                    if (!e.covers(e.c + ex + ey)) {
                        outside = true;
                        break;
                    }
                }
                if (outside) continue;
            }
            auto& bin = mBins[static_cast<std::size_t>(tile)];
            const DrawState*& last = mTileState[static_cast<std::size_t>(tile)];
            if (last != tri->draw) { // state only when it changes in this tile
                bin.push_back({BinOp::SetState, tri->draw});
                last = tri->draw;
                ++mStateCommands;
                mBinBytes += sizeof(BinEntry);
            }
            bin.push_back({BinOp::Triangle, tri});
            mBinBytes += sizeof(BinEntry);
            ++entries;
        }
    }
    return entries;
}

int Scene::binClear(const ClearCommand* clear) {
    const PixelRect& r = clear->rect;
    if (r.empty()) return 0;
    int entries = 0;
    for (int ty = r.y0 / mTileSize; ty <= r.y1 / mTileSize; ++ty)
        for (int tx = r.x0 / mTileSize; tx <= r.x1 / mTileSize; ++tx) {
            mBins[static_cast<std::size_t>(ty * mTilesX + tx)].push_back({BinOp::Clear, clear});
            mBinBytes += sizeof(BinEntry);
            ++entries;
        }
    return entries;
}

} // namespace tessera::rast
