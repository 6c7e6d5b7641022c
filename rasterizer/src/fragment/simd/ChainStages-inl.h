// The stages of the SIMD chains (Block.h), declared once per instruction set,
// and the small vector helpers they share. Highway's per-target include guard:
// each of ChainShade.cpp, ChainSample.cpp, ChainWrite.cpp and Chain.cpp
// includes this once for every target foreach_target.h compiles it for.
#include "fragment/FragmentProgram.h"
#include "fragment/simd/Block.h"

#include <bit>
#include <cmath>
#include <cstdint>

#if defined(TESSERA_CHAIN_STAGES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_CHAIN_STAGES_INL_H_
#undef TESSERA_CHAIN_STAGES_INL_H_
#else
#define TESSERA_CHAIN_STAGES_INL_H_
#endif

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace tessera::rast::HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

/// The lanes of quad q (Block.h's layout) as a bit mask.
constexpr unsigned quadLanes(int q) noexcept { return 0x33u << (8 * (q >> 1) + 2 * (q & 1)); }
/// The quad of lane l.
constexpr int laneQuad(int l) noexcept { return 2 * (l >> 3) + ((l >> 1) & 1); }

/// Lanes [i, i + N) of a block's bit mask as a vector mask of d.
template <class D>
HWY_INLINE hn::Mask<D> LaneMask(D d, unsigned bits, int i) {
    const unsigned n = static_cast<unsigned>(hn::Lanes(d));
    const unsigned v = (bits >> i) & (n >= 16 ? 0xFFFFu : (1u << n) - 1u);
    const std::uint8_t bytes[8] = {static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v >> 8), 0, 0, 0, 0, 0, 0};
    return hn::LoadMaskBits(d, bytes);
}

/// A vector mask of lanes [i, i + N) as bits of a block mask.
template <class D>
HWY_INLINE unsigned MaskBits(D d, hn::Mask<D> m, int i) {
    std::uint8_t bytes[8] = {};
    hn::StoreMaskBits(d, m, bytes);
    return (static_cast<unsigned>(bytes[0]) | static_cast<unsigned>(bytes[1]) << 8) << i;
}

/// saturate() of ColorConvert.h: v > 0 ? (v < 1 ? v : 1) : 0, NaN → 0.
template <class D, class V>
HWY_INLINE V Saturate(D d, V v) {
    const auto one = hn::Set(d, 1.0f);
    return hn::IfThenElseZero(hn::Gt(v, hn::Zero(d)), hn::IfThenElse(hn::Lt(v, one), v, one));
}

/// compare() of CompareFunc.h on vectors: incoming func reference; NOTEQUAL is
/// !(a == b), so that a NaN compares as in C++.
template <class V>
HWY_INLINE auto Compare(CompareFunc f, V incoming, V reference) -> decltype(hn::Eq(incoming, reference)) {
    const hn::DFromV<V> d;
    switch (f) {
    case CompareFunc::Never: return hn::MaskFromVec(hn::Zero(d));
    case CompareFunc::Less: return hn::Lt(incoming, reference);
    case CompareFunc::Equal: return hn::Eq(incoming, reference);
    case CompareFunc::LEqual:
        // Highway has <= and >= for floats only; for integers they are !(>) and !(<).
        if constexpr (hwy::IsFloat<hn::TFromV<V>>()) return hn::Le(incoming, reference);
        else return hn::Not(hn::Gt(incoming, reference));
    case CompareFunc::Greater: return hn::Gt(incoming, reference);
    case CompareFunc::NotEqual: return hn::Not(hn::Eq(incoming, reference));
    case CompareFunc::GEqual:
        if constexpr (hwy::IsFloat<hn::TFromV<V>>()) return hn::Ge(incoming, reference);
        else return hn::Not(hn::Lt(incoming, reference));
    case CompareFunc::Always:
    default: return hn::Not(hn::MaskFromVec(hn::Zero(d)));
    }
}

// ChainShade.cpp
/// Once per triangle and tile, before its blocks: constant varyings' rows and the differences.
void PrepareInterpolation(Block& b) noexcept;
bool StageInterpolateDepth(Block& b, int) noexcept;
bool StageInterpolate(Block& b, int) noexcept;
bool StageColorSmooth(Block& b, int) noexcept;
bool StageColorFlat(Block& b, int) noexcept;
bool StageLighting(Block& b, int) noexcept;
bool StagePrimary(Block& b, int) noexcept;
bool StageTexCoord2D(Block& b, int unit) noexcept;
bool StageTexCoordCube(Block& b, int unit) noexcept;
bool StageSample2D(Block& b, int unit) noexcept;
bool StageSampleCube(Block& b, int unit) noexcept;
bool StageTexEnv(Block& b, int unit) noexcept;
bool StageCombine(Block& b, int unit) noexcept;
bool StageFog(Block& b, int) noexcept;
bool StageAlphaTest(Block& b, int) noexcept;
// ChainSample.cpp
/// The filtered texels of 2D unit u at (texS, texT) with λ per quad, into b.texel.
void SampleTexture2D(Block& b, int unit) noexcept;
/// The same for cube-map unit u at the directions (texS, texT, texR).
void SampleTextureCube(Block& b, int unit) noexcept;
// ChainWrite.cpp
bool StageDepth(Block& b, int) noexcept;
bool StageStencilDepth(Block& b, int) noexcept;
bool StageCountWritten(Block& b, int) noexcept;
/// The colour write for format F (its layout a constant); instantiated for every ColorFormat.
template <ColorFormat F>
bool StageColorOut(Block& b, int) noexcept;
bool StageWriteScalar(Block& b, int) noexcept;

} // namespace tessera::rast::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif // TESSERA_CHAIN_STAGES_INL_H_
