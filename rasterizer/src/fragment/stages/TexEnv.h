// Texture environment (GLES 1.1 §3.7.12, tables 3.15 and 3.16): combines the
// incoming fragment colour Cp/Ap with the filtered texel Cs/As of one unit
// according to the unit's mode and the texture's base format. Called by
// the fragment programs once per enabled unit, in unit order. Texels arrive as RGBA
// with luminance replicated in RGB (Texture.h), so Lt = R.
//
// | format | REPLACE     | MODULATE      | DECAL               | BLEND                     | ADD            |
// |--------|-------------|---------------|---------------------|---------------------------|----------------|
// | A      | Cp, As      | Cp, Ap·As     | (undefined)         | Cp, Ap·As                 | Cp, Ap·As      |
// | L      | Ls, Ap      | Cp·Ls, Ap     | (undefined)         | Cp(1−Ls)+Cc·Ls, Ap        | Cp+Ls, Ap      |
// | LA     | Ls, As      | Cp·Ls, Ap·As  | (undefined)         | Cp(1−Ls)+Cc·Ls, Ap·As     | Cp+Ls, Ap·As   |
// | RGB    | Cs, Ap      | Cp·Cs, Ap     | Cs, Ap              | Cp(1−Cs)+Cc·Cs, Ap        | Cp+Cs, Ap      |
// | RGBA   | Cs, As      | Cp·Cs, Ap·As  | Cp(1−As)+Cs·As, Ap  | Cp(1−Cs)+Cc·Cs, Ap·As     | Cp+Cs, Ap·As   |
//
// DECAL with an A, L or LA texture is undefined in GL; we pass the fragment
// through unchanged (the behaviour most implementations show). ADD clamps to 1.
#pragma once

#include <rasterizer/PipelineState.h>
#include <rasterizer/Texture.h>

namespace tessera::rast {

inline void applyTexEnv(TexEnvMode mode, TextureFormat fmt, const float tex[4], const float envColor[4],
                        float c[4]) noexcept {
    const bool hasColor = fmt != TextureFormat::Alpha;             // L, LA, RGB, RGBA
    const bool hasAlpha = fmt == TextureFormat::Alpha || fmt == TextureFormat::LuminanceAlpha ||
                          fmt == TextureFormat::RGBA;
    switch (mode) {
    case TexEnvMode::Replace:
        if (hasColor)
            for (int i = 0; i < 3; ++i) c[i] = tex[i];
        if (hasAlpha) c[3] = tex[3];
        break;
    case TexEnvMode::Modulate:
        if (hasColor)
            for (int i = 0; i < 3; ++i) c[i] *= tex[i];
        if (hasAlpha) c[3] *= tex[3];
        break;
    case TexEnvMode::Decal:
        if (fmt == TextureFormat::RGB) {
            for (int i = 0; i < 3; ++i) c[i] = tex[i];
        } else if (fmt == TextureFormat::RGBA) {
            for (int i = 0; i < 3; ++i) c[i] = c[i] * (1.0f - tex[3]) + tex[i] * tex[3];
        }
        break;
    case TexEnvMode::Blend:
        if (hasColor)
            for (int i = 0; i < 3; ++i) c[i] = c[i] * (1.0f - tex[i]) + envColor[i] * tex[i];
        if (hasAlpha) c[3] *= tex[3];
        break;
    case TexEnvMode::Add:
        if (hasColor)
            for (int i = 0; i < 3; ++i) {
                const float v = c[i] + tex[i];
                c[i] = v < 1.0f ? v : 1.0f;
            }
        if (hasAlpha) c[3] *= tex[3];
        break;
    }
}

} // namespace tessera::rast
