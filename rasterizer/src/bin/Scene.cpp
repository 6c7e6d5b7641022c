// Scene: bins (see Scene.h).
#include "bin/Scene.h"

#include "raster/SamplePattern.h"

#include <algorithm>
#include <cstdlib>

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
    mTileStateCommands.assign(static_cast<std::size_t>(tileCount()), 0);
    mWorkerArenas.resize(static_cast<std::size_t>(workerArenas));
    restart();
}

void Scene::clearBins() noexcept {
    for (std::vector<BinEntry>& b : mBins) b.clear();
    // A tile's state lives in its bin: an empty bin has none, so the next
    // triangle there must be preceded by a SetState again.
    std::fill(mTileState.begin(), mTileState.end(), nullptr);
}

void Scene::restart() noexcept {
    clearBins();
    mArena.reset();
    for (Arena& a : mWorkerArenas) a.reset();
}

std::uint64_t Scene::stateCommands() const noexcept {
    std::uint64_t n = 0;
    for (std::uint64_t c : mTileStateCommands) n += c;
    return n;
}

std::size_t Scene::bytesUsed() const noexcept {
    std::size_t total = mArena.bytesUsed();
    for (const auto& b : mBins) total += b.size() * sizeof(BinEntry);
    for (const Arena& a : mWorkerArenas) total += a.bytesUsed();
    return total;
}

PixelRect Scene::tileRect(int tile) const noexcept {
    const int tx = tile % mTilesX, ty = tile / mTilesX;
    return {tx * mTileSize, ty * mTileSize, std::min((tx + 1) * mTileSize, mWidth) - 1,
            std::min((ty + 1) * mTileSize, mHeight) - 1};
}

template <class F> int Scene::forEachTile(const SetupTriangle* tri, F&& f) const {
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
                // linear E over the tile's pixel centres is at one of its corners;
                // with per-sample coverage, samples reach MAX_SAMPLE_OFFSET further.
                const PixelRect t = intersect(tileRect(tile), r);
                const std::int64_t reach = tri->draw->sampleCoverage ? MAX_SAMPLE_OFFSET : 0;
                bool outside = false;
                for (const EdgeFunction& e : tri->edge) {
                    const std::int64_t ex = std::max(e.a * t.x0, e.a * t.x1);
                    const std::int64_t ey = std::max(e.b * t.y0, e.b * t.y1);
                    const std::int64_t slack = (std::abs(e.a) + std::abs(e.b)) / FIXED_ONE * reach;
                    if (!e.covers(e.c + ex + ey + slack)) {
                        outside = true;
                        break;
                    }
                }
                if (outside) continue;
            }
            f(tile);
            ++entries;
        }
    }
    return entries;
}

int Scene::tilesOf(const SetupTriangle* tri, std::vector<const SetupTriangle*>* perTile) const {
    return forEachTile(tri, [&](int tile) { perTile[tile].push_back(tri); });
}

void Scene::appendToTile(int tile, const SetupTriangle* tri) {
    auto& bin = mBins[static_cast<std::size_t>(tile)];
    const DrawState*& last = mTileState[static_cast<std::size_t>(tile)];
    if (last != tri->draw) { // state only when it changes in this tile
        bin.push_back({BinOp::SetState, tri->draw});
        last = tri->draw;
        ++mTileStateCommands[static_cast<std::size_t>(tile)];
    }
    bin.push_back({BinOp::Triangle, tri});
}

void Scene::appendToTile(int tile, const std::vector<const SetupTriangle*>& tris) {
    if (tris.empty()) return;
    // On locals, stored back once: neighbouring tiles' bins, last states and
    // counters sit side by side, and the workers merge neighbouring tiles.
    const auto t = static_cast<std::size_t>(tile);
    std::vector<BinEntry> bin = std::move(mBins[t]);
    const DrawState* last = mTileState[t];
    std::uint64_t states = 0;
    for (const SetupTriangle* tri : tris) {
        if (last != tri->draw) {
            bin.push_back({BinOp::SetState, tri->draw});
            last = tri->draw;
            ++states;
        }
        bin.push_back({BinOp::Triangle, tri});
    }
    mBins[t] = std::move(bin);
    mTileState[t] = last;
    mTileStateCommands[t] += states;
}

int Scene::binTriangle(const SetupTriangle* tri) {
    return forEachTile(tri, [&](int tile) { appendToTile(tile, tri); });
}

int Scene::binClear(const ClearCommand* clear) {
    const PixelRect& r = clear->rect;
    if (r.empty()) return 0;
    int entries = 0;
    for (int ty = r.y0 / mTileSize; ty <= r.y1 / mTileSize; ++ty)
        for (int tx = r.x0 / mTileSize; tx <= r.x1 / mTileSize; ++tx) {
            mBins[static_cast<std::size_t>(ty * mTilesX + tx)].push_back({BinOp::Clear, clear});
            ++entries;
        }
    return entries;
}

} // namespace tessera::rast
