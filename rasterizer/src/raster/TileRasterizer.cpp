// Tile rendering (see TileRasterizer.h).
#include "raster/TileRasterizer.h"

#include <algorithm>

namespace tessera::rast {

namespace {

void clearRect(const ClearCommand& cmd, const PixelRect& r, const Surfaces& target) noexcept {
    if (cmd.color && target.color.pixels) {
        for (int y = r.y0; y <= r.y1; ++y) {
            std::uint8_t* row = target.color.pixels + static_cast<std::size_t>(y) * target.color.rowStride;
            for (int x = r.x0; x <= r.x1; ++x)
                for (int c = 0; c < 4; ++c)
                    if (cmd.colorMask[c]) row[static_cast<std::size_t>(x) * 4 + static_cast<std::size_t>(c)] = cmd.colorValue[c];
        }
    }
    if (cmd.depth && target.depth.values) {
        for (int y = r.y0; y <= r.y1; ++y) {
            float* row = target.depth.values + static_cast<std::size_t>(y) * target.depth.rowStride;
            std::fill(row + r.x0, row + r.x1 + 1, cmd.depthValue);
        }
    }
}

void rasterizeTriangle(const SetupTriangle& tri, const PixelRect& tileRect, const Surfaces& target,
                       FragmentCounters& counters) noexcept {
    const PixelRect r = intersect(tri.bounds, tileRect);
    if (r.empty()) return;
    const EdgeFunction& e0 = tri.edge[0];
    const EdgeFunction& e1 = tri.edge[1];
    const EdgeFunction& e2 = tri.edge[2];

    // Quads start on even coordinates (tiles are 64-aligned, so a quad never
    // straddles two tiles); pixels of the quad outside r are masked out, which
    // also applies the scissor and the target's right/bottom edge.
    const int qx0 = r.x0 & ~1, qy0 = r.y0 & ~1;
    for (int y = qy0; y <= r.y1; y += 2) {
        // E at the quad origin, stepped along the row (exact integer steps).
        std::int64_t row0 = e0.at(qx0, y), row1 = e1.at(qx0, y), row2 = e2.at(qx0, y);
        const bool rowIn0 = y >= r.y0, rowIn1 = y + 1 <= r.y1;
        for (int x = qx0; x <= r.x1; x += 2, row0 += 2 * e0.a, row1 += 2 * e1.a, row2 += 2 * e2.a) {
            std::int64_t e[4][3];
            e[0][0] = row0;               e[0][1] = row1;               e[0][2] = row2;
            e[1][0] = row0 + e0.a;        e[1][1] = row1 + e1.a;        e[1][2] = row2 + e2.a;
            e[2][0] = row0 + e0.b;        e[2][1] = row1 + e1.b;        e[2][2] = row2 + e2.b;
            e[3][0] = row0 + e0.a + e0.b; e[3][1] = row1 + e1.a + e1.b; e[3][2] = row2 + e2.a + e2.b;
            const bool colIn0 = x >= r.x0, colIn1 = x + 1 <= r.x1;
            const bool inRect[4] = {rowIn0 && colIn0, rowIn0 && colIn1, rowIn1 && colIn0, rowIn1 && colIn1};
            unsigned mask = 0;
            for (int p = 0; p < 4; ++p)
                if (inRect[p] && e0.covers(e[p][0]) && e1.covers(e[p][1]) && e2.covers(e[p][2]))
                    mask |= 1u << p;
            if (mask) shadeQuadGeneric(tri, target, x, y, e, mask, counters);
        }
    }
}

} // namespace

void renderTile(const Scene& scene, int tile, const Surfaces& target, FragmentCounters& counters) noexcept {
    const PixelRect tileRect = scene.tileRect(tile);
    for (const BinEntry& entry : scene.bin(tile)) {
        switch (entry.op) {
        case BinOp::Clear: {
            const ClearCommand& cmd = *static_cast<const ClearCommand*>(entry.data);
            const PixelRect r = intersect(cmd.rect, tileRect);
            if (!r.empty()) clearRect(cmd, r, target);
            break;
        }
        case BinOp::Triangle:
            rasterizeTriangle(*static_cast<const SetupTriangle*>(entry.data), tileRect, target, counters);
            break;
        }
    }
}

} // namespace tessera::rast
