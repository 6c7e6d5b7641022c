// Fog (GLES 1.1 §3.8): blends the fragment's RGB towards the fog colour by the
// factor f of <rasterizer/FogFunction.h>: C' = f·C + (1 − f)·C_fog; alpha is
// unchanged.
// Called by the fragment programs (fragment/FragmentProgram.h) after the texture environment.
#pragma once

#include <rasterizer/FogFunction.h>

namespace tessera::rast {

inline void applyFog(float f, const float fogColor[4], float c[4]) noexcept {
    if (f == 1.0f) return; // exact: no fog leaves the colour bit-identical
    for (int i = 0; i < 3; ++i) c[i] = f * c[i] + (1.0f - f) * fogColor[i];
}

} // namespace tessera::rast
