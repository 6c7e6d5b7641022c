// BlendTableTest: conformance-suite style blend tables. For every colour format,
// every (source factor, destination factor) pair of the 15 BlendFactor values
// (SRC_ALPHA_SATURATE on both sides) and each of the 5 equations, a handful of
// source colours, destinations on the format's grid and constant colours are
// blended by the rasterizer and compared with the spec formula evaluated here in
// double:
//   factors: GLES 1.1 §4.1.7 table 4.1 plus GL 1.4's constant colour (and
//   OES_blend_func_separate / _equation_separate / _subtract for the rest);
//   SRC_ALPHA_SATURATE = (f, f, f, 1), f = min(As, 1 − Ad);
//   ADD s·S + d·D, SUBTRACT s·S − d·D, REVERSE_SUBTRACT d·D − s·S,
//   MIN min(S, D), MAX max(S, D) (factors ignored);
//   the result clamped to [0, 1], then round(c·(2^b − 1)) to the format's bits.
// D is the destination as the format reads it (Surface.h: RGB formats alpha 1,
// L8 (L, L, L, 1), A8 (0, 0, 0, A)); only the channels the format stores are
// compared.
//
// Tolerance: exact, except where the double result lies within 1e-4 of an LSB
// of a rounding boundary (k + 1/2): the rasterizer evaluates in float, which may
// land on either side there, so both neighbours are accepted.
//
// Table 1 uses the same factors and equation for colour and alpha; table 2
// separate ones (every colour pair and equation with a different alpha state,
// and every alpha pair and equation with a different colour state).
#include "FormatTarget.h"
#include "TestHelpers.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

constexpr BlendFactor FACTORS[15] = {
    BlendFactor::Zero,          BlendFactor::One,
    BlendFactor::SrcColor,      BlendFactor::OneMinusSrcColor,
    BlendFactor::DstColor,      BlendFactor::OneMinusDstColor,
    BlendFactor::SrcAlpha,      BlendFactor::OneMinusSrcAlpha,
    BlendFactor::DstAlpha,      BlendFactor::OneMinusDstAlpha,
    BlendFactor::ConstantColor, BlendFactor::OneMinusConstantColor,
    BlendFactor::ConstantAlpha, BlendFactor::OneMinusConstantAlpha,
    BlendFactor::SrcAlphaSaturate};
constexpr BlendEquation EQUATIONS[5] = {BlendEquation::Add, BlendEquation::Subtract, BlendEquation::ReverseSubtract,
                                        BlendEquation::Min, BlendEquation::Max};

const char* factorName(BlendFactor f) {
    static const char* const names[] = {"ZERO",
                                        "ONE",
                                        "SRC_COLOR",
                                        "ONE_MINUS_SRC_COLOR",
                                        "DST_COLOR",
                                        "ONE_MINUS_DST_COLOR",
                                        "SRC_ALPHA",
                                        "ONE_MINUS_SRC_ALPHA",
                                        "DST_ALPHA",
                                        "ONE_MINUS_DST_ALPHA",
                                        "CONSTANT_COLOR",
                                        "ONE_MINUS_CONSTANT_COLOR",
                                        "CONSTANT_ALPHA",
                                        "ONE_MINUS_CONSTANT_ALPHA",
                                        "SRC_ALPHA_SATURATE"};
    return names[static_cast<int>(f)];
}
const char* equationName(BlendEquation e) {
    static const char* const names[] = {"ADD", "SUBTRACT", "REVERSE_SUBTRACT", "MIN", "MAX"};
    return names[static_cast<int>(e)];
}

using Color = std::array<double, 4>;

// Source colours, each paired with a constant colour (so four constants are
// covered at no extra cost); values include 0 and 1, the others have four
// digits (short decimals such as 0.1 or 0.5 times 255 or 15 land on exact
// rounding ties, where the tolerance below accepts either neighbour).
const std::array<float, 4> SOURCES[4] = {{0.9137f, 0.6182f, 0.3089f, 0.7123f},
                                         {0.2311f, 0.8594f, 0.5717f, 0.3671f},
                                         {1.0f, 0.0f, 0.5293f, 1.0f},
                                         {0.0419f, 0.4287f, 0.9613f, 0.0f}};
const std::array<float, 4> CONSTANTS[4] = {{0.2633f, 0.5209f, 0.7577f, 0.1213f},
                                           {0.8117f, 0.3361f, 0.1429f, 0.6211f},
                                           {0.0f, 1.0f, 0.4583f, 0.8897f},
                                           {0.6073f, 0.1741f, 0.3637f, 0.5689f}};
// Destinations, snapped to each format's grid (alpha 0 and 1 included).
const Color DESTINATIONS[4] = {{0.16, 0.39, 0.63, 0.86}, {0.9, 0.1, 0.5, 0.3}, {0.0, 1.0, 0.25, 1.0},
                               {0.55, 0.8, 1.0, 0.0}};
constexpr int NS = 4, ND = 4, COLS = NS * ND;

/// Factor for channel ch (0–2 colour, 3 alpha), §4.1.7 table 4.1.
double factor(BlendFactor f, int ch, const Color& s, const Color& d, const Color& k) {
    const auto c = static_cast<std::size_t>(ch);
    switch (f) {
    case BlendFactor::Zero: return 0;
    case BlendFactor::One: return 1;
    case BlendFactor::SrcColor: return s[c];
    case BlendFactor::OneMinusSrcColor: return 1 - s[c];
    case BlendFactor::DstColor: return d[c];
    case BlendFactor::OneMinusDstColor: return 1 - d[c];
    case BlendFactor::SrcAlpha: return s[3];
    case BlendFactor::OneMinusSrcAlpha: return 1 - s[3];
    case BlendFactor::DstAlpha: return d[3];
    case BlendFactor::OneMinusDstAlpha: return 1 - d[3];
    case BlendFactor::ConstantColor: return k[c];
    case BlendFactor::OneMinusConstantColor: return 1 - k[c];
    case BlendFactor::ConstantAlpha: return k[3];
    case BlendFactor::OneMinusConstantAlpha: return 1 - k[3];
    case BlendFactor::SrcAlphaSaturate: return ch == 3 ? 1.0 : std::min(s[3], 1 - d[3]);
    }
    return 0;
}

double blendChannel(BlendEquation e, BlendFactor sf, BlendFactor df, int ch, const Color& s, const Color& d,
                    const Color& k) {
    const auto c = static_cast<std::size_t>(ch);
    const double S = s[c], D = d[c];
    switch (e) {
    case BlendEquation::Add: return S * factor(sf, ch, s, d, k) + D * factor(df, ch, s, d, k);
    case BlendEquation::Subtract: return S * factor(sf, ch, s, d, k) - D * factor(df, ch, s, d, k);
    case BlendEquation::ReverseSubtract: return D * factor(df, ch, s, d, k) - S * factor(sf, ch, s, d, k);
    case BlendEquation::Min: return std::min(S, D);
    case BlendEquation::Max: return std::max(S, D);
    }
    return 0;
}

Color expectedBlend(const BlendState& b, const Color& s, const Color& d, const Color& k) {
    Color out{};
    for (int ch = 0; ch < 3; ++ch)
        out[static_cast<std::size_t>(ch)] = clamp01(blendChannel(b.colorEquation, b.srcColor, b.dstColor, ch, s, d, k));
    out[3] = clamp01(blendChannel(b.alphaEquation, b.srcAlpha, b.dstAlpha, 3, s, d, k));
    return out;
}

std::string describe(const BlendState& b) {
    std::ostringstream o;
    o << "colour " << equationName(b.colorEquation) << "(" << factorName(b.srcColor) << ", " << factorName(b.dstColor)
      << "), alpha " << equationName(b.alphaEquation) << "(" << factorName(b.srcAlpha) << ", "
      << factorName(b.dstAlpha) << ")";
    return o.str();
}

struct TableResult {
    std::size_t cases = 0;    ///< (state, source, destination) triples compared
    std::size_t channels = 0; ///< channel values compared
    std::size_t tolerated = 0; ///< compared where both neighbours were accepted
    std::size_t failures = 0;
    std::vector<std::string> firstFailures;
};

/// Draws every state of `states` over the four destinations with the four
/// sources in a 16-column target of `f` (one row per state), and compares.
/// `depth`: also bind a D32F plane with a passing depth test (so RGBA8 runs its
/// fast "depth test + blend" program rather than the generic one).
void runTable(ColorFormat f, const std::vector<BlendState>& states, bool depth, TableResult& res) {
    const FormatSpec& s = formatSpec(f);
    constexpr int ROWS_PER_FRAME = 256;
    for (std::size_t first = 0; first < states.size(); first += ROWS_PER_FRAME) {
        const int rows = static_cast<int>(std::min<std::size_t>(ROWS_PER_FRAME, states.size() - first));
        FormatTarget t(f, COLS, rows, 2);
        Pixel dst[ND];
        for (int j = 0; j < ND; ++j) dst[j] = convert(s, DESTINATIONS[j]);
        for (int y = 0; y < rows; ++y)
            for (int x = 0; x < COLS; ++x) t.set(x, y, dst[x % ND]);
        std::vector<float> depthPlane(static_cast<std::size_t>(COLS * rows), 1.0f);
        Surfaces surf = t.surfaces();
        if (depth) {
            surf.depth.values = depthPlane.data();
            surf.depth.rowStride = COLS;
            surf.depth.format = DepthFormat::D32F;
        }
        {
            static Rasterizer r(0); // one for all frames: construction is costly under ASan
            r.beginFrame(surf, t.fullViewport());
            for (int y = 0; y < rows; ++y)
                for (int i = 0; i < NS; ++i) {
                    const std::vector<float> pos = rectPositions(i * ND, y, (i + 1) * ND, y + 1, COLS, rows);
                    DrawCommand cmd = makeDraw(pos);
                    setColor(cmd, SOURCES[i][0], SOURCES[i][1], SOURCES[i][2], SOURCES[i][3]);
                    cmd.uniforms.blendColor = CONSTANTS[i];
                    cmd.state.blend = states[first + static_cast<std::size_t>(y)];
                    cmd.state.blend.enabled = true;
                    if (depth) cmd.state.depthTest = true; // LEqual, 0.5 against 1: passes
                    r.draw(cmd);
                }
            r.finish();
        }
        for (int y = 0; y < rows; ++y) {
            const BlendState& b = states[first + static_cast<std::size_t>(y)];
            for (int x = 0; x < COLS; ++x) {
                const int i = x / ND, j = x % ND;
                const Color src{SOURCES[i][0], SOURCES[i][1], SOURCES[i][2], SOURCES[i][3]};
                const Color k{CONSTANTS[i][0], CONSTANTS[i][1], CONSTANTS[i][2], CONSTANTS[i][3]};
                const Color d = readsAs(s, dst[j]);
                const Color e = expectedBlend(b, src, d, k);
                const Pixel got = t.at(x, y);
                ++res.cases;
                for (int ch = 0; ch < 4; ++ch) {
                    if (!hasChannel(s, ch)) continue;
                    const auto c = static_cast<std::size_t>(ch);
                    const unsigned max = channelMaxOf(s, ch);
                    ++res.channels;
                    const double v = e[c] * max;
                    if (std::abs(v - std::floor(v) - 0.5) < 1e-4) ++res.tolerated;
                    if (roundMatches(e[c], max, got[c])) continue;
                    ++res.failures;
                    if (res.firstFailures.size() < 12) {
                        std::ostringstream o;
                        o.precision(9);
                        o << s.name << (depth ? " (depth test)" : "") << ", " << describe(b) << ", src ("
                          << src[0] << ", " << src[1] << ", " << src[2] << ", " << src[3] << "), dst (" << dst[j][0]
                          << ", " << dst[j][1] << ", " << dst[j][2] << ", " << dst[j][3] << "), constant (" << k[0]
                          << ", " << k[1] << ", " << k[2] << ", " << k[3] << "), channel " << ch << ": expected "
                          << v << " → " << roundToGrid(e[c], max) << ", got " << got[c];
                        res.firstFailures.push_back(o.str());
                    }
                }
            }
        }
        if (t.outsideBytesChanged() != 0) {
            ++res.failures;
            res.firstFailures.push_back(std::string(s.name) + ": bytes outside the pixels changed");
        }
    }
}

void report(const TableResult& res) {
    for (const std::string& m : res.firstFailures) FAIL_CHECK(m);
    INFO(res.cases << " cases, " << res.channels << " channel values, " << res.tolerated
                   << " within 1e-4 LSB of a rounding boundary");
    CHECK(res.failures == 0u);
}

} // namespace

TEST_CASE("BlendTable: every factor pair and equation in every format (same colour and alpha state)",
          "[rasterizer][blend-table]") {
    std::vector<BlendState> states;
    for (BlendEquation e : EQUATIONS)
        for (BlendFactor sf : FACTORS)
            for (BlendFactor df : FACTORS) states.push_back({true, sf, df, sf, df, e, e});
    REQUIRE(states.size() == 1125u); // 15 × 15 factor pairs × 5 equations

    TableResult res;
    for (ColorFormat f : ALL_FORMATS) runTable(f, states, false, res);
    runTable(ColorFormat::RGBA8, states, true, res);
    report(res);
    // The table's size, for the docs: 1125 states × 16 (source, destination)
    // cases × (7 formats + RGBA8 again with a depth test) = 144,000 pixels.
    CHECK(res.cases == 1125u * 16u * 8u);
    SUCCEED("blend table 1: " << res.cases << " cases, " << res.channels << " channel values, " << res.tolerated
                               << " of them at a rounding boundary");
}

TEST_CASE("BlendTable: separate colour and alpha factors and equations in every format",
          "[rasterizer][blend-table]") {
    // Every (src, dst, equation) of the colour with an alpha state that differs
    // from it, and every one of the alpha with a different colour state (the
    // partner is picked by fixed index permutations, covering all factors).
    std::vector<BlendState> states;
    for (int e = 0; e < 5; ++e)
        for (int i = 0; i < 15; ++i)
            for (int j = 0; j < 15; ++j) {
                const BlendFactor a = FACTORS[i], b = FACTORS[j];
                const BlendFactor pa = FACTORS[(i * 7 + j * 2 + 3) % 15], pb = FACTORS[(j * 4 + i + 9) % 15];
                const BlendEquation eq = EQUATIONS[e], peq = EQUATIONS[(e + 1 + i + j) % 5];
                states.push_back({true, a, b, pa, pb, eq, peq}); // colour swept, alpha partner
                states.push_back({true, pa, pb, a, b, peq, eq}); // alpha swept, colour partner
            }
    REQUIRE(states.size() == 2250u);
    std::size_t separate = 0;
    for (const BlendState& s : states)
        if (s.srcColor != s.srcAlpha || s.dstColor != s.dstAlpha || s.colorEquation != s.alphaEquation) ++separate;
    CHECK(separate == states.size()); // every row really has separate colour and alpha states

    TableResult res;
    for (ColorFormat f : ALL_FORMATS) runTable(f, states, false, res);
    report(res);
    CHECK(res.cases == 2250u * 16u * 7u); // 252,000 pixels
    SUCCEED("blend table 2: " << res.cases << " cases, " << res.channels << " channel values, " << res.tolerated
                               << " of them at a rounding boundary");
}
