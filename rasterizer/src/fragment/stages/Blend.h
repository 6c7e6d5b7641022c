// Blending (GLES 1.1 §4.1.7 with OES_blend_subtract / blend_func_separate /
// blend_equation_separate and the constant colour of GL 1.4): combines the
// fragment colour S with the destination D as the colour format reads it
// (format/ColorPixel.h). Colour and alpha use separate factors and equations:
//     ADD  s·S + d·D,  SUBTRACT s·S − d·D,  REVERSE_SUBTRACT d·D − s·S,
//     MIN  min(S, D),  MAX max(S, D)   (MIN/MAX ignore the factors)
// SRC_ALPHA_SATURATE is (f, f, f, 1) with f = min(As, 1 − Ad). The result is
// clamped to [0, 1] before conversion. Called by the fragment program last, before
// the colour write mask.
#pragma once

#include <cstdint>

#include <rasterizer/PipelineState.h>

namespace tessera::rast {

/// Factor for channel `ch` (0–2 colour, 3 alpha).
inline float blendFactor(BlendFactor f, int ch, const float s[4], const float d[4], const float k[4]) noexcept {
    switch (f) {
    case BlendFactor::Zero: return 0.0f;
    case BlendFactor::One: return 1.0f;
    case BlendFactor::SrcColor: return s[ch];
    case BlendFactor::OneMinusSrcColor: return 1.0f - s[ch];
    case BlendFactor::DstColor: return d[ch];
    case BlendFactor::OneMinusDstColor: return 1.0f - d[ch];
    case BlendFactor::SrcAlpha: return s[3];
    case BlendFactor::OneMinusSrcAlpha: return 1.0f - s[3];
    case BlendFactor::DstAlpha: return d[3];
    case BlendFactor::OneMinusDstAlpha: return 1.0f - d[3];
    case BlendFactor::ConstantColor: return k[ch];
    case BlendFactor::OneMinusConstantColor: return 1.0f - k[ch];
    case BlendFactor::ConstantAlpha: return k[3];
    case BlendFactor::OneMinusConstantAlpha: return 1.0f - k[3];
    case BlendFactor::SrcAlphaSaturate: {
        if (ch == 3) return 1.0f;
        const float inv = 1.0f - d[3];
        return s[3] < inv ? s[3] : inv;
    }
    }
    return 0.0f;
}

inline float blendEquation(BlendEquation e, float s, float fs, float d, float fd) noexcept {
    switch (e) {
    case BlendEquation::Add: return s * fs + d * fd;
    case BlendEquation::Subtract: return s * fs - d * fd;
    case BlendEquation::ReverseSubtract: return d * fd - s * fs;
    case BlendEquation::Min: return s < d ? s : d;
    case BlendEquation::Max: return s > d ? s : d;
    }
    return s;
}

/// Blends s (clamped fragment colour) with d (destination) into out.
inline void applyBlend(const BlendState& b, const float s[4], const float d[4], const float k[4],
                       float out[4]) noexcept {
    for (int ch = 0; ch < 3; ++ch)
        out[ch] = blendEquation(b.colorEquation, s[ch], blendFactor(b.srcColor, ch, s, d, k), d[ch],
                                blendFactor(b.dstColor, ch, s, d, k));
    out[3] = blendEquation(b.alphaEquation, s[3], blendFactor(b.srcAlpha, 3, s, d, k), d[3],
                           blendFactor(b.dstAlpha, 3, s, d, k));
}

/// §4.1.9 logical operation of source s and destination d: raw pixels in the
/// colour format (the ops are bitwise, so whole words are per-channel ops).
/// Bits outside the format's channels are garbage; the store masks them.
inline std::uint32_t applyLogicOp(LogicOp op, std::uint32_t s, std::uint32_t d) noexcept {
    std::uint32_t r = 0;
    switch (op) {
    case LogicOp::Clear: r = 0; break;
    case LogicOp::And: r = s & d; break;
    case LogicOp::AndReverse: r = s & ~d; break;
    case LogicOp::Copy: r = s; break;
    case LogicOp::AndInverted: r = ~s & d; break;
    case LogicOp::Noop: r = d; break;
    case LogicOp::Xor: r = s ^ d; break;
    case LogicOp::Or: r = s | d; break;
    case LogicOp::Nor: r = ~(s | d); break;
    case LogicOp::Equiv: r = ~(s ^ d); break;
    case LogicOp::Invert: r = ~d; break;
    case LogicOp::OrReverse: r = s | ~d; break;
    case LogicOp::CopyInverted: r = ~s; break;
    case LogicOp::OrInverted: r = ~s | d; break;
    case LogicOp::Nand: r = ~(s & d); break;
    case LogicOp::Set: r = ~0u; break;
    }
    return r;
}

} // namespace tessera::rast
