// Block: the unit of work of the SIMD fragment chains (fragment/simd/Chain*.cpp).
//
// A chain shades one 4×4 block of pixels at a time: sixteen lanes, lane
// 4·j + i for pixel (x0 + i, y0 + j), so the block's four 2×2 quads are lanes
// {0, 1, 4, 5}, {2, 3, 6, 7}, {8, 9, 12, 13} and {10, 11, 14, 15}. Every value a
// stage produces for the next lives here in structure-of-arrays form (one
// 64-byte-aligned row of sixteen lanes per quantity), so each stage is a loop of
// whole vectors — one AVX-512 vector per row, two AVX2 or four SSE4 ones — with
// no gather or scatter between stages. The block stays in L1 for its whole trip
// down the chain.
//
// Why 4×4 and not a whole 8-pixel row (Skia's raster pipeline runs spans):
// texture LOD is per 2×2 quad and the triangle traversal (raster/
// TriangleTraversal.h) already classifies 4×4 blocks, so a block is the natural
// grain both above and below; and sixteen lanes fill AVX-512's float vectors.
#pragma once

#include "fragment/FragmentKey.h"

#include <rasterizer/Limits.h>

#include <cstdint>

namespace tessera::rast {

struct SetupTriangle;
struct DrawState;
struct Surfaces;

inline constexpr int BLOCK_LANES = 16;
/// Varyings a draw can carry: colour, (s, t, q, r) per unit, fog, eye, normal.
inline constexpr int MAX_BLOCK_VARYINGS = 4 + 4 * MAX_TEXTURE_UNITS + 1 + 3 + 3;

/// Lane of pixel p (0 top-left, 1 top-right, 2 bottom-left, 3 bottom-right) of quad q.
constexpr int quadLane(int q, int p) noexcept { return 8 * (q >> 1) + 2 * (q & 1) + 4 * (p >> 1) + (p & 1); }

struct alignas(64) Block {
    // --- Set by the traversal for each block ----------------------------------
    const SetupTriangle* tri = nullptr;
    const DrawState* ds = nullptr;
    const Surfaces* target = nullptr;
    int x0 = 0, y0 = 0;
    /// Lanes still alive: covered (inside target and scissor) and not yet
    /// rejected by a test. Bit l = lane l. Stages update it; an empty mask ends the chain.
    unsigned live = 0;
    std::uint64_t written = 0; ///< fragments of this block that passed every test

    // --- Lane rows ----------------------------------------------------------------
    alignas(64) std::int64_t edge[3][BLOCK_LANES];  ///< unbiased edge values E_i at each pixel
    alignas(64) double depth[BLOCK_LANES];          ///< window depth (screen-linear, unclamped)
    alignas(64) float bary[3][BLOCK_LANES];         ///< the weights varyings are interpolated with
    alignas(64) float var[MAX_BLOCK_VARYINGS][BLOCK_LANES];
    alignas(64) float color[4][BLOCK_LANES];        ///< the fragment colour, stage by stage
    alignas(64) float primary[4][BLOCK_LANES];      ///< GL_COMBINE's PRIMARY_COLOR
    alignas(64) float texS[MAX_TEXTURE_UNITS][BLOCK_LANES];
    alignas(64) float texT[MAX_TEXTURE_UNITS][BLOCK_LANES];
    alignas(64) float texR[MAX_TEXTURE_UNITS][BLOCK_LANES];
    alignas(64) float texel[4][BLOCK_LANES];        ///< the current unit's filtered texel
    alignas(64) std::int32_t cubeFace[BLOCK_LANES]; ///< the current cube-map unit's face per lane (cubeFaceCoord)
    alignas(64) float cubeS[BLOCK_LANES];           ///< and (s, t) on it
    alignas(64) float cubeT[BLOCK_LANES];
    float lod[MAX_TEXTURE_UNITS][4];                ///< λ per unit and quad
    // --- Per triangle (PrepareInterpolation, once per triangle and tile) --------
    std::uint32_t constant = 0;                     ///< constantVaryings: rows written once, not interpolated
    bool allConstant = true;                        ///< every varying constant: no weights needed
    float dv1[MAX_BLOCK_VARYINGS], dv2[MAX_BLOCK_VARYINGS]; ///< v1 − v0 and v2 − v0 per varying
    unsigned behind[MAX_TEXTURE_UNITS] = {};        ///< projective clip: lanes with q ≤ 0
};

/// One stage of a chain: works on the live lanes of `b`; `arg` is its
/// parameter (a texture unit). Returns false when no lane is left alive.
using StageFn = bool (*)(Block& b, int arg) noexcept;

struct StageCall {
    StageFn fn = nullptr;
    int arg = 0;
};

/// A FragmentKey's chain: the stages its state calls for, in pipeline order,
/// all compiled for one instruction set (the best the CPU has, picked once).
struct Chain {
    /// The longest chain, every stage on: depth ×2, interpolation, colour, lighting, primary,
    /// three per unit, fog, alpha test, stencil, count, colour write — 21.
    static constexpr int MAX_STAGES = 32;
    StageCall stages[MAX_STAGES];
    int count = 0;

    void add(StageFn fn, int arg = 0) noexcept { stages[count++] = {fn, arg}; }
};

} // namespace tessera::rast
