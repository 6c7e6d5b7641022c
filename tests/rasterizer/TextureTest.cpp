// TextureTest: Texture::create (validation, mip chain formula), the sampler
// (GLES 1.1 §3.7.7: NEAREST and LINEAR at texel centres and midpoints, wrap
// modes) and the texture environment tables 3.15/3.16 — all exact bytes.
#include "TestHelpers.h"

#include <catch2/catch.hpp>

#include "texture/Sampler.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

std::vector<std::uint8_t> rgba(std::initializer_list<int> v) {
    std::vector<std::uint8_t> out;
    for (int x : v) out.push_back(static_cast<std::uint8_t>(x));
    return out;
}

/// Draws a full-target quad with texture unit 0 and the given per-corner (s, t)
/// (top-left, bottom-right corner values; linear in between).
Target drawTextured(int size, const std::shared_ptr<const Texture>& tex, const TextureUnitState& unit,
                    float s0, float t0, float s1, float t1, Vec4 color = {1, 1, 1, 1}) {
    const std::vector<float> pos = rectPositions(0, 0, size, size, size, size);
    const std::vector<float> tc = {s0, t0, s1, t0, s1, t1, s0, t0, s1, t1, s0, t1};
    DrawCommand cmd = makeDraw(pos);
    cmd.uniforms.color = color;
    cmd.state.textureUnits[0] = unit;
    cmd.state.textureUnits[0].enabled = true;
    cmd.uniforms.textures[0] = tex;
    cmd.uniforms.envColors[0] = {0.2f, 0.4f, 0.6f, 1.0f};
    cmd.vertices.texCoords[0] = {tc.data(), 2, 0};
    Target target(size, size, false);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.draw(cmd);
    rast.finish();
    return target;
}

} // namespace

TEST_CASE("Texture: generated mipmaps follow the (sum + 2) / 4 formula", "[rasterizer][texture]") {
    // 5 × 3 image: R = 10x + 50y + 3, G = 255 − R, B = 7xy, A = 255.
    std::vector<std::uint8_t> texels;
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) {
            const int r = 10 * x + 50 * y + 3;
            for (int v : {r, 255 - r, 7 * x * y, 255}) texels.push_back(static_cast<std::uint8_t>(v));
        }
    const auto tex = Texture::create(5, 3, TextureFormat::RGBA, texels, true);
    REQUIRE(tex->levelCount() == 3);
    REQUIRE(tex->level(1).width == 2);
    REQUIRE(tex->level(1).height == 1);
    REQUIRE(tex->level(2).width == 1);
    REQUIRE(tex->level(2).height == 1);
    // Level 1, texel (0,0) from (0,0) (1,0) (0,1) (1,1):
    //   R (3 + 13 + 53 + 63 + 2)/4 = 134/4 = 33;  G (252+242+202+192+2)/4 = 222
    //   B (0 + 0 + 0 + 7 + 2)/4 = 2;              A (4·255 + 2)/4 = 255
    // Texel (1,0) from x = 2, 3 (column 4 and row 2 are dropped):
    //   R (23+33+73+83+2)/4 = 53;  G (232+222+182+172+2)/4 = 202;  B (0+0+14+21+2)/4 = 9
    CHECK(tex->level(1).texels == rgba({33, 222, 2, 255, 53, 202, 9, 255}));
    // Level 2 from the 2 × 1 level, rows clamped: R (33+53+33+53+2)/4 = 43,
    // G (222+202+222+202+2)/4 = 212, B (2+9+2+9+2)/4 = 6.
    CHECK(tex->level(2).texels == rgba({43, 212, 6, 255}));
    CHECK(tex->level(0).texels == texels);
}

TEST_CASE("Texture: chain lengths, luminance replication and validation", "[rasterizer][texture]") {
    const auto tall = Texture::create(1, 5, TextureFormat::RGBA, std::vector<std::uint8_t>(20, 7), true);
    CHECK(tall->levelCount() == 3); // 1×5 → 1×2 → 1×1
    const auto flat = Texture::create(4, 4, TextureFormat::RGBA, std::vector<std::uint8_t>(64, 7), false);
    CHECK(flat->levelCount() == 1);
    const auto lum = Texture::create(1, 1, TextureFormat::Luminance, rgba({90, 1, 2, 3}), false);
    CHECK(lum->level(0).texels == rgba({90, 90, 90, 3}));
    CHECK_THROWS_AS(Texture::create(0, 4, TextureFormat::RGBA, {}, false), std::invalid_argument);
    CHECK_THROWS_AS(Texture::create(MAX_TEXTURE_SIZE + 1, 1, TextureFormat::RGBA, {}, false), std::invalid_argument);
    CHECK_THROWS_AS(Texture::create(2, 2, TextureFormat::RGBA, std::vector<std::uint8_t>(15), false),
                    std::invalid_argument);
}

TEST_CASE("Texture: NEAREST and LINEAR at texel centres and midpoints", "[rasterizer][texture]") {
    // 2 × 2 texture; row 0 is t = 0.
    const auto tex = Texture::create(2, 2, TextureFormat::RGBA,
                                     rgba({10, 20, 30, 255, 50, 60, 70, 255, 90, 100, 110, 255, 130, 140, 150, 255}),
                                     false);
    // On a 4 × 4 target with s, t from 0.125 to 1.125, pixel p samples
    // u = v = 0.5 + 0.5·p: texel centre 0 (p = 0), the 0|1 midpoint (p = 1),
    // texel centre 1 (p = 2) and the 1|2 midpoint (p = 3), where REPEAT wraps
    // to texel 0. λ = log2(0.5) = −1: magnification.
    auto texel = [&](int i, int j, int c) { return int(tex->level(0).texels[static_cast<std::size_t>((j * 2 + i) * 4 + c)]); };
    for (TexWrap wrap : {TexWrap::Repeat, TexWrap::ClampToEdge, TexWrap::MirroredRepeat}) {
        TextureUnitState unit;
        unit.wrapS = unit.wrapT = wrap;
        unit.minFilter = TexFilter::NearestMipmapNearest; // must not be used (λ < 0)
        unit.envMode = TexEnvMode::Replace;

        // NEAREST: i = wrap(⌊u⌋): p → 0, 1, 1, wrap(2).
        const int wrapped2 = wrap == TexWrap::Repeat ? 0 : 1; // clamp and mirror give texel 1
        const int nearestIndex[4] = {0, 1, 1, wrapped2};
        unit.magFilter = TexFilter::Nearest;
        const Target n = drawTextured(4, tex, unit, 0.125f, 0.125f, 1.125f, 1.125f);
        for (int py = 0; py < 4; ++py)
            for (int px = 0; px < 4; ++px)
                for (int c = 0; c < 4; ++c) {
                    INFO("NEAREST wrap " << int(wrap) << " pixel " << px << "," << py << " c " << c);
                    REQUIRE(int(n.at(px, py, c)) == texel(nearestIndex[px], nearestIndex[py], c));
                }

        // LINEAR: weights (1 − α, α) between texels i0 and i1 per axis.
        struct Tap {
            int i0, i1;
            bool half;
        };
        const Tap taps[4] = {{0, 0, false}, {0, 1, true}, {1, 1, false}, {1, wrapped2, true}};
        unit.magFilter = TexFilter::Linear;
        const Target l = drawTextured(4, tex, unit, 0.125f, 0.125f, 1.125f, 1.125f);
        for (int py = 0; py < 4; ++py)
            for (int px = 0; px < 4; ++px)
                for (int c = 0; c < 3; ++c) { // the values make every average an integer
                    const Tap tx = taps[px], ty = taps[py];
                    const int expected = (texel(tx.i0, ty.i0, c) + texel(tx.i1, ty.i0, c) +
                                          texel(tx.i0, ty.i1, c) + texel(tx.i1, ty.i1, c)) / 4;
                    INFO("LINEAR wrap " << int(wrap) << " pixel " << px << "," << py << " c " << c);
                    REQUIRE(int(l.at(px, py, c)) == expected);
                }
    }
}

TEST_CASE("Texture: environment functions per base format (tables 3.15, 3.16)", "[rasterizer][texture]") {
    // Primary colour Cp = (0.4, 0.6, 0.8, 0.6) → bytes (102, 153, 204, 153);
    // texel (100, 150, 200, 50); env colour Cc = (0.2, 0.4, 0.6).
    struct Row {
        TextureFormat format;
        TexEnvMode mode;
        int expected[4];
    };
    const Row rows[] = {
        {TextureFormat::RGB, TexEnvMode::Replace, {100, 150, 200, 153}},
        {TextureFormat::Alpha, TexEnvMode::Replace, {102, 153, 204, 50}},
        // L = 100: Cp·L = 0.4·100 …; alpha untouched.
        {TextureFormat::Luminance, TexEnvMode::Modulate, {40, 60, 80, 153}},
        {TextureFormat::RGBA, TexEnvMode::Modulate, {40, 90, 160, 30}},
        // Cp(1 − L) + Cc·L in bytes: 0.4·155 + 0.2·100 = 82, 0.6·155 + 0.4·100 = 133, 184; A 0.6·50 = 30.
        {TextureFormat::LuminanceAlpha, TexEnvMode::Blend, {82, 133, 184, 30}},
        // Cp(1 − At) + Ct·At: 102·205/255 + 100·50/255 = 101.6 → 102; 152.4 → 152; 203.2 → 203.
        {TextureFormat::RGBA, TexEnvMode::Decal, {102, 152, 203, 153}},
        {TextureFormat::RGB, TexEnvMode::Add, {202, 255, 255, 153}},
    };
    for (const Row& r : rows) {
        INFO("format " << int(r.format) << " mode " << int(r.mode));
        const auto tex = Texture::create(1, 1, r.format, rgba({100, 150, 200, 50}), false);
        TextureUnitState unit;
        unit.envMode = r.mode;
        unit.magFilter = TexFilter::Nearest;
        unit.minFilter = TexFilter::Nearest;
        // Luminance formats replicate R = 100 into G and B.
        const Target t = drawTextured(4, tex, unit, 0, 0, 1, 1, {0.4f, 0.6f, 0.8f, 0.6f});
        for (int c = 0; c < 4; ++c) CHECK(int(t.at(1, 2, c)) == r.expected[c]);
    }
}

TEST_CASE("Texture: MODULATE with an unlit vertex colour stream", "[rasterizer][texture]") {
    const auto tex = Texture::create(1, 1, TextureFormat::RGBA, rgba({200, 100, 50, 128}), false);
    const std::vector<float> pos = rectPositions(0, 0, 4, 4, 4, 4);
    const std::vector<float> tc(12, 0.5f);
    std::vector<float> colors;
    for (int i = 0; i < 6; ++i) colors.insert(colors.end(), {0.5f, 1.0f, 0.2f, 0.5f});
    DrawCommand cmd = makeDraw(pos);
    cmd.state.textureUnits[0].enabled = true;
    cmd.state.textureUnits[0].envMode = TexEnvMode::Modulate;
    cmd.uniforms.textures[0] = tex;
    cmd.vertices.texCoords[0] = {tc.data(), 2, 0};
    cmd.vertices.color = {colors.data(), 4, 0};
    Target target(4, 4, false);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.draw(cmd);
    rast.finish();
    // (0.5·200, 1·100, 0.2·50, 0.5·128) = (100, 100, 10, 64)
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            CHECK(int(target.at(x, y, 0)) == 100);
            CHECK(int(target.at(x, y, 1)) == 100);
            CHECK(int(target.at(x, y, 2)) == 10);
            CHECK(int(target.at(x, y, 3)) == 64);
        }
}

TEST_CASE("Texture: minification picks mip levels by lambda", "[rasterizer][texture]") {
    // An 8×8 checkerboard of 0 and 200: level 0 returns 0 or 200, every
    // generated level is the uniform average 100, so the result tells which
    // level NEAREST_MIPMAP_NEAREST picked.
    std::vector<std::uint8_t> texels;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const int v = ((x + y) % 2) ? 200 : 0;
            for (int c : {v, v, v, 255}) texels.push_back(static_cast<std::uint8_t>(c));
        }
    const auto tex = Texture::create(8, 8, TextureFormat::RGBA, texels, true);
    REQUIRE(tex->levelCount() == 4);
    // Level 1 texel = (0 + 200 + 200 + 0 + 2)/4 = 100 everywhere; so are levels 2, 3.
    CHECK(int(tex->level(3).texels[0]) == 100);
    TextureUnitState unit;
    unit.envMode = TexEnvMode::Replace;
    unit.minFilter = TexFilter::NearestMipmapNearest;
    unit.magFilter = TexFilter::Nearest;
    // 2 × 2 target spanning s, t ∈ [0, 8]: 32 texels per pixel, λ = 5 → level 3.
    const Target t = drawTextured(2, tex, unit, 0, 0, 8, 8);
    CHECK(int(t.at(0, 0, 0)) == 100);
    // Same with a non-mipmapped texture: a mipmap filter then uses level 0.
    const auto single = Texture::create(8, 8, TextureFormat::RGBA, texels, false);
    const Target t0 = drawTextured(2, single, unit, 0, 0, 8, 8);
    const int v = int(t0.at(0, 0, 0));
    CHECK((v == 0 || v == 200));
}

TEST_CASE("Texture: λ's log2 is exact at powers of two and within 1e-6 of log2 elsewhere", "[rasterizer][texture]") {
    using tessera::rast::lodLog2;
    for (int e = -126; e <= 127; ++e) CHECK(lodLog2(std::ldexp(1.0f, e)) == static_cast<float>(e));
    // Against the double-precision log2, over every binade λ meets (and the
    // mantissas either side of the √2 fold): the error is the float result's rounding.
    std::mt19937 rng(5);
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
        const float m = std::uniform_real_distribution<float>(1.0f, 2.0f)(rng);
        const float rho = std::ldexp(m, static_cast<int>(rng() % 80) - 40);
        const double err = std::fabs(static_cast<double>(lodLog2(rho)) - std::log2(static_cast<double>(rho)));
        worst = std::max(worst, err / std::max(1.0, std::fabs(std::log2(static_cast<double>(rho)))));
    }
    CHECK(worst < 1e-6);
    CHECK(lodLog2(std::nextafter(1.41421356f, 2.0f)) > 0.5f);
    CHECK(lodLog2(0.0f) == -HUGE_VALF);
    CHECK(lodLog2(1e-40f) == -HUGE_VALF); // below FLT_MIN
    CHECK(lodLog2(HUGE_VALF) == HUGE_VALF);
    CHECK(std::isnan(lodLog2(std::nanf(""))));
}
