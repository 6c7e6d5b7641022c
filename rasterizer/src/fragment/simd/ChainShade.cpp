// The SIMD chains' shading stages (Block.h): interpolation, the primary
// colour, per-pixel lighting, texture coordinates and λ, sampling, the texture
// environments and GL_COMBINE, fog and the alpha test. Compiled once per
// instruction set by Highway (foreach_target.h re-includes this file for
// AVX-512, AVX2, SSE4 and the portable fallback); Chain.cpp picks the stages.
//
// Bit-identity with the generic program (FragmentProgram.h) is by construction:
// every stage performs, lane by lane, the same IEEE operations in the same
// order on the same values as shadeQuad does per pixel (the rasterizer is
// built with -ffp-contract=off, so neither side fuses a multiply and an add).
// Comparisons mirror the scalar code's NaN behaviour: a != b is !(a == b).
// Functions the scalar code calls are mirrored operation for operation
// (computeLod with lodLog2, fogFactor with fogExp, cubeFaceCoord, applyCombine);
// the one it calls that is not vectorized yet, the per-pixel lighting equation,
// runs on each live lane — "scalar lanes" — so that state runs the chain too
// (docs/performance.md lists what is vectorized).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "fragment/simd/ChainShade.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep

#include "fragment/simd/ChainStages-inl.h"

#include <hwy/highway.h>

#include <cfloat>

HWY_BEFORE_NAMESPACE();
namespace tessera::rast::HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

// --- Interpolation ------------------------------------------------------------
// λ_i = E_i / (2·area) in double; depth = Σ λ_i z_i + offset; the float weights
// b_i = λ_i (· 1/w_i, normalized, with perspective); var = v0 + b1·(v1 − v0) + b2·(v2 − v0).
// Depth comes first, alone, so that an early depth test can end a block
// before anything else is interpolated (Chain.cpp).

bool StageInterpolateDepth(Block& b, int) noexcept {
    const SetupTriangle& tri = *b.tri;
    const hn::ScalableTag<double> dd;
    const hn::Rebind<std::int64_t, decltype(dd)> di;
    const auto inv = hn::Set(dd, tri.invArea2);
    const auto z0 = hn::Set(dd, tri.z[0]), z1 = hn::Set(dd, tri.z[1]), z2 = hn::Set(dd, tri.z[2]);
    const auto off = hn::Set(dd, tri.depthOffset);
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(dd))) {
        const auto l0 = hn::Mul(hn::ConvertTo(dd, hn::Load(di, b.edge[0] + i)), inv);
        const auto l1 = hn::Mul(hn::ConvertTo(dd, hn::Load(di, b.edge[1] + i)), inv);
        const auto l2 = hn::Mul(hn::ConvertTo(dd, hn::Load(di, b.edge[2] + i)), inv);
        hn::Store(hn::Add(hn::Add(hn::Add(hn::Mul(l0, z0), hn::Mul(l1, z1)), hn::Mul(l2, z2)), off), dd, b.depth + i);
    }
    return true;
}

void PrepareInterpolation(Block& b) noexcept {
    const SetupTriangle& tri = *b.tri;
    const DrawState& ds = *b.ds;
    const int nv = ds.varyingCount;
    b.constant = 0;
    b.allConstant = true;
    if (nv == 0 || !ds.key.color) return;
    const hn::ScalableTag<float> df;
    const float* v0 = tri.varyings;
    const float* v1 = v0 + nv;
    const float* v2 = v1 + nv;
    b.constant = constantVaryings(tri, ds);
    for (int k = 0; k < nv; ++k) {
        b.dv1[k] = v1[k] - v0[k];
        b.dv2[k] = v2[k] - v0[k];
        if ((b.constant >> k) & 1u)
            for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(df)))
                hn::Store(hn::Set(df, v0[k]), df, b.var[k] + i);
    }
    b.allConstant = b.constant == (nv >= 32 ? ~0u : (1u << nv) - 1u);
}

bool StageInterpolate(Block& b, int) noexcept {
    if (b.allConstant) return true; // nothing varies (PrepareInterpolation wrote the rows): no weights needed
    const SetupTriangle& tri = *b.tri;
    const DrawState& ds = *b.ds;
    const int nv = ds.varyingCount;
    const std::uint32_t constant = b.constant;
    const float* v0 = tri.varyings;

    const hn::ScalableTag<double> dd;
    const hn::Rebind<std::int64_t, decltype(dd)> di;
    const hn::Rebind<float, decltype(dd)> dh;
    const auto inv = hn::Set(dd, tri.invArea2);
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(dd))) {
        hn::Store(hn::DemoteTo(dh, hn::Mul(hn::ConvertTo(dd, hn::Load(di, b.edge[0] + i)), inv)), dh, b.bary[0] + i);
        hn::Store(hn::DemoteTo(dh, hn::Mul(hn::ConvertTo(dd, hn::Load(di, b.edge[1] + i)), inv)), dh, b.bary[1] + i);
        hn::Store(hn::DemoteTo(dh, hn::Mul(hn::ConvertTo(dd, hn::Load(di, b.edge[2] + i)), inv)), dh, b.bary[2] + i);
    }

    const hn::ScalableTag<float> df;
    const auto one = hn::Set(df, 1.0f);
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(df))) {
        auto b0 = hn::Load(df, b.bary[0] + i), b1 = hn::Load(df, b.bary[1] + i), b2 = hn::Load(df, b.bary[2] + i);
        if (ds.key.perspective) {
            b0 = hn::Mul(b0, hn::Set(df, tri.invW[0]));
            b1 = hn::Mul(b1, hn::Set(df, tri.invW[1]));
            b2 = hn::Mul(b2, hn::Set(df, tri.invW[2]));
            const auto r = hn::Div(one, hn::Add(hn::Add(b0, b1), b2));
            b1 = hn::Mul(b1, r);
            b2 = hn::Mul(b2, r);
        }
        for (int k = 0; k < nv; ++k)
            if (!((constant >> k) & 1u))
                hn::Store(hn::Add(hn::Add(hn::Set(df, v0[k]), hn::Mul(b1, hn::Set(df, b.dv1[k]))),
                                  hn::Mul(b2, hn::Set(df, b.dv2[k]))),
                          df, b.var[k] + i);
    }
    return true;
}

// --- The primary colour -----------------------------------------------------------
bool StageColorSmooth(Block& b, int) noexcept {
    const hn::ScalableTag<float> df;
    const int off = b.ds->colorOffset;
    for (int k = 0; k < 4; ++k)
        for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(df)))
            hn::Store(Saturate(df, hn::Load(df, b.var[off + k] + i)), df, b.color[k] + i);
    return true;
}

bool StageColorFlat(Block& b, int) noexcept {
    const hn::ScalableTag<float> df;
    for (int k = 0; k < 4; ++k)
        for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(df)))
            hn::Store(hn::Set(df, b.tri->flatColor[k]), df, b.color[k] + i);
    return true;
}

/// Per-pixel lighting, scalar lanes: the lighting equation of vertex/Lighting.h
/// at each live lane's eye position and renormalized normal.
bool StageLighting(Block& b, int) noexcept {
    const DrawState& ds = *b.ds;
    const bool negateBack = b.tri->backFacing && ds.state.twoSidedLighting;
    for (unsigned m = b.live; m; m &= m - 1) {
        const int l = std::countr_zero(m);
        const float eyeP[3] = {b.var[ds.eyeOffset][l], b.var[ds.eyeOffset + 1][l], b.var[ds.eyeOffset + 2][l]};
        float n[3] = {b.var[ds.normalOffset][l], b.var[ds.normalOffset + 1][l], b.var[ds.normalOffset + 2][l]};
        const float len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
        const float inv = len2 > 0.0f && std::isfinite(len2) ? 1.0f / std::sqrt(len2) : 0.0f;
        const float sign = negateBack ? -inv : inv;
        for (float& v : n) v *= sign;
        const float base[4] = {b.color[0][l], b.color[1][l], b.color[2][l], b.color[3][l]};
        float c[4];
        lightPoint(*ds.lighting, eyeP, n, base, c);
        for (int k = 0; k < 4; ++k) b.color[k][l] = c[k];
    }
    return true;
}

bool StagePrimary(Block& b, int) noexcept {
    const hn::ScalableTag<float> df;
    for (int k = 0; k < 4; ++k)
        for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(df)))
            hn::Store(hn::Load(df, b.color[k] + i), df, b.primary[k] + i);
    return true;
}

// --- Texture coordinates and λ ---------------------------------------------------------
/// Whether λ can change a texel of this unit: not when the minification and
/// magnification filters are one and the same non-mipmap filter (sampleChain
/// reads λ only to choose between them then). The quads' λ is set to 0 instead.
inline bool lodMatters(Block& b, const TextureUnitState& unit, int u) noexcept {
    const bool mipmap = unit.minFilter != TexFilter::Nearest && unit.minFilter != TexFilter::Linear;
    if (mipmap || unit.minFilter != unit.magFilter) return true;
    for (float& l : b.lod[u]) l = 0.0f;
    return false;
}

/// computeLod (Sampler.cpp) of the block's four quads at once, from the
/// coarse differences of (s, t): ρ in float, λ = lodLog2(ρ) in double, the
/// same operations in the same order, then NaN → 0 and the clamp to ±1000.
void QuadLods(const Texture& tex, const float* s, const float* t, float lod[4]) noexcept {
    const hn::CappedTag<double, 4> dd;
    const hn::Rebind<float, decltype(dd)> df;
    const hn::Rebind<std::int32_t, decltype(dd)> di;
    const hn::Rebind<std::uint32_t, decltype(dd)> du;
    alignas(32) float dsdx[4], dtdx[4], dsdy[4], dtdy[4];
    for (int q = 0; q < 4; ++q) {
        const int l0 = quadLane(q, 0), l1 = quadLane(q, 1), l2 = quadLane(q, 2);
        dsdx[q] = s[l1] - s[l0];
        dtdx[q] = t[l1] - t[l0];
        dsdy[q] = s[l2] - s[l0];
        dtdy[q] = t[l2] - t[l0];
    }
    const MipLevel& base = tex.level(0);
    const auto w = hn::Set(df, static_cast<float>(base.width)), h = hn::Set(df, static_cast<float>(base.height));
    for (int q = 0; q < 4; q += static_cast<int>(hn::Lanes(dd))) {
        const auto dudx = hn::Mul(hn::Load(df, dsdx + q), w), dvdx = hn::Mul(hn::Load(df, dtdx + q), h);
        const auto dudy = hn::Mul(hn::Load(df, dsdy + q), w), dvdy = hn::Mul(hn::Load(df, dtdy + q), h);
        const auto a = hn::Sqrt(hn::Add(hn::Mul(dudx, dudx), hn::Mul(dvdx, dvdx)));
        const auto c = hn::Sqrt(hn::Add(hn::Mul(dudy, dudy), hn::Mul(dvdy, dvdy)));
        const auto rho = hn::IfThenElse(hn::Lt(a, c), c, a); // std::max(a, c)
        // lodLog2: exponent and mantissa m ∈ [1, 2), folded into [√½, √2).
        const auto bits = hn::BitCast(du, rho);
        auto e = hn::Sub(hn::BitCast(di, hn::ShiftRight<23>(bits)), hn::Set(di, 127));
        const auto mf = hn::BitCast(df, hn::Or(hn::And(bits, hn::Set(du, 0x7FFFFFu)), hn::Set(du, 0x3F800000u)));
        // (double) m > √2 exactly when m is above the float below √2, and halving a float m is exact.
        const auto fold = hn::Gt(mf, hn::Set(df, 1.41421353816986083984375f));
        const auto m = hn::PromoteTo(dd, hn::IfThenElse(fold, hn::Mul(mf, hn::Set(df, 0.5f)), mf));
        e = hn::IfThenElse(hn::RebindMask(di, fold), hn::Add(e, hn::Set(di, 1)), e);
        const auto one = hn::Set(dd, 1.0);
        const auto x = hn::Div(hn::Sub(m, one), hn::Add(m, one)), x2 = hn::Mul(x, x);
        auto series = hn::Add(hn::Mul(x2, hn::Set(dd, 1.0 / 11.0)), hn::Set(dd, 1.0 / 9.0));
        series = hn::Add(hn::Mul(series, x2), hn::Set(dd, 1.0 / 7.0));
        series = hn::Add(hn::Mul(series, x2), hn::Set(dd, 1.0 / 5.0));
        series = hn::Add(hn::Mul(series, x2), hn::Set(dd, 1.0 / 3.0));
        series = hn::Add(hn::Mul(series, x2), one);
        const auto log2 = hn::Add(hn::PromoteTo(dd, e), hn::Mul(hn::Mul(x, series), hn::Set(dd, 2.8853900817779268)));
        auto lambda = hn::DemoteTo(df, log2);
        // The special values, and computeLod's NaN → 0 and clamp to [−1000, 1000]:
        // ρ < FLT_MIN (0 included) gives −∞, then −1000; ρ > FLT_MAX ∞, then 1000.
        const auto lo = hn::Set(df, -1000.0f), hi = hn::Set(df, 1000.0f);
        lambda = hn::IfThenElse(hn::Lt(lambda, lo), lo, hn::IfThenElse(hn::Lt(hi, lambda), hi, lambda));
        lambda = hn::IfThenElse(hn::Gt(rho, hn::Set(df, FLT_MAX)), hi, lambda);
        lambda = hn::IfThenElse(hn::Not(hn::Ge(rho, hn::Set(df, FLT_MIN))), lo, lambda);
        lambda = hn::IfThenElseZero(hn::Eq(rho, rho), lambda);
        hn::StoreU(lambda, df, lod + q);
    }
}

/// 2D unit u: (s/q, t/q), the projective clip, λ per quad from its coarse differences.
bool StageTexCoord2D(Block& b, int u) noexcept {
    const DrawState& ds = *b.ds;
    const int off = ds.texOffset[u];
    const hn::ScalableTag<float> df;
    const auto one = hn::Set(df, 1.0f);
    const bool qClip = ds.key.qClip(u);
    unsigned behind = 0;
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(df))) {
        const auto q = hn::Load(df, b.var[off + 2] + i);
        if (qClip) behind |= MaskBits(df, hn::Not(hn::Gt(q, hn::Zero(df))), i);
        const auto iq = hn::Div(one, q);
        hn::Store(hn::Mul(hn::Load(df, b.var[off] + i), iq), df, b.texS[u] + i);
        hn::Store(hn::Mul(hn::Load(df, b.var[off + 1] + i), iq), df, b.texT[u] + i);
    }
    b.behind[u] = behind;
    if (!lodMatters(b, ds.state.textureUnits[static_cast<std::size_t>(u)], u)) return true;
    QuadLods(*ds.textures[u], b.texS[u], b.texT[u], b.lod[u]);
    return true;
}

/// projectOnFace of Sampler.cpp on vectors: (s, t) of direction r on each
/// lane's `face` (0 … 5); |ma| = 0 or not finite, or a non-finite result, gives ½.
template <class DF, class VI, class V>
HWY_INLINE void ProjectOnFace(DF df, VI face, V rx, V ry, V rz, V& s, V& t) {
    const hn::RebindToSigned<DF> di;
    auto is = [&](int f) { return hn::RebindMask(df, hn::Eq(face, hn::Set(di, f))); };
    const auto x = hn::Or(is(0), is(1)), y = hn::Or(is(2), is(3));
    // +X (−rz, −ry, rx), −X (rz, −ry, rx), +Y (rx, rz, ry), −Y (rx, −rz, ry), +Z (rx, −ry, rz), −Z (−rx, −ry, rz)
    const auto sc = hn::IfThenElse(is(0), hn::Neg(rz),
                    hn::IfThenElse(is(1), rz, hn::IfThenElse(is(5), hn::Neg(rx), rx)));
    const auto tc = hn::IfThenElse(is(2), rz, hn::IfThenElse(is(3), hn::Neg(rz), hn::Neg(ry)));
    const auto ma = hn::IfThenElse(x, rx, hn::IfThenElse(y, ry, rz));
    const auto m = hn::Abs(ma);
    const auto half = hn::Set(df, 0.5f), one = hn::Set(df, 1.0f), big = hn::Set(df, FLT_MAX);
    const auto valid = hn::And(hn::Gt(m, hn::Zero(df)), hn::Le(m, big)); // m > 0 and finite
    const auto sv = hn::Mul(half, hn::Add(hn::Div(sc, m), one));
    const auto tv = hn::Mul(half, hn::Add(hn::Div(tc, m), one));
    s = hn::IfThenElse(hn::And(valid, hn::Le(hn::Abs(sv), big)), sv, half); // |NaN| ≤ max is false too
    t = hn::IfThenElse(hn::And(valid, hn::Le(hn::Abs(tv), big)), tv, half);
}

/// cubeFaceCoord of Sampler.cpp for the sixteen lanes of unit u: the face of
/// the largest magnitude (ties prefer x, then y; any NaN: +X), and (s, t) on it.
void CubeFaces(Block& b, int u) noexcept {
    const hn::ScalableTag<float> df;
    const hn::RebindToSigned<decltype(df)> di;
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(df))) {
        const auto rx = hn::Load(df, b.texS[u] + i), ry = hn::Load(df, b.texT[u] + i), rz = hn::Load(df, b.texR[u] + i);
        const auto ax = hn::Abs(rx), ay = hn::Abs(ry), az = hn::Abs(rz);
        const auto zero = hn::Zero(df);
        const auto nan = hn::Not(hn::And(hn::And(hn::Ge(ax, zero), hn::Ge(ay, zero)), hn::Ge(az, zero)));
        const auto xMajor = hn::Or(hn::And(hn::Ge(ax, ay), hn::Ge(ax, az)), nan);
        const auto yMajor = hn::AndNot(xMajor, hn::Ge(ay, az));
        const auto neg = [&](auto v) { return hn::RebindMask(di, hn::Lt(v, zero)); };
        const auto one = hn::Set(di, 1);
        const auto xFace = hn::IfThenElseZero(hn::AndNot(hn::RebindMask(di, nan), neg(rx)), one);
        const auto yFace = hn::Add(hn::Set(di, 2), hn::IfThenElseZero(neg(ry), one));
        const auto zFace = hn::Add(hn::Set(di, 4), hn::IfThenElseZero(neg(rz), one));
        const auto face = hn::IfThenElse(hn::RebindMask(di, xMajor), xFace,
                                         hn::IfThenElse(hn::RebindMask(di, yMajor), yFace, zFace));
        hn::Vec<decltype(df)> s, t;
        ProjectOnFace(df, face, rx, ry, rz, s, t);
        hn::Store(face, di, b.cubeFace + i);
        hn::Store(s, df, b.cubeS + i);
        hn::Store(t, df, b.cubeT + i);
    }
}

/// Cube-map unit u: the direction (s, t, r) as interpolated, each lane's face
/// and (s, t) on it (CubeFaces), and λ per quad as computeCubeLod takes it:
/// the quad's directions projected on its first pixel's face, then QuadLods.
bool StageTexCoordCube(Block& b, int u) noexcept {
    const DrawState& ds = *b.ds;
    const int off = ds.texOffset[u];
    const hn::ScalableTag<float> df;
    const hn::RebindToSigned<decltype(df)> di;
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(df))) {
        hn::Store(hn::Load(df, b.var[off] + i), df, b.texS[u] + i);
        hn::Store(hn::Load(df, b.var[off + 1] + i), df, b.texT[u] + i);
        hn::Store(hn::Load(df, b.var[off + 3] + i), df, b.texR[u] + i);
    }
    CubeFaces(b, u);
    if (!lodMatters(b, ds.state.textureUnits[static_cast<std::size_t>(u)], u)) return true;
    alignas(64) std::int32_t quadFace[BLOCK_LANES];
    for (int l = 0; l < BLOCK_LANES; ++l) quadFace[l] = b.cubeFace[quadLane(laneQuad(l), 0)];
    alignas(64) float s[BLOCK_LANES], t[BLOCK_LANES];
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(df))) {
        hn::Vec<decltype(df)> sv, tv;
        ProjectOnFace(df, hn::Load(di, quadFace + i), hn::Load(df, b.texS[u] + i), hn::Load(df, b.texT[u] + i),
                      hn::Load(df, b.texR[u] + i), sv, tv);
        hn::Store(sv, df, s + i);
        hn::Store(tv, df, t + i);
    }
    QuadLods(*ds.textures[u], s, t, b.lod[u]);
    return true;
}

// --- Sampling ------------------------------------------------------------------------------
/// Cube maps: SampleTextureCube (ChainSample.cpp).
bool StageSampleCube(Block& b, int u) noexcept {
    SampleTextureCube(b, u);
    return true;
}

/// 2D textures: SampleTexture2D (ChainSample.cpp) on the block's lanes, then
/// the projective clip's zero texels.
bool StageSample2D(Block& b, int u) noexcept {
    SampleTexture2D(b, u);
    if (const unsigned behind = b.behind[u] & b.live)
        for (unsigned m = behind; m; m &= m - 1)
            for (int k = 0; k < 4; ++k) b.texel[k][std::countr_zero(m)] = 0.0f;
    return true;
}

// --- Texture environments (TexEnv.h) ------------------------------------------------------
bool StageTexEnv(Block& b, int u) noexcept {
    const DrawState& ds = *b.ds;
    const auto mode = static_cast<TexEnvMode>(ds.key.texEnv[u]);
    const TextureFormat fmt = ds.textures[u]->format();
    const bool hasColor = fmt != TextureFormat::Alpha;
    const bool hasAlpha = fmt == TextureFormat::Alpha || fmt == TextureFormat::LuminanceAlpha || fmt == TextureFormat::RGBA;
    const hn::ScalableTag<float> df;
    const auto one = hn::Set(df, 1.0f);
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(df))) {
        auto c0 = hn::Load(df, b.color[0] + i), c1 = hn::Load(df, b.color[1] + i), c2 = hn::Load(df, b.color[2] + i),
             c3 = hn::Load(df, b.color[3] + i);
        const auto t0 = hn::Load(df, b.texel[0] + i), t1 = hn::Load(df, b.texel[1] + i),
                   t2 = hn::Load(df, b.texel[2] + i), t3 = hn::Load(df, b.texel[3] + i);
        switch (mode) {
        case TexEnvMode::Replace:
            if (hasColor) c0 = t0, c1 = t1, c2 = t2;
            if (hasAlpha) c3 = t3;
            break;
        case TexEnvMode::Modulate:
            if (hasColor) c0 = hn::Mul(c0, t0), c1 = hn::Mul(c1, t1), c2 = hn::Mul(c2, t2);
            if (hasAlpha) c3 = hn::Mul(c3, t3);
            break;
        case TexEnvMode::Decal:
            if (fmt == TextureFormat::RGB) {
                c0 = t0, c1 = t1, c2 = t2;
            } else if (fmt == TextureFormat::RGBA) {
                const auto ia = hn::Sub(one, t3);
                c0 = hn::Add(hn::Mul(c0, ia), hn::Mul(t0, t3));
                c1 = hn::Add(hn::Mul(c1, ia), hn::Mul(t1, t3));
                c2 = hn::Add(hn::Mul(c2, ia), hn::Mul(t2, t3));
            }
            break;
        case TexEnvMode::Blend:
            if (hasColor) {
                c0 = hn::Add(hn::Mul(c0, hn::Sub(one, t0)), hn::Mul(hn::Set(df, ds.envColor[u][0]), t0));
                c1 = hn::Add(hn::Mul(c1, hn::Sub(one, t1)), hn::Mul(hn::Set(df, ds.envColor[u][1]), t1));
                c2 = hn::Add(hn::Mul(c2, hn::Sub(one, t2)), hn::Mul(hn::Set(df, ds.envColor[u][2]), t2));
            }
            if (hasAlpha) c3 = hn::Mul(c3, t3);
            break;
        case TexEnvMode::Add:
            if (hasColor) {
                // v < 1 ? v : 1 — a NaN sum becomes 1, as in applyTexEnv.
                const auto s0 = hn::Add(c0, t0), s1 = hn::Add(c1, t1), s2 = hn::Add(c2, t2);
                c0 = hn::IfThenElse(hn::Lt(s0, one), s0, one);
                c1 = hn::IfThenElse(hn::Lt(s1, one), s1, one);
                c2 = hn::IfThenElse(hn::Lt(s2, one), s2, one);
            }
            if (hasAlpha) c3 = hn::Mul(c3, t3);
            break;
        case TexEnvMode::Combine:
            break;
        }
        hn::Store(c0, df, b.color[0] + i);
        hn::Store(c1, df, b.color[1] + i);
        hn::Store(c2, df, b.color[2] + i);
        hn::Store(c3, df, b.color[3] + i);
    }
    return true;
}

/// GL_COMBINE (applyCombine of TexEnv.h) on vectors: the texture source in
/// its base format's components, each argument its source read by its
/// operand, the function, × scale, clamped; DOT3_RGBA puts the dot product in
/// alpha too; in the alpha combiner DOT3 acts as REPLACE and colour operands
/// read as alpha ones.
bool StageCombine(Block& b, int u) noexcept {
    const DrawState& ds = *b.ds;
    const TextureUnitState& unit = ds.state.textureUnits[static_cast<std::size_t>(u)];
    const TexCombine& rgb = unit.combineRgb;
    const TexCombine& alpha = unit.combineAlpha;
    const TextureFormat fmt = ds.textures[u]->format();
    const hn::ScalableTag<float> df;
    using VF = hn::Vec<decltype(df)>;
    const auto one = hn::Set(df, 1.0f), half = hn::Set(df, 0.5f);
    const float* env = ds.envColor[u];
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(df))) {
        VF ts[4], prev[4], primary[4], constant[4];
        for (int k = 0; k < 4; ++k) {
            ts[k] = hn::Load(df, b.texel[k] + i);
            prev[k] = hn::Load(df, b.color[k] + i);
            primary[k] = hn::Load(df, b.primary[k] + i);
            constant[k] = hn::Set(df, env[k]);
        }
        if (fmt == TextureFormat::Alpha) ts[0] = ts[1] = ts[2] = hn::Zero(df);
        if (fmt == TextureFormat::Luminance || fmt == TextureFormat::RGB) ts[3] = one;
        auto source = [&](CombineSource src) -> const VF* {
            switch (src) {
            case CombineSource::Texture: return ts;
            case CombineSource::Constant: return constant;
            case CombineSource::PrimaryColor: return primary;
            case CombineSource::Previous:
            default: return prev;
            }
        };
        // RGB combiner: each argument a colour.
        VF a[3][3];
        for (auto& arg : a) arg[0] = arg[1] = arg[2] = hn::Zero(df);
        const int nRgb = combineArgCount(rgb.func);
        for (int j = 0; j < nRgb; ++j) {
            const VF* src = source(rgb.source[static_cast<std::size_t>(j)]);
            for (int k = 0; k < 3; ++k) {
                switch (rgb.operand[static_cast<std::size_t>(j)]) {
                case CombineOperand::SrcColor: a[j][k] = src[k]; break;
                case CombineOperand::OneMinusSrcColor: a[j][k] = hn::Sub(one, src[k]); break;
                case CombineOperand::SrcAlpha: a[j][k] = src[3]; break;
                case CombineOperand::OneMinusSrcAlpha: a[j][k] = hn::Sub(one, src[3]); break;
                }
            }
        }
        VF out[4];
        const auto sRgb = hn::Set(df, combineScale(rgb.scale));
        VF dot = hn::Zero(df);
        const bool dot3 = rgb.func == CombineFunc::Dot3Rgb || rgb.func == CombineFunc::Dot3Rgba;
        if (dot3) {
            const auto p0 = hn::Mul(hn::Sub(a[0][0], half), hn::Sub(a[1][0], half));
            const auto p1 = hn::Mul(hn::Sub(a[0][1], half), hn::Sub(a[1][1], half));
            const auto p2 = hn::Mul(hn::Sub(a[0][2], half), hn::Sub(a[1][2], half));
            dot = hn::Mul(hn::Set(df, 4.0f), hn::Add(hn::Add(p0, p1), p2));
            out[0] = out[1] = out[2] = Saturate(df, hn::Mul(dot, sRgb));
        } else {
            for (int k = 0; k < 3; ++k) {
                VF v;
                switch (rgb.func) {
                case CombineFunc::Replace: v = a[0][k]; break;
                case CombineFunc::Modulate: v = hn::Mul(a[0][k], a[1][k]); break;
                case CombineFunc::Add: v = hn::Add(a[0][k], a[1][k]); break;
                case CombineFunc::AddSigned: v = hn::Sub(hn::Add(a[0][k], a[1][k]), half); break;
                case CombineFunc::Interpolate:
                    v = hn::Add(hn::Mul(a[0][k], a[2][k]), hn::Mul(a[1][k], hn::Sub(one, a[2][k])));
                    break;
                case CombineFunc::Subtract:
                default: v = hn::Sub(a[0][k], a[1][k]); break;
                }
                out[k] = Saturate(df, hn::Mul(v, sRgb));
            }
        }
        const auto sAlpha = hn::Set(df, combineScale(alpha.scale));
        if (rgb.func == CombineFunc::Dot3Rgba) {
            out[3] = Saturate(df, hn::Mul(dot, sAlpha));
        } else {
            const CombineFunc f = alpha.func == CombineFunc::Dot3Rgb || alpha.func == CombineFunc::Dot3Rgba
                                      ? CombineFunc::Replace
                                      : alpha.func;
            VF c[3] = {hn::Zero(df), hn::Zero(df), hn::Zero(df)};
            const int nA = combineArgCount(f);
            for (int j = 0; j < nA; ++j) {
                const VF v = source(alpha.source[static_cast<std::size_t>(j)])[3];
                const CombineOperand op = alpha.operand[static_cast<std::size_t>(j)];
                c[j] = op == CombineOperand::OneMinusSrcAlpha || op == CombineOperand::OneMinusSrcColor ? hn::Sub(one, v) : v;
            }
            VF v;
            switch (f) {
            case CombineFunc::Replace: v = c[0]; break;
            case CombineFunc::Modulate: v = hn::Mul(c[0], c[1]); break;
            case CombineFunc::Add: v = hn::Add(c[0], c[1]); break;
            case CombineFunc::AddSigned: v = hn::Sub(hn::Add(c[0], c[1]), half); break;
            case CombineFunc::Interpolate: v = hn::Add(hn::Mul(c[0], c[2]), hn::Mul(c[1], hn::Sub(one, c[2]))); break;
            case CombineFunc::Subtract:
            default: v = hn::Sub(c[0], c[1]); break;
            }
            out[3] = Saturate(df, hn::Mul(v, sAlpha));
        }
        for (int k = 0; k < 4; ++k) hn::Store(out[k], df, b.color[k] + i);
    }
    return true;
}

// --- Fog ----------------------------------------------------------------------------------------
/// fogExp of FogFunction.h on vectors of doubles holding floats' values.
template <class D, class V>
HWY_INLINE V FogExpV(D dd, V x) {
    const hn::RebindToSigned<D> di;
    const auto y = hn::Mul(x, hn::Set(dd, 1.4426950408889634));
    const auto k = hn::Floor(hn::Add(y, hn::Set(dd, 0.5)));
    const auto r = hn::Mul(hn::Sub(y, k), hn::Set(dd, 0.6931471805599453));
    auto p = hn::Set(dd, 1.0 / 39916800.0);
    for (const double c : {1.0 / 3628800.0, 1.0 / 362880.0, 1.0 / 40320.0, 1.0 / 5040.0, 1.0 / 720.0, 1.0 / 120.0,
                           1.0 / 24.0, 1.0 / 6.0, 0.5, 1.0, 1.0})
        p = hn::Add(hn::Mul(p, r), hn::Set(dd, c));
    // ldexp(p, k) for k in [−150, 128]: times 2^k, an exact double.
    const auto kc = hn::IfThenElse(hn::Lt(k, hn::Set(dd, -150.0)), hn::Set(dd, -150.0),
                                   hn::IfThenElse(hn::Lt(hn::Set(dd, 128.0), k), hn::Set(dd, 128.0), k));
    const auto two = hn::BitCast(dd, hn::ShiftLeft<52>(hn::Add(hn::ConvertTo(di, kc), hn::Set(di, 1023))));
    auto e = hn::Mul(p, two);
    e = hn::IfThenElseZero(hn::Not(hn::Lt(y, hn::Set(dd, -149.5))), e);
    e = hn::IfThenElse(hn::Gt(y, hn::Set(dd, 128.0)), hn::Set(dd, HUGE_VAL), e);
    return hn::IfThenElse(hn::Eq(x, x), e, x);
}

/// fogFactor of FogFunction.h for the sixteen lanes: the distance |z_eye| or
/// the radial one (radialDistance, in double), then LINEAR, EXP or EXP2 and the clamp.
void FogFactors(const Block& b, FogMode mode, bool radial, float* out) noexcept {
    const DrawState& ds = *b.ds;
    const hn::ScalableTag<double> dd;
    const hn::Rebind<float, decltype(dd)> dh;
    const float start = ds.fogStart, end = ds.fogEnd, density = ds.fogDensity;
    const auto one = hn::Set(dh, 1.0f), zero = hn::Zero(dh);
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(dd))) {
        hn::Vec<decltype(dh)> z;
        if (radial) {
            const auto x = hn::PromoteTo(dd, hn::Load(dh, b.var[ds.eyeOffset] + i));
            const auto y = hn::PromoteTo(dd, hn::Load(dh, b.var[ds.eyeOffset + 1] + i));
            const auto w = hn::PromoteTo(dd, hn::Load(dh, b.var[ds.eyeOffset + 2] + i));
            z = hn::DemoteTo(dh, hn::Sqrt(hn::Add(hn::Add(hn::Mul(x, x), hn::Mul(y, y)), hn::Mul(w, w))));
        } else {
            z = hn::Abs(hn::Load(dh, b.var[ds.fogOffset] + i));
        }
        hn::Vec<decltype(dh)> f;
        if (mode == FogMode::Linear) {
            if (start == end) {
                hn::Store(hn::IfThenElseZero(hn::Lt(z, hn::Set(dh, end)), one), dh, out + i);
                continue;
            }
            f = hn::Div(hn::Sub(hn::Set(dh, end), z), hn::Set(dh, end - start));
        } else {
            const auto dz = hn::Mul(hn::Set(dh, density), z);
            const auto arg = mode == FogMode::Exp ? hn::Neg(dz) : hn::Neg(hn::Mul(dz, dz));
            f = hn::DemoteTo(dh, FogExpV(dd, hn::PromoteTo(dd, arg)));
            f = hn::IfThenElse(hn::Eq(dz, dz), f, one); // a NaN product: no fog
        }
        // f > 0 ? (f < 1 ? f : 1) : (f == f ? 0 : 1)
        f = hn::IfThenElse(hn::Gt(f, zero), hn::IfThenElse(hn::Lt(f, one), f, one),
                           hn::IfThenElseZero(hn::Not(hn::Eq(f, f)), one));
        hn::Store(f, dh, out + i);
    }
}

/// The factor f (FogFactors, or the per-vertex factor), then
/// C' = f·C + (1 − f)·C_fog, leaving lanes with f = 1 bit-identical (applyFog).
bool StageFog(Block& b, int) noexcept {
    const DrawState& ds = *b.ds;
    const auto mode = static_cast<FogMode>(ds.key.fog);
    const auto source = static_cast<FogSource>(ds.key.fogSource);
    alignas(64) float f[BLOCK_LANES];
    const hn::ScalableTag<float> df;
    if (source == FogSource::VertexFactor) {
        for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(df)))
            hn::Store(Saturate(df, hn::Load(df, b.var[ds.fogOffset] + i)), df, f + i);
    } else {
        FogFactors(b, mode, source == FogSource::Radial, f);
    }
    const auto one = hn::Set(df, 1.0f);
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(df))) {
        const auto fv = hn::Load(df, f + i);
        const auto keep = hn::Eq(fv, one);
        const auto g = hn::Sub(one, fv);
        for (int k = 0; k < 3; ++k) {
            const auto c = hn::Load(df, b.color[k] + i);
            const auto fogged = hn::Add(hn::Mul(fv, c), hn::Mul(g, hn::Set(df, ds.fogColor[k])));
            hn::Store(hn::IfThenElse(keep, c, fogged), df, b.color[k] + i);
        }
    }
    return true;
}

// --- Alpha test ---------------------------------------------------------------------------------
/// §4.1.4 on 8-bit values: toUnorm8(alpha) func alphaRef.
bool StageAlphaTest(Block& b, int) noexcept {
    const DrawState& ds = *b.ds;
    const hn::ScalableTag<float> df;
    const hn::RebindToSigned<decltype(df)> di;
    const auto ref = hn::Set(di, static_cast<std::int32_t>(ds.alphaRef));
    const auto func = ds.state.alphaFunc;
    unsigned pass = 0;
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(df))) {
        const auto a = Saturate(df, hn::Load(df, b.color[3] + i));
        const auto q = hn::ConvertTo(di, hn::Add(hn::Mul(a, hn::Set(df, 255.0f)), hn::Set(df, 0.5f)));
        pass |= MaskBits(di, Compare(func, q, ref), i);
    }
    b.live &= pass;
    return b.live != 0;
}

} // namespace tessera::rast::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();
