// The fog factor (GLES 1.1 §3.8; the chapter's equations 3.10–3.12), as every
// fragment program, the per-vertex fog option and the engine's Fog::factor()
// evaluate it — public so that plots and tests use the very same function:
//     LINEAR f = (end − z)/(end − start),  EXP f = e^(−d·z),  EXP2 f = e^(−(d·z)²)
// clamped to [0, 1]; the colour becomes f·C + (1 − f)·C_fog. Defined results at
// the edges (DESIGN.md promise 2):
//   * LINEAR with start == end: no fog nearer than end, full fog at and beyond;
//   * d = 0 gives f = 1 exactly (no fog); a huge d·z gives f = 0 exactly;
//   * a NaN product (d = ∞ at z = 0) counts as distance 0: no fog. Never NaN.
#pragma once

#include <rasterizer/PipelineState.h>

#include <cmath>

namespace tessera::rast {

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
        f = std::isnan(dz) ? 1.0f : std::exp(-dz);
        break;
    }
    case FogMode::Exp2: {
        const float dz = density * z;
        f = std::isnan(dz) ? 1.0f : std::exp(-(dz * dz));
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
