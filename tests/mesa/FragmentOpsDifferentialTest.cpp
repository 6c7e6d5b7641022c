// Randomized differential test of the per-fragment operations (GLES 1.1 §4.1)
// against Mesa: COMBINATIONS seeds from 1 each make a 32×32 target in a random
// colour format (all seven of Surface.h) and depth format, with random colour,
// depth and stencil contents and 2–3 overlapping rectangles (plus, at times,
// clears), each with random alpha test, two-sided stencil, depth test and
// write, blending or logic op, colour mask, scissor and (ignored on these
// single-sampled targets) multisample operations; both renderers draw them and
// the results must agree. A seed is the same test on every driver; one whose
// format the driver does not store with exactly our bits is skipped (counted,
// and warned about) and the next seed taken.
//
// The comparison is step by step: both renderers start every operation from
// Mesa's result of the one before, so each step is judged alone and a rounding
// difference of one blend cannot grow through later ones (through DST_ALPHA, or a
// logic op on the bits). When every step was exact, the whole frame rendered by
// us in one go must also equal Mesa's final result (that covers our state
// changes between draws inside a frame).
//
// So that the comparison is about the fragment operations and nothing else:
//   * rectangles have integer corners (pixel centres are never on an edge, so
//     coverage is identical) and one colour and one depth over their area;
//   * colours lie on the format's grid (k / (2^bits − 1); 8 bits for a channel
//     the format lacks), so conversion is exact. Off the grid, GL lets the
//     conversion to fewer than 8 bits give either of the two nearest values
//     (see the conversion test at the end), and llvmpipe and we choose
//     differently;
//   * fragment and cleared depths are 0 or k/64 > 1/2, stored depths (2k + 1)/128,
//     0 or 1. GL lets the conversion to a unorm depth round or truncate ("rounding
//     to nearest is preferred", GL 4.5 §2.3.5.2), and softpipe truncates: for a
//     dyadic z > 1/2, z·(2^b − 1) = z·2^b − z lies less than 1/2 above an
//     integer, so both give that integer. And a fragment and a stored value are
//     either equal and exact (0, 1) or at least 1/128 apart, so no depth decision
//     depends on the conversion either.
// Agreement is: stencil and depth bit for bit; colour bit for bit (the logic op
// and the write masks work on bits) except after a blended draw, then within
// 1 LSB of the format per channel — the GL spec fixes blending's arithmetic only
// up to the conversion to fixed point (§2.1.2, §4.1.8): llvmpipe blends in 8-bit
// fixed point (5- and 6-bit channels are widened to 8 bits, blended, and the low
// bits dropped), softpipe and we in float.
//
// Known driver deviations from the spec are avoided by inputs that by the spec
// give the same result (MesaQuirks); a test at the end checks they are still
// where quirksOf() says.
#include "mesa/DescribeState.h"
#include "mesa/MesaFixture.h"
#include "support/DrawBuilders.h"
#include "support/ImageCompare.h"

#include <engine/Image2D.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <random>
#include <span>
#include <sstream>
#include <string>
#include <vector>

using namespace tessera;
using namespace tessera::test::mesa;

namespace {

constexpr int W = 32, H = 32;
constexpr int COMBINATIONS = 2000; // seeds 1..COMBINATIONS; TESSERA_MESA_COMBINATIONS=N overrides (quick runs)
constexpr int MAX_REPORTED = 10;   // failures printed in full (with images); the rest are counted

using Rng = std::mt19937;

int uniform(Rng& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
bool chance(Rng& rng, double p) { return std::bernoulli_distribution(p)(rng); }
template <class E> E pick(Rng& rng, int count) { return static_cast<E>(uniform(rng, 0, count - 1)); }

/// A value on the grid of a `bits`-bit channel (8 bits for an absent channel).
float gridValue(Rng& rng, int bits) {
    const int maxv = (1 << (bits > 0 ? bits : 8)) - 1;
    return static_cast<float>(uniform(rng, 0, maxv)) / static_cast<float>(maxv);
}

std::array<float, 4> gridColor(Rng& rng, ColorFormat f) {
    const auto bits = channelBits(f);
    return {gridValue(rng, bits[0]), gridValue(rng, bits[1]), gridValue(rng, bits[2]), gridValue(rng, bits[3])};
}

/// Fragment and cleared depths: 0 or k/64 > 1/2 (see the header).
float fragmentDepth(Rng& rng) {
    const int k = uniform(rng, 32, 64);
    return k == 32 ? 0.0f : static_cast<float>(k) / 64.0f;
}

/// Stored and cleared depths: (2k + 1)/128, or now and then exactly 0 or 1.
double storedDepth(Rng& rng) {
    const int r = uniform(rng, 0, 69);
    if (r == 68) return 0.0;
    if (r == 69) return 1.0;
    return (2.0 * (r % 64) + 1.0) / 128.0;
}

void randomContents(Rng& rng, TargetImage& t) {
    for (auto& b : t.color) b = static_cast<std::uint8_t>(uniform(rng, 0, 255));
    for (std::size_t i = 0; i < t.pixelCount(); ++i) {
        const double z = storedDepth(rng);
        const auto s = static_cast<std::uint32_t>(uniform(rng, 0, 255));
        if (!t.depth16.empty()) t.depth16[i] = static_cast<std::uint16_t>(std::lround(z * 65535.0));
        if (!t.depth24s8.empty()) t.depth24s8[i] = static_cast<std::uint32_t>(std::lround(z * 16777215.0)) << 8 | s;
        if (!t.depth32f.empty()) t.depth32f[i] = static_cast<float>(z);
        if (!t.stencil8.empty()) t.stencil8[i] = static_cast<std::uint8_t>(s);
    }
}

std::array<int, 4> randomRect(Rng& rng) {
    const int x = uniform(rng, -4, W - 1), y = uniform(rng, -4, H - 1);
    return {x, y, uniform(rng, 0, W + 4 - x), uniform(rng, 0, H + 4 - y)};
}

int stencilRef(Rng& rng) {
    // Now and then outside [0, 255]: both clamp it (§4.1.5).
    const int r = uniform(rng, 0, 19);
    return r == 0 ? -3 : r == 1 ? 300 : uniform(rng, 0, 255);
}

std::uint8_t stencilMask(Rng& rng) {
    return chance(rng, 0.5) ? std::uint8_t{0xFF} : static_cast<std::uint8_t>(uniform(rng, 0, 255));
}

rast::StencilFaceState stencilFace(Rng& rng) {
    rast::StencilFaceState f;
    f.func = pick<rast::CompareFunc>(rng, 8);
    f.fail = pick<rast::StencilOp>(rng, 8);
    f.depthFail = pick<rast::StencilOp>(rng, 8);
    f.depthPass = pick<rast::StencilOp>(rng, 8);
    return f;
}

/// One combination: the initial target, the operations and the storage the
/// draw commands point into.
struct Combination {
    std::uint32_t seed = 0;
    TargetImage initial;
    std::vector<Operation> operations;
    std::deque<std::vector<float>> streams; // a deque keeps the pointers stable
    bool blendFamily = false;               ///< blending draws, else logic-op draws
};

/// Colour LSBs a step may differ by: 1 after blending (see the header), else 0.
int tolerance(const Operation& op) {
    const auto* d = std::get_if<rast::DrawCommand>(&op);
    return d && d->state.blend.enabled && !d->state.logicOpEnabled ? 1 : 0;
}

/// Window rectangle [x0, x1) × [y0, y1) (y down) as two triangles in clip space at
/// window depth z; counter-clockwise in GL's y-up window space when `ccw`.
std::vector<float> rectangle(int x0, int y0, int x1, int y1, float z, bool ccw) {
    const float l = 2.0f * static_cast<float>(x0) / W - 1.0f, r = 2.0f * static_cast<float>(x1) / W - 1.0f;
    const float t = 1.0f - 2.0f * static_cast<float>(y0) / H, b = 1.0f - 2.0f * static_cast<float>(y1) / H;
    const float zn = 2.0f * z - 1.0f; // window z = (ndc + 1)/2 for the default depth range; exact for k/64
    std::vector<float> p = {l, b, zn, 1, r, b, zn, 1, r, t, zn, 1, l, b, zn, 1, r, t, zn, 1, l, t, zn, 1};
    if (!ccw) // swap the second and third vertex of both triangles
        for (std::size_t tri = 0; tri < 2; ++tri)
            for (std::size_t k = 0; k < 4; ++k) std::swap(p[tri * 12 + 4 + k], p[tri * 12 + 8 + k]);
    return p;
}

rast::ClearParams randomClear(Rng& rng, ColorFormat f) {
    rast::ClearParams c;
    c.color = chance(rng, 0.7);
    c.depth = chance(rng, 0.6);
    c.stencil = chance(rng, 0.6);
    c.colorValue = gridColor(rng, f);
    c.depthValue = fragmentDepth(rng);
    c.stencilValue = static_cast<std::uint8_t>(uniform(rng, 0, 255));
    for (auto& m : c.colorWriteMask) m = chance(rng, 0.8);
    c.scissorTest = chance(rng, 0.4);
    if (c.scissorTest) c.scissor = randomRect(rng);
    return c;
}

/// Differences of a Mesa driver from the spec that the inputs must avoid; each
/// is worked around by an input that by the spec gives the same result.
struct MesaQuirks {
    /// The alpha test against the unclamped reference, where §4.1.4 clamps it to
    /// [0, 1] first: softpipe (Mesa 22.3) always; llvmpipe for every colour
    /// format but the 8-bit RGBA/RGBX ones (lp_build_alpha_test clamps and
    /// converts only for util_format_is_rgba8_variant). The reference is clamped
    /// in the input.
    bool unclampedAlphaRef = false;
    /// llvmpipe blends an alpha-only target (A8) with the RGB blend equation (and
    /// the alpha factors): lp_build_blend_aos passes state->rgb_func for its one
    /// channel. The colour equation is set to the alpha one in the input, which
    /// changes nothing by the spec, as A8 stores no colour.
    bool alphaOnlyBlendsWithColorEquation = false;
};

MesaQuirks quirksOf(const std::string& driver, ColorFormat f) {
    MesaQuirks q;
    const bool rgba8Variant = f == ColorFormat::RGBA8 || f == ColorFormat::RGB8;
    q.unclampedAlphaRef = driver == "softpipe" || (driver == "llvmpipe" && !rgba8Variant);
    q.alphaOnlyBlendsWithColorEquation = driver == "llvmpipe" && f == ColorFormat::A8;
    return q;
}

void addDraw(Rng& rng, Combination& c, const std::string& driver) {
    const ColorFormat f = c.initial.colorFormat;
    const MesaQuirks quirks = quirksOf(driver, f);
    const int x0 = uniform(rng, 0, W - 8), y0 = uniform(rng, 0, H - 8);
    const int x1 = uniform(rng, x0 + 4, W), y1 = uniform(rng, y0 + 4, H);
    const bool ccw = chance(rng, 0.5);
    const std::vector<float>& pos = c.streams.emplace_back(rectangle(x0, y0, x1, y1, fragmentDepth(rng), ccw));

    rast::DrawCommand cmd = tessera::test::makeDraw(pos);
    rast::PipelineState& st = cmd.state;
    rast::Uniforms& u = cmd.uniforms;
    st.frontFace = chance(rng, 0.5) ? rast::FrontFace::CCW : rast::FrontFace::CW;
    st.shadeModel = chance(rng, 0.5) ? rast::ShadeModel::Flat : rast::ShadeModel::Smooth;
    const std::array<float, 4> color = gridColor(rng, f);
    if (chance(rng, 0.5)) { // the same colour at every vertex, as a stream
        std::vector<float>& colors = c.streams.emplace_back();
        for (int v = 0; v < 6; ++v) colors.insert(colors.end(), color.begin(), color.end());
        cmd.vertices.color = {colors.data(), 4, 0};
    } else {
        u.color = color;
    }

    if (chance(rng, 0.3)) {
        st.scissorTest = true;
        u.scissor = randomRect(rng);
    }
    if (chance(rng, 0.5)) {
        st.alphaFunc = pick<rast::CompareFunc>(rng, 8);
        const int r = uniform(rng, 0, 19); // now and then outside [0, 1]: both clamp
        u.alphaRef = r == 0 ? -0.25f : r == 1 ? 1.5f : gridValue(rng, channelBits(f)[3]);
        if (quirks.unclampedAlphaRef) u.alphaRef = std::clamp(u.alphaRef, 0.0f, 1.0f);
    }
    if (chance(rng, 0.6)) {
        st.stencil.enabled = true;
        st.stencil.front = stencilFace(rng);
        st.stencil.back = stencilFace(rng);
        for (auto& v : u.stencil) v = {stencilRef(rng), stencilMask(rng), stencilMask(rng)};
    }
    st.depthTest = chance(rng, 0.6);
    st.depthFunc = pick<rast::CompareFunc>(rng, 8);
    st.depthWrite = chance(rng, 0.6);

    const bool logicOp = !c.blendFamily && chance(rng, 0.75);
    // In the logic-op family, blending is set now and then under the logic op,
    // which must ignore it.
    if (c.blendFamily ? chance(rng, 0.75) : logicOp && chance(rng, 0.3)) {
        st.blend.enabled = true;
        // Every factor; SRC_ALPHA_SATURATE is a source factor only (GLES 1.1 §4.1.7).
        st.blend.srcColor = pick<rast::BlendFactor>(rng, 15);
        st.blend.dstColor = pick<rast::BlendFactor>(rng, 14);
        st.blend.srcAlpha = pick<rast::BlendFactor>(rng, 15);
        st.blend.dstAlpha = pick<rast::BlendFactor>(rng, 14);
        st.blend.colorEquation = pick<rast::BlendEquation>(rng, 5);
        st.blend.alphaEquation = pick<rast::BlendEquation>(rng, 5);
        u.blendColor = gridColor(rng, f);
        if (quirks.alphaOnlyBlendsWithColorEquation) st.blend.colorEquation = st.blend.alphaEquation;
    }
    if (logicOp) {
        st.logicOpEnabled = true;
        st.logicOp = pick<rast::LogicOp>(rng, 16);
    }
    for (auto& m : st.colorWriteMask) m = chance(rng, 0.8);
    // The multisample operations, now and then: on these single-sampled
    // targets both must ignore them (§4.1.3: only with SAMPLE_BUFFERS = 1).
    if (chance(rng, 0.1)) {
        st.multisample = chance(rng, 0.8);
        st.sampleAlphaToCoverage = chance(rng, 0.5);
        st.sampleAlphaToOne = chance(rng, 0.5);
        st.sampleCoverage = chance(rng, 0.5);
        u.sampleCoverageValue = static_cast<float>(uniform(rng, 0, 4)) / 4.0f;
        u.sampleCoverageInvert = chance(rng, 0.5);
    }

    c.operations.emplace_back(std::move(cmd));
}

/// The combination of `seed`; the driver only decides the quirk workarounds,
/// which consume no random numbers, so a seed is the same test on every driver.
Combination makeCombination(std::uint32_t seed, const std::string& driver) {
    Rng rng(seed);
    Combination c;
    c.seed = seed;
    const ColorFormat cf = ALL_COLOR_FORMATS[static_cast<std::size_t>(uniform(rng, 0, int(ALL_COLOR_FORMATS.size()) - 1))];
    const int d = uniform(rng, 0, 8); // D16, D24S8, D32F, D32FS8 twice as often as no depth plane
    c.initial = d == 8 ? TargetImage(W, H, cf, std::nullopt)
                       : TargetImage(W, H, cf, ALL_DEPTH_FORMATS[static_cast<std::size_t>(d / 2)]);
    randomContents(rng, c.initial);
    c.blendFamily = chance(rng, 0.5);
    if (chance(rng, 0.3)) c.operations.emplace_back(randomClear(rng, cf));
    const int draws = uniform(rng, 2, 3); // each draw is a new llvmpipe shader: most of the run time
    for (int i = 0; i < draws; ++i) {
        addDraw(rng, c, driver);
        if (chance(rng, 0.08)) c.operations.emplace_back(randomClear(rng, cf));
    }
    return c;
}

void renderOurs(rast::Rasterizer& r, TargetImage& t, std::span<const Operation> ops) {
    rast::Viewport v;
    v.width = t.width;
    v.height = t.height;
    r.beginFrame(t.surfaces(), v);
    for (const Operation& op : ops) {
        if (const auto* vp = std::get_if<rast::Viewport>(&op))
            r.setViewport(*vp);
        else if (const auto* c = std::get_if<rast::ClearParams>(&op))
            r.clear(*c);
        else
            r.draw(std::get<rast::DrawCommand>(op));
    }
    r.finish();
}

/// Comparison of one combination.
struct Outcome {
    int maxColorDiff = 0;     ///< largest |ours − Mesa| of any channel, in the format's LSBs
    int colorOverTolerance = 0, depthMismatches = 0, stencilMismatches = 0;
    std::string firstMismatches; ///< a few pixels, for the message
    bool passed() const { return colorOverTolerance == 0 && depthMismatches == 0 && stencilMismatches == 0; }
};

/// Ours and Mesa's result of one step from `before`, colour within `tol` LSBs.
Outcome compare(const TargetImage& before, const TargetImage& ours, const TargetImage& mesa, int tol) {
    Outcome o;
    std::ostringstream s;
    int listed = 0;
    const auto bits = channelBits(ours.colorFormat);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const auto a = ours.channels(x, y), b = mesa.channels(x, y);
            int diff = 0;
            for (std::size_t k = 0; k < 4; ++k)
                if (bits[k] > 0) diff = std::max(diff, std::abs(int(a[k]) - int(b[k])));
            o.maxColorDiff = std::max(o.maxColorDiff, diff);
            const bool colorBad = diff > tol;
            const bool depthBad = ours.depthFormat && ours.depthBits(x, y) != mesa.depthBits(x, y);
            const bool stencilBad = ours.stencilAt(x, y) != mesa.stencilAt(x, y);
            o.colorOverTolerance += colorBad;
            o.depthMismatches += depthBad;
            o.stencilMismatches += stencilBad;
            if ((colorBad || depthBad || stencilBad) && listed++ < 6) {
                const auto i = before.channels(x, y);
                s << "    pixel (" << x << ", " << y << "): colour ours (" << a[0] << ", " << a[1] << ", " << a[2]
                  << ", " << a[3] << ") Mesa (" << b[0] << ", " << b[1] << ", " << b[2] << ", " << b[3] << ") before ("
                  << i[0] << ", " << i[1] << ", " << i[2] << ", " << i[3] << ")";
                if (ours.depthFormat)
                    s << "; depth ours " << ours.depthValue(x, y) << " Mesa " << mesa.depthValue(x, y) << " before "
                      << before.depthValue(x, y) << " (stored 0x" << std::hex << ours.depthBits(x, y) << ", 0x"
                      << mesa.depthBits(x, y) << ", 0x" << before.depthBits(x, y) << std::dec << ')';
                if (ours.hasStencil())
                    s << "; stencil ours " << int(ours.stencilAt(x, y)) << " Mesa " << int(mesa.stencilAt(x, y))
                      << " before " << int(before.stencilAt(x, y));
                s << '\n';
            }
        }
    o.firstMismatches = s.str();
    return o;
}

/// The combination, with a marker on operation `failedStep` (−1: none).
std::string describeCombination(const Combination& c, int failedStep) {
    std::ostringstream s;
    s << "seed " << c.seed << ": " << W << "×" << H << ' ' << name(c.initial.colorFormat) << " + "
      << (c.initial.depthFormat ? name(*c.initial.depthFormat) : "no depth") << '\n';
    int i = 0;
    for (const Operation& op : c.operations) {
        s << (i == failedStep ? "→ [" : "  [") << i << "] ";
        ++i;
        if (const auto* cl = std::get_if<rast::ClearParams>(&op)) {
            s << describe(*cl) << '\n';
        } else if (const auto* d = std::get_if<rast::DrawCommand>(&op)) {
            const float* p = d->vertices.position.data;
            // Corners back in window pixels (y down) for the reader.
            float l = p[0], r = p[0], b = p[1], t = p[1];
            for (int v = 1; v < 6; ++v) {
                l = std::min(l, p[v * 4]);
                r = std::max(r, p[v * 4]);
                b = std::min(b, p[v * 4 + 1]);
                t = std::max(t, p[v * 4 + 1]);
            }
            const auto wx = [](float v) { return std::lround((v + 1.0f) * 0.5f * W); };
            const auto wy = [](float v) { return std::lround((1.0f - v) * 0.5f * H); };
            const bool ccw = (p[4] - p[0]) * (p[9] - p[1]) - (p[5] - p[1]) * (p[8] - p[0]) > 0;
            s << "draw x [" << wx(l) << ", " << wx(r) << "), y [" << wy(t) << ", " << wy(b) << "), window z "
              << (p[2] + 1.0f) * 0.5f << ", " << (ccw ? "CCW" : "CW") << " in window space"
              << (d->vertices.color.data ? ", colour stream" : "") << '\n';
            rast::Uniforms u = d->uniforms;
            if (d->vertices.color.data) std::copy_n(d->vertices.color.data, 4, u.color.begin());
            s << describe(d->state, u, "      ");
        }
    }
    return s.str();
}

void writeImages(const Combination& c, const std::string& driver, const TargetImage& before, const TargetImage& ours,
                 const TargetImage& mesa) {
    const auto save = [&](const TargetImage& t, const std::string& what) {
        std::vector<std::uint8_t> rgba, stencil;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const auto p = t.rgba8(x, y);
                rgba.insert(rgba.end(), p.begin(), p.end());
                stencil.push_back(t.stencilAt(x, y));
            }
        const std::string base = "mesa-" + driver + "-seed" + std::to_string(c.seed) + "-" + what;
        tessera::test::writeTestOutput(Image2D(Image2D::RGBA, W, H, std::move(rgba)), base + ".png");
        if (t.hasStencil())
            tessera::test::writeTestOutput(Image2D(Image2D::LUMINANCE, W, H, std::move(stencil)),
                                           base + "-stencil.png");
    };
    save(before, "before");
    save(ours, "ours");
    save(mesa, "mesa");
}

/// Counts of one colour format, or of all.
struct Tally {
    int run = 0, exact = 0, withinOne = 0, failed = 0, skipped = 0, maxDiff = 0;
    double seconds = 0; ///< both renderers, comparisons included (llvmpipe: mostly compiling its code)

    std::string line(const std::string& what) const {
        std::ostringstream s;
        s << what << ": " << run << " combinations, " << exact << " exact, " << withinOne << " within 1 LSB, max diff "
          << maxDiff;
        if (failed) s << ", " << failed << " FAILED";
        if (skipped) s << ", " << skipped << " skipped (format not native)";
        return s.str();
    }
};

} // namespace

TEST_CASE("Mesa: random fragment operations agree with Mesa", "[mesa][fragment]") {
    MesaReference& mesa = sharedMesa();
    const std::string driver = mesa.driver();
    std::ostringstream formats;
    std::vector<bool> native(ALL_COLOR_FORMATS.size());
    for (std::size_t i = 0; i < ALL_COLOR_FORMATS.size(); ++i) {
        const FormatCheck check = mesa.checkColorFormat(ALL_COLOR_FORMATS[i]);
        native[i] = check.exact;
        formats << (i ? "; " : "") << check.description;
        if (!check.exact) WARN("mesa[" << driver << "] skips " << check.description);
    }

    rast::Rasterizer ours(rast::RasterizerOptions{0});
    Tally all;
    std::array<Tally, ALL_COLOR_FORMATS.size()> perFormat{};
    const auto start = std::chrono::steady_clock::now();
    const char* override = std::getenv("TESSERA_MESA_COMBINATIONS");
    const int count = override ? std::atoi(override) : COMBINATIONS;
    // Seeds from 1 until `count` combinations ran: a seed whose format Mesa does
    // not store exactly is skipped (and counted), the next one taken.
    for (std::uint32_t seed = 1; all.run < count && seed <= static_cast<std::uint32_t>(count) * 20u; ++seed) {
        const Combination c = makeCombination(seed, driver);
        const auto fi = static_cast<std::size_t>(
            std::find(ALL_COLOR_FORMATS.begin(), ALL_COLOR_FORMATS.end(), c.initial.colorFormat) -
            ALL_COLOR_FORMATS.begin());
        Tally& tally = perFormat[fi];
        if (!native[fi]) {
            ++tally.skipped;
            ++all.skipped;
            continue;
        }
        const auto combinationStart = std::chrono::steady_clock::now();
        // Step by step from Mesa's results (see the header).
        TargetImage theirs = c.initial;
        Outcome worst;
        int failedStep = -1;
        TargetImage before, mine;
        for (std::size_t i = 0; i < c.operations.size() && failedStep < 0; ++i) {
            before = theirs;
            mine = theirs;
            const std::span<const Operation> step(&c.operations[i], 1);
            renderOurs(ours, mine, step);
            mesa.render(theirs, step);
            Outcome o = compare(before, mine, theirs, tolerance(c.operations[i]));
            worst.maxColorDiff = std::max(worst.maxColorDiff, o.maxColorDiff);
            if (!o.passed()) {
                failedStep = static_cast<int>(i);
                worst = o;
            }
        }
        // All steps exact: our whole frame in one go must give Mesa's final result.
        bool wholeFrameDiffers = false;
        if (failedStep < 0 && worst.maxColorDiff == 0) {
            before = c.initial;
            mine = c.initial;
            renderOurs(ours, mine, c.operations);
            worst = compare(before, mine, theirs, 0);
            wholeFrameDiffers = !worst.passed();
        }
        const bool passed = failedStep < 0 && !wholeFrameDiffers;
        tally.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - combinationStart).count();
        for (Tally* t : {&all, &tally}) {
            ++t->run;
            t->maxDiff = std::max(t->maxDiff, worst.maxColorDiff);
            if (passed && worst.maxColorDiff == 0) ++t->exact;
            else if (passed) ++t->withinOne;
            else ++t->failed;
        }
        if (!passed && all.failed <= MAX_REPORTED) {
            writeImages(c, driver, before, mine, theirs);
            FAIL_CHECK("mesa[" << driver << "] disagrees "
                               << (wholeFrameDiffers ? "on the whole frame (every step alone agreed)"
                                                     : "at step " + std::to_string(failedStep))
                               << ": " << worst.colorOverTolerance << " colour, " << worst.depthMismatches
                               << " depth, " << worst.stencilMismatches << " stencil pixels; images mesa-"
                               << driver << "-seed" << c.seed << "-*.png in " TESSERA_TEST_OUTPUT_DIR "\n"
                               << describeCombination(c, failedStep) << worst.firstMismatches);
        }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    // The summary line, then one line per colour format (1 LSB is the format's).
    std::ostringstream details;
    details << all.line("mesa[" + driver + "]") << '\n';
    for (std::size_t i = 0; i < ALL_COLOR_FORMATS.size(); ++i)
        details << perFormat[i].line("mesa[" + driver + "] " + name(ALL_COLOR_FORMATS[i])) << '\n';
    details << "renderer: " << mesa.renderer() << "\ncolour formats: " << formats.str() << "\ntime: " << seconds
            << " s (";
    for (std::size_t i = 0; i < ALL_COLOR_FORMATS.size(); ++i)
        details << (i ? ", " : "") << name(ALL_COLOR_FORMATS[i]) << ' ' << std::lround(perFormat[i].seconds * 10) / 10.0
                << " s";
    details << ")\n";
    std::filesystem::create_directories(TESSERA_TEST_OUTPUT_DIR);
    std::ofstream(std::string(TESSERA_TEST_OUTPUT_DIR) + "/mesa-fragment-ops-" + driver + ".txt") << details.str();
    WARN(details.str()); // the summary, always shown
    CHECK(all.failed == 0);
    CHECK(all.run == count);
}

// The conversion of fragment colours that are not on the format's grid: every
// 8-bit value v/255 in every channel, one pixel each, drawn without blending.
// No v/255 lies halfway between two 4-, 5- or 6-bit values (v·(2^b − 1)/255 is
// never an odd multiple of 1/2 for b = 4, 5, 6), so rounding to nearest has one
// answer, and ours must be it.
//
// GL leaves a freedom here: the colour is first rounded to nearest with m bits,
// m at least the framebuffer's (GLES 1.1 §2.12.9, GL 1.1 §2.13.9), then, with
// dithering off, "truncated" to the framebuffer's bits (§4.1.8, GL 1.1 §4.1.6).
// We take m = b (so the truncation changes nothing), softpipe too; llvmpipe
// takes m = 8 and then drops the low bits for 5- and 6-bit channels, so its
// value is the other of the two nearest ones for some v. Both are conforming:
// Mesa's values must be one of the two representable values nearest v·(2^b −
// 1)/255, and equal ours for 8-bit channels. The differential test above keeps
// its colours on the format's grid, where every m gives the same value.
TEST_CASE("Mesa: 8-bit colours convert to every format as the spec allows", "[mesa][fragment]") {
    MesaReference& mesa = sharedMesa();
    const std::string driver = mesa.driver();
    rast::Rasterizer ours(rast::RasterizerOptions{0});
    std::ostringstream report;
    for (ColorFormat f : ALL_COLOR_FORMATS) {
        if (!mesa.checkColorFormat(f).exact) continue; // warned about by the round-trip test
        Combination c;
        c.initial = TargetImage(W, H, f, std::nullopt);
        std::array<std::array<int, 4>, 256> values{};
        for (int v = 0; v < 256; ++v) {
            const int x = v % W, y = v / W;
            const std::vector<float>& pos = c.streams.emplace_back(rectangle(x, y, x + 1, y + 1, 0.75f, true));
            rast::DrawCommand cmd = tessera::test::makeDraw(pos);
            values[static_cast<std::size_t>(v)] = {v, 255 - v, (v + 85) % 256, (v + 170) % 256};
            for (std::size_t k = 0; k < 4; ++k)
                cmd.uniforms.color[k] = static_cast<float>(values[static_cast<std::size_t>(v)][k]) / 255.0f;
            c.operations.emplace_back(std::move(cmd));
        }
        TargetImage mine = c.initial, theirs = c.initial;
        renderOurs(ours, mine, c.operations);
        mesa.render(theirs, c.operations);

        const auto bits = channelBits(f);
        int checked = 0, nearest = 0, otherNeighbour = 0, wrong = 0;
        std::ostringstream firstWrong;
        for (int v = 0; v < 256; ++v) {
            const auto a = mine.channels(v % W, v / W), b = theirs.channels(v % W, v / W);
            for (std::size_t k = 0; k < 4; ++k) {
                if (bits[k] == 0) continue;
                // x = num/255 exactly; floor, ceiling and nearest in integers.
                const int num = values[static_cast<std::size_t>(v)][k] * ((1 << bits[k]) - 1);
                const int lo = num / 255, hi = (num + 254) / 255, round = (2 * num + 255) / 510;
                ++checked;
                INFO(name(f) << " channel " << k << " value " << values[static_cast<std::size_t>(v)][k] << "/255");
                CHECK(int(a[k]) == round); // ours: rounded to nearest
                const int m = static_cast<int>(b[k]);
                if (m == round) ++nearest;
                else if ((m == lo || m == hi) && bits[k] < 8) ++otherNeighbour;
                else if (wrong++ < 4)
                    firstWrong << " " << values[static_cast<std::size_t>(v)][k] << "/255 → " << m << " (ours "
                               << a[k] << ");";
            }
        }
        report << "mesa[" << driver << "] conversion " << name(f) << ": " << checked << " channel values, " << nearest
               << " rounded to nearest, " << otherNeighbour << " the other nearest value\n";
        INFO("mesa[" << driver << "] " << name(f) << ":" << firstWrong.str());
        CHECK(wrong == 0);
    }
    std::filesystem::create_directories(TESSERA_TEST_OUTPUT_DIR);
    std::ofstream(std::string(TESSERA_TEST_OUTPUT_DIR) + "/mesa-color-conversion-" + driver + ".txt") << report.str();
    WARN(report.str());
}

// The driver quirks the differential test works around (MesaQuirks), each
// shown on the input it avoids: Mesa must still differ from the spec exactly
// where quirksOf() says, and we must not. When Mesa is fixed (or upgraded) this
// fails, and quirksOf() is updated; a workaround never hides a difference of
// ours, since by the spec it does not change the result.
TEST_CASE("Mesa: the driver quirks worked around are where quirksOf says", "[mesa][fragment]") {
    MesaReference& mesa = sharedMesa();
    const std::string driver = mesa.driver();
    rast::Rasterizer ours(rast::RasterizerOptions{0});
    const std::vector<float> pos = rectangle(0, 0, W, H, 0.75f, true);
    for (ColorFormat f : ALL_COLOR_FORMATS) {
        if (!mesa.checkColorFormat(f).exact) continue;
        const MesaQuirks quirks = quirksOf(driver, f);
        INFO("mesa[" << driver << "] " << name(f));
        TargetImage initial(W, H, f, std::nullopt);
        std::fill(initial.color.begin(), initial.color.end(), std::uint8_t{0x55});

        // Alpha 0 GREATER the reference −0.25: clamped to 0 (§4.1.4), so the test fails.
        rast::DrawCommand alpha = tessera::test::makeDraw(pos);
        alpha.uniforms.color = {1, 1, 1, 0};
        alpha.state.alphaFunc = rast::CompareFunc::Greater;
        alpha.uniforms.alphaRef = -0.25f;
        {
            const std::vector<Operation> ops{alpha};
            TargetImage mine = initial, theirs = initial;
            renderOurs(ours, mine, ops);
            mesa.render(theirs, ops);
            CHECK(mine.color == initial.color);
            CHECK((theirs.color != initial.color) == quirks.unclampedAlphaRef);
        }
        if (f != ColorFormat::A8) continue;
        // A8 at 128/255, alpha REVERSE_SUBTRACT(ONE, ONE) of 64/255: 64; with the
        // colour equation ADD instead, 192.
        std::fill(initial.color.begin(), initial.color.end(), std::uint8_t{128});
        rast::DrawCommand blend = tessera::test::makeDraw(pos);
        blend.uniforms.color = {1, 1, 1, 64.0f / 255.0f};
        blend.state.blend.enabled = true;
        blend.state.blend.srcColor = blend.state.blend.dstColor = rast::BlendFactor::One;
        blend.state.blend.srcAlpha = blend.state.blend.dstAlpha = rast::BlendFactor::One;
        blend.state.blend.colorEquation = rast::BlendEquation::Add;
        blend.state.blend.alphaEquation = rast::BlendEquation::ReverseSubtract;
        const std::vector<Operation> ops{blend};
        TargetImage mine = initial, theirs = initial;
        renderOurs(ours, mine, ops);
        mesa.render(theirs, ops);
        CHECK(mine.channels(0, 0)[3] == 64u);
        CHECK(theirs.channels(0, 0)[3] == (quirks.alphaOnlyBlendsWithColorEquation ? 192u : 64u));
    }
}
