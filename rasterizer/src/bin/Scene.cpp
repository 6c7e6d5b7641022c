// Scene: bins (see Scene.h).
#include "bin/Scene.h"

#include <algorithm>

namespace tessera::rast {

void Scene::begin(int width, int height) {
    mArena.reset();
    mTextures.clear();
    mWidth = width;
    mHeight = height;
    mTilesX = (width + TILE_SIZE - 1) / TILE_SIZE;
    mTilesY = (height + TILE_SIZE - 1) / TILE_SIZE;
    mBins.resize(static_cast<std::size_t>(tileCount()));
    clearBins();
}

void Scene::clearBins() noexcept {
    for (std::vector<BinEntry>& b : mBins) b.clear();
}

PixelRect Scene::tileRect(int tile) const noexcept {
    const int tx = tile % mTilesX, ty = tile / mTilesX;
    return {tx * TILE_SIZE, ty * TILE_SIZE, std::min((tx + 1) * TILE_SIZE, mWidth) - 1,
            std::min((ty + 1) * TILE_SIZE, mHeight) - 1};
}

int Scene::binTriangle(const SetupTriangle* tri) {
    const PixelRect& r = tri->bounds;
    const int tx0 = r.x0 / TILE_SIZE, tx1 = r.x1 / TILE_SIZE;
    const int ty0 = r.y0 / TILE_SIZE, ty1 = r.y1 / TILE_SIZE;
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
            mBins[static_cast<std::size_t>(tile)].push_back({BinOp::Triangle, tri});
            ++entries;
        }
    }
    return entries;
}

int Scene::binClear(const ClearCommand* clear) {
    const PixelRect& r = clear->rect;
    if (r.empty()) return 0;
    int entries = 0;
    for (int ty = r.y0 / TILE_SIZE; ty <= r.y1 / TILE_SIZE; ++ty)
        for (int tx = r.x0 / TILE_SIZE; tx <= r.x1 / TILE_SIZE; ++tx) {
            mBins[static_cast<std::size_t>(ty * mTilesX + tx)].push_back({BinOp::Clear, clear});
            ++entries;
        }
    return entries;
}

} // namespace tessera::rast
