// CombineTest: GL_COMBINE (GLES 1.1 §3.7.12, tables 3.17 and 3.18). Every
// CombineFunc with random sources, operands, scales and texture base formats
// (table 3.15), against the table's formulas evaluated here in double and
// rounded as an RGBA8 colour write does (round to nearest), within 1 LSB; DOT3
// with known normals; and the fragment key's folding of unused combine state.
#include "TestHelpers.h"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <string>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

using D4 = std::array<double, 4>;

/// The texture source as table 3.15 gives its components for each base format.
D4 asBaseFormat(TextureFormat f, const std::array<int, 4>& texel) {
    D4 t;
    for (std::size_t i = 0; i < 4; ++i) t[i] = texel[i] / 255.0;
    switch (f) {
    case TextureFormat::Alpha: return {0, 0, 0, t[3]};
    case TextureFormat::Luminance: return {t[0], t[0], t[0], 1};
    case TextureFormat::LuminanceAlpha: return {t[0], t[0], t[0], t[3]};
    case TextureFormat::RGB: return {t[0], t[1], t[2], 1};
    case TextureFormat::RGBA: default: return t;
    }
}

double function(CombineFunc f, const double a[3]) {
    switch (f) {
    case CombineFunc::Replace: return a[0];
    case CombineFunc::Modulate: return a[0] * a[1];
    case CombineFunc::Add: return a[0] + a[1];
    case CombineFunc::AddSigned: return a[0] + a[1] - 0.5;
    case CombineFunc::Interpolate: return a[0] * a[2] + a[1] * (1 - a[2]);
    case CombineFunc::Subtract: return a[0] - a[1];
    default: return 0; // DOT3: see expected()
    }
}

double clamp01(double v) { return v < 0 ? 0 : v > 1 ? 1 : v; }

struct Sources {
    D4 texture, constant, primary, previous;
    const D4& operator[](CombineSource s) const {
        switch (s) {
        case CombineSource::Texture: return texture;
        case CombineSource::Constant: return constant;
        case CombineSource::PrimaryColor: return primary;
        case CombineSource::Previous: default: return previous;
        }
    }
};

/// The combined RGBA, per tables 3.17/3.18, in double.
D4 expected(const TexCombine& rgb, const TexCombine& alpha, const Sources& src) {
    D4 out{};
    double arg[3][3] = {};
    for (int i = 0; i < 3; ++i) {
        const D4& s = src[rgb.source[static_cast<std::size_t>(i)]];
        for (int k = 0; k < 3; ++k) {
            switch (rgb.operand[static_cast<std::size_t>(i)]) {
            case CombineOperand::SrcColor: arg[k][i] = s[static_cast<std::size_t>(k)]; break;
            case CombineOperand::OneMinusSrcColor: arg[k][i] = 1 - s[static_cast<std::size_t>(k)]; break;
            case CombineOperand::SrcAlpha: arg[k][i] = s[3]; break;
            case CombineOperand::OneMinusSrcAlpha: arg[k][i] = 1 - s[3]; break;
            }
        }
    }
    double d = 0;
    if (rgb.func == CombineFunc::Dot3Rgb || rgb.func == CombineFunc::Dot3Rgba) {
        for (int k = 0; k < 3; ++k) d += (arg[k][0] - 0.5) * (arg[k][1] - 0.5);
        out[0] = out[1] = out[2] = clamp01(4 * d * rgb.scale);
    } else {
        for (int k = 0; k < 3; ++k) out[static_cast<std::size_t>(k)] = clamp01(function(rgb.func, arg[k]) * rgb.scale);
    }
    if (rgb.func == CombineFunc::Dot3Rgba) {
        // GL 1.3 §3.8.13: the dot product in alpha too, times ALPHA_SCALE.
        out[3] = clamp01(4 * d * alpha.scale);
    } else {
        double a[3];
        for (int i = 0; i < 3; ++i) {
            const double v = src[alpha.source[static_cast<std::size_t>(i)]][3];
            a[i] = alpha.operand[static_cast<std::size_t>(i)] == CombineOperand::OneMinusSrcAlpha ? 1 - v : v;
        }
        out[3] = clamp01(function(alpha.func, a) * alpha.scale);
    }
    return out;
}

int quantize(double v) { return static_cast<int>(std::floor(clamp01(v) * 255.0 + 0.5)); }

std::shared_ptr<const Texture> texel(TextureFormat f, const std::array<int, 4>& v) {
    return Texture::create(1, 1, f,
                           {static_cast<std::uint8_t>(v[0]), static_cast<std::uint8_t>(v[1]),
                            static_cast<std::uint8_t>(v[2]), static_cast<std::uint8_t>(v[3])},
                           false);
}

/// One 4 × 4 quad: primary colour P, unit 0 MODULATE with RGBA texel t0 (so that
/// Previous = P·t0 differs from the primary colour), unit 1 COMBINE.
struct CombineDraw {
    Vec4 primary{};
    std::array<int, 4> t0{}, t1{};
    TextureFormat format1 = TextureFormat::RGBA;
    Vec4 constant{};
    TexCombine rgb{}, alpha = DEFAULT_ALPHA_COMBINE;
};

std::array<int, 4> render(const CombineDraw& d, std::string* stages = nullptr) {
    const std::vector<float> pos = rectPositions(0, 0, 4, 4, 4, 4);
    const std::vector<float> tc(12, 0.5f);
    DrawCommand cmd = makeDraw(pos);
    cmd.uniforms.color = d.primary;
    for (int u = 0; u < 2; ++u) {
        TextureUnitState& unit = cmd.state.textureUnits[static_cast<std::size_t>(u)];
        unit.enabled = true;
        unit.minFilter = unit.magFilter = TexFilter::Nearest;
        cmd.vertices.texCoords[static_cast<std::size_t>(u)] = {tc.data(), 2, 0};
    }
    cmd.uniforms.textures[0] = texel(TextureFormat::RGBA, d.t0);
    cmd.uniforms.textures[1] = texel(d.format1, d.t1);
    cmd.state.textureUnits[1].envMode = TexEnvMode::Combine;
    cmd.state.textureUnits[1].combineRgb = d.rgb;
    cmd.state.textureUnits[1].combineAlpha = d.alpha;
    cmd.uniforms.envColors[1] = d.constant;
    Target t(4, 4, false);
    Rasterizer rast(0);
    rast.beginFrame(t.surfaces(), t.fullViewport());
    rast.draw(cmd);
    rast.finish();
    if (stages) *stages = rast.programStats().at(0).stages;
    return {t.at(1, 2, 0), t.at(1, 2, 1), t.at(1, 2, 2), t.at(1, 2, 3)};
}

D4 expectedOf(const CombineDraw& d) {
    Sources s;
    for (std::size_t i = 0; i < 4; ++i) {
        s.primary[i] = d.primary[i];
        s.constant[i] = d.constant[i];
        s.previous[i] = d.primary[i] * (d.t0[i] / 255.0);
    }
    s.texture = asBaseFormat(d.format1, d.t1);
    return expected(d.rgb, d.alpha, s);
}

void checkDraw(const CombineDraw& d) {
    const std::array<int, 4> got = render(d);
    const D4 want = expectedOf(d);
    for (std::size_t c = 0; c < 4; ++c) {
        INFO("channel " << c << " rgb func " << int(d.rgb.func) << " alpha func " << int(d.alpha.func)
                        << " format " << int(d.format1) << " want " << want[c]);
        CHECK(std::abs(got[c] - quantize(want[c])) <= 1);
    }
}

} // namespace

TEST_CASE("Combine: every function against tables 3.17/3.18", "[rasterizer][texture][combine]") {
    std::mt19937 rng(20240517u);
    auto unit = [&] { return std::uniform_real_distribution<float>(0, 1)(rng); };
    auto byte = [&] { return std::uniform_int_distribution<int>(0, 255)(rng); };
    auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
    constexpr std::uint8_t SCALES[3] = {1, 2, 4};
    int cases = 0;
    for (int f = 0; f < 8; ++f)
        for (int i = 0; i < 40; ++i) {
            CombineDraw d;
            d.primary = {unit(), unit(), unit(), unit()};
            d.constant = {unit(), unit(), unit(), unit()};
            d.t0 = {byte(), byte(), byte(), byte()};
            d.t1 = {byte(), byte(), byte(), byte()};
            d.format1 = static_cast<TextureFormat>(pick(5));
            d.rgb.func = static_cast<CombineFunc>(f);
            d.alpha.func = static_cast<CombineFunc>(pick(6)); // no DOT3 in the alpha combiner
            for (std::size_t k = 0; k < 3; ++k) {
                d.rgb.source[k] = static_cast<CombineSource>(pick(4));
                d.rgb.operand[k] = static_cast<CombineOperand>(pick(4));
                d.alpha.source[k] = static_cast<CombineSource>(pick(4));
                d.alpha.operand[k] = static_cast<CombineOperand>(2 + pick(2));
            }
            d.rgb.scale = SCALES[pick(3)];
            d.alpha.scale = SCALES[pick(3)];
            checkDraw(d);
            ++cases;
        }
    CHECK(cases == 320);
}

TEST_CASE("Combine: DOT3 with known normals", "[rasterizer][texture][combine]") {
    // Normals encoded as n·½ + ½ in bytes: (0.5, 0.5, 1) is +z.
    auto dot3 = [](std::array<int, 4> n0, Vec4 n1, CombineFunc f, std::uint8_t scale = 1) {
        CombineDraw d;
        d.primary = {1, 1, 1, 0.25f};
        d.t0 = {255, 255, 255, 255};
        d.t1 = n0;
        d.constant = n1;
        d.rgb.func = f;
        d.rgb.source = {CombineSource::Texture, CombineSource::Constant, CombineSource::Constant};
        d.rgb.operand = {CombineOperand::SrcColor, CombineOperand::SrcColor, CombineOperand::SrcAlpha};
        d.rgb.scale = scale;
        d.alpha.func = CombineFunc::Replace;
        d.alpha.source[0] = CombineSource::Previous;
        return render(d);
    };
    using A = std::array<int, 4>;
    // +z · +z = 1: white (128/255 ≈ 0.502 leaves 4·(2·0.002² + 0.5²) ≈ 1.00003, clamped).
    CHECK(dot3({128, 128, 255, 255}, {0.5f, 0.5f, 1, 1}, CombineFunc::Dot3Rgb) == A{255, 255, 255, 64});
    // +x · +y = 0: black but for the byte encoding: 4·(½·(128/255 − ½)) = 0.0039 → 1.
    CHECK(dot3({255, 128, 128, 255}, {0.5f, 1, 0.5f, 1}, CombineFunc::Dot3Rgb) == A{1, 1, 1, 64});
    CHECK(dot3({255, 127, 128, 255}, {0.5f, 1, 0.5f, 1}, CombineFunc::Dot3Rgb) == A{0, 0, 0, 64}); // 127: < 0 → 0
    // +z · −z = −1: clamped to 0.
    CHECK(dot3({128, 128, 255, 255}, {0.5f, 0.5f, 0, 1}, CombineFunc::Dot3Rgb) == A{0, 0, 0, 64});
    // 60° apart: cos = ½ → 128; ×2 → 255; DOT3_RGBA puts it in alpha too (alpha combiner ignored).
    // n1 = (cos 60°, 0, sin 60°) = (0.5, 0, 0.866) → (0.75, 0.5, 0.933); n0 = +x = (1, 0.5, 0.5).
    // 4·((1 − ½)(0.75 − ½) + 0 + 0) = 0.5 (texel 255 → exactly 1, 128 → 0.502: tiny).
    const A half = dot3({255, 128, 128, 255}, {0.75f, 0.5f, 0.9330127f, 1}, CombineFunc::Dot3Rgb);
    CHECK(std::abs(half[0] - 128) <= 1);
    CHECK(half[0] == half[1]);
    CHECK(half[1] == half[2]);
    CHECK(dot3({255, 128, 128, 255}, {0.75f, 0.5f, 0.9330127f, 1}, CombineFunc::Dot3Rgb, 2)[0] == 255);
    const A rgba = dot3({255, 128, 128, 255}, {0.75f, 0.5f, 0.9330127f, 1}, CombineFunc::Dot3Rgba);
    CHECK(std::abs(rgba[3] - 128) <= 1);
    CHECK(rgba[3] == rgba[0]);
    // RGB_SCALE 2 scales RGB only: alpha keeps ALPHA_SCALE 1.
    const A rgbScaled = dot3({255, 128, 128, 255}, {0.75f, 0.5f, 0.9330127f, 1}, CombineFunc::Dot3Rgba, 2);
    CHECK(rgbScaled[0] == 255);
    CHECK(std::abs(rgbScaled[3] - 128) <= 1);
}

TEST_CASE("Combine: the key folds what cannot change a pixel and names the stage", "[rasterizer][texture][combine]") {
    const std::vector<float> pos = rectPositions(0, 0, 4, 4, 4, 4);
    const std::vector<float> tc(12, 0.5f);
    const auto tex = texel(TextureFormat::RGBA, {10, 20, 30, 40});
    auto cmdWith = [&](TexEnvMode mode, TexCombine rgb, TexCombine alpha) {
        DrawCommand cmd = makeDraw(pos);
        TextureUnitState& u = cmd.state.textureUnits[0];
        u.enabled = true;
        u.envMode = mode;
        u.combineRgb = rgb;
        u.combineAlpha = alpha;
        cmd.uniforms.textures[0] = tex;
        cmd.vertices.texCoords[0] = {tc.data(), 2, 0};
        return cmd;
    };
    auto programs = [&](std::initializer_list<DrawCommand> cmds) {
        Target t(4, 4, false);
        Rasterizer rast(0);
        rast.beginFrame(t.surfaces(), t.fullViewport());
        for (const DrawCommand& c : cmds) rast.draw(c);
        rast.finish();
        return rast.programStats();
    };
    TexCombine replaceA{}, replaceB{};
    replaceA.func = replaceB.func = CombineFunc::Replace;
    replaceB.source[1] = CombineSource::PrimaryColor; // Arg1, Arg2 unread by REPLACE
    replaceB.operand[2] = CombineOperand::OneMinusSrcColor;
    CHECK(programs({cmdWith(TexEnvMode::Combine, replaceA, DEFAULT_ALPHA_COMBINE),
                    cmdWith(TexEnvMode::Combine, replaceB, DEFAULT_ALPHA_COMBINE)})
              .size() == 1);
    // A non-combine unit ignores its combiners.
    TexCombine dot{};
    dot.func = CombineFunc::Dot3Rgba;
    CHECK(programs({cmdWith(TexEnvMode::Modulate, dot, replaceA),
                    cmdWith(TexEnvMode::Modulate, TexCombine{}, DEFAULT_ALPHA_COMBINE)})
              .size() == 1);
    // DOT3_RGBA ignores the alpha combiner.
    const auto dotPrograms = programs({cmdWith(TexEnvMode::Combine, dot, replaceA),
                                       cmdWith(TexEnvMode::Combine, dot, DEFAULT_ALPHA_COMBINE)});
    REQUIRE(dotPrograms.size() == 1);
    CHECK(dotPrograms[0].instance.rfind("simd:", 0) == 0); // a SIMD chain (fragment/simd/Chain.h)
    CHECK(dotPrograms[0].stages.find("texture0:combine(dot3rgba)") != std::string::npos);
    // A different used argument is a different program.
    TexCombine modA{}, modB{};
    modB.operand[1] = CombineOperand::OneMinusSrcColor;
    const auto mod = programs({cmdWith(TexEnvMode::Combine, modA, DEFAULT_ALPHA_COMBINE),
                               cmdWith(TexEnvMode::Combine, modB, DEFAULT_ALPHA_COMBINE)});
    REQUIRE(mod.size() == 2);
    CHECK(mod[0].stages.find("texture0:combine(modulate,modulate)") != std::string::npos);
}
