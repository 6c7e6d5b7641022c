// Fixed-function state of one draw: everything that selects *what* the pipeline
// does (GLES 1.1 enables, modes, functions and factors). The values the selected
// code merely uses (matrices, colours, references) are in Uniforms.h.
//
// The rasterizer reduces this to its own internal keys; callers set it freely.
// IMPORTANT: a field added here must be honoured by src/ (vertex and fragment
// stages) and covered by a test.
#pragma once

#include <rasterizer/Limits.h>

#include <array>
#include <cstdint>

namespace tessera::rast {

enum class CompareFunc : std::uint8_t { Never, Less, Equal, LEqual, Greater, NotEqual, GEqual, Always };

enum class BlendFactor : std::uint8_t {
    Zero, One,
    SrcColor, OneMinusSrcColor, DstColor, OneMinusDstColor,
    SrcAlpha, OneMinusSrcAlpha, DstAlpha, OneMinusDstAlpha,
    ConstantColor, OneMinusConstantColor, ConstantAlpha, OneMinusConstantAlpha,
    SrcAlphaSaturate
};
enum class BlendEquation : std::uint8_t { Add, Subtract, ReverseSubtract, Min, Max };

enum class CullMode : std::uint8_t { None, Back, Front };
enum class FrontFace : std::uint8_t { CCW, CW };
enum class ShadeModel : std::uint8_t { Smooth, Flat };
/// GLES 1.1 §2.6.1: points, the three line types and the three triangle types.
enum class Primitive : std::uint8_t {
    Triangles, TriangleStrip, TriangleFan,
    Points, Lines, LineStrip, LineLoop
};

/// GLES 1.1 texture environment functions (§3.7.12, table 3.16); Combine is
/// GL_COMBINE (tables 3.17, 3.18), configured by TextureUnitState::combineRgb/Alpha.
enum class TexEnvMode : std::uint8_t { Replace, Modulate, Decal, Blend, Add, Combine };
/// The texture target a unit samples (OES_texture_cube_map).
enum class TexTarget : std::uint8_t { Texture2D, CubeMap };
/// Texture-coordinate generation (GL 1.3 §2.10.4; REFLECTION_MAP and NORMAL_MAP
/// from OES_texture_cube_map). See TextureUnitState::texGen.
enum class TexGenMode : std::uint8_t { None, ObjectLinear, EyeLinear, SphereMap, ReflectionMap, NormalMap };

/// GL_COMBINE functions (GLES 1.1 table 3.17), on arguments Arg0, Arg1, Arg2:
/// Replace: Arg0; Modulate: Arg0·Arg1; Add: Arg0 + Arg1; AddSigned: Arg0 + Arg1 − ½;
/// Interpolate: Arg0·Arg2 + Arg1·(1 − Arg2); Subtract: Arg0 − Arg1;
/// Dot3Rgb/Dot3Rgba: 4·Σ_{r,g,b}(Arg0 − ½)(Arg1 − ½) in every channel (Rgba also
/// in alpha, the alpha combiner then ignored but for its scale). RGB functions
/// only: Dot3* (in the alpha combiner they act as Replace).
enum class CombineFunc : std::uint8_t { Replace, Modulate, Add, AddSigned, Interpolate, Subtract, Dot3Rgb, Dot3Rgba };
/// Where an argument comes from (table 3.18): this unit's texel (in the texture's
/// base format, table 3.15), Uniforms::envColors[unit], the fragment's primary
/// colour (before texturing), or the previous unit's result (unit 0: primary).
enum class CombineSource : std::uint8_t { Texture, Constant, PrimaryColor, Previous };
/// How an argument reads its source: C, 1 − C, A, 1 − A (alpha combiners: the
/// colour operands are not allowed; SrcColor reads as SrcAlpha, OneMinusSrcColor
/// as OneMinusSrcAlpha).
enum class CombineOperand : std::uint8_t { SrcColor, OneMinusSrcColor, SrcAlpha, OneMinusSrcAlpha };

/// One GL_COMBINE combiner (the RGB or the alpha one) of a unit.
struct TexCombine {
    CombineFunc func = CombineFunc::Modulate;
    std::array<CombineSource, 3> source{CombineSource::Texture, CombineSource::Previous, CombineSource::Constant};
    std::array<CombineOperand, 3> operand{CombineOperand::SrcColor, CombineOperand::SrcColor,
                                          CombineOperand::SrcAlpha};
    std::uint8_t scale = 1; ///< RGB_SCALE / ALPHA_SCALE: 1, 2 or 4 (others read as 1); result clamped to [0, 1]
};
/// GL's initial alpha combiner: MODULATE of (Texture, Previous, Constant), all SRC_ALPHA.
inline constexpr TexCombine DEFAULT_ALPHA_COMBINE{
    CombineFunc::Modulate,
    {CombineSource::Texture, CombineSource::Previous, CombineSource::Constant},
    {CombineOperand::SrcAlpha, CombineOperand::SrcAlpha, CombineOperand::SrcAlpha},
    1};
enum class TexFilter : std::uint8_t {
    Nearest, Linear,
    NearestMipmapNearest, LinearMipmapNearest, NearestMipmapLinear, LinearMipmapLinear
};
enum class TexWrap : std::uint8_t { Repeat, ClampToEdge, MirroredRepeat };

enum class FogMode : std::uint8_t { None, Linear, Exp, Exp2 };
/// The eye distance fog is computed from (§3.8 allows either): |z_eye| (GL's
/// usual approximation) or the radial distance |(x, y, z)_eye| from the eye.
enum class FogDistance : std::uint8_t { EyeZ, Radial };

/// The 16 logical operations of §4.1.9 (glLogicOp), on the colour buffer's bits:
/// s is the fragment's colour converted to the buffer's format, d the stored one.
enum class LogicOp : std::uint8_t {
    Clear, And, AndReverse, Copy, AndInverted, Noop, Xor, Or,
    Nor, Equiv, Invert, OrReverse, CopyInverted, OrInverted, Nand, Set
};

/// Stencil operations (§4.1.5; INCR_WRAP and DECR_WRAP from OES_stencil_wrap).
enum class StencilOp : std::uint8_t { Keep, Zero, Replace, Incr, Decr, IncrWrap, DecrWrap, Invert };

/// One face's stencil test: the compare function and what to write when the
/// stencil test fails, the depth test fails, or both pass.
struct StencilFaceState {
    CompareFunc func = CompareFunc::Always;
    StencilOp fail = StencilOp::Keep, depthFail = StencilOp::Keep, depthPass = StencilOp::Keep;
};

/// The stencil test with separate front and back faces (as M3G 2.0's Stencil
/// and GL 2.0's glStencilFuncSeparate; GLES 1.1 has one set for both). Points
/// and lines are front-facing. Needs a stencil plane (D24S8 or D32FS8 with a
/// StencilSurface); without one the test is off (§4.1.5).
struct StencilState {
    bool enabled = false;
    StencilFaceState front{}, back{};
};

struct BlendState {
    bool enabled = false;
    BlendFactor srcColor = BlendFactor::One, dstColor = BlendFactor::Zero;
    BlendFactor srcAlpha = BlendFactor::One, dstAlpha = BlendFactor::Zero;
    BlendEquation colorEquation = BlendEquation::Add, alphaEquation = BlendEquation::Add;
};

struct TextureUnitState {
    bool enabled = false;           ///< needs Uniforms::textures[unit] and a texCoord stream (or texGen)
    /// Which kind of texture the unit samples. A bound texture of the other kind
    /// (Texture::isCube() differs) leaves the unit disabled, as an incomplete
    /// texture does in GL (§3.7.10). Cube maps sample (s, t, r) without a divide
    /// by q and ignore wrapS/wrapT (always CLAMP_TO_EDGE on the selected face);
    /// see src/texture/Sampler.h for face selection and λ.
    TexTarget target = TexTarget::Texture2D;
    /// Texture-coordinate generation, before the texture matrix (GL 1.3 §2.10.4):
    ///  - ObjectLinear: coord_i = texGenPlanes[unit][i] · object position, i = s, t, r, q;
    ///  - EyeLinear: coord_i = texGenPlanes[unit][i] · eye position (planes in eye space);
    ///  - SphereMap: r = u − 2n(n·u), m = 2√(rx² + ry² + (rz + 1)²), (rx/m + ½, ry/m + ½, 0, 1);
    ///  - ReflectionMap: (r, 1) with r as for SphereMap;
    ///  - NormalMap: (n, 1);
    /// u the unit vector from the eye to the vertex, n the eye-space normal (the
    /// normal stream or Uniforms::normal through the normal matrix, normalized or
    /// rescaled as for lighting). None: the texCoord stream (or (0, 0, 0, 1)).
    TexGenMode texGen = TexGenMode::None;
    TexEnvMode envMode = TexEnvMode::Modulate;
    /// GL_COMBINE's combiners, used only when envMode is Combine.
    TexCombine combineRgb{};
    TexCombine combineAlpha = DEFAULT_ALPHA_COMBINE;
    TexFilter minFilter = TexFilter::LinearMipmapLinear;
    TexFilter magFilter = TexFilter::Linear; ///< only Nearest or Linear are meaningful
    TexWrap wrapS = TexWrap::Repeat, wrapT = TexWrap::Repeat;
    /// OES_point_sprite GL_COORD_REPLACE_OES: with PipelineState::pointSprite on,
    /// points replace this unit's (s, t) by the sprite coordinates (0 → 1 across
    /// the square, t = 0 on the top row; see src/primitive/PointLineSetup.h).
    bool coordReplace = false;
    /// Projective clip (Tessera, for projected textures): a 2D unit's texel is
    /// (0, 0, 0, 0) — then read through the texture's base format as any texel —
    /// where the fragment's interpolated q ≤ 0, i.e. behind the projector, instead
    /// of the texture sampled at (s/q, t/q). Ignored by cube maps.
    bool projectiveClip = false;
};

struct PipelineState {
    // Primitive assembly and rasterization (GLES 1.1 §2.12, §3.5)
    CullMode cull = CullMode::Back;
    FrontFace frontFace = FrontFace::CCW;
    ShadeModel shadeModel = ShadeModel::Smooth;
    bool perspectiveCorrection = true;
    float depthOffsetFactor = 0.0f, depthOffsetUnits = 0.0f; ///< glPolygonOffset; 0,0 = off (polygons only)
    bool pointSprite = false;          ///< GL_POINT_SPRITE_OES (§3.3 + OES_point_sprite)
    /// User clip planes (§2.11): bit i enables Uniforms::clipPlanes[i], i < MAX_CLIP_PLANES.
    std::uint8_t clipPlaneMask = 0;

    // Lighting (§2.12.1). Off: the primary colour is the colour stream (or Uniforms::color).
    bool lighting = false;
    bool twoSidedLighting = false;
    bool localViewer = false;          ///< GL_LIGHT_MODEL_LOCAL_VIEWER (M3G localCameraLighting)
    bool colorMaterial = false;        ///< vertex colour tracks ambient and diffuse
    bool normalize = true;             ///< GL_NORMALIZE
    /// GL_RESCALE_NORMAL: transformed normals multiplied by 1/|third row of the
    /// inverse model-view| (undoing a uniform scale), cheaper than normalizing;
    /// with GL_NORMALIZE on as well, normalizing wins.
    bool rescaleNormal = false;
    /// Quality option: the lighting equation per fragment from interpolated eye
    /// position and normal (renormalized) instead of per vertex. Smooth shading
    /// only (flat shading lights the provoking vertex).
    bool perPixelLighting = false;
    int lightCount = 0;                ///< lights [0, lightCount) of Uniforms::lights are on

    // Texturing (§3.7)
    std::array<TextureUnitState, MAX_TEXTURE_UNITS> textureUnits{};

    // Fog (§3.8): per fragment from the interpolated eye distance (exact: |z_eye|
    // and the eye position are linear over a triangle), or as the fast option
    // per vertex, the factor interpolated.
    FogMode fog = FogMode::None;
    FogDistance fogDistance = FogDistance::EyeZ;
    bool fogPerVertex = false;

    // Multisampling (§3.2, §4.1.3); only with a multisampled target (Surfaces::samples > 1).
    /// GL_MULTISAMPLE: off, a multisampled target is rasterized with one sample
    /// at the pixel centre that covers (and takes the depth of) all its samples.
    bool multisample = true;
    bool sampleAlphaToCoverage = false; ///< the fragment's alpha masks its samples: round(4·α) of them
    bool sampleAlphaToOne = false;      ///< then its alpha becomes 1
    bool sampleCoverage = false;        ///< Uniforms::sampleCoverageValue masks the samples

    // Per-fragment operations, in GLES order (§4.1)
    bool scissorTest = false;
    CompareFunc alphaFunc = CompareFunc::Always;
    StencilState stencil{};
    bool depthTest = true;
    CompareFunc depthFunc = CompareFunc::LEqual;
    bool depthWrite = true;            ///< M3G: writes depth even when depthTest is false
    BlendState blend{};
    /// GL_COLOR_LOGIC_OP: when enabled it replaces blending (§4.1.9: "if the logic
    /// operation is enabled … blending is ignored"). Copy is the same as off.
    bool logicOpEnabled = false;
    LogicOp logicOp = LogicOp::Copy;
    std::array<bool, 4> colorWriteMask{true, true, true, true}; ///< R, G, B, A
    /// GL_DITHER (§4.1.8): an ordered 4×4 dither picks, per channel, one of the
    /// two representable values nearest the colour. Off (the default here, unlike
    /// GL's initial state, as M3G's DITHER hint is off unless asked for): rounded to
    /// nearest, so the result never depends on the pixel's position.
    bool dither = false;
};

} // namespace tessera::rast
