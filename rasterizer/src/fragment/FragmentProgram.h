// FragmentProgram: the code that scans one triangle over a tile and shades its
// pixels, chosen per draw by its FragmentKey (ProgramCache.h).
//
// A draw runs one of two programs: its key's SIMD chain (fragment/simd/Chain.h,
// the fast path: only the stages the state calls for, on 4×4 blocks in vector
// registers), or the generic program here, rasterizeWith<GenericSpec>, scalar,
// one 2×2 quad at a time, every decision read from the key at run time. The
// generic program is the reference: the chains do the same IEEE operations in
// the same order lane by lane (some stages call writeFragment below, or the
// same sampler and combiner functions, per lane), and
// tests/rasterizer/FragmentProgramTest.cpp checks them bit-identical to it on
// random states for every instruction set. It also serves the one state no
// chain does yet: per-sample coverage (rasterizeSamples).
//
// The Spec of rasterizeWith answers each of the key's questions ("is there a
// depth test?", "which colour format?"); GenericSpec from the key.
//
// Stages, in GLES 1.1 order (§3.7–§4.1): interpolation (perspective-correct
// varyings, screen-linear depth) → [per-pixel lighting] → texture sampling
// (2D or cube map, Sampler.h) and environment or GL_COMBINE per unit (TexEnv.h) → fog (Fog.h) → [scissor: already in the coverage mask]
// → multisample coverage operations → alpha test → stencil test → depth test
// and write → blending (Blend.h) → dithering and conversion to the colour
// format (format/ColorPixel.h) → logic op → colour write mask → store.
#pragma once

#include "fragment/FragmentKey.h"
#include "fragment/stages/Blend.h"
#include "fragment/stages/ColorConvert.h"
#include "fragment/stages/CompareFunc.h"
#include "fragment/stages/Fog.h"
#include "fragment/stages/TexEnv.h"
#include "fragment/simd/Block.h"
#include "format/ColorPixel.h"
#include "format/DepthStencil.h"
#include "raster/SamplePattern.h"
#include "raster/TriangleTraversal.h"
#include "setup/TriangleSetup.h"
#include "texture/Sampler.h"
#include "vertex/Lighting.h"

#include <rasterizer/Surface.h>

#include <cstdint>
#include <vector>

namespace tessera::rast {

/// Per-thread fragment counters, merged by the Rasterizer in finish(). Padded
/// to a cache line so workers never share one.
struct alignas(64) FragmentCounters {
    std::uint64_t shaded = 0;  ///< covered pixels entering the fragment stage
    std::uint64_t written = 0; ///< fragments that passed every test
    /// shaded per FragmentProgram::id; sized by the Rasterizer before tiles run
    std::vector<std::uint64_t> programShaded;
};

/// Scans `tri` over r (inside one tile) and shades the covered pixels.
using RasterizeFn = void (*)(const SetupTriangle& tri, const DrawState& ds, const PixelRect& r,
                             const Surfaces& target, FragmentCounters& counters);

struct FragmentProgram {
    FragmentKey key;
    RasterizeFn rasterize = nullptr;
    const char* instance = "generic"; ///< what runs it: "generic", or "simd:" and the instruction set
    int id = 0;                       ///< index in the ProgramCache, for per-program counters
    Chain chain;                      ///< the SIMD chain's stages (fragment/simd/Chain.h), if it runs one
};

/// The Spec of the generic path: every answer from the key.
struct GenericSpec {
    static ColorFormat format(const FragmentKey& k) noexcept { return static_cast<ColorFormat>(k.colorFormat); }
    static bool colorOut(const FragmentKey& k) noexcept { return k.hasColor(); }
    static bool color(const FragmentKey& k) noexcept { return k.color; }
    static bool smooth(const FragmentKey& k) noexcept { return k.smooth; }
    static bool perspective(const FragmentKey& k) noexcept { return k.perspective; }
    static bool textured(const FragmentKey& k, int u) noexcept { return k.textured(u); }
    static TexEnvMode envMode(const FragmentKey& k, int u) noexcept { return static_cast<TexEnvMode>(k.texEnv[u]); }
    static bool cube(const FragmentKey& k, int u) noexcept { return k.cube(u); }
    static bool qClip(const FragmentKey& k, int u) noexcept { return k.qClip(u); }
    static FogMode fog(const FragmentKey& k) noexcept { return static_cast<FogMode>(k.fog); }
    static FogSource fogSource(const FragmentKey& k) noexcept { return static_cast<FogSource>(k.fogSource); }
    static bool perPixelLighting(const FragmentKey& k) noexcept { return k.perPixelLighting; }
    static bool alphaTest(const FragmentKey& k) noexcept { return k.alphaTest(); }
    static bool stencil(const FragmentKey& k) noexcept { return k.stencil; }
    static bool depthTest(const FragmentKey& k) noexcept { return k.depthTest(); }
    static bool depthWrite(const FragmentKey& k) noexcept { return k.depthWrite; }
    static bool blend(const FragmentKey& k) noexcept { return k.blending(); }
    static bool dither(const FragmentKey& k) noexcept { return k.dither; }
    static bool logicOp(const FragmentKey& k) noexcept { return k.logic(); }
    static bool fullMask(const FragmentKey&) noexcept { return false; }
    static int samples(const FragmentKey& k) noexcept { return k.samples; }
    static bool sampleCoverage(const FragmentKey& k) noexcept { return k.sampleCoverage; }
    static bool alphaToCoverage(const FragmentKey& k) noexcept { return k.alphaToCoverage; }
    static bool alphaToOne(const FragmentKey& k) noexcept { return k.alphaToOne; }
    static bool coverageMask(const FragmentKey& k) noexcept { return k.coverageMask; }
};

/// The varyings of `tri` that are the same at its three vertices and are no
/// texture coordinate, as bits: they are v0 at every pixel, taken as they are
/// rather than interpolated. Inside the triangle the interpolation gives v0
/// anyway but for the sign of a zero (or a NaN where the weights overflow);
/// texture coordinates are left to it because λ reads them at helper pixels
/// outside the triangle too. Both the generic program and the SIMD chains
/// decide so, the chains skipping interpolation when every varying is constant.
inline std::uint32_t constantVaryings(const SetupTriangle& tri, const DrawState& ds) noexcept {
    const int nv = ds.varyingCount;
    const float* v0 = tri.varyings;
    const float* v1 = v0 + nv;
    const float* v2 = v1 + nv;
    std::uint32_t texture = 0;
    for (int u = 0; u < MAX_TEXTURE_UNITS; ++u)
        if (ds.texOffset[u] >= 0) texture |= (ds.textures[u]->isCube() ? 0xFu : 0x7u) << ds.texOffset[u];
    std::uint32_t constant = 0;
    for (int k = 0; k < nv; ++k)
        if (v0[k] == v1[k] && v0[k] == v2[k]) constant |= 1u << k;
    return constant & ~texture;
}

/// The per-sample part of one fragment at (px, py) in GLES 1.1 order: stencil
/// test, depth test and write, blending, dithering and conversion, logic op,
/// write mask and store, for each sample in `samples`; `c` is the fragment's
/// colour after alpha test. `e` (the pixel's three edge values) gives per-sample
/// depth with per-sample coverage; `pixelDepth` is the depth at the centre.
/// Returns whether any sample passed (the fragment counts as written). Shared
/// by shadeQuad and the SIMD chains' scalar stages (fragment/simd), so both
/// run the same statements.
template <class Spec>
inline bool writeFragment(const SetupTriangle& tri, const DrawState& ds, const Surfaces& target, int px, int py,
                          const std::int64_t e[3], double pixelDepth, unsigned samples, const float c[4]) noexcept {
    const FragmentKey& key = ds.key;
    const PipelineState& st = ds.state;
    const bool needDepth = Spec::stencil(key) || Spec::depthTest(key) || Spec::depthWrite(key);
    const ColorLayout layout = colorLayout(Spec::format(key));
    bool anyWritten = false;
    for (int smp = 0; smp < Spec::samples(key); ++smp) {
        if (!(samples & (1u << smp))) continue;
        // The sample's column in its plane's row (Surface.h) and its depth:
        // at the sample with per-sample coverage, else the pixel centre's.
        const int col = px * Spec::samples(key) + smp;
        double z = pixelDepth;
        if (needDepth && Spec::samples(key) > 1 && Spec::sampleCoverage(key)) {
            const double l0 = static_cast<double>(atSample(tri.edge[0], e[0], smp)) * tri.invArea2;
            const double l1 = static_cast<double>(atSample(tri.edge[1], e[1], smp)) * tri.invArea2;
            const double l2 = static_cast<double>(atSample(tri.edge[2], e[2], smp)) * tri.invArea2;
            z = l0 * tri.z[0] + l1 * tri.z[1] + l2 * tri.z[2] + tri.depthOffset;
        }

        // Stencil test (§4.1.5), then the depth test: the stencil value is
        // updated by the face's fail, depth-fail or depth-pass operation, with
        // the write mask. (ref & mask) func (stored & mask); a disabled or absent
        // depth test counts as passed.
        if (Spec::stencil(key)) {
            const int f = tri.backFacing ? 1 : 0;
            const StencilFaceState& face = tri.backFacing ? st.stencil.back : st.stencil.front;
            const std::uint8_t stored = loadStencil(target, col, py);
            const std::uint8_t valueMask = ds.stencilValueMask[f], ref = ds.stencilRef[f];
            StencilOp op = face.depthPass;
            bool pass = compare(face.func, static_cast<std::uint8_t>(ref & valueMask),
                                static_cast<std::uint8_t>(stored & valueMask));
            if (!pass) {
                op = face.fail;
            } else if (Spec::depthTest(key) &&
                       !depthTestWrite(target.depth, col, py, z, st.depthFunc, true, false)) {
                op = face.depthFail;
                pass = false;
            }
            if (op != StencilOp::Keep)
                storeStencil(target, col, py, applyStencilOp(op, stored, ref), ds.stencilWriteMask[f]);
            if (!pass) continue;
            // Passed both: write depth (M3G: even with the depth test off).
            if (Spec::depthWrite(key)) depthTestWrite(target.depth, col, py, z, st.depthFunc, false, true);
        } else if ((Spec::depthTest(key) || Spec::depthWrite(key)) &&
                   !depthTestWrite(target.depth, col, py, z, st.depthFunc, Spec::depthTest(key),
                                   Spec::depthWrite(key))) {
            // Depth test (§4.1.5). M3G's rule: depth is written when depthWrite is
            // set even if the test is disabled; without a depth plane neither
            // happens. The depth is clamped and quantized to the plane's format
            // first, so the compare is between stored values (format/DepthStencil.h).
            continue;
        }

        anyWritten = true;
        if (!Spec::colorOut(key)) continue;

        // Blending (§4.1.7) on the destination as the format reads it, then
        // conversion with or without dithering (§4.1.8, by pixel), the logic op
        // on the stored bits (§4.1.9, replacing blending), the write mask (§4.2.2).
        std::uint8_t* dst = target.color.pixels + static_cast<std::size_t>(py) * target.color.rowStride +
                            static_cast<std::size_t>(col) * static_cast<std::size_t>(layout.bytes);
        const bool readsDst = Spec::blend(key) || Spec::logicOp(key) || !Spec::fullMask(key);
        const std::uint32_t old = readsDst ? loadRaw(layout, dst) : 0u;
        const float threshold = ditherThreshold(Spec::dither(key), px, py);
        std::uint32_t value;
        if (Spec::blend(key)) {
            float s[4], d[4], out[4];
            for (int k = 0; k < 4; ++k) s[k] = saturate(c[k]);
            unpackColor(layout, old, d);
            applyBlend(st.blend, s, d, ds.blendColor, out);
            value = packColor(layout, out, threshold);
        } else {
            value = packColor(layout, c, threshold);
        }
        if (Spec::logicOp(key)) value = applyLogicOp(st.logicOp, value, old);
        storeRaw(layout, dst, Spec::fullMask(key) ? value : maskedStore(old, value, ds.colorWriteBits));
    }
    return anyWritten;
}

/// Shades quad (x, y)…(x+1, y+1). `e[p][i]` is the unbiased value of edge i at
/// pixel p (0 top-left, 1 top-right, 2 bottom-left, 3 bottom-right); bit p of
/// `mask` says pixel p is covered (and inside target and scissor); with
/// per-sample coverage, bit s of sampleMask[p] says its sample s is (else null).
template <class Spec>
inline void shadeQuad(const SetupTriangle& tri, const DrawState& ds, const Surfaces& target, int x, int y,
                      const std::int64_t e[4][3], unsigned mask, const std::uint8_t* sampleMask,
                      FragmentCounters& counters) noexcept {
    const FragmentKey& key = ds.key;
    const PipelineState& st = ds.state;
    const int nv = ds.varyingCount;
    constexpr int MAX_VARYINGS = 4 + 4 * MAX_TEXTURE_UNITS + 1 + 3 + 3; // colour, units, fog, eye, normal
    static_assert(MAX_VARYINGS <= 32);

    // --- Interpolation for all four pixels (helpers included) --------------------
    // Screen barycentrics λ_i = E_i / (2·area) are exact ratios of integers.
    // Depth is linear in screen space (§3.5.1); other attributes use
    // b_i = λ_i/w_i / Σ λ_j/w_j (perspective-correct, §3.5.1 eq. 3.7) unless
    // perspective correction is off.
    const bool needDepth = Spec::stencil(key) || Spec::depthTest(key) || Spec::depthWrite(key);
    double depth[4] = {};
    float var[4][MAX_VARYINGS];
    const std::uint32_t constant = Spec::color(key) ? constantVaryings(tri, ds) : 0u;
    for (int p = 0; p < 4; ++p) {
        const double l0 = static_cast<double>(e[p][0]) * tri.invArea2;
        const double l1 = static_cast<double>(e[p][1]) * tri.invArea2;
        const double l2 = static_cast<double>(e[p][2]) * tri.invArea2;
        if (needDepth) depth[p] = l0 * tri.z[0] + l1 * tri.z[1] + l2 * tri.z[2] + tri.depthOffset;
        if (!Spec::color(key) || nv == 0) continue;
        float b0 = static_cast<float>(l0), b1 = static_cast<float>(l1), b2 = static_cast<float>(l2);
        if (Spec::perspective(key)) {
            b0 *= tri.invW[0];
            b1 *= tri.invW[1];
            b2 *= tri.invW[2];
            const float inv = 1.0f / (b0 + b1 + b2);
            b0 *= inv;
            b1 *= inv;
            b2 *= inv;
        }
        // v0 + b1·(v1 − v0) + b2·(v2 − v0): the same value for b0 + b1 + b2 = 1,
        // but exact for an attribute that is constant over the triangle (the float
        // weights need not sum to exactly 1, and a constant fog distance exactly at
        // a LINEAR start == end step must not flicker across pixels).
        // Constant ones (but texture coordinates) are v0 itself (constantVaryings).
        const float* v0 = tri.varyings;
        const float* v1 = v0 + nv;
        const float* v2 = v1 + nv;
        for (int k = 0; k < nv; ++k)
            var[p][k] = (constant >> k) & 1u ? v0[k] : v0[k] + b1 * (v1[k] - v0[k]) + b2 * (v2[k] - v0[k]);
    }

    // --- Texture coordinates and λ per unit, from the quad's differences ---------
    // (§3.7.7: ρ from ∂(u, v)/∂x and ∂(u, v)/∂y; here the coarse differences
    // of the top-left pixel's row and column, as GPUs do.) A cube map's
    // (s, t, r) is the direction, not divided by q (computeCubeLod for λ).
    float texS[MAX_TEXTURE_UNITS][4], texT[MAX_TEXTURE_UNITS][4], texR[MAX_TEXTURE_UNITS][4], lod[MAX_TEXTURE_UNITS];
    bool behind[MAX_TEXTURE_UNITS][4] = {}; // projective clip: q ≤ 0 (TextureUnitState::projectiveClip)
    for (int u = 0; u < MAX_TEXTURE_UNITS; ++u) {
        if (!Spec::textured(key, u)) continue;
        const int off = ds.texOffset[u];
        if (Spec::cube(key, u)) {
            float dir[4][3];
            for (int p = 0; p < 4; ++p) {
                dir[p][0] = texS[u][p] = var[p][off];
                dir[p][1] = texT[u][p] = var[p][off + 1];
                dir[p][2] = texR[u][p] = var[p][off + 3];
            }
            lod[u] = computeCubeLod(*ds.textures[u], dir);
            continue;
        }
        for (int p = 0; p < 4; ++p) {
            const float q = var[p][off + 2];
            if (Spec::qClip(key, u)) behind[u][p] = !(q > 0.0f);
            const float iq = 1.0f / q;
            texS[u][p] = var[p][off] * iq;
            texT[u][p] = var[p][off + 1] * iq;
        }
        lod[u] = computeLod(*ds.textures[u], texS[u][1] - texS[u][0], texT[u][1] - texT[u][0],
                            texS[u][2] - texS[u][0], texT[u][2] - texT[u][0]);
    }

    std::uint64_t shaded = 0, written = 0;

    for (int p = 0; p < 4; ++p) {
        if (!(mask & (1u << p))) continue;
        ++shaded;
        const int px = x + (p & 1), py = y + (p >> 1);

        float c[4] = {};
        float primary[4] = {}; // GL_COMBINE's PRIMARY_COLOR: the colour entering texturing
        if (Spec::color(key)) {
            // Primary colour: interpolated, or the provoking vertex's (FLAT, §2.13.7).
            if (Spec::smooth(key)) {
                for (int k = 0; k < 4; ++k) c[k] = saturate(var[p][ds.colorOffset + k]);
            } else {
                for (int k = 0; k < 4; ++k) c[k] = tri.flatColor[k];
            }
            // Per-pixel lighting: the §2.12.1 equation at the interpolated eye
            // position with the renormalized interpolated normal (negated on a
            // two-sided back face); the interpolated colour is the unlit vertex
            // colour colour material reads.
            if (Spec::perPixelLighting(key)) {
                const float* eyeP = &var[p][ds.eyeOffset];
                float n[3] = {var[p][ds.normalOffset], var[p][ds.normalOffset + 1], var[p][ds.normalOffset + 2]};
                const float len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
                const float inv = len2 > 0.0f && std::isfinite(len2) ? 1.0f / std::sqrt(len2) : 0.0f;
                const float sign = tri.backFacing && st.twoSidedLighting ? -inv : inv;
                for (float& v : n) v *= sign;
                const float base[4] = {c[0], c[1], c[2], c[3]};
                lightPoint(*ds.lighting, eyeP, n, base, c);
            }
            // Texture environments, unit by unit (§3.7.12).
            for (int k = 0; k < 4; ++k) primary[k] = c[k];
            for (int u = 0; u < MAX_TEXTURE_UNITS; ++u) {
                if (!Spec::textured(key, u)) continue;
                const TextureUnitState& unit = st.textureUnits[static_cast<std::size_t>(u)];
                float texel[4];
                if (Spec::cube(key, u)) {
                    sampleCube(*ds.textures[u], unit, texS[u][p], texT[u][p], texR[u][p], lod[u], texel);
                } else if (Spec::qClip(key, u) && behind[u][p]) {
                    for (float& v : texel) v = 0.0f;
                } else {
                    sampleTexture(*ds.textures[u], unit, texS[u][p], texT[u][p], lod[u], texel);
                }
                if (Spec::envMode(key, u) == TexEnvMode::Combine) {
                    applyCombine(unit.combineRgb, unit.combineAlpha, ds.textures[u]->format(), texel, ds.envColor[u],
                                 primary, c);
                } else {
                    applyTexEnv(Spec::envMode(key, u), ds.textures[u]->format(), texel, ds.envColor[u], c);
                }
            }
            // Fog (§3.8).
            if (Spec::fog(key) != FogMode::None) {
                float f;
                if (Spec::fogSource(key) == FogSource::VertexFactor) {
                    f = saturate(var[p][ds.fogOffset]);
                } else {
                    const float z = Spec::fogSource(key) == FogSource::Radial
                                        ? radialDistance(var[p][ds.eyeOffset], var[p][ds.eyeOffset + 1],
                                                         var[p][ds.eyeOffset + 2])
                                        : std::fabs(var[p][ds.fogOffset]);
                    f = fogFactor(Spec::fog(key), z, ds.fogStart, ds.fogEnd, ds.fogDensity);
                }
                applyFog(f, ds.fogColor, c);
            }
        }

        // Multisample fragment operations (§4.1.3): the samples the fragment
        // covers, masked by alpha-to-coverage and the sample coverage value;
        // alpha-to-one after. One sample per pixel: sample 0 is the pixel.
        unsigned samples = 1u;
        if (Spec::samples(key) > 1) {
            samples = Spec::sampleCoverage(key) ? sampleMask[p] : firstSamples(MAX_SAMPLES);
            if (Spec::alphaToCoverage(key))
                samples &= firstSamples(static_cast<int>(saturate(c[3]) * static_cast<float>(MAX_SAMPLES) + 0.5f));
            if (Spec::coverageMask(key)) samples &= ds.sampleCoverageMask;
            if (!samples) continue;
            if (Spec::alphaToOne(key)) c[3] = 1.0f;
        }

        // Alpha test (§4.1.4): the reference is clamped and converted to 8 bits
        // (on every colour format), so compare 8-bit values.
        if (Spec::alphaTest(key) && !compare(st.alphaFunc, toUnorm8(c[3]), ds.alphaRef)) continue;

        if (writeFragment<Spec>(tri, ds, target, px, py, e[p], depth[p], samples, c)) ++written;
    }
    counters.shaded += shaded;
    counters.written += written;
}

/// Per-sample coverage (multisampled target, GL_MULTISAMPLE on): every 2×2
/// quad of r, aligned to even coordinates, with each pixel's mask of covered
/// samples (SamplePattern.h); a pixel is shaded when any sample is covered.
/// Plain rather than hierarchical: the multisampled path is the quality option.
template <class Spec>
void rasterizeSamples(const SetupTriangle& tri, const DrawState& ds, const PixelRect& r, const Surfaces& target,
                      FragmentCounters& counters) {
    const EdgeFunction(&edge)[3] = tri.edge;
    for (int y = r.y0 & ~1; y <= r.y1; y += 2)
        for (int x = r.x0 & ~1; x <= r.x1; x += 2) {
            std::int64_t e[4][3];
            std::uint8_t sampleMask[4] = {};
            unsigned mask = 0;
            for (int p = 0; p < 4; ++p) {
                const int px = x + (p & 1), py = y + (p >> 1);
                for (int k = 0; k < 3; ++k) e[p][k] = edge[k].at(px, py);
                if (px < r.x0 || px > r.x1 || py < r.y0 || py > r.y1) continue;
                for (int smp = 0; smp < MAX_SAMPLES; ++smp) {
                    bool in = true;
                    for (int k = 0; k < 3; ++k) in = in && edge[k].covers(atSample(edge[k], e[p][k], smp));
                    if (in) sampleMask[p] = static_cast<std::uint8_t>(sampleMask[p] | (1u << smp));
                }
                if (sampleMask[p]) mask |= 1u << p;
            }
            if (mask) shadeQuad<Spec>(tri, ds, target, x, y, e, mask, sampleMask, counters);
        }
}

/// The whole program: coverage by the hierarchical traversal
/// (TriangleTraversal.h), then shadeQuad<Spec> on each covered quad with the
/// exact int64 edge values of its four pixels as barycentrics, so shading does
/// not depend on how coverage was found.
template <class Spec>
void rasterizeWith(const SetupTriangle& tri, const DrawState& ds, const PixelRect& r, const Surfaces& target,
                   FragmentCounters& counters) {
    if (Spec::samples(ds.key) > 1 && Spec::sampleCoverage(ds.key)) {
        rasterizeSamples<Spec>(tri, ds, r, target, counters);
        return;
    }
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
        shadeQuad<Spec>(tri, ds, target, x, y, e, mask, nullptr, counters);
    });
}

} // namespace tessera::rast
