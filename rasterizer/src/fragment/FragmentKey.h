// FragmentKey: the canonical description of what a draw's fragment stage does,
// made once per draw from its PipelineState and the target's planes. Two states
// that must produce the same pixels get the same key: everything that cannot
// change a result is folded away (STYLE.md §5, as llvmpipe's lp_fragment_shader
// variant keys do), e.g.
//
//   - an absent colour plane, or a write mask with none of the format's
//     channels, drops colour: no blending, logic op, dither or fog, and no
//     texturing or colour unless the alpha test reads them;
//   - a depth test with ALWAYS is no test (the write is kept: M3G's rule);
//   - a stencil test that can neither fail nor write is no test;
//   - ALWAYS as alpha function, COPY as logic op, and blending with
//     ONE, ZERO, ADD for colour and alpha, are off; a logic op turns blending
//     off (§4.1.9); MIN and MAX ignore their factors (stored as NONE);
//   - the multisample coverage operations exist only with per-sample coverage
//     (a multisampled target and GL_MULTISAMPLE on, §4.1.3), alpha-to-one only
//     with colour out, and a sample coverage mask keeping every sample is none;
//   - a unit's GL_COMBINE state exists only with envMode Combine: arguments
//     its function does not read are NONE, the alpha combiner is NONE with
//     DOT3_RGBA (but for its scale), alpha-combiner colour operands read as the alpha ones and a
//     DOT3 alpha function as REPLACE, a scale other than 2 or 4 is 1 (TexEnv.h).
//     Texture generation is vertex work and not in the key; the target is, and
//     the projective clip (texQClip) for 2D units only (cube maps ignore q).
//
// The key selects the fragment program (ProgramCache) and names its stages.
#pragma once

#include <rasterizer/Limits.h>
#include <rasterizer/PipelineState.h>
#include <rasterizer/Surface.h>

#include <compare>
#include <cstddef>
#include <cstdint>
#include <string>

namespace tessera::rast {

struct DrawState;

/// Where a fragment's fog comes from: the interpolated |z_eye|, the length of
/// the interpolated eye position (radial), or the interpolated per-vertex factor.
enum class FogSource : std::uint8_t { EyeZ, Radial, VertexFactor };

struct FragmentKey {
    static constexpr std::uint8_t NONE = 0xFF;
    static constexpr int COMBINE_BYTES = 16;

    std::uint8_t colorFormat = NONE;  ///< ColorFormat, NONE: no colour written
    std::uint8_t colorMask = 0;       ///< bit ch: channel ch written (format's channels only)
    bool dither = false;
    bool color = false;               ///< the primary colour is needed (colour out or alpha test)
    bool smooth = false;              ///< interpolated colour (else the provoking vertex's)
    bool perspective = false;         ///< perspective-correct varyings
    std::uint8_t texEnv[MAX_TEXTURE_UNITS] = {NONE, NONE, NONE, NONE}; ///< TexEnvMode per active unit
    std::uint8_t texTarget[MAX_TEXTURE_UNITS] = {0, 0, 0, 0}; ///< TexTarget per active unit (0 otherwise)
    /// Per unit with envMode Combine (else all NONE), the canonical combiners:
    /// [0] RGB func, [1–3] sources, [4–6] operands, [7] scale; [8–15] the same for alpha.
    std::uint8_t combine[MAX_TEXTURE_UNITS][COMBINE_BYTES] = {
        {NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE},
        {NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE},
        {NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE},
        {NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE, NONE}};
    std::uint8_t texQClip = 0;        ///< bit u: 2D unit u's texel is 0 where q ≤ 0 (TextureUnitState::projectiveClip)
    bool perPixelLighting = false;    ///< the lighting equation per fragment
    std::uint8_t fog = 0;             ///< FogMode (None = 0)
    std::uint8_t fogSource = 0;       ///< FogSource: where the fog distance or factor comes from
    std::uint8_t alphaFunc = NONE;    ///< CompareFunc; NONE: no alpha test
    bool stencil = false;
    std::uint8_t depthFunc = NONE;    ///< CompareFunc; NONE: no depth test
    bool depthWrite = false;
    std::uint8_t depthFormat = NONE;  ///< DepthFormat, when depth or stencil is used
    /// srcColor, dstColor, srcAlpha, dstAlpha (BlendFactor), colorEq, alphaEq
    /// (BlendEquation); all NONE: no blending.
    std::uint8_t blend[6] = {NONE, NONE, NONE, NONE, NONE, NONE};
    std::uint8_t logicOp = NONE;      ///< LogicOp; NONE: off
    // Multisampling (§3.2, §4.1.3)
    std::uint8_t samples = 1;         ///< the target's samples per pixel
    bool sampleCoverage = false;      ///< per-sample coverage (GL_MULTISAMPLE on a multisampled target)
    bool alphaToCoverage = false;     ///< these three only with sampleCoverage
    bool alphaToOne = false;
    bool coverageMask = false;        ///< glSampleCoverage's mask keeps fewer than all samples

    bool operator==(const FragmentKey&) const = default;

    bool hasColor() const noexcept { return colorFormat != NONE; }
    bool blending() const noexcept { return blend[4] != NONE; }
    bool textured(int unit) const noexcept { return texEnv[unit] != NONE; }
    bool cube(int unit) const noexcept { return texTarget[unit] == static_cast<std::uint8_t>(TexTarget::CubeMap); }
    bool qClip(int unit) const noexcept { return (texQClip >> unit) & 1u; }
    bool depthTest() const noexcept { return depthFunc != NONE; }
    bool alphaTest() const noexcept { return alphaFunc != NONE; }
    bool logic() const noexcept { return logicOp != NONE; }
};

struct FragmentKeyHash {
    std::size_t operator()(const FragmentKey& k) const noexcept;
};

/// The canonical key of a draw (its DrawState's planes and state, already
/// reduced to what the target has).
FragmentKey makeFragmentKey(const DrawState& ds, const Surfaces& target) noexcept;

/// Stages a program with this key runs, in pipeline order, e.g.
/// "interpolate texture0:modulate alphatest depth depthwrite blend colorwrite:rgba8";
/// a cube-map unit reads "texture1:cube:modulate", a projectively clipped one
/// "texture0:qclip:modulate", a combine unit
/// "texture0:combine(dot3rgb,replace)" (RGB, alpha function; DOT3_RGBA alone: "combine(dot3rgba)").
std::string stageList(const FragmentKey& k);

} // namespace tessera::rast
