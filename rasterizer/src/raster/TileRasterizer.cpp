// Tile rendering (see TileRasterizer.h).
#include "raster/TileRasterizer.h"

#include "format/ColorPixel.h"
#include "format/DepthStencil.h"

#include <algorithm>
#include <cstring>

namespace tessera::rast {

namespace {

constexpr bool ALL_CHANNELS[4] = {true, true, true, true};

/// `count` copies of the Bytes-byte `pattern` from p on: sixteen at a time, so
/// the copies are wide stores whatever p's alignment.
template <std::size_t Bytes>
void fillPattern(std::uint8_t* p, std::size_t count, const std::uint8_t* pattern) noexcept {
    std::uint8_t chunk[16 * Bytes];
    for (std::size_t i = 0; i < 16; ++i) std::memcpy(chunk + i * Bytes, pattern, Bytes);
    std::size_t i = 0;
    for (; i + 16 <= count; i += 16, p += sizeof chunk) std::memcpy(p, chunk, sizeof chunk);
    for (; i < count; ++i, p += Bytes) std::memcpy(p, pattern, Bytes);
}

/// Depth quantized to the plane's format; stencil in D24S8's low byte or the
/// separate D32FS8 plane (format/DepthStencil.h); the columns of all samples.
void clearDepthStencilOf(const ClearCommand& cmd, const PixelRect& r, const Surfaces& target) noexcept {
    const int n = target.samples;
    if (cmd.depth || cmd.stencil)
        clearDepthStencil(target, r.x0 * n, r.y0, r.x1 * n + n - 1, r.y1, cmd.depth, cmd.depthValue, cmd.stencil,
                          cmd.stencilValue);
}

void clearRect(const ClearCommand& cmd, const PixelRect& r, const Surfaces& target) noexcept {
    if (cmd.color && target.color.pixels) {
        // The clear colour converted to the format (format/ColorPixel.h); with
        // dithering per pixel, else once. Only the write mask's bits change.
        // Every sample of a pixel is cleared alike (samples sit side by side, Surface.h).
        const ColorLayout l = colorLayout(target.color.format);
        const std::uint32_t bits = writeBits(l, cmd.colorMask);
        const std::uint32_t flat = packColor(l, cmd.colorValue, ditherThreshold(false, 0, 0));
        const int n = target.samples;
        const auto bytes = static_cast<std::size_t>(l.bytes);
        if (!cmd.dither && bits == writeBits(l, ALL_CHANNELS)) {
            // Every channel, one value: the rows are a repeated pattern (its bytes as storeRaw writes them).
            std::uint8_t pattern[4];
            storeRaw(l, pattern, flat);
            const std::size_t count = static_cast<std::size_t>(r.x1 - r.x0 + 1) * static_cast<std::size_t>(n);
            for (int y = r.y0; y <= r.y1; ++y) {
                std::uint8_t* p = target.color.pixels + static_cast<std::size_t>(y) * target.color.rowStride +
                                  static_cast<std::size_t>(r.x0 * n) * bytes;
                switch (bytes) {
                case 4: fillPattern<4>(p, count, pattern); break;
                case 3: fillPattern<3>(p, count, pattern); break;
                case 2: fillPattern<2>(p, count, pattern); break;
                default: std::memset(p, pattern[0], count); break;
                }
            }
            clearDepthStencilOf(cmd, r, target);
            return;
        }
        for (int y = r.y0; y <= r.y1; ++y) {
            std::uint8_t* row = target.color.pixels + static_cast<std::size_t>(y) * target.color.rowStride;
            for (int x = r.x0; x <= r.x1; ++x) {
                const std::uint32_t v = cmd.dither ? packColor(l, cmd.colorValue, ditherThreshold(true, x, y)) : flat;
                for (int s = 0; s < n; ++s) {
                    std::uint8_t* p = row + static_cast<std::size_t>(x * n + s) * static_cast<std::size_t>(l.bytes);
                    storeRaw(l, p, maskedStore(loadRaw(l, p), v, bits));
                }
            }
        }
    }
    clearDepthStencilOf(cmd, r, target);
}

void rasterizeTriangle(const SetupTriangle& tri, const DrawState& state, const PixelRect& tileRect,
                       const Surfaces& target, FragmentCounters& counters) noexcept {
    const PixelRect r = intersect(tri.bounds, tileRect);
    if (r.empty()) return;
    const std::uint64_t before = counters.shaded;
    state.program->rasterize(tri, state, r, target, counters);
    counters.programShaded[static_cast<std::size_t>(state.program->id)] += counters.shaded - before;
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
