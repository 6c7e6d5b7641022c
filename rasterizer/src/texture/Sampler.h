// Sampler: texel fetch and filtering for one texture unit (GLES 1.1 §3.7.7):
// wrap modes, NEAREST / LINEAR, mipmap level selection and the two-level blend;
// and cube maps (OES_texture_cube_map, GL 1.3 §3.8.6): face selection, then the
// same filtering on that face with CLAMP_TO_EDGE. Called per fragment by the
// fragment programs with 2D coordinates already divided by q (cube coordinates
// are not divided) and λ already computed from the quad's derivatives
// (computeLod, computeCubeLod). Pure function of its inputs; does no texture
// environment (that is TexEnv.h).
#pragma once

#include <rasterizer/PipelineState.h>
#include <rasterizer/Texture.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>

namespace tessera::rast {

/// log2(ρ) as λ uses it. Not libm's log2f, whose last bit differs between its
/// implementations (glibc picks one by CPU, with FMA or without): the exponent
/// of ρ plus log2 of its mantissa m ∈ [√½, √2), by the series 2·atanh(s)/ln 2
/// with s = (m − 1)/(m + 1) to s¹¹, in double — |error| < 10⁻⁹ (the first
/// term left out is below 10⁻¹⁰), exact at powers of two, the same result on
/// every machine. ρ below FLT_MIN gives −∞, ∞ gives ∞, NaN stays NaN.
inline float lodLog2(float rho) noexcept {
    if (!(rho >= FLT_MIN)) return rho == rho ? -HUGE_VALF : rho;
    if (rho > FLT_MAX) return HUGE_VALF;
    const auto bits = std::bit_cast<std::uint32_t>(rho);
    int e = static_cast<int>(bits >> 23) - 127;
    double m = static_cast<double>(std::bit_cast<float>((bits & 0x7FFFFFu) | 0x3F800000u));
    if (m > 1.4142135623730951) {
        m *= 0.5;
        e += 1;
    }
    const double s = (m - 1.0) / (m + 1.0), s2 = s * s;
    const double series = ((((s2 * (1.0 / 11.0) + 1.0 / 9.0) * s2 + 1.0 / 7.0) * s2 + 1.0 / 5.0) * s2 + 1.0 / 3.0) * s2 + 1.0;
    return static_cast<float>(static_cast<double>(e) + s * series * 2.8853900817779268); // 2/ln 2
}

/// λ = log2(ρ), ρ = max(‖(∂u/∂x, ∂v/∂x)‖, ‖(∂u/∂y, ∂v/∂y)‖) in level-0 texels
/// (§3.7.7, eq. 3.18 with the scale factor approximation), log2 by lodLog2.
/// Derivatives are of (s, t); the texture size scales them. Non-finite input gives λ = 0.
float computeLod(const Texture& tex, float dsdx, float dtdx, float dsdy, float dtdy) noexcept;

/// Samples `tex` at (s, t) with level-of-detail λ, returning RGBA in [0, 1].
/// λ > 0 uses the minification filter, otherwise the magnification filter.
/// A mipmap filter on a texture with one level behaves as if the chain were
/// complete at level 0 (the level index is clamped to levelCount() − 1).
void sampleTexture(const Texture& tex, const TextureUnitState& unit, float s, float t,
                   float lambda, float out[4]) noexcept;

/// A cube-map direction's face (0 … 5 = +X, −X, +Y, −Y, +Z, −Z) and (s, t) on it.
struct CubeFaceCoord {
    int face = 0;
    float s = 0.5f, t = 0.5f;
};

/// Face selection (table 3.19): the major axis is the component of largest
/// magnitude (ties prefer x, then y), its sign picks the face; with that face's
/// (sc, tc, ma), s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2.
///   +X: (−rz, −ry, rx)  −X: (rz, −ry, rx)  +Y: (rx, rz, ry)
///   −Y: (rx, −rz, ry)   +Z: (rx, −ry, rz)  −Z: (−rx, −ry, rz)
/// The zero vector (and any NaN component) gives +X at its centre (½, ½).
CubeFaceCoord cubeFaceCoord(float rx, float ry, float rz) noexcept;

/// λ of a quad of cube directions r[p] (pixel 0 top-left, 1 its right, 2 below):
/// the four are projected on pixel 0's face (each by its own |component| on that
/// face's axis) and λ is computeLod of those (s, t) differences in face texels.
/// A neighbour on another face thus gives a large but finite λ at edges.
float computeCubeLod(const Texture& tex, const float r[4][3]) noexcept;

/// Samples cube map `tex` in direction (rx, ry, rz): face and (s, t) by
/// cubeFaceCoord, then filtering as sampleTexture on that face's chain with
/// CLAMP_TO_EDGE in both directions (unit.wrapS/T are ignored).
void sampleCube(const Texture& tex, const TextureUnitState& unit, float rx, float ry, float rz, float lambda,
                float out[4]) noexcept;

} // namespace tessera::rast
