// FastSpec: the Spec (FragmentProgram.h) of a fast instance — one whose key's
// control decisions are compile-time constants, so the compiler keeps only the
// stages the state calls for. Functions and factors that are mere values
// (depth func, blend factors, texture filters) stay run-time arguments.
//
// An instance serves a key exactly when matches() says so; any other key runs
// the generic path. Which instances exist is decided by measurement
// (tests/bench/FragmentProgramBench.cpp, see docs/fragment-ops.md).
#pragma once

#include "fragment/FragmentProgram.h"

namespace tessera::rast {

/// One sample per pixel; smooth, perspective-correct, no fog, alpha test, stencil,
/// dither or logic op, every channel of format F written; `Textured`: unit 0
/// alone, 2D, MODULATE (never a cube map, GL_COMBINE or a projective clip).
template <ColorFormat F, bool Textured, bool DepthTest, bool DepthWrite, bool Blend>
struct FastSpec {
    static constexpr ColorFormat format(const FragmentKey&) noexcept { return F; }
    static constexpr bool colorOut(const FragmentKey&) noexcept { return true; }
    static constexpr bool color(const FragmentKey&) noexcept { return true; }
    static constexpr bool smooth(const FragmentKey&) noexcept { return true; }
    static constexpr bool perspective(const FragmentKey&) noexcept { return true; }
    static constexpr bool textured(const FragmentKey&, int u) noexcept { return Textured && u == 0; }
    static constexpr TexEnvMode envMode(const FragmentKey&, int) noexcept { return TexEnvMode::Modulate; }
    static constexpr bool cube(const FragmentKey&, int) noexcept { return false; }
    static constexpr bool qClip(const FragmentKey&, int) noexcept { return false; }
    static constexpr FogMode fog(const FragmentKey&) noexcept { return FogMode::None; }
    static constexpr FogSource fogSource(const FragmentKey&) noexcept { return FogSource::EyeZ; }
    static constexpr bool perPixelLighting(const FragmentKey&) noexcept { return false; }
    static constexpr bool alphaTest(const FragmentKey&) noexcept { return false; }
    static constexpr bool stencil(const FragmentKey&) noexcept { return false; }
    static constexpr bool depthTest(const FragmentKey&) noexcept { return DepthTest; }
    static constexpr bool depthWrite(const FragmentKey&) noexcept { return DepthWrite; }
    static constexpr bool blend(const FragmentKey&) noexcept { return Blend; }
    static constexpr bool dither(const FragmentKey&) noexcept { return false; }
    static constexpr bool logicOp(const FragmentKey&) noexcept { return false; }
    static constexpr bool fullMask(const FragmentKey&) noexcept { return true; }
    static constexpr int samples(const FragmentKey&) noexcept { return 1; }
    static constexpr bool sampleCoverage(const FragmentKey&) noexcept { return false; }
    static constexpr bool alphaToCoverage(const FragmentKey&) noexcept { return false; }
    static constexpr bool alphaToOne(const FragmentKey&) noexcept { return false; }
    static constexpr bool coverageMask(const FragmentKey&) noexcept { return false; }

    static bool matches(const FragmentKey& k) noexcept {
        const ColorLayout l = colorLayout(F);
        std::uint8_t all = 0;
        for (int ch = 0; ch < 4; ++ch)
            if (l.bits[ch]) all = static_cast<std::uint8_t>(all | (1u << ch));
        if (k.colorFormat != static_cast<std::uint8_t>(F) || k.colorMask != all || k.dither || k.samples != 1)
            return false;
        if (!k.color || !k.smooth || !k.perspective || k.fog != 0 || k.alphaTest() || k.stencil || k.logic() ||
            k.perPixelLighting || k.texQClip != 0)
            return false;
        for (int u = 0; u < MAX_TEXTURE_UNITS; ++u)
            if (k.textured(u) != textured(k, u)) return false;
        if (Textured && (k.texEnv[0] != static_cast<std::uint8_t>(TexEnvMode::Modulate) || k.cube(0))) return false;
        return k.depthTest() == DepthTest && k.depthWrite == DepthWrite && k.blending() == Blend;
    }
};

/// One fast instance: its name (stats, tests), key filter and entry point.
struct FastProgram {
    const char* name;
    bool (*matches)(const FragmentKey&) noexcept;
    RasterizeFn rasterize;
};

template <class S>
constexpr FastProgram fastProgram(const char* name) noexcept {
    return {name, &S::matches, &rasterizeWith<S>};
}

/// The instances of each translation unit (split to keep builds parallel).
extern const FastProgram FAST_PROGRAMS_UNTEXTURED[4];
extern const FastProgram FAST_PROGRAMS_TEXTURED[4];

} // namespace tessera::rast
