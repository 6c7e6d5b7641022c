// DepthStencil: the storage formats of the depth/stencil plane (Surface.h,
// DepthFormat) — quantization of window z, the per-pixel depth test and write,
// the clear of a rectangle, and the polygon-offset unit r of each format.
// Called by the fragment programs (fragment/FragmentProgram.h: depth test and
// write, on worker threads, pixels of the caller's tile only), TileRasterizer
// (clears) and TriangleSetup (polygon offset).
// The stencil plane's load, masked store and operations live here too; the
// stencil *test* itself is sequenced by the fragment program (alpha → stencil → depth).
//
// Quantization (GLES 1.1 §2.11.1 and §4.1.5: window z in [0, 1] is converted to
// the buffer's fixed-point representation, z_b = round(z·(2^n − 1))): the
// fragment's depth is clamped to [0, 1] and quantized *before* the compare and
// the write, so the test compares exactly the values that would be stored.
//
// | format | stored                         | r (polygon offset unit, §3.5.5)      |
// |--------|--------------------------------|--------------------------------------|
// | D16    | uint16 round(z·65535)          | 1/(2^16 − 1): one stored step        |
// | D24S8  | uint32 round(z·(2^24−1)) << 8 | 1/(2^24 − 1): one stored step        |
// |        |   | stencil (low byte)         |                                      |
// | D32F   | float (float) z                | 2^(e − 23), e = exponent of the      |
// | D32FS8 | float + separate uint8 stencil |   primitive's largest |z| (GL 4.6 §14.6.5, D3D) |
//
// r for the unsigned formats is one quantum, 1/(2^n − 1), not 2^-n: §3.5.5 defines
// r as the smallest difference "guaranteed to remain distinct … in the depth
// buffer", and 2^-n is *less* than one quantum, so one unit of 2^-n can round to
// the same stored value (e.g. D16 at z = 0.5). With one quantum each unit moves
// the stored value by exactly one step (D3D's definition for UNORM depth).
#pragma once

#include "fragment/stages/CompareFunc.h"

#include <rasterizer/PipelineState.h>
#include <rasterizer/Surface.h>

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace tessera::rast {

inline constexpr double D16_MAX = 65535.0;
inline constexpr double D24_MAX = 16777215.0;

/// Clamps window z to [0, 1] (NaN → 0).
inline double clampDepth(double z) noexcept { return z > 0.0 ? (z < 1.0 ? z : 1.0) : 0.0; }

/// round(z·(2^n − 1)) of a clamped z, for n-bit unsigned formats (ties up).
inline std::uint32_t quantizeUnorm(double z, double maxValue) noexcept {
    return static_cast<std::uint32_t>(std::floor(clampDepth(z) * maxValue + 0.5));
}

/// Depth test and write of one fragment at (px, py) with window depth z
/// (unclamped). Returns false when the test fails (nothing is written then).
/// `test`/`write` are the draw's depth test and write enables (a plane exists).
inline bool depthTestWrite(const DepthSurface& d, int px, int py, double z, CompareFunc func, bool test,
                           bool write) noexcept {
    const std::size_t i = static_cast<std::size_t>(py) * d.rowStride + static_cast<std::size_t>(px);
    switch (d.format) {
    case DepthFormat::D16: {
        std::uint16_t* p = static_cast<std::uint16_t*>(d.values) + i;
        const auto q = static_cast<std::uint16_t>(quantizeUnorm(z, D16_MAX));
        if (test && !compare(func, q, *p)) return false;
        if (write) *p = q;
        return true;
    }
    case DepthFormat::D24S8: {
        std::uint32_t* p = static_cast<std::uint32_t*>(d.values) + i;
        const std::uint32_t q = quantizeUnorm(z, D24_MAX);
        if (test && !compare(func, q, *p >> 8)) return false;
        if (write) *p = (q << 8) | (*p & 0xFFu); // stencil bits are kept
        return true;
    }
    case DepthFormat::D32F:
    case DepthFormat::D32FS8:
    default: {
        float* p = static_cast<float*>(d.values) + i;
        const auto q = static_cast<float>(clampDepth(z));
        if (test && !compare(func, q, *p)) return false;
        if (write) *p = q;
        return true;
    }
    }
}

/// The stencil value at (px, py): D24S8's low byte or D32FS8's separate plane.
/// Expects a format with stencil (DrawState::stencilTest guarantees it).
inline std::uint8_t loadStencil(const Surfaces& t, int px, int py) noexcept {
    if (t.depth.format == DepthFormat::D24S8) {
        const std::size_t i = static_cast<std::size_t>(py) * t.depth.rowStride + static_cast<std::size_t>(px);
        return static_cast<std::uint8_t>(static_cast<const std::uint32_t*>(t.depth.values)[i] & 0xFFu);
    }
    return t.stencil.values[static_cast<std::size_t>(py) * t.stencil.rowStride + static_cast<std::size_t>(px)];
}

/// Writes the bits of `value` selected by `writeMask` (§4.2.2, glStencilMask);
/// D24S8's depth bits are kept.
inline void storeStencil(const Surfaces& t, int px, int py, std::uint8_t value, std::uint8_t writeMask) noexcept {
    if (writeMask == 0) return;
    if (t.depth.format == DepthFormat::D24S8) {
        const std::size_t i = static_cast<std::size_t>(py) * t.depth.rowStride + static_cast<std::size_t>(px);
        std::uint32_t& w = static_cast<std::uint32_t*>(t.depth.values)[i];
        const std::uint32_t old = w & 0xFFu;
        w = (w & ~0xFFu) | ((old & ~std::uint32_t{writeMask}) | (value & writeMask));
        return;
    }
    std::uint8_t& s = t.stencil.values[static_cast<std::size_t>(py) * t.stencil.rowStride + static_cast<std::size_t>(px)];
    s = static_cast<std::uint8_t>((s & ~writeMask) | (value & writeMask));
}

/// The new stencil value of operation `op` on stored value `s` (§4.1.5): INCR and
/// DECR saturate at 255 and 0, the _WRAP forms wrap modulo 256, INVERT flips bits.
inline std::uint8_t applyStencilOp(StencilOp op, std::uint8_t s, std::uint8_t ref) noexcept {
    switch (op) {
    case StencilOp::Keep: return s;
    case StencilOp::Zero: return 0;
    case StencilOp::Replace: return ref;
    case StencilOp::Incr: return s == 255 ? 255 : static_cast<std::uint8_t>(s + 1);
    case StencilOp::Decr: return s == 0 ? 0 : static_cast<std::uint8_t>(s - 1);
    case StencilOp::IncrWrap: return static_cast<std::uint8_t>(s + 1);
    case StencilOp::DecrWrap: return static_cast<std::uint8_t>(s - 1);
    case StencilOp::Invert: return static_cast<std::uint8_t>(~s);
    }
    return s;
}

/// Reads the stored depth at (px, py) back as window z in [0, 1].
double loadDepth(const DepthSurface& d, int px, int py) noexcept;

/// Clears the inclusive rectangle [x0, x1] × [y0, y1]: depth (quantized like a
/// fragment's) when `depth`, stencil when `stencil` (D24S8: the low byte of each
/// word, the depth bits kept; D32FS8: Surfaces::stencil; other formats have none).
void clearDepthStencil(const Surfaces& target, int x0, int y0, int x1, int y1, bool depth, float depthValue,
                       bool stencil, std::uint8_t stencilValue) noexcept;

/// The polygon-offset unit r (§3.5.5) for `format`; `maxAbsZ` is the largest |z|
/// of the primitive's window depths (used by the float formats only).
double depthOffsetUnit(DepthFormat format, double maxAbsZ) noexcept;

} // namespace tessera::rast
