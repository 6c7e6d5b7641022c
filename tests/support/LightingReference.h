// LightingReference: the OpenGL ES 1.1 lighting equation (§2.12.1, "Lighting
// Operation") and the normal transformation it is fed by (§2.11.3, "Normal
// Transformation"), evaluated for one point in double precision. Written from
// the specification, not from the library's code (src/vertex/Lighting.cpp), so
// that the rasterizer can be checked against an independent statement of what
// it must compute. Used by tests/rasterizer/LightingReferenceTest.cpp; meant to
// be reusable (e.g. by a comparison against Mesa). Public rasterizer headers only.
//
// Conventions (those of rasterizer/Uniforms.h): lights and all vectors are in
// eye space, the eye is at the origin looking down −z; a light with
// position.w = 0 is directional and shines from position.xyz towards the
// origin; spotCutoff = 180 means "not a spot light"; colours are RGBA.
#pragma once

#include <rasterizer/PipelineState.h>
#include <rasterizer/Uniforms.h>

#include <array>

namespace tessera::test {

using RefVec3 = std::array<double, 3>;
using RefVec4 = std::array<double, 4>;

/// The eye-space position M·p of an object-space point (homogeneous, as given).
RefVec4 referenceEyePosition(const rast::Mat4& modelView, const RefVec4& objectPosition);

/// The eye-space normal n' = (n_x n_y n_z)·M⁻¹ of §2.11.3, M the upper-left 3×3
/// of the model-view (i.e. n' = M⁻ᵀ·n), *before* rescaling and normalization
/// (referenceLighting applies those per the state's flags). M must be invertible.
RefVec3 referenceEyeNormal(const rast::Mat4& modelView, const RefVec3& objectNormal);

/// The normal the lighting equation uses, from n' (referenceEyeNormal) as
/// §2.11.3 specifies: with GL_RESCALE_NORMAL n'' = f·n', f = 1/sqrt(m31² + m32²
/// + m33²) with m_ij the elements of M⁻¹ (row i, column j, 1-based; M =
/// uniforms.modelView's upper 3×3); with GL_NORMALIZE n = n''/|n''| (a zero
/// normal stays zero). Normalizing makes rescaling irrelevant, so with both on
/// the result is the normalized n'.
RefVec3 referenceLightingNormal(const rast::PipelineState& state, const rast::Uniforms& uniforms,
                                const RefVec3& eyeNormal);

/// The primary colour of one point (§2.12.1), clamped to [0, 1] as the
/// "Clamping or Masking" subsection of §2.12 requires after lighting.
///
///   eyePosition  the point's eye-space position V (homogeneous; divided by w)
///   eyeNormal    n' as referenceEyeNormal returns it (rescaling and
///                normalization are applied here, per state.rescaleNormal and
///                state.normalize)
///   vertexColor  the current/vertex colour: a_cm and d_cm under colour
///                material, and the result when lighting is off
///   backFacing   the point belongs to a back-facing polygon: with two-sided
///                lighting its colour is the back colour, lit with −n
///
/// Degenerate attenuation: the spec leaves 1/(k0 + k1·d + k2·d²) undefined when
/// the denominator is ≤ 0 (e.g. k0 = k1 = k2 = 0). The reference then lets the
/// light contribute nothing at all (ambient included), the rasterizer's
/// documented choice (src/vertex/Lighting.cpp), rather than produce Inf/NaN.
RefVec4 referenceLighting(const rast::PipelineState& state, const rast::Uniforms& uniforms,
                          const RefVec4& eyePosition, const RefVec3& eyeNormal, const RefVec4& vertexColor,
                          bool backFacing);

} // namespace tessera::test
