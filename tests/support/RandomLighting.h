// RandomLighting: the seeded random inputs of the lighting tests
// (tests/rasterizer/LightingReferenceTest.cpp against the double-precision
// reference, tests/mesa/LightingDifferentialTest.cpp against Mesa) and the
// geometry that places those inputs at pixel centres: a glFrustum projection
// and an affine model-view with the double inverse of its float matrix.
//
// Shared so that both tests draw their lights, materials, normals and pixels
// the same way; where the two tests want different ranges (RandomLightLimits)
// the caller says which, and every function consumes the same random numbers
// in the same order as the copies it replaces, so a seed gives the same scene
// as before. Random numbers come from mt19937's standardised output only (the
// <random> distributions differ between standard libraries). Public rasterizer
// headers only.
#pragma once

#include "support/LightingReference.h"

#include <rasterizer/DrawCommand.h>
#include <rasterizer/PipelineState.h>
#include <rasterizer/Uniforms.h>

#include <array>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace tessera::test {

// ---------------------------------------------------------------------------
// Small double vector helpers (test-side geometry, not the equation).

inline RefVec3 add(const RefVec3& a, const RefVec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline RefVec3 sub(const RefVec3& a, const RefVec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline RefVec3 mul(const RefVec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const RefVec3& a, const RefVec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double length(const RefVec3& v);
RefVec3 unit(const RefVec3& v);

/// Deterministic random numbers from mt19937's standardised output (the
/// <random> distributions differ between standard libraries).
struct Rng {
    std::mt19937 g;
    explicit Rng(std::uint32_t seed) : g(seed) {}
    double uni() { return double(g()) / 4294967296.0; }
    double uni(double a, double b) { return a + (b - a) * uni(); }
    int pick(int n) { return int(uni() * n); }
    bool coin(double p = 0.5) { return uni() < p; }
    /// A unit vector, uniform on the sphere (rejection from the unit ball).
    RefVec3 direction();
    /// RGB each uniform in [lo, hi), alpha as given.
    rast::Vec4 color(double lo, double hi, double alpha = 1.0);
};

// ---------------------------------------------------------------------------
// Projection and model-view: placing samples at pixel centres.

/// glFrustum(−r, r, −t, t, n, f), written out from the GL definition.
struct Frustum {
    double n = 0.5, f = 60.0, r = 0.3, t = 0.3;
    rast::Mat4 matrix() const;
    /// The eye-space point at depth z (< 0) on the ray through window point
    /// (wx, wy) (y down) of a width × height viewport.
    RefVec3 eyeAt(double wx, double wy, double z, int width, int height) const;
    /// The view ray's direction (unnormalised, z = −1) through window point (wx, wy).
    RefVec3 ray(double wx, double wy, int width, int height) const { return eyeAt(wx, wy, -1.0, width, height); }
};

/// An affine model-view (float, as drawn) and the double inverse of that float
/// matrix, used only to place object positions; the reference recomputes eye
/// positions and normals from the float inputs.
struct ModelView {
    rast::Mat4 m = rast::IDENTITY;
    double inv[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    RefVec3 translation{0, 0, 0};

    /// M = T·R·S: rotation by `angle` about `axis`, scale (sx, sy, sz), then translation.
    static ModelView make(const RefVec3& axis, double angle, const RefVec3& scale, const RefVec3& translation);
    /// Recomputes inv and translation from m.
    void setInverse();
    /// Object position (float) whose eye position is `eye`.
    std::array<float, 4> objectPosition(const RefVec3& eye) const;
    /// Object normal whose eye normal (M⁻ᵀ·n) points along `eyeNormal`: n = Mᵀ·eyeNormal.
    RefVec3 objectNormal(const RefVec3& eyeNormal) const;
};

// ---------------------------------------------------------------------------
// Random lights, materials, normals and pixels.

enum class LightKind { Directional, Point, Spot };

/// What the two tests draw differently (each keeps its own, so that its seeds
/// keep their scenes).
struct RandomLightLimits {
    /// Spot cut-offs are uniform in [5°, maxSpotCutoff). The Mesa test stays
    /// ≤ 88° so that a cut-off is never near 90°, where cos(cut-off) ≈ 0 and
    /// every vertex behind the light sits on the cone's edge.
    double maxSpotCutoff = 90.0;
    /// How many of the attenuation patterns of randomAttenuation to draw from:
    /// 6 leaves out the last, (k0, k1, 0); 7 is all of them.
    int attenuationPatterns = 6;
};

/// Attenuation (k0, k1, k2), one of the patterns (1, 0, 0), (k0, k1, k2),
/// (0, k1, 0), (0, 0, k2), (0, k1, k2), (k0, 0, k2), (k0, k1, 0) (the first
/// `patterns` of them), zero terms included; none is all zero, so every one
/// gives a positive denominator at every distance > 0.
void randomAttenuation(Rng& rng, rast::LightParams& L, int patterns);

/// A light of `kind` around the sample volume (eye z in [−12, −2]); colours
/// scaled by `strength` so that a few lights rarely saturate. Positional
/// lights have w = 1, 2 or 0.5 (homogeneous positions), spots an exponent of
/// 0, 1, any in [0, 10) or any in [0, 128).
rast::LightParams randomLight(Rng& rng, LightKind kind, double strength, const RandomLightLimits& limits = {});

/// 0, 1, 5, 128 or any in [0, 128).
float randomShininess(Rng& rng);

/// Material colours (emission dim), randomShininess and a dim light-model ambient.
void randomMaterial(Rng& rng, rast::Uniforms& u);

/// The eye-space point of a positional light (w ≠ 0).
RefVec3 lightPoint(const rast::LightParams& L);
/// VP of §2.12.1: from the eye-space point V towards light L (unit), and the
/// distance to it (0 for a directional light).
RefVec3 towardsLight(const rast::LightParams& L, const RefVec3& V, double* distance = nullptr);
/// The half vector VP + (unit vector to the eye), unnormalised (§2.12.1).
RefVec3 halfVector(const rast::PipelineState& st, const RefVec3& vp, const RefVec3& V);

/// An eye-space normal for a sample at V lit by `cmd`'s lights: a third random,
/// a third facing a light, a third near a light's half vector (so that high
/// shininess shows); always random without lights.
RefVec3 randomNormal(Rng& rng, const rast::DrawCommand& cmd, const RefVec3& V);

/// `count` distinct pixels of a width × height target, in random order.
std::vector<std::pair<int, int>> randomPixels(Rng& rng, int width, int height, int count);

} // namespace tessera::test
