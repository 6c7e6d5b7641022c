// Fog (GLES 1.1 §3.8): blends the fragment's RGB towards the fog colour by
// f computed from the eye distance z (|z_eye|, interpolated per fragment):
//     LINEAR f = (end − z)/(end − start),  EXP f = e^(−d·z),  EXP2 f = e^(−(d·z)²)
//     C' = f·C + (1 − f)·C_fog,  f clamped to [0, 1]; alpha is unchanged.
// Defined results at the edges (DESIGN.md promise 2):
//   * LINEAR with start == end: no fog nearer than end, full fog at and beyond;
//   * d = 0 gives f = 1 exactly (no fog); a huge d gives f = 0 exactly;
//   * a NaN product (d = ∞ at z = 0) counts as distance 0: no fog. Never NaN.
// Called by the fragment programs (fragment/FragmentProgram.h) after the texture environment.
#pragma once

#include <rasterizer/PipelineState.h>

#include <cmath>

namespace tessera::rast {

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

inline void applyFog(float f, const float fogColor[4], float c[4]) noexcept {
    if (f == 1.0f) return; // exact: no fog leaves the colour bit-identical
    for (int i = 0; i < 3; ++i) c[i] = f * c[i] + (1.0f - f) * fogColor[i];
}

} // namespace tessera::rast
