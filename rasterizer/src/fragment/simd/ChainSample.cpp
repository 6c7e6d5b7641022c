// Texture sampling for the SIMD chains (Block.h): the filtered texel of every
// lane of a block, 2D or cube map. Per-target compilation and bit-identity as in
// ChainShade.cpp; the arithmetic is Sampler.cpp's, step for step.
//
// λ is per 2×2 quad, so the filter, the mip level(s) and the blend weight
// between levels are decided once per quad ("plan"), in scalar code exactly as
// sampleChain decides them. Quads with the same plan — in practice all four
// of a block — are sampled together: texel addresses for sixteen lanes at
// once, one gather per texel of the 2×2 footprint, the bilinear weights and
// the level blend in vectors. Wrap modes are per-lane integer operations:
// CLAMP_TO_EDGE always, REPEAT and MIRRORED_REPEAT for power-of-two sizes;
// other sizes with a repeating wrap take sampleTexture per lane. A cube map's
// lanes are grouped by face (after cubeFaceCoord per lane) and each face's
// group is sampled the same way on that face's chain.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "fragment/simd/ChainSample.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep

#include "fragment/simd/ChainStages-inl.h"

#include <hwy/highway.h>

#include <algorithm>

HWY_BEFORE_NAMESPACE();
namespace tessera::rast::HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

namespace {

/// What sampleChain does for one λ: one level, or two blended by f.
struct Plan {
    int level[2] = {0, 0};
    int levels = 1;   ///< 1 or 2
    bool linear = false;
    float f = 0.0f;   ///< weight of level[1]
    bool operator==(const Plan&) const = default;
};

Plan planFor(const TextureUnitState& unit, int levelCount, float lambda) noexcept {
    Plan p;
    const TexFilter filter = lambda > 0.0f ? unit.minFilter : unit.magFilter;
    const int q = levelCount - 1;
    switch (filter) {
    case TexFilter::Nearest:
    case TexFilter::Linear: p.linear = filter == TexFilter::Linear; break;
    case TexFilter::NearestMipmapNearest:
    case TexFilter::LinearMipmapNearest:
        p.linear = filter == TexFilter::LinearMipmapNearest;
        if (lambda > 0.5f) p.level[0] = std::min(static_cast<int>(std::ceil(lambda + 0.5f)) - 1, q);
        break;
    case TexFilter::NearestMipmapLinear:
    case TexFilter::LinearMipmapLinear:
    default: {
        p.linear = filter == TexFilter::LinearMipmapLinear;
        const float l = std::max(lambda, 0.0f);
        if (l >= static_cast<float>(q)) {
            p.level[0] = q;
            break;
        }
        const int d1 = static_cast<int>(std::floor(l));
        p.level[0] = d1;
        p.level[1] = d1 + 1;
        p.levels = 2;
        p.f = l - static_cast<float>(d1);
        break;
    }
    }
    return p;
}

bool isPow2(int n) noexcept { return (n & (n - 1)) == 0; }

/// Whether every level a wrap mode can address wraps with integer masks.
bool vectorWrap(TexWrap mode, int n) noexcept { return mode == TexWrap::ClampToEdge || isPow2(n); }

/// wrapIndex of Sampler.cpp on a vector of texel indices (n a power of two for the repeating modes).
template <class V>
HWY_INLINE V Wrap(V i, int n, TexWrap mode) {
    const hn::DFromV<V> d;
    switch (mode) {
    case TexWrap::ClampToEdge: return hn::Min(hn::Max(i, hn::Zero(d)), hn::Set(d, n - 1));
    case TexWrap::MirroredRepeat: {
        const auto m = hn::And(i, hn::Set(d, 2 * n - 1));
        return hn::IfThenElse(hn::Lt(m, hn::Set(d, n)), m, hn::Sub(hn::Set(d, 2 * n - 1), m));
    }
    case TexWrap::Repeat:
    default: return hn::And(i, hn::Set(d, n - 1));
    }
}

/// sanitize of Sampler.cpp: NaN → 0, clamped to ±2^24.
template <class D, class V>
HWY_INLINE V Sanitize(D d, V u) {
    const auto lo = hn::Set(d, -16777216.0f), hi = hn::Set(d, 16777216.0f);
    const auto c = hn::IfThenElse(hn::Lt(u, lo), lo, hn::IfThenElse(hn::Lt(hi, u), hi, u));
    return hn::IfThenElseZero(hn::Eq(u, u), c);
}

using VF = hn::Vec<hn::ScalableTag<float>>;

/// sampleLevel of Sampler.cpp for one vector of lanes at (s, t): out[c], in [0, 1].
HWY_INLINE void TexelsAt(const MipLevel& lv, bool linear, TexWrap ws, TexWrap wt, VF s, VF t, VF (&out)[4]) {
    const hn::ScalableTag<float> df;
    const hn::RebindToSigned<decltype(df)> di;
    const hn::RebindToUnsigned<decltype(df)> du;
    const auto* base = reinterpret_cast<const std::uint32_t*>(lv.texels.data());
    const auto inv255 = hn::Set(df, 1.0f / 255.0f);
    const auto stride = hn::Set(di, lv.width);
    // Channel c of RGBA8 words (byte c, little-endian) as floats 0 … 255.
    auto channel = [&](auto word, int c) {
        const auto bits = c == 3 ? hn::ShiftRight<24>(word)
                                 : hn::And(c == 0 ? word : hn::ShiftRightSame(word, 8 * c), hn::Set(du, 0xFFu));
        return hn::ConvertTo(df, hn::BitCast(di, bits));
    };
    auto fetch = [&](auto x, auto y) { return hn::GatherIndex(du, base, hn::Add(hn::Mul(y, stride), x)); };
    const auto u = Sanitize(df, hn::Mul(s, hn::Set(df, static_cast<float>(lv.width))));
    const auto v = Sanitize(df, hn::Mul(t, hn::Set(df, static_cast<float>(lv.height))));
    if (!linear) {
        const auto x = Wrap(hn::ConvertTo(di, hn::Floor(u)), lv.width, ws);
        const auto y = Wrap(hn::ConvertTo(di, hn::Floor(v)), lv.height, wt);
        const auto word = fetch(x, y);
        for (int c = 0; c < 4; ++c) out[c] = hn::Mul(channel(word, c), inv255);
        return;
    }
    const auto half = hn::Set(df, 0.5f), one = hn::Set(df, 1.0f);
    const auto uf = hn::Sub(u, half), vf = hn::Sub(v, half);
    const auto fu = hn::Floor(uf), fv = hn::Floor(vf);
    const auto a = hn::Sub(uf, fu), bw = hn::Sub(vf, fv);
    const auto i0 = hn::ConvertTo(di, fu), j0 = hn::ConvertTo(di, fv);
    const auto ione = hn::Set(di, 1);
    const auto x0 = Wrap(i0, lv.width, ws), x1 = Wrap(hn::Add(i0, ione), lv.width, ws);
    const auto y0 = Wrap(j0, lv.height, wt), y1 = Wrap(hn::Add(j0, ione), lv.height, wt);
    const auto t00 = fetch(x0, y0), t10 = fetch(x1, y0), t01 = fetch(x0, y1), t11 = fetch(x1, y1);
    const auto ia = hn::Sub(one, a), ib = hn::Sub(one, bw);
    const auto w00 = hn::Mul(ia, ib), w10 = hn::Mul(a, ib), w01 = hn::Mul(ia, bw), w11 = hn::Mul(a, bw);
    for (int c = 0; c < 4; ++c) {
        auto sum = hn::Add(hn::Mul(w00, channel(t00, c)), hn::Mul(w10, channel(t10, c)));
        sum = hn::Add(sum, hn::Mul(w01, channel(t01, c)));
        sum = hn::Add(sum, hn::Mul(w11, channel(t11, c)));
        out[c] = hn::Mul(sum, inv255);
    }
}

/// The texels of plan p over mip chain `levels` for all lanes into out; with
/// two levels both are fetched in the same pass (their gathers overlap) and
/// blended as (1 − f)·c1 + f·c2.
void samplePlan(const MipLevel* levels, const Plan& p, TexWrap ws, TexWrap wt, const float* s, const float* t,
                float (*out)[BLOCK_LANES]) noexcept {
    const hn::ScalableTag<float> df;
    const auto f = hn::Set(df, p.f), g = hn::Set(df, 1.0f - p.f);
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(df))) {
        const auto sv = hn::Load(df, s + i), tv = hn::Load(df, t + i);
        VF first[4];
        TexelsAt(levels[p.level[0]], p.linear, ws, wt, sv, tv, first);
        if (p.levels == 1) {
            for (int c = 0; c < 4; ++c) hn::Store(first[c], df, out[c] + i);
            continue;
        }
        VF second[4];
        TexelsAt(levels[p.level[1]], p.linear, ws, wt, sv, tv, second);
        for (int c = 0; c < 4; ++c) hn::Store(hn::Add(hn::Mul(g, first[c]), hn::Mul(f, second[c])), df, out[c] + i);
    }
}

/// Copies the lanes in `lanes` of `from` into `to`.
void copyLanes(unsigned lanes, const float (*from)[BLOCK_LANES], float (*to)[BLOCK_LANES]) noexcept {
    for (unsigned m = lanes; m; m &= m - 1) {
        const int l = std::countr_zero(m);
        for (int k = 0; k < 4; ++k) to[k][l] = from[k][l];
    }
}

/// sampleChain of Sampler.cpp over mip chain `levels` (`count` of them) at
/// (s, t) for the lanes in `lanes`, with λ per quad: `out` gets those lanes
/// (the others may be overwritten too). Quads are grouped by plan; the first
/// plan fills every lane's row, each further one (quads whose λ picked other
/// levels) replaces its own lanes.
void sampleChainLanes(const MipLevel* levels, int count, const TextureUnitState& unit, TexWrap ws, TexWrap wt,
                      const float* s, const float* t, const float lod[4], unsigned lanes,
                      float (*out)[BLOCK_LANES]) noexcept {
    Plan plans[4];
    unsigned pending = 0; // quads with lanes still to sample
    for (int q = 0; q < 4; ++q)
        if (lanes & quadLanes(q)) {
            plans[q] = planFor(unit, count, lod[q]);
            pending |= 1u << q;
        }
    bool first = true;
    while (pending) {
        const int q0 = std::countr_zero(pending);
        unsigned group = 0;
        for (int q = q0; q < 4; ++q)
            if ((pending >> q & 1u) && plans[q] == plans[q0]) {
                group |= quadLanes(q);
                pending &= ~(1u << q);
            }
        if (first) {
            samplePlan(levels, plans[q0], ws, wt, s, t, out);
            first = false;
            continue;
        }
        alignas(64) float tmp[4][BLOCK_LANES];
        samplePlan(levels, plans[q0], ws, wt, s, t, tmp);
        copyLanes(group & lanes, tmp, out);
    }
}

} // namespace

void SampleTexture2D(Block& b, int u) noexcept {
    const DrawState& ds = *b.ds;
    const Texture& tex = *ds.textures[u];
    const TextureUnitState& unit = ds.state.textureUnits[static_cast<std::size_t>(u)];
    const MipLevel& base = tex.level(0);
    if (!vectorWrap(unit.wrapS, base.width) || !vectorWrap(unit.wrapT, base.height)) {
        // A repeating wrap on a size that is not a power of two: per lane.
        for (unsigned m = b.live; m; m &= m - 1) {
            const int l = std::countr_zero(m);
            float texel[4];
            sampleTexture(tex, unit, b.texS[u][l], b.texT[u][l], b.lod[u][laneQuad(l)], texel);
            for (int k = 0; k < 4; ++k) b.texel[k][l] = texel[k];
        }
        return;
    }
    // (A level of a power-of-two texture is a power of two: levels halve, down to 1.)
    sampleChainLanes(&tex.level(0), tex.levelCount(), unit, unit.wrapS, unit.wrapT, b.texS[u], b.texT[u], b.lod[u],
                     b.live, b.texel);
}

/// Cube maps (sampleCube): with each lane's face and (s, t) from
/// StageTexCoordCube, the lanes of each face sampled together on that face's
/// chain with CLAMP_TO_EDGE.
void SampleTextureCube(Block& b, int u) noexcept {
    const DrawState& ds = *b.ds;
    const Texture& tex = *ds.textures[u];
    const TextureUnitState& unit = ds.state.textureUnits[static_cast<std::size_t>(u)];
    const float* s = b.cubeS;
    const float* t = b.cubeT;
    unsigned faces[6] = {};
    for (unsigned m = b.live; m; m &= m - 1) {
        const int l = std::countr_zero(m);
        faces[b.cubeFace[l]] |= 1u << l;
    }
    bool first = true;
    for (int f = 0; f < 6; ++f) {
        if (!faces[f]) continue;
        const MipLevel* levels = &tex.faceLevel(f, 0);
        if (first) {
            sampleChainLanes(levels, tex.levelCount(), unit, TexWrap::ClampToEdge, TexWrap::ClampToEdge, s, t,
                             b.lod[u], faces[f], b.texel);
            first = false;
            continue;
        }
        alignas(64) float tmp[4][BLOCK_LANES];
        sampleChainLanes(levels, tex.levelCount(), unit, TexWrap::ClampToEdge, TexWrap::ClampToEdge, s, t, b.lod[u],
                         faces[f], tmp);
        copyLanes(faces[f], tmp, b.texel);
    }
}

} // namespace tessera::rast::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();
