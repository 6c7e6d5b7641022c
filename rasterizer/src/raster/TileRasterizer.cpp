// Tile rendering (see TileRasterizer.h).
#include "raster/TileRasterizer.h"

#include "format/DepthStencil.h"

#include "raster/TriangleTraversal.h"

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
    // Depth quantized to the plane's format; stencil in D24S8's low byte or the
    // separate D32FS8 plane (format/DepthStencil.h).
    if (cmd.depth || cmd.stencil)
        clearDepthStencil(target, r.x0, r.y0, r.x1, r.y1, cmd.depth, cmd.depthValue, cmd.stencil, cmd.stencilValue);
}

void rasterizeTriangle(const SetupTriangle& tri, const DrawState& state, const PixelRect& tileRect,
                       const Surfaces& target, FragmentCounters& counters) noexcept {
    const PixelRect r = intersect(tri.bounds, tileRect);
    if (r.empty()) return;
    // Coverage comes from the hierarchical traversal (TriangleTraversal.h); the
    // fragment stage gets the exact int64 edge values of the quad's four pixels
    // as its barycentrics, so shading does not depend on how coverage was found.
    const EdgeFunction(&edge)[3] = tri.edge;
    traverseTriangle(edge, edgesFitInt32(edge), r, [&](int x, int y, unsigned mask) {
        std::int64_t e[4][3];
        for (int k = 0; k < 3; ++k) {
            const std::int64_t v = edge[k].at(x, y);
            e[0][k] = v;
            e[1][k] = v + edge[k].a;
            e[2][k] = v + edge[k].b;
            e[3][k] = v + edge[k].a + edge[k].b;
        }
        shadeQuadGeneric(tri, state, target, x, y, e, mask, counters);
    });
}

} // namespace

void renderTile(const Scene& scene, int tile, const Surfaces& target, FragmentCounters& counters) noexcept {
    const PixelRect tileRect = scene.tileRect(tile);
    const DrawState* state = nullptr; // set by the SetState that precedes any triangle
    for (const BinEntry& entry : scene.bin(tile)) {
        switch (entry.op) {
        case BinOp::SetState:
            state = static_cast<const DrawState*>(entry.data);
            break;
        case BinOp::Clear: {
            const ClearCommand& cmd = *static_cast<const ClearCommand*>(entry.data);
            const PixelRect r = intersect(cmd.rect, tileRect);
            if (!r.empty()) clearRect(cmd, r, target);
            break;
        }
        case BinOp::Triangle:
            rasterizeTriangle(*static_cast<const SetupTriangle*>(entry.data), *state, tileRect, target, counters);
            break;
        }
    }
}

} // namespace tessera::rast
