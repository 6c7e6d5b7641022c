// PointTest: GLES 1.1 points (§3.3) with point parameters, OES_point_size_array
// and OES_point_sprite — the exact covered squares of non-antialiased points
// against the spec's odd/even centre rule, the distance attenuation formula, the
// min/max clamp, the fade threshold, sprite coordinates, and clipping by centre.
// Positions are given in clip space (identity matrices) unless stated.
#include "TestHelpers.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <utility>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

constexpr int N = 32;
using PixelSet = std::set<std::pair<int, int>>;

PixelSet covered(const Target& t) {
    PixelSet s;
    for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x)
            if (t.at(x, y, 0) != 0) s.insert({x, y});
    return s;
}

/// §3.3 for a non-antialiased point of rasterized side s at window (x, y):
/// odd s is centred at (floor(x) + ½, floor(y) + ½), even s at
/// (floor(x + ½), floor(y + ½)); the square of side s around that centre.
PixelSet specSquare(double x, double y, int s) {
    double cx, cy;
    if (s % 2 == 1) {
        cx = std::floor(x) + 0.5;
        cy = std::floor(y) + 0.5;
    } else {
        cx = std::floor(x + 0.5);
        cy = std::floor(y + 0.5);
    }
    PixelSet out;
    for (int py = 0; py < N; ++py)
        for (int px = 0; px < N; ++px)
            if (px + 0.5 > cx - s / 2.0 && px + 0.5 < cx + s / 2.0 && py + 0.5 > cy - s / 2.0 &&
                py + 0.5 < cy + s / 2.0)
                out.insert({px, py});
    return out;
}

DrawCommand pointAt(std::vector<float>& pos, double wx, double wy, float size, float z = 0.0f) {
    float x, y;
    windowToClip(wx, wy, N, N, x, y);
    pos = {x, y, z, 1};
    DrawCommand cmd = makeDraw(pos, Primitive::Points);
    cmd.uniforms.pointSize = size;
    return cmd;
}

PixelSet renderPoint(double wx, double wy, float size) {
    Target target(N, N);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.clear({});
    std::vector<float> pos;
    rast.draw(pointAt(pos, wx, wy, size));
    rast.finish();
    return covered(target);
}

} // namespace

TEST_CASE("Points: squares of side round(size) at integer, half-integer and other centres", "[rasterizer][points]") {
    const float sizes[] = {1.0f, 2.0f, 3.0f, 4.5f};
    const double centres[][2] = {{10, 10}, {10.5, 10.5}, {10.25, 9.75}, {7, 12.5}, {20.75, 20.375}};
    for (float size : sizes) {
        const int s = static_cast<int>(std::floor(size + 0.5)); // 4.5 → 5
        for (const auto& c : centres) {
            INFO("size " << size << " centre " << c[0] << ", " << c[1]);
            const PixelSet got = renderPoint(c[0], c[1], size);
            const PixelSet want = specSquare(c[0], c[1], s);
            CHECK(want.size() == static_cast<std::size_t>(s * s));
            CHECK(got == want);
        }
    }
}

TEST_CASE("Points: size 2 at an integer centre covers the 2x2 block around it", "[rasterizer][points]") {
    // A literal case of the rule: centre (10, 10) → pixels 9..10 × 9..10.
    const PixelSet want = {{9, 9}, {10, 9}, {9, 10}, {10, 10}};
    CHECK(renderPoint(10, 10, 2.0f) == want);
    // Size 3 at (10.5, 10.5) → centre pixel (10, 10) and its 8 neighbours.
    CHECK(renderPoint(10.5, 10.5, 3.0f).size() == 9u);
    CHECK(renderPoint(10.5, 10.5, 3.0f).count({9, 9}) == 1u);
    CHECK(renderPoint(10.5, 10.5, 3.0f).count({11, 11}) == 1u);
}

TEST_CASE("Points: distance attenuation and the min/max clamp", "[rasterizer][points]") {
    // Eye position (0, 0, −0.5) with identity matrices: d = 0.5.
    struct Case {
        float a, b, c, min, max;
    };
    const Case cases[] = {
        {1, 0, 0, 0, 64},     // 8
        {1, 2, 4, 0, 64},     // 8/sqrt(3) = 4.62 → 5
        {0, 0, 16, 0, 64},    // 8/sqrt(4) = 4
        {0.25f, 0, 0, 0, 64}, // 8·2 = 16
        {1, 2, 4, 6, 64},     // 4.62 clamped up to 6
        {1, 0, 0, 0, 3},      // 8 clamped down to 3
    };
    const double d = 0.5;
    for (const Case& k : cases) {
        double derived = 8.0 * std::sqrt(1.0 / (k.a + k.b * d + k.c * d * d));
        derived = std::min(std::max(derived, static_cast<double>(k.min)), static_cast<double>(k.max));
        const int side = static_cast<int>(std::floor(derived + 0.5));
        Target target(N, N);
        Rasterizer rast(0);
        rast.beginFrame(target.surfaces(), target.fullViewport());
        rast.clear({});
        std::vector<float> pos = {0, 0, -0.5f, 1};
        DrawCommand cmd = makeDraw(pos, Primitive::Points);
        cmd.uniforms.pointSize = 8.0f;
        cmd.uniforms.pointDistanceAttenuation = {k.a, k.b, k.c};
        cmd.uniforms.pointSizeMin = k.min;
        cmd.uniforms.pointSizeMax = k.max;
        rast.draw(cmd);
        rast.finish();
        INFO("a b c " << k.a << " " << k.b << " " << k.c << " → side " << side);
        CHECK(covered(target) == specSquare(16, 16, side));
        CHECK(rast.stats().pointsSubmitted == 1u);
    }
}

TEST_CASE("Points: per-vertex size stream (OES_point_size_array)", "[rasterizer][points]") {
    Target target(N, N);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.clear({});
    std::vector<float> pos(8);
    windowToClip(6, 6, N, N, pos[0], pos[1]);
    windowToClip(20.5, 20.5, N, N, pos[4], pos[5]);
    pos[2] = pos[6] = 0;
    pos[3] = pos[7] = 1;
    const std::vector<float> sizes = {2.0f, 5.0f};
    DrawCommand cmd = makeDraw(pos, Primitive::Points);
    cmd.uniforms.pointSize = 9.0f; // ignored: the stream wins
    cmd.vertices.pointSize = {sizes.data(), 1, 0};
    rast.draw(cmd);
    rast.finish();
    PixelSet want = specSquare(6, 6, 2);
    const PixelSet second = specSquare(20.5, 20.5, 5);
    want.insert(second.begin(), second.end());
    CHECK(covered(target) == want);
    CHECK(want.size() == 4u + 25u);
    CHECK(rast.stats().pointsSubmitted == 2u);
    CHECK(rast.stats().pointsDrawn == 2u);
}

TEST_CASE("Points: below the fade threshold the width is the threshold and alpha fades", "[rasterizer][points]") {
    Target target(N, N);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.clear({});
    std::vector<float> pos;
    DrawCommand cmd = pointAt(pos, 16, 16, 2.0f);
    cmd.uniforms.pointFadeThresholdSize = 4.0f;
    setColor(cmd, 1, 1, 1, 1);
    rast.draw(cmd);
    rast.finish();
    CHECK(covered(target) == specSquare(16, 16, 4));
    // fade = (2/4)² = 0.25 → alpha 0.25·255 + 0.5 → 64
    CHECK(int(target.at(16, 16, 3)) == 64);
    CHECK(int(target.at(16, 16, 0)) == 255);
}

TEST_CASE("Points: sprite coordinates run 0→1 across the square, t = 0 on the top row", "[rasterizer][points]") {
    // A k×k texture whose texel (i, j) has R = 10·i + 1, G = 10·j + 1; a sprite of
    // side k shows texel (i, j) at pixel (x0 + i, y0 + j): s = ½ + (x − x_w)/size at
    // the pixel centre, t likewise with y down (row 0 of the texture on top).
    for (int k : {3, 4}) {
        std::vector<std::uint8_t> texels;
        for (int j = 0; j < k; ++j)
            for (int i = 0; i < k; ++i) {
                texels.push_back(static_cast<std::uint8_t>(10 * i + 1));
                texels.push_back(static_cast<std::uint8_t>(10 * j + 1));
                texels.push_back(0);
                texels.push_back(255);
            }
        auto tex = Texture::create(k, k, TextureFormat::RGBA, texels, false);
        for (bool replace : {true, false}) {
            Target target(N, N);
            Rasterizer rast(0);
            rast.beginFrame(target.surfaces(), target.fullViewport());
            rast.clear({});
            const double c = k % 2 ? 16.5 : 16.0; // half-integer centre for odd, integer for even
            std::vector<float> pos;
            DrawCommand cmd = pointAt(pos, c, c, static_cast<float>(k));
            const std::vector<float> tc = {0.9f, 0.1f}; // the vertex's own coordinates
            cmd.vertices.texCoords[0] = {tc.data(), 2, 0};
            cmd.state.pointSprite = true;
            TextureUnitState& unit = cmd.state.textureUnits[0];
            unit.enabled = true;
            unit.envMode = TexEnvMode::Replace;
            unit.minFilter = TexFilter::Nearest;
            unit.magFilter = TexFilter::Nearest;
            unit.wrapS = unit.wrapT = TexWrap::ClampToEdge;
            unit.coordReplace = replace;
            cmd.uniforms.textures[0] = tex;
            rast.draw(cmd);
            rast.finish();
            const int x0 = 16 - k / 2, y0 = 16 - k / 2;
            INFO("side " << k << " coordReplace " << replace);
            for (int j = 0; j < k; ++j)
                for (int i = 0; i < k; ++i) {
                    // Without replacement every fragment samples (0.9, 0.1): texel (floor(0.9k), floor(0.1k)).
                    const int ti = replace ? i : static_cast<int>(0.9 * k);
                    const int tj = replace ? j : static_cast<int>(0.1 * k);
                    CHECK(int(target.at(x0 + i, y0 + j, 0)) == 10 * ti + 1);
                    CHECK(int(target.at(x0 + i, y0 + j, 1)) == 10 * tj + 1);
                }
            CHECK(int(target.at(x0 - 1, y0, 3)) == 0);
            CHECK(int(target.at(x0 + k, y0 + k - 1, 3)) == 0);
        }
    }
}

TEST_CASE("Points: clipped whole by the centre at the near plane", "[rasterizer][points]") {
    // Window (16.5, 16.5), size 5; clip z = −w is on the near plane (kept), just
    // beyond it is outside (dropped, even though the square would reach the screen).
    const float zs[] = {-1.0f, std::nextafter(-1.0f, -2.0f), 1.0f, std::nextafter(1.0f, 2.0f)};
    const bool kept[] = {true, false, true, false};
    for (int i = 0; i < 4; ++i) {
        Target target(N, N);
        Rasterizer rast(0);
        rast.beginFrame(target.surfaces(), target.fullViewport());
        rast.clear({});
        std::vector<float> pos;
        rast.draw(pointAt(pos, 16.5, 16.5, 5.0f, zs[i]));
        rast.finish();
        INFO("z " << zs[i]);
        CHECK(covered(target).size() == (kept[i] ? 25u : 0u));
        CHECK(rast.stats().pointsDrawn == (kept[i] ? 1u : 0u));
    }
    // A point whose centre is just outside the left side is dropped whole even
    // though its square would overlap the viewport (GL clips points by centre).
    Target target(N, N);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.clear({});
    std::vector<float> pos;
    rast.draw(pointAt(pos, -0.5, 16.5, 9.0f));
    rast.finish();
    CHECK(covered(target).empty());
}
