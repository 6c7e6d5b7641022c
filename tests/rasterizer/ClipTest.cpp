// ClipTest: homogeneous clipping (GLES 1.1 §2.11) — near-plane crossings,
// geometry behind the eye, guard-band clipping of huge triangles, and the
// isolation of non-finite vertices (DESIGN.md promise 2).
#include "TestHelpers.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

/// glFrustum-style perspective, 90° vertical field of view, aspect 1.
Mat4 perspective(float n, float f) {
    return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, (f + n) / (n - f), -1, 0, 0, 2 * f * n / (n - f), 0};
}

} // namespace

TEST_CASE("Clip: a floor crossing the near plane covers exactly the lower half", "[rasterizer][clip]") {
    // Eye-space floor y = −1: two far corners at z = −1000 (|x| = 3000 puts them
    // at NDC x = ±3, off screen) and one vertex 1000 behind the eye. In front of
    // the eye it fills everything below its far edge, which projects to
    // NDC y = −1/1000: window row 64.064 of 128, so rows 64…127 exactly.
    constexpr int S = 128;
    const std::vector<float> pos = {-3000, -1, -1000, 1, 3000, -1, -1000, 1, 0, -1, 1000, 1};
    DrawCommand cmd = makeDraw(pos);
    cmd.uniforms.projection = perspective(0.1f, 2000.0f);
    cmd.state.depthTest = true;
    cmd.state.depthWrite = true;
    setColor(cmd, 1, 1, 1, 1);
    Target target(S, S);
    Rasterizer rast(2);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.clear({});
    rast.draw(cmd);
    rast.finish();
    int wrong = 0;
    for (int y = 0; y < S; ++y)
        for (int x = 0; x < S; ++x) {
            const bool expected = y >= 64;
            if ((target.at(x, y, 0) == 255) != expected) ++wrong;
            const float d = target.depthAt(x, y);
            if (!std::isfinite(d) || d < 0.0f || d > 1.0f) ++wrong;
            if (expected && !(d < 1.0f)) ++wrong;
        }
    CHECK(wrong == 0);
    CHECK(rast.stats().trianglesClipped == 1);
    CHECK(rast.stats().trianglesBinned == 1);
    CHECK(rast.stats().fragmentsWritten == static_cast<std::uint64_t>(S * S / 2));
}

TEST_CASE("Clip: a triangle entirely behind the eye draws nothing", "[rasterizer][clip]") {
    const std::vector<float> pos = {-1, -1, 2, 1, 1, -1, 3, 1, 0, 1, 5, 1};
    DrawCommand cmd = makeDraw(pos);
    cmd.uniforms.projection = perspective(0.1f, 100.0f);
    Target target(32, 32);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.draw(cmd);
    rast.finish();
    for (std::uint8_t v : target.color) REQUIRE(int(v) == 0);
    CHECK(rast.stats().trianglesCulled == 1);
    CHECK(rast.stats().fragmentsShaded == 0);
}

TEST_CASE("Clip: a non-finite vertex drops only its own triangle", "[rasterizer][clip]") {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    for (int variant = 0; variant < 4; ++variant) {
        // Three separate triangles in columns; the middle one gets the bad vertex.
        std::vector<float> pos;
        for (int t = 0; t < 3; ++t) {
            const float x0 = -1.0f + t * (2.0f / 3), x1 = x0 + 2.0f / 3;
            const float tri[12] = {x0, -1, 0, 1, x1, -1, 0, 1, x0, 1, 0, 1};
            pos.insert(pos.end(), tri, tri + 12);
        }
        const float bad[4] = {nan, inf, -inf, 0.0f};
        if (variant < 3) pos[4 * 4 + 1] = bad[variant];  // y of vertex 4
        else pos[5 * 4 + 3] = inf;                         // w of vertex 5
        DrawCommand cmd = makeDraw(pos);
        Target target(30, 30);
        Rasterizer rast(3);
        rast.beginFrame(target.surfaces(), target.fullViewport());
        rast.draw(cmd);
        rast.finish();
        INFO("variant " << variant);
        CHECK(rast.stats().trianglesSubmitted == 3);
        CHECK(rast.stats().trianglesDropped == 1);
        CHECK(rast.stats().trianglesBinned == 2);
        CHECK(int(target.at(2, 27, 0)) == 255);  // left triangle, near its right angle
        CHECK(int(target.at(22, 27, 0)) == 255); // right triangle
        CHECK(int(target.at(12, 27, 0)) == 0);   // the dropped one
    }
}

TEST_CASE("Clip: indices beyond vertexCount drop their triangle", "[rasterizer][clip]") {
    const std::vector<float> pos = {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1, 1, 1, 0, 1};
    const std::uint32_t idx[] = {0, 1, 2, 1, 3, 7, 2, 1, 3};
    DrawCommand cmd = makeDraw(pos);
    cmd.indices = idx;
    cmd.indexCount = 9;
    Target target(16, 16);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.draw(cmd);
    rast.finish();
    CHECK(rast.stats().trianglesDropped == 1);
    CHECK(rast.stats().trianglesBinned == 2);
    CHECK(rast.stats().fragmentsWritten == 256);
}

TEST_CASE("Clip: huge triangles are clipped at the guard band without cracks", "[rasterizer][clip]") {
    // A quad 10^5 times the screen (beyond the guard band), split along its
    // diagonal, which crosses the (non-square) screen: both halves are
    // side-clipped, and every pixel must be hit exactly once.
    const float k = 1.0e5f;
    const std::vector<float> pos = {-k, -k, 0, 1, k, -k, 0, 1, k, k, 0, 1,
                                    -k, -k, 0, 1, k, k, 0, 1, -k, k, 0, 1};
    DrawCommand cmd = makeDraw(pos);
    cmd.state.blend.enabled = true;
    cmd.state.blend.srcColor = cmd.state.blend.dstColor = BlendFactor::One;
    setColor(cmd, 1.0f / 255, 0, 0, 1);
    Target target(100, 70);
    Rasterizer rast(2);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.draw(cmd);
    rast.finish();
    for (int y = 0; y < 70; ++y)
        for (int x = 0; x < 100; ++x) {
            INFO("pixel " << x << "," << y);
            REQUIRE(int(target.at(x, y, 0)) == 1);
        }
    CHECK(rast.stats().trianglesClipped == 2);
}

TEST_CASE("Clip: a vertex at w = 0 stays finite", "[rasterizer][clip]") {
    const std::vector<float> pos = {-1, -1, 0, 1, 1, -1, 0, 1, 0, 0.5f, 0, 0};
    DrawCommand cmd = makeDraw(pos);
    cmd.state.depthTest = true;
    cmd.state.depthWrite = true;
    Target target(32, 32);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.clear({});
    rast.draw(cmd);
    rast.finish();
    for (float d : target.depth) REQUIRE((std::isfinite(d) && d >= 0.0f && d <= 1.0f));
    CHECK(rast.stats().fragmentsWritten > 0);
}

TEST_CASE("Clip: a smaller viewport confines guard-band geometry", "[rasterizer][clip]") {
    const std::vector<float> pos = {-3, -3, 0, 1, 3, -3, 0, 1, 0, 3, 0, 1};
    DrawCommand cmd = makeDraw(pos);
    Target target(40, 40);
    Rasterizer rast(0);
    Viewport vp;
    vp.x = 10;
    vp.y = 5;
    vp.width = 20;
    vp.height = 30;
    rast.beginFrame(target.surfaces(), vp);
    rast.draw(cmd);
    rast.finish();
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) {
            const bool inViewport = x >= 10 && x < 30 && y >= 5 && y < 35;
            if (!inViewport) REQUIRE(int(target.at(x, y, 0)) == 0);
        }
    CHECK(int(target.at(20, 30, 0)) == 255);
}
