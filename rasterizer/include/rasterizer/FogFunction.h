// The fog factor (GLES 1.1 §3.8; the chapter's equations 3.10–3.12), as every
// fragment program, the per-vertex fog option and the engine's Fog::factor()
// evaluate it — public so that plots and tests use the very same function:
//     LINEAR f = (end − z)/(end − start),  EXP f = e^(−d·z),  EXP2 f = e^(−(d·z)²)
// clamped to [0, 1] (e^x by fogExp); the colour becomes f·C + (1 − f)·C_fog. Defined results at
// the edges (DESIGN.md promise 2):
//   * LINEAR with start == end: no fog nearer than end, full fog at and beyond;
//   * d = 0 gives f = 1 exactly (no fog); a huge d·z gives f = 0 exactly;
//   * a NaN product (d = ∞ at z = 0) counts as distance 0: no fog. Never NaN.
#pragma once

#include <rasterizer/PipelineState.h>

#include <cmath>

namespace tessera::rast {

/// e^x as fog uses it, for x ≤ 0 (and any x). Not libm's expf, whose last bit
/// differs between its implementations (glibc picks one by CPU): 2^k · 2^r with
/// k the nearest integer to x·log2 e and 2^r, |r| ≤ ½, by its Taylor series to
/// r¹¹ in double (the first term left out is below 10⁻¹³) — within one float
/// rounding of e^x, and the same result on every machine; the SIMD fragment
/// programs compute it with the same operations. Below e^−103 (2^−149) it is 0,
/// above e^88.7 ∞; NaN stays NaN.
inline float fogExp(float x) noexcept {
    if (x != x) return x;
    const double y = static_cast<double>(x) * 1.4426950408889634; // log2 e
    if (y < -149.5) return 0.0f;
    if (y > 128.0) return HUGE_VALF;
    const double k = std::floor(y + 0.5);
    const double r = (y - k) * 0.6931471805599453; // ln 2: e^(r ln 2)
    double p = 1.0 / 39916800.0;                   // 1/11!
    p = p * r + 1.0 / 3628800.0;
    p = p * r + 1.0 / 362880.0;
    p = p * r + 1.0 / 40320.0;
    p = p * r + 1.0 / 5040.0;
    p = p * r + 1.0 / 720.0;
    p = p * r + 1.0 / 120.0;
    p = p * r + 1.0 / 24.0;
    p = p * r + 1.0 / 6.0;
    p = p * r + 0.5;
    p = p * r + 1.0;
    p = p * r + 1.0;
    return static_cast<float>(std::ldexp(p, static_cast<int>(k)));
}

/// f for eye distance z ≥ 0 (|z_eye| or the radial distance, PipelineState::fogDistance).
inline float fogFactor(FogMode mode, float z, float start, float end, float density) noexcept {
    float f = 1.0f;
    switch (mode) {
    case FogMode::None: return 1.0f;
    case FogMode::Linear:
        if (start == end) return z < end ? 1.0f : 0.0f;
        f = (end - z) / (end - start);
        break;
    case FogMode::Exp: {
        const float dz = density * z;
        f = std::isnan(dz) ? 1.0f : fogExp(-dz);
        break;
    }
    case FogMode::Exp2: {
        const float dz = density * z;
        f = std::isnan(dz) ? 1.0f : fogExp(-(dz * dz));
        break;
    }
    }
    return f > 0.0f ? (f < 1.0f ? f : 1.0f) : (f == f ? 0.0f : 1.0f); // NaN → no fog
}

/// The radial eye distance |(x, y, z)| of FogDistance::Radial, in double so that
/// the squares cannot overflow (an infinite result only beyond FLT_MAX).
inline float radialDistance(float x, float y, float z) noexcept {
    const double dx = x, dy = y, dz = z;
    return static_cast<float>(std::sqrt(dx * dx + dy * dy + dz * dz));
}

} // namespace tessera::rast
