// Sampler: texel fetch and filtering for one texture unit (GLES 1.1 §3.7.7):
// wrap modes, NEAREST / LINEAR, mipmap level selection and the two-level blend.
// Called per fragment by the fragment programs with coordinates already divided by q
// and λ already computed from the quad's derivatives (computeLod). Pure
// function of its inputs; does no texture environment (that is TexEnv.h).
#pragma once

#include <rasterizer/PipelineState.h>
#include <rasterizer/Texture.h>

namespace tessera::rast {

/// λ = log2(ρ), ρ = max(‖(∂u/∂x, ∂v/∂x)‖, ‖(∂u/∂y, ∂v/∂y)‖) in level-0 texels
/// (§3.7.7, eq. 3.18 with the scale factor approximation). Derivatives are of
/// (s, t); the texture size scales them. Non-finite input gives λ = 0.
float computeLod(const Texture& tex, float dsdx, float dtdx, float dsdy, float dtdy) noexcept;

/// Samples `tex` at (s, t) with level-of-detail λ, returning RGBA in [0, 1].
/// λ > 0 uses the minification filter, otherwise the magnification filter.
/// A mipmap filter on a texture with one level behaves as if the chain were
/// complete at level 0 (the level index is clamped to levelCount() − 1).
void sampleTexture(const Texture& tex, const TextureUnitState& unit, float s, float t,
                   float lambda, float out[4]) noexcept;

} // namespace tessera::rast
