// The canonical fragment key (see FragmentKey.h for the folding rules).
#include "fragment/FragmentKey.h"

#include "bin/DrawState.h"
#include "format/ColorPixel.h"
#include "fragment/stages/TexEnv.h"
#include "raster/SamplePattern.h"

#include <cstring>
#include <type_traits>

namespace tessera::rast {

namespace {

constexpr std::uint8_t u8(auto e) noexcept { return static_cast<std::uint8_t>(e); }

/// A face's stencil state that can change nothing: passes always and writes nothing.
bool inertFace(const StencilFaceState& f, std::uint8_t writeMask) noexcept {
    if (f.func != CompareFunc::Always) return false;
    if (writeMask == 0) return true;
    // Func ALWAYS never takes the fail operation; depth-fail and depth-pass remain.
    return f.depthFail == StencilOp::Keep && f.depthPass == StencilOp::Keep;
}

/// The canonical bytes of one combiner (FragmentKey.h): func, 3 sources, 3 operands, scale.
void foldCombine(const TexCombine& c, bool alpha, std::uint8_t out[8]) noexcept {
    CombineFunc f = c.func;
    if (alpha && (f == CombineFunc::Dot3Rgb || f == CombineFunc::Dot3Rgba)) f = CombineFunc::Replace;
    out[0] = u8(f);
    const int n = combineArgCount(f);
    for (int i = 0; i < 3; ++i) {
        const auto si = static_cast<std::size_t>(i);
        CombineOperand op = c.operand[si];
        if (alpha && op == CombineOperand::SrcColor) op = CombineOperand::SrcAlpha;
        if (alpha && op == CombineOperand::OneMinusSrcColor) op = CombineOperand::OneMinusSrcAlpha;
        out[1 + i] = i < n ? u8(c.source[si]) : FragmentKey::NONE;
        out[4 + i] = i < n ? u8(op) : FragmentKey::NONE;
    }
    out[7] = static_cast<std::uint8_t>(combineScale(c.scale));
}

} // namespace

std::size_t FragmentKeyHash::operator()(const FragmentKey& k) const noexcept {
    // FNV-1a over the bytes; the key has no padding (all members are bytes).
    static_assert(std::has_unique_object_representations_v<FragmentKey>, "FragmentKey must stay padding-free");
    unsigned char bytes[sizeof(FragmentKey)];
    std::memcpy(bytes, &k, sizeof bytes);
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ull;
    return static_cast<std::size_t>(h);
}

FragmentKey makeFragmentKey(const DrawState& ds, const Surfaces& target) noexcept {
    const PipelineState& st = ds.state;
    FragmentKey k;

    // Colour out: a plane and at least one of its channels enabled.
    if (target.color.pixels) {
        const ColorLayout l = colorLayout(target.color.format);
        std::uint8_t mask = 0;
        for (int ch = 0; ch < 4; ++ch)
            if (st.colorWriteMask[static_cast<std::size_t>(ch)] && l.bits[ch]) mask |= u8(1u << ch);
        if (mask) {
            k.colorFormat = u8(target.color.format);
            k.colorMask = mask;
        }
    }
    if (st.alphaFunc != CompareFunc::Always) k.alphaFunc = u8(st.alphaFunc);
    k.samples = u8(ds.samples);
    if (ds.samples > 1 && st.multisample) {
        k.sampleCoverage = true;
        k.alphaToCoverage = st.sampleAlphaToCoverage;
        k.alphaToOne = st.sampleAlphaToOne && k.hasColor();
        k.coverageMask = st.sampleCoverage && ds.sampleCoverageMask != firstSamples(MAX_SAMPLES);
    }
    k.color = k.hasColor() || k.alphaTest() || k.alphaToCoverage;

    if (k.color) {
        k.smooth = ds.colorOffset >= 0;
        k.perPixelLighting = ds.lighting != nullptr;
        for (int u = 0; u < MAX_TEXTURE_UNITS; ++u)
            if (ds.texOffset[u] >= 0) {
                const TextureUnitState& unit = st.textureUnits[static_cast<std::size_t>(u)];
                k.texEnv[u] = u8(unit.envMode);
                k.texTarget[u] = u8(unit.target);
                if (unit.projectiveClip && unit.target == TexTarget::Texture2D)
                    k.texQClip = static_cast<std::uint8_t>(k.texQClip | (1u << u));
                if (unit.envMode == TexEnvMode::Combine) {
                    foldCombine(unit.combineRgb, false, k.combine[u]);
                    if (unit.combineRgb.func != CombineFunc::Dot3Rgba)
                        foldCombine(unit.combineAlpha, true, k.combine[u] + 8);
                    else // only ALPHA_SCALE of the alpha combiner counts
                        k.combine[u][15] = static_cast<std::uint8_t>(combineScale(unit.combineAlpha.scale));
                }
            }
        k.perspective = st.perspectiveCorrection && ds.varyingCount > 0;
    }
    if (k.hasColor()) {
        // Fog changes colour only, never alpha (§3.8).
        if (st.fog != FogMode::None) {
            k.fog = u8(st.fog);
            k.fogSource = u8(st.fogPerVertex                            ? FogSource::VertexFactor
                             : st.fogDistance == FogDistance::Radial ? FogSource::Radial
                                                                     : FogSource::EyeZ);
        }
        k.dither = st.dither;
        if (st.logicOpEnabled && st.logicOp != LogicOp::Copy) {
            k.logicOp = u8(st.logicOp);
        } else if (st.logicOpEnabled) {
            // COPY: the source as it is, no blending (§4.1.9).
        } else if (st.blend.enabled) {
            const BlendState& b = st.blend;
            const bool identity = b.srcColor == BlendFactor::One && b.dstColor == BlendFactor::Zero &&
                                  b.srcAlpha == BlendFactor::One && b.dstAlpha == BlendFactor::Zero &&
                                  b.colorEquation == BlendEquation::Add && b.alphaEquation == BlendEquation::Add;
            if (!identity) {
                const bool colorMinMax = b.colorEquation == BlendEquation::Min || b.colorEquation == BlendEquation::Max;
                const bool alphaMinMax = b.alphaEquation == BlendEquation::Min || b.alphaEquation == BlendEquation::Max;
                k.blend[0] = colorMinMax ? FragmentKey::NONE : u8(b.srcColor);
                k.blend[1] = colorMinMax ? FragmentKey::NONE : u8(b.dstColor);
                k.blend[2] = alphaMinMax ? FragmentKey::NONE : u8(b.srcAlpha);
                k.blend[3] = alphaMinMax ? FragmentKey::NONE : u8(b.dstAlpha);
                k.blend[4] = u8(b.colorEquation);
                k.blend[5] = u8(b.alphaEquation);
            }
        }
    }

    if (ds.stencilTest && !(inertFace(st.stencil.front, ds.stencilWriteMask[0]) &&
                            inertFace(st.stencil.back, ds.stencilWriteMask[1])))
        k.stencil = true;
    if (ds.depthTest && st.depthFunc != CompareFunc::Always) k.depthFunc = u8(st.depthFunc);
    k.depthWrite = ds.depthWrite;
    if (k.stencil || k.depthTest() || k.depthWrite) k.depthFormat = u8(target.depth.format);
    return k;
}

std::string stageList(const FragmentKey& k) {
    static constexpr const char* ENV[] = {"replace", "modulate", "decal", "blend", "add", "combine"};
    static constexpr const char* COMBINE[] = {"replace",     "modulate", "add",     "addsigned",
                                              "interpolate", "subtract", "dot3rgb", "dot3rgba"};
    static constexpr const char* FOG[] = {"none", "linear", "exp", "exp2"};
    static constexpr const char* FORMAT[] = {"rgba8", "rgb8", "rgb565", "rgba4444", "rgba5551", "l8", "a8"};
    static constexpr const char* FOG_SOURCE[] = {"", ":radial", ":vertex"};
    std::string s = k.sampleCoverage ? "interpolate samples:" + std::to_string(k.samples)
                    : k.samples > 1       ? "interpolate samples:" + std::to_string(k.samples) + ":centre"
                                          : std::string("interpolate");
    if (k.perPixelLighting) s += " lighting";
    for (int u = 0; u < MAX_TEXTURE_UNITS; ++u)
        if (k.textured(u)) {
            s += " texture" + std::to_string(u) + (k.cube(u) ? ":cube:" : k.qClip(u) ? ":qclip:" : ":") + ENV[k.texEnv[u]];
            if (k.texEnv[u] == static_cast<std::uint8_t>(TexEnvMode::Combine)) {
                s += std::string("(") + COMBINE[k.combine[u][0]];
                if (k.combine[u][8] != FragmentKey::NONE) s += std::string(",") + COMBINE[k.combine[u][8]];
                s += ")";
            }
        }
    if (k.fog) s += std::string(" fog:") + FOG[k.fog] + FOG_SOURCE[k.fogSource];
    if (k.alphaToCoverage) s += " alpha-to-coverage";
    if (k.coverageMask) s += " sample-coverage";
    if (k.alphaToOne) s += " alpha-to-one";
    if (k.alphaTest()) s += " alphatest";
    if (k.stencil) s += " stencil";
    if (k.depthTest()) s += " depth";
    if (k.depthWrite) s += " depthwrite";
    if (k.blending()) s += " blend";
    if (k.dither) s += " dither";
    if (k.logic()) s += " logicop";
    if (k.hasColor()) s += std::string(" colorwrite:") + FORMAT[k.colorFormat];
    return s;
}

} // namespace tessera::rast
