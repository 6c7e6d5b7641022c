// TriangleTraversal: which pixels of one tile a triangle covers, found
// hierarchically — 16×16 blocks, then 4×4 blocks, then pixels — with trivial
// reject and trivial accept at each level (llvmpipe's lp_rast_tri_tmp.h scheme,
// RYG's "Optimizing the basic rasterizer"). Covered pixels are delivered as
// 4×4 blocks (or 2×2 quads) with a coverage mask to the caller's `shade`; a
// block every edge accepts is delivered without a single per-pixel edge test.
//
// Exactness: every decision is an exact integer comparison of the same edge
// values E = c + a·x + b·y the naive loop would compute, so the covered set is
// identical (FillRuleTest and the stability suite check it against a reference).
//
// Block classification. E is linear, so over the pixel centres of a block
// [x0, x0+S) × [y0, y0+S) it is largest at a corner:
//     max E = E(x0, y0) + max(0, a·(S−1)) + max(0, b·(S−1)),
//     min E = E(x0, y0) + min(0, a·(S−1)) + min(0, b·(S−1)).
// An edge rejects the block when max E + bias < 0 and accepts it when
// min E + bias ≥ 0 (bias is the fill-rule term of EdgeFunction.h). These are
// evaluated in int64: |E| < 2^49 (EdgeFunction.h) and |a|·S, |b|·S ≤ 2^40.
//
// int32 inside a 4×4 block — the proof. In a 4×4 block that an edge neither
// accepts nor rejects, E takes both signs at the block's corner centres (max ≥
// −bias ≥ 0 > min + bias − 1), so for every pixel p of the block
//     |E(p)| ≤ max E − min E = (|a| + |b|)·3.
// If (|a| + |b|)·3 + 1 < 2^31, every value of such an edge in the block —
// including its anchor E(x0, y0) and every step — fits in int32, and the
// per-pixel tests run in 32-bit arithmetic. SetupTriangle computes that
// condition once per triangle (edgesFitInt32): |a| + |b| = 256·(|dx| + |dy|)
// with dx, dy in fixed units, so it holds for every edge shorter (in L1 length)
// than 2^31 / (3·256) ≈ 2.8·10^6 fixed units ≈ 10900 pixels — everything but
// guard-band-sized triangles, which take the int64 path. Each tested value is
// formed as anchor + b·j + a·i with i, j ≤ 3, never stepping past the block, so
// no intermediate leaves that bound either.
#pragma once

#include "setup/TriangleSetup.h"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace tessera::rast {

/// True when the int32 proof above holds for all three edges.
inline bool edgesFitInt32(const EdgeFunction (&edge)[3]) noexcept {
    constexpr std::int64_t limit = (std::int64_t{1} << 31) - 2;
    for (const EdgeFunction& e : edge) {
        const std::int64_t span = (e.a < 0 ? -e.a : e.a) + (e.b < 0 ? -e.b : e.b);
        if (span > (limit - 1) / 3) return false;
    }
    return true;
}

namespace traversal {

enum : unsigned { REJECT = 0, PARTIAL = 1, ACCEPT = 2 };

inline unsigned classify(const EdgeFunction& e, int x0, int y0, int size) noexcept {
    const std::int64_t s = size - 1;
    const std::int64_t base = e.at(x0, y0) + e.bias;
    const std::int64_t da = e.a * s, db = e.b * s;
    const std::int64_t hi = base + std::max<std::int64_t>(0, da) + std::max<std::int64_t>(0, db);
    if (hi < 0) return REJECT;
    const std::int64_t lo = base + std::min<std::int64_t>(0, da) + std::min<std::int64_t>(0, db);
    return lo >= 0 ? ACCEPT : PARTIAL;
}

/// Mask of the 4×4 block at (x0, y0) restricted to rect r (bit 4·j + i:
/// pixel (x0 + i, y0 + j)).
inline unsigned rectMask4(const PixelRect& r, int x0, int y0) noexcept {
    unsigned row = 0;
    for (int i = 0; i < 4; ++i)
        if (x0 + i >= r.x0 && x0 + i <= r.x1) row |= 1u << i;
    unsigned m = 0;
    for (int j = 0; j < 4; ++j)
        if (y0 + j >= r.y0 && y0 + j <= r.y1) m |= row << (4 * j);
    return m;
}

/// Per-pixel tests in a partial 4×4 block at (x0, y0) for the edges in `edgeMask`
/// (bit i: edge i still undecided), in Int arithmetic (see the proof above).
/// Returns the covered pixels, bit 4·j + i for pixel (x0 + i, y0 + j).
template <class Int>
unsigned coverPartial4(const EdgeFunction (&edge)[3], unsigned edgeMask, int x0, int y0) noexcept {
    unsigned covered = 0xffffu;
    for (int k = 0; k < 3; ++k) {
        if (!(edgeMask & (1u << k))) continue;
        const EdgeFunction& e = edge[k];
        const Int a = static_cast<Int>(e.a), b = static_cast<Int>(e.b);
        const Int anchor = static_cast<Int>(e.at(x0, y0) + e.bias);
        unsigned bits = 0;
        for (int j = 0; j < 4; ++j) {
            const Int row = anchor + b * static_cast<Int>(j);
            for (int i = 0; i < 4; ++i)
                if (row + a * static_cast<Int>(i) >= 0) bits |= 1u << (4 * j + i);
        }
        covered &= bits;
    }
    return covered;
}

} // namespace traversal

/// The per-pixel tests of a partial 4×4 block (coverPartial4 in the arithmetic
/// the proof above allows); a SIMD caller may pass its own, which must give
/// the same bits.
struct ScalarCover {
    unsigned operator()(const EdgeFunction (&edge)[3], unsigned edgeMask, int x0, int y0, bool int32Edges) const noexcept {
        return int32Edges ? traversal::coverPartial4<std::int32_t>(edge, edgeMask, x0, y0)
                          : traversal::coverPartial4<std::int64_t>(edge, edgeMask, x0, y0);
    }
};

/// Visits the pixels of `r` (inside one tile, tile origin a multiple of 16)
/// covered by the triangle, one 4×4 block at a time: `shade(x0, y0, mask)` gets
/// each block with any coverage, x0 and y0 multiples of 4, bit 4·j + i of mask
/// for pixel (x0 + i, y0 + j) (covered and inside r). Blocks come in no
/// particular order; each at most once. `cover` tests the pixels of partial blocks.
template <class Shade, class Cover = ScalarCover>
void traverseTriangleBlocks(const EdgeFunction (&edge)[3], bool int32Edges, const PixelRect& r, Shade&& shade,
                            const Cover& cover = Cover{}) {
    using namespace traversal;
    if (r.empty()) return;
    const int bx0 = r.x0 & ~15, by0 = r.y0 & ~15;
    for (int by = by0; by <= r.y1; by += 16) {
        for (int bx = bx0; bx <= r.x1; bx += 16) {
            // 16×16 block: which edges still matter here?
            unsigned undecided = 0;
            bool rejected = false;
            for (int k = 0; k < 3 && !rejected; ++k) {
                const unsigned c = classify(edge[k], bx, by, 16);
                rejected = c == REJECT;
                if (c == PARTIAL) undecided |= 1u << k;
            }
            if (rejected) continue;
            // 4×4 blocks of the 16×16 block; a fully covered one needs no edge test at all.
            for (int sy = by; sy < by + 16 && sy <= r.y1; sy += 4) {
                if (sy + 3 < r.y0) continue;
                for (int sx = bx; sx < bx + 16 && sx <= r.x1; sx += 4) {
                    if (sx + 3 < r.x0) continue;
                    unsigned partial = 0;
                    bool out = false;
                    for (int k = 0; k < 3 && !out; ++k) {
                        if (!(undecided & (1u << k))) continue;
                        const unsigned c = classify(edge[k], sx, sy, 4);
                        out = c == REJECT;
                        if (c == PARTIAL) partial |= 1u << k;
                    }
                    if (out) continue;
                    unsigned mask = rectMask4(r, sx, sy);
                    if (partial) mask &= cover(edge, partial, sx, sy, int32Edges);
                    if (mask) shade(sx, sy, mask);
                }
            }
        }
    }
}

/// The same pixels as 2×2 quads: `shade(x, y, mask)` gets each quad with
/// coverage, bit p of mask for pixel p (0 top-left, 1 top-right, 2 bottom-left,
/// 3 bottom-right).
template <class Shade>
void traverseTriangle(const EdgeFunction (&edge)[3], bool int32Edges, const PixelRect& r, Shade&& shade) {
    traverseTriangleBlocks(edge, int32Edges, r, [&](int x0, int y0, unsigned block) {
        for (int qy = 0; qy < 4; qy += 2)
            for (int qx = 0; qx < 4; qx += 2) {
                const int shift = 4 * qy + qx;
                const unsigned m = ((block >> shift) & 0x3u) | (((block >> (shift + 4)) & 0x3u) << 2);
                if (m) shade(x0 + qx, y0 + qy, m);
            }
    });
}

} // namespace tessera::rast
