// The SIMD chains' writing stages (Block.h): the depth test and write, the
// stencil test and update, and blending, dithering, conversion, logic op and
// write mask for every colour format — vectorized for one sample per pixel;
// multisampled targets run writeFragment (FragmentProgram.h), the generic
// program's own code, on each live lane (StageWriteScalar). Per-target
// compilation and bit-identity as in ChainShade.cpp.
//
// A 4×4 block spans four rows of a plane: where it lies inside the target,
// 32-bit planes are read and written by rows of four (wholeRows), else lane
// by lane; the arithmetic between is in vectors.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "fragment/simd/ChainWrite.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep

#include "fragment/simd/ChainStages-inl.h"

#include <hwy/highway.h>

#include <cstring>

HWY_BEFORE_NAMESPACE();
namespace tessera::rast::HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

namespace {

/// Index of lane l's pixel in a plane of `rowStride` elements per row.
inline std::size_t planeIndex(const Block& b, std::size_t rowStride, int l) noexcept {
    return static_cast<std::size_t>(b.y0 + (l >> 2)) * rowStride + static_cast<std::size_t>(b.x0 + (l & 3));
}

/// clampDepth of DepthStencil.h: z > 0 ? (z < 1 ? z : 1) : 0, NaN → 0.
template <class D, class V>
HWY_INLINE V ClampDepth(D d, V z) {
    const auto one = hn::Set(d, 1.0);
    return hn::IfThenElseZero(hn::Gt(z, hn::Zero(d)), hn::IfThenElse(hn::Lt(z, one), z, one));
}

/// depthTestWrite for the unsigned formats: q = ⌊clamp(z)·max + ½⌋ against the stored values.
/// Whether the block's sixteen pixels are all inside the target: then plane
/// rows of four are read, and written back with the dead lanes' old values —
/// safe, since the block lies in one tile and a tile is one thread's (TileExecutor.h).
inline bool wholeRows(const Block& b) noexcept {
    return b.x0 + 3 < b.target->width && b.y0 + 3 < b.target->height;
}


#if HWY_TARGET != HWY_SCALAR
/// Lanes [i, i + N) of a block's 32-bit pixels, read straight from the plane
/// as rows of four (`row0` the block's first row, `stride` bytes apart): one
/// 128-bit load per row, combined — not through an array, whose four 16-byte
/// stores a 64-byte load could not forward from.
template <class D>
HWY_INLINE hn::Vec<D> LoadRows(D d, const std::uint8_t* row0, std::size_t stride, int i) {
    using T = hn::TFromD<D>;
    const hn::Full128<T> d4;
    auto row = [&](int j) { return hn::LoadU(d4, reinterpret_cast<const T*>(row0 + static_cast<std::size_t>(j) * stride)); };
    if constexpr (hn::MaxLanes(D()) == 16) {
        const hn::Half<D> dh;
        return hn::Combine(d, hn::Combine(dh, row(3), row(2)), hn::Combine(dh, row(1), row(0)));
    } else if constexpr (hn::MaxLanes(D()) == 8) {
        return hn::Combine(d, row(i / 4 + 1), row(i / 4));
    } else {
        return row(i / 4);
    }
}
#endif

#if HWY_TARGET != HWY_SCALAR
/// The inverse of LoadRows: lanes [i, i + N) back into their rows.
template <class D>
HWY_INLINE void StoreRows(D /*d*/, hn::Vec<D> v, std::uint8_t* row0, std::size_t stride, int i) {
    using T = hn::TFromD<D>;
    const hn::Full128<T> d4;
    auto row = [&](int j, hn::Vec<decltype(d4)> r) {
        hn::StoreU(r, d4, reinterpret_cast<T*>(row0 + static_cast<std::size_t>(j) * stride));
    };
    if constexpr (hn::MaxLanes(D()) == 16) {
        const hn::Half<D> dh;
        const auto lo = hn::LowerHalf(dh, v), hi = hn::UpperHalf(dh, v);
        row(0, hn::LowerHalf(d4, lo));
        row(1, hn::UpperHalf(d4, lo));
        row(2, hn::LowerHalf(d4, hi));
        row(3, hn::UpperHalf(d4, hi));
    } else if constexpr (hn::MaxLanes(D()) == 8) {
        row(i / 4, hn::LowerHalf(d4, v));
        row(i / 4 + 1, hn::UpperHalf(d4, v));
    } else {
        row(i / 4, v);
    }
}

/// depthTestWrite for 32-bit planes of a block inside the target, all in
/// vectors: D24S8 (Float false: q = ⌊clamp(z)·(2^24 − 1) + ½⌋ against word >> 8,
/// written as q << 8 | the stencil byte) or D32F (q = (float) clamp(z) against
/// the stored float). Rows are read and written whole (wholeRows).
template <bool Float>
unsigned depthRows(Block& b, std::uint32_t* plane, std::size_t stride, CompareFunc func, bool test, bool write) noexcept {
    const hn::ScalableTag<std::uint32_t> du;
    const hn::Half<decltype(du)> dh;
    const hn::Rebind<double, decltype(dh)> dd;
    const hn::Rebind<std::int32_t, decltype(dd)> di;
    const hn::Rebind<float, decltype(dd)> df;
    auto* row0 = reinterpret_cast<std::uint8_t*>(plane + planeIndex(b, stride, 0));
    const std::size_t bytes = stride * 4;
    const int half = static_cast<int>(hn::Lanes(dd));
    unsigned pass = 0;
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(du))) {
        const auto w = LoadRows(du, row0, bytes, i);
        hn::Vec<decltype(dh)> qs[2];
        for (int h = 0; h < 2; ++h) {
            const auto wh = h ? hn::UpperHalf(dh, w) : hn::LowerHalf(dh, w);
            const auto z = ClampDepth(dd, hn::Load(dd, b.depth + i + h * half));
            if constexpr (Float) {
                const auto q = hn::DemoteTo(df, z);
                if (test) pass |= MaskBits(df, Compare(func, q, hn::BitCast(df, wh)), i + h * half);
                qs[h] = hn::BitCast(dh, q);
            } else {
                const auto q = hn::Floor(hn::Add(hn::Mul(z, hn::Set(dd, D24_MAX)), hn::Set(dd, 0.5)));
                const auto stored = hn::PromoteTo(dd, hn::BitCast(di, hn::ShiftRight<8>(wh)));
                if (test) pass |= MaskBits(dd, Compare(func, q, stored), i + h * half);
                qs[h] = hn::ShiftLeft<8>(hn::BitCast(dh, hn::DemoteTo(di, q)));
            }
        }
        if (!write) continue;
        auto next = hn::Combine(du, qs[1], qs[0]);
        if constexpr (!Float) next = hn::Or(next, hn::And(w, hn::Set(du, 0xFFu))); // the stencil byte kept
        const unsigned writes = (test ? pass : 0xFFFFu) & b.live;
        if ((writes >> i) & ((1u << hn::Lanes(du)) - 1u))
            StoreRows(du, hn::IfThenElse(LaneMask(du, writes, i), next, w), row0, bytes, i);
    }
    return (test ? pass : 0xFFFFu) & b.live;
}
#endif

/// The block's values of a plane, by rows when it can (wholeRows), else the live lanes'.
template <class Word>
void loadPlane(const Block& b, const Word* plane, std::size_t stride, bool rows, Word (&out)[BLOCK_LANES]) noexcept {
#if HWY_TARGET != HWY_SCALAR
    if constexpr (sizeof(Word) == 4) {
        // 32-bit planes through vectors: whole-vector stores, which every later
        // read of `out` (a lane or a vector) can forward from.
        if (rows) {
            const hn::ScalableTag<std::uint32_t> du;
            const auto* row0 = reinterpret_cast<const std::uint8_t*>(plane + planeIndex(b, stride, 0));
            for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(du)))
                hn::StoreU(LoadRows(du, row0, stride * 4, i), du, reinterpret_cast<std::uint32_t*>(out) + i);
            return;
        }
    }
#endif
    if (rows) {
        for (int j = 0; j < 4; ++j) std::memcpy(out + 4 * j, plane + planeIndex(b, stride, 4 * j), 4 * sizeof(Word));
        return;
    }
    for (unsigned m = b.live; m; m &= m - 1) {
        const int l = std::countr_zero(m);
        out[l] = plane[planeIndex(b, stride, l)];
    }
}

/// Writes `values` to the lanes in `lanes` (by rows with wholeRows: `values`
/// must then hold the old contents in the other lanes).
template <class Word>
void storePlane(const Block& b, Word* plane, std::size_t stride, bool rows, unsigned lanes,
                const Word (&values)[BLOCK_LANES]) noexcept {
    if (rows) {
        for (int j = 0; j < 4; ++j)
            if ((lanes >> (4 * j)) & 0xFu)
                std::memcpy(plane + planeIndex(b, stride, 4 * j), values + 4 * j, 4 * sizeof(Word));
        return;
    }
    for (unsigned m = lanes; m; m &= m - 1) {
        const int l = std::countr_zero(m);
        plane[planeIndex(b, stride, l)] = values[l];
    }
}

template <class Word, int Shift>
unsigned depthUnorm(Block& b, Word* plane, std::size_t stride, double maxValue, CompareFunc func, bool test,
                    bool write) noexcept {
    const bool rows = wholeRows(b);
    Word words[BLOCK_LANES] = {};
    loadPlane(b, plane, stride, rows, words);
    alignas(64) double stored[BLOCK_LANES];
    alignas(64) double q[BLOCK_LANES];
    for (int l = 0; l < BLOCK_LANES; ++l) stored[l] = static_cast<double>(words[l] >> Shift);
    const hn::ScalableTag<double> dd;
    unsigned pass = 0;
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(dd))) {
        const auto qv = hn::Floor(hn::Add(hn::Mul(ClampDepth(dd, hn::Load(dd, b.depth + i)), hn::Set(dd, maxValue)),
                                          hn::Set(dd, 0.5)));
        hn::Store(qv, dd, q + i);
        if (test) pass |= MaskBits(dd, Compare(func, qv, hn::Load(dd, stored + i)), i);
    }
    if (!test) pass = b.live;
    pass &= b.live;
    if (write && pass) {
        for (int l = 0; l < BLOCK_LANES; ++l) {
            const auto v = static_cast<std::uint32_t>(q[l]); // stencil bits (D24S8's low byte) kept
            const auto w = Shift ? static_cast<Word>((v << Shift) | (words[l] & 0xFFu)) : static_cast<Word>(v);
            words[l] = (pass >> l) & 1u ? w : words[l];
        }
        storePlane(b, plane, stride, rows, pass, words);
    }
    return pass;
}

/// depthTestWrite for the float formats: q = (float) clamp(z) against the stored floats.
unsigned depthFloat(Block& b, float* plane, std::size_t stride, CompareFunc func, bool test, bool write) noexcept {
    const bool rows = wholeRows(b);
    alignas(64) float stored[BLOCK_LANES] = {};
    alignas(64) float q[BLOCK_LANES];
    loadPlane(b, plane, stride, rows, stored);
    const hn::ScalableTag<double> dd;
    const hn::Rebind<float, decltype(dd)> dh;
    unsigned pass = 0;
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(dd))) {
        const auto qv = hn::DemoteTo(dh, ClampDepth(dd, hn::Load(dd, b.depth + i)));
        hn::Store(qv, dh, q + i);
        if (test) pass |= MaskBits(dh, Compare(func, qv, hn::Load(dh, stored + i)), i);
    }
    if (!test) pass = b.live;
    pass &= b.live;
    if (write && pass) {
        for (int l = 0; l < BLOCK_LANES; ++l) stored[l] = (pass >> l) & 1u ? q[l] : stored[l];
        storePlane(b, plane, stride, rows, pass, stored);
    }
    return pass;
}

/// ditherThreshold of ColorPixel.h for the sixteen lanes of a block, with and without dithering.
struct DitherTable {
    alignas(64) float bayer[BLOCK_LANES];
    alignas(64) float half[BLOCK_LANES];
    DitherTable() noexcept {
        for (int l = 0; l < BLOCK_LANES; ++l) {
            bayer[l] = ditherThreshold(true, l & 3, l >> 2);
            half[l] = ditherThreshold(false, l & 3, l >> 2);
        }
    }
};

// --- Blending (Blend.h) on vectors ------------------------------------------------------
template <class D, class V>
HWY_INLINE V BlendFactorV(D d, BlendFactor f, int ch, const V (&s)[4], const V (&dst)[4], const float k[4]) {
    const auto one = hn::Set(d, 1.0f);
    switch (f) {
    case BlendFactor::Zero: return hn::Zero(d);
    case BlendFactor::One: return one;
    case BlendFactor::SrcColor: return s[ch];
    case BlendFactor::OneMinusSrcColor: return hn::Sub(one, s[ch]);
    case BlendFactor::DstColor: return dst[ch];
    case BlendFactor::OneMinusDstColor: return hn::Sub(one, dst[ch]);
    case BlendFactor::SrcAlpha: return s[3];
    case BlendFactor::OneMinusSrcAlpha: return hn::Sub(one, s[3]);
    case BlendFactor::DstAlpha: return dst[3];
    case BlendFactor::OneMinusDstAlpha: return hn::Sub(one, dst[3]);
    case BlendFactor::ConstantColor: return hn::Set(d, k[ch]);
    case BlendFactor::OneMinusConstantColor: return hn::Sub(one, hn::Set(d, k[ch]));
    case BlendFactor::ConstantAlpha: return hn::Set(d, k[3]);
    case BlendFactor::OneMinusConstantAlpha: return hn::Sub(one, hn::Set(d, k[3]));
    case BlendFactor::SrcAlphaSaturate: {
        if (ch == 3) return one;
        const auto inv = hn::Sub(one, dst[3]);
        return hn::IfThenElse(hn::Lt(s[3], inv), s[3], inv);
    }
    }
    return hn::Zero(d);
}

template <class V>
HWY_INLINE V BlendEquationV(BlendEquation e, V s, V fs, V d, V fd) {
    switch (e) {
    case BlendEquation::Add: return hn::Add(hn::Mul(s, fs), hn::Mul(d, fd));
    case BlendEquation::Subtract: return hn::Sub(hn::Mul(s, fs), hn::Mul(d, fd));
    case BlendEquation::ReverseSubtract: return hn::Sub(hn::Mul(d, fd), hn::Mul(s, fs));
    case BlendEquation::Min: return hn::IfThenElse(hn::Lt(s, d), s, d);
    case BlendEquation::Max: return hn::IfThenElse(hn::Gt(s, d), s, d);
    }
    return s;
}

template <class V>
HWY_INLINE V LogicOpV(LogicOp op, V s, V d) {
    const hn::DFromV<V> du;
    const auto ones = hn::Not(hn::Zero(du));
    switch (op) {
    case LogicOp::Clear: return hn::Zero(du);
    case LogicOp::And: return hn::And(s, d);
    case LogicOp::AndReverse: return hn::AndNot(d, s);
    case LogicOp::Copy: return s;
    case LogicOp::AndInverted: return hn::AndNot(s, d);
    case LogicOp::Noop: return d;
    case LogicOp::Xor: return hn::Xor(s, d);
    case LogicOp::Or: return hn::Or(s, d);
    case LogicOp::Nor: return hn::Not(hn::Or(s, d));
    case LogicOp::Equiv: return hn::Not(hn::Xor(s, d));
    case LogicOp::Invert: return hn::Not(d);
    case LogicOp::OrReverse: return hn::Or(s, hn::Not(d));
    case LogicOp::CopyInverted: return hn::Not(s);
    case LogicOp::OrInverted: return hn::Or(hn::Not(s), d);
    case LogicOp::Nand: return hn::Not(hn::And(s, d));
    case LogicOp::Set: return ones;
    }
    return s;
}

} // namespace

/// The depth test and write of one sample per pixel without stencil (M3G: the
/// write happens with the test off too).
bool StageDepth(Block& b, int) noexcept {
    const DrawState& ds = *b.ds;
    const DepthSurface& d = b.target->depth;
    const bool test = ds.key.depthTest(), write = ds.key.depthWrite;
    const CompareFunc func = ds.state.depthFunc;
    unsigned pass;
#if HWY_TARGET != HWY_SCALAR
    if (wholeRows(b) && d.format != DepthFormat::D16) {
        auto* plane = static_cast<std::uint32_t*>(d.values);
        pass = d.format == DepthFormat::D24S8 ? depthRows<false>(b, plane, d.rowStride, func, test, write)
                                              : depthRows<true>(b, plane, d.rowStride, func, test, write);
        b.live = pass;
        return pass != 0;
    }
#endif
    switch (d.format) {
    case DepthFormat::D16:
        pass = depthUnorm<std::uint16_t, 0>(b, static_cast<std::uint16_t*>(d.values), d.rowStride, D16_MAX, func, test,
                                            write);
        break;
    case DepthFormat::D24S8:
        pass = depthUnorm<std::uint32_t, 8>(b, static_cast<std::uint32_t*>(d.values), d.rowStride, D24_MAX, func, test,
                                            write);
        break;
    case DepthFormat::D32F:
    case DepthFormat::D32FS8:
    default: pass = depthFloat(b, static_cast<float*>(d.values), d.rowStride, func, test, write); break;
    }
    b.live = pass;
    return pass != 0;
}

namespace {

/// applyStencilOp of DepthStencil.h on eight-bit values held in 32-bit lanes.
template <class V>
HWY_INLINE V StencilOpV(StencilOp op, V s, V ref) {
    const hn::DFromV<V> d;
    const auto one = hn::Set(d, 1), byte = hn::Set(d, 255);
    switch (op) {
    case StencilOp::Keep: return s;
    case StencilOp::Zero: return hn::Zero(d);
    case StencilOp::Replace: return ref;
    case StencilOp::Incr: return hn::Min(hn::Add(s, one), byte);
    case StencilOp::Decr: return hn::Max(hn::Sub(s, one), hn::Zero(d));
    case StencilOp::IncrWrap: return hn::And(hn::Add(s, one), byte);
    case StencilOp::DecrWrap: return hn::And(hn::Sub(s, one), byte);
    case StencilOp::Invert: return hn::AndNot(s, byte);
    }
    return s;
}

/// The quantized depths of the block (depthTestWrite's), as 32-bit words for
/// D24S8 (q, unshifted) or float bits for D32FS8, and the lanes whose depth
/// test passes against `stored` (all lanes without a test).
template <bool Float>
unsigned depthQuantized(const Block& b, const std::uint32_t (&stored)[BLOCK_LANES], CompareFunc func, bool test,
                        std::uint32_t (&q)[BLOCK_LANES]) noexcept {
    const hn::ScalableTag<double> dd;
    const hn::Rebind<float, decltype(dd)> dh;
    unsigned pass = 0;
    alignas(64) double qd[BLOCK_LANES];
    alignas(64) float qf[BLOCK_LANES];
    alignas(64) double sd[BLOCK_LANES];
    alignas(64) float sf[BLOCK_LANES];
    for (int l = 0; l < BLOCK_LANES; ++l) {
        if constexpr (Float) std::memcpy(&sf[l], &stored[l], 4);
        else sd[l] = static_cast<double>(stored[l] >> 8);
    }
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(dd))) {
        const auto z = ClampDepth(dd, hn::Load(dd, b.depth + i));
        if constexpr (Float) {
            const auto qv = hn::DemoteTo(dh, z);
            hn::Store(qv, dh, qf + i);
            if (test) pass |= MaskBits(dh, Compare(func, qv, hn::Load(dh, sf + i)), i);
        } else {
            const auto qv = hn::Floor(hn::Add(hn::Mul(z, hn::Set(dd, D24_MAX)), hn::Set(dd, 0.5)));
            hn::Store(qv, dd, qd + i);
            if (test) pass |= MaskBits(dd, Compare(func, qv, hn::Load(dd, sd + i)), i);
        }
    }
    for (int l = 0; l < BLOCK_LANES; ++l) {
        if constexpr (Float) std::memcpy(&q[l], &qf[l], 4);
        else q[l] = static_cast<std::uint32_t>(qd[l]);
    }
    return test ? pass : 0xFFFFu;
}

} // namespace

/// The stencil test with the depth test and write (§4.1.5), one sample per
/// pixel: writeFragment's sequence on vectors. The stencil value is replaced
/// by the face's fail, depth-fail or depth-pass operation under the write mask
/// (KEEP, or a zero mask, leave it as it was); depth is written where both pass.
bool StageStencilDepth(Block& b, int) noexcept {
    const DrawState& ds = *b.ds;
    const FragmentKey& key = ds.key;
    const Surfaces& t = *b.target;
    const int f = b.tri->backFacing ? 1 : 0;
    const StencilFaceState& face = b.tri->backFacing ? ds.state.stencil.back : ds.state.stencil.front;
    const bool d24 = t.depth.format == DepthFormat::D24S8;
    const bool rows = wholeRows(b);
    // The depth words (D24S8: depth << 8 | stencil; D32FS8: float bits) and the stencil values.
    std::uint32_t words[BLOCK_LANES] = {};
    loadPlane(b, static_cast<const std::uint32_t*>(t.depth.values), t.depth.rowStride, rows, words);
    std::uint8_t stencil8[BLOCK_LANES] = {};
    if (!d24) loadPlane(b, t.stencil.values, t.stencil.rowStride, rows, stencil8);
    alignas(64) std::int32_t sv[BLOCK_LANES];
    for (int l = 0; l < BLOCK_LANES; ++l) sv[l] = d24 ? static_cast<std::int32_t>(words[l] & 0xFFu) : stencil8[l];

    std::uint32_t q[BLOCK_LANES];
    const unsigned depthPass = d24 ? depthQuantized<false>(b, words, ds.state.depthFunc, key.depthTest(), q)
                                   : depthQuantized<true>(b, words, ds.state.depthFunc, key.depthTest(), q);

    const hn::ScalableTag<std::int32_t> di;
    const auto ref = hn::Set(di, ds.stencilRef[f]);
    const auto valueMask = hn::Set(di, ds.stencilValueMask[f]);
    const auto writeMask = hn::Set(di, ds.stencilWriteMask[f]);
    const auto refMasked = hn::And(ref, valueMask);
    alignas(64) std::int32_t next[BLOCK_LANES];
    unsigned stencilPass = 0;
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(di))) {
        const auto s = hn::Load(di, sv + i);
        const auto sp = Compare(face.func, refMasked, hn::And(s, valueMask));
        stencilPass |= MaskBits(di, sp, i);
        const auto zp = LaneMask(di, depthPass, i);
        const auto v = hn::IfThenElse(sp, hn::IfThenElse(zp, StencilOpV(face.depthPass, s, ref), StencilOpV(face.depthFail, s, ref)),
                                      StencilOpV(face.fail, s, ref));
        hn::Store(hn::Or(hn::AndNot(writeMask, s), hn::And(v, writeMask)), di, next + i);
    }
    const unsigned pass = stencilPass & depthPass & b.live;
    const bool depthWrite = key.depthWrite;
    for (unsigned m = b.live; m; m &= m - 1) { // dead lanes keep what they hold (rows are written whole)
        const int l = std::countr_zero(m);
        const bool writesDepth = depthWrite && ((pass >> l) & 1u);
        if (d24) {
            const std::uint32_t depthBits = writesDepth ? q[l] << 8 : words[l] & ~0xFFu;
            words[l] = depthBits | static_cast<std::uint32_t>(next[l]);
        } else {
            if (writesDepth) words[l] = q[l];
            stencil8[l] = static_cast<std::uint8_t>(next[l]);
        }
    }
    storePlane(b, static_cast<std::uint32_t*>(t.depth.values), t.depth.rowStride, rows, b.live, words);
    if (!d24) storePlane(b, t.stencil.values, t.stencil.rowStride, rows, b.live, stencil8);
    b.live = pass;
    return pass != 0;
}

/// Every live lane passed its tests: it counts as written.
bool StageCountWritten(Block& b, int) noexcept {
    b.written += static_cast<std::uint64_t>(std::popcount(b.live));
    return true;
}

/// Blending on the destination as the format reads it, conversion with the
/// dither threshold or ½, the logic op, the write mask, the store — one sample
/// per pixel, any colour format (ColorPixel.h's layouts).
template <ColorFormat F>
bool StageColorOut(Block& b, int) noexcept {
    const DrawState& ds = *b.ds;
    const FragmentKey& key = ds.key;
    constexpr ColorLayout layout = colorLayout(F); // shifts and widths are constants
    const ColorSurface& cs = b.target->color;
    const auto bytes = static_cast<std::size_t>(layout.bytes);
    auto pixel = [&](int l) {
        return cs.pixels + static_cast<std::size_t>(b.y0 + (l >> 2)) * cs.rowStride +
               static_cast<std::size_t>(b.x0 + (l & 3)) * bytes;
    };
    alignas(64) std::uint32_t old[BLOCK_LANES] = {};
    alignas(64) std::uint32_t out[BLOCK_LANES];
    // 32-bit pixels: by rows (wholeRows).
    const bool rows = bytes == 4 && wholeRows(b) && HWY_TARGET != HWY_SCALAR; // one-lane vectors have no rows
    if (!rows) {
        for (unsigned m = b.live; m; m &= m - 1) {
            const int l = std::countr_zero(m);
            old[l] = loadRaw(layout, pixel(l));
        }
    }
    // The dither threshold depends on (x mod 4, y mod 4) only, and blocks start at multiples of 4.
    static const DitherTable dither;
    const float* threshold = key.dither ? dither.bayer : dither.half;

    const hn::ScalableTag<float> df;
    const hn::RebindToUnsigned<decltype(df)> du;
    const hn::RebindToSigned<decltype(df)> di;
    using VF = hn::Vec<decltype(df)>;
    const bool blend = key.blending();
    const BlendState& bs = ds.state.blend;
    for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(df))) {
#if HWY_TARGET == HWY_SCALAR
        const auto oldV = hn::Load(du, old + i);
#else
        const auto oldV = rows ? LoadRows(du, pixel(0), cs.rowStride, i) : hn::Load(du, old + i);
#endif
        VF c[4];
        for (int k = 0; k < 4; ++k) c[k] = hn::Load(df, b.color[k] + i);
        if (blend) {
            VF s[4], d[4];
            for (int k = 0; k < 4; ++k) s[k] = Saturate(df, c[k]);
            for (int ch = 0; ch < 4; ++ch) {
                if (layout.bits[ch]) {
                    const auto bits = hn::And(hn::ShiftRightSame(oldV, layout.shift[ch]),
                                              hn::Set(du, channelMax(layout, ch)));
                    d[ch] = hn::Mul(hn::ConvertTo(df, hn::BitCast(di, bits)),
                                    hn::Set(df, 1.0f / static_cast<float>(channelMax(layout, ch))));
                } else {
                    d[ch] = hn::Set(df, ch == 3 ? 1.0f : 0.0f);
                }
            }
            if (layout.luminance) d[1] = d[2] = d[0];
            for (int ch = 0; ch < 3; ++ch)
                c[ch] = BlendEquationV(bs.colorEquation, s[ch], BlendFactorV(df, bs.srcColor, ch, s, d, ds.blendColor),
                                       d[ch], BlendFactorV(df, bs.dstColor, ch, s, d, ds.blendColor));
            c[3] = BlendEquationV(bs.alphaEquation, s[3], BlendFactorV(df, bs.srcAlpha, 3, s, d, ds.blendColor), d[3],
                                  BlendFactorV(df, bs.dstAlpha, 3, s, d, ds.blendColor));
        }
        // packColor: q = (uint) (saturate(c)·max + t) per channel, shifted into place.
        const auto t = hn::Load(df, threshold + i);
        auto raw = hn::Zero(du);
        for (int ch = 0; ch < 4; ++ch) {
            if (!layout.bits[ch]) continue;
            const auto q = hn::ConvertTo(
                di, hn::Add(hn::Mul(Saturate(df, c[ch]), hn::Set(df, static_cast<float>(channelMax(layout, ch)))), t));
            raw = hn::Or(raw, hn::ShiftLeftSame(hn::BitCast(du, q), layout.shift[ch]));
        }
        if (key.logic()) raw = LogicOpV(ds.state.logicOp, raw, oldV);
        const auto bits = hn::Set(du, ds.colorWriteBits);
        const auto stored = hn::Or(hn::AndNot(bits, oldV), hn::And(raw, bits));
        hn::Store(rows ? hn::IfThenElse(LaneMask(du, b.live, i), stored, oldV) : stored, du, out + i);
    }
    if (rows) {
        for (int j = 0; j < 4; ++j)
            if ((b.live >> (4 * j)) & 0xFu) std::memcpy(pixel(4 * j), out + 4 * j, 16);
    } else {
        for (unsigned m = b.live; m; m &= m - 1) {
            const int l = std::countr_zero(m);
            storeRaw(layout, pixel(l), out[l]);
        }
    }
    return true;
}

template bool StageColorOut<ColorFormat::RGBA8>(Block&, int) noexcept;
template bool StageColorOut<ColorFormat::RGB8>(Block&, int) noexcept;
template bool StageColorOut<ColorFormat::RGB565>(Block&, int) noexcept;
template bool StageColorOut<ColorFormat::RGBA4444>(Block&, int) noexcept;
template bool StageColorOut<ColorFormat::RGBA5551>(Block&, int) noexcept;
template bool StageColorOut<ColorFormat::L8>(Block&, int) noexcept;
template bool StageColorOut<ColorFormat::A8>(Block&, int) noexcept;

/// The stencil test, multisampled targets: writeFragment per live lane, the
/// very code of the generic program.
bool StageWriteScalar(Block& b, int) noexcept {
    const DrawState& ds = *b.ds;
    const unsigned samples = ds.key.samples > 1 ? firstSamples(MAX_SAMPLES) : 1u;
    for (unsigned m = b.live; m; m &= m - 1) {
        const int l = std::countr_zero(m);
        const std::int64_t e[3] = {b.edge[0][l], b.edge[1][l], b.edge[2][l]};
        const float c[4] = {b.color[0][l], b.color[1][l], b.color[2][l], b.color[3][l]};
        if (writeFragment<GenericSpec>(*b.tri, ds, *b.target, b.x0 + (l & 3), b.y0 + (l >> 2), e, b.depth[l], samples,
                                       c))
            ++b.written;
    }
    return true;
}

} // namespace tessera::rast::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();
