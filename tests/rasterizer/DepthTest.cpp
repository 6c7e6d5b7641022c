// DepthTest: the depth test and depth writes (GLES 1.1 §4.1.5) with M3G's rule
// that depthWrite writes even when the test is off, plus polygon offset units.
#include "TestHelpers.h"

#include <catch2/catch.hpp>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

constexpr int N = 16;

DrawCommand quadAt(const std::vector<float>& pos, float r, float g, float b) {
    DrawCommand cmd = makeDraw(pos);
    setColor(cmd, r, g, b, 1);
    cmd.state.depthTest = true;
    cmd.state.depthWrite = true;
    return cmd;
}

} // namespace

TEST_CASE("Depth: LESS rejects and LEQUAL accepts a coplanar redraw", "[rasterizer][depth]") {
    const std::vector<float> pos = rectPositions(0, 0, N, N, N, N, 0.0f); // window z = 0.5
    for (CompareFunc f : {CompareFunc::Less, CompareFunc::LEqual}) {
        Target target(N, N);
        Rasterizer rast(1);
        rast.beginFrame(target.surfaces(), target.fullViewport());
        rast.clear({});
        DrawCommand first = quadAt(pos, 1, 0, 0);
        first.state.depthFunc = CompareFunc::Less;
        rast.draw(first);
        DrawCommand second = quadAt(pos, 0, 1, 0);
        second.state.depthFunc = f;
        rast.draw(second);
        rast.finish();
        const bool secondWins = f == CompareFunc::LEqual;
        for (int y = 0; y < N; ++y)
            for (int x = 0; x < N; ++x) {
                REQUIRE(int(target.at(x, y, 0)) == (secondWins ? 0 : 255));
                REQUIRE(int(target.at(x, y, 1)) == (secondWins ? 255 : 0));
                REQUIRE(target.depthAt(x, y) == 0.5f);
            }
        CHECK(rast.stats().fragmentsShaded == 2u * N * N);
        CHECK(rast.stats().fragmentsWritten == (secondWins ? 2u : 1u) * N * N);
    }
}

TEST_CASE("Depth: every compare function against a stored 0.5", "[rasterizer][depth]") {
    struct Row {
        CompareFunc func;
        bool passNearer, passEqual, passFarther;
    };
    constexpr Row ROWS[] = {
        {CompareFunc::Never, false, false, false},  {CompareFunc::Less, true, false, false},
        {CompareFunc::Equal, false, true, false},   {CompareFunc::LEqual, true, true, false},
        {CompareFunc::Greater, false, false, true}, {CompareFunc::NotEqual, true, false, true},
        {CompareFunc::GEqual, false, true, true},   {CompareFunc::Always, true, true, true},
    };
    const std::vector<float> ref = rectPositions(0, 0, N, N, N, N, 0.0f);
    const float zs[3] = {-0.5f, 0.0f, 0.5f}; // window 0.25, 0.5, 0.75
    for (const Row& r : ROWS) {
        for (int k = 0; k < 3; ++k) {
            Target target(N, N);
            Rasterizer rast(0);
            rast.beginFrame(target.surfaces(), target.fullViewport());
            rast.clear({});
            DrawCommand first = quadAt(ref, 1, 0, 0);
            rast.draw(first);
            const std::vector<float> pos = rectPositions(0, 0, N, N, N, N, zs[k]);
            DrawCommand second = quadAt(pos, 0, 0, 1);
            second.state.depthFunc = r.func;
            rast.draw(second);
            rast.finish();
            const bool pass = k == 0 ? r.passNearer : (k == 1 ? r.passEqual : r.passFarther);
            INFO("func " << int(r.func) << " depth " << zs[k]);
            CHECK(int(target.at(5, 5, 2)) == (pass ? 255 : 0));
            CHECK(target.depthAt(5, 5) == (pass ? 0.5f + 0.5f * zs[k] : 0.5f));
        }
    }
}

TEST_CASE("Depth: depthWrite with depthTest off still writes (M3G)", "[rasterizer][depth]") {
    Target target(N, N);
    Rasterizer rast(2);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.clear({});
    const std::vector<float> left = rectPositions(0, 0, N / 2, N, N, N, 0.5f);  // window 0.75
    const std::vector<float> right = rectPositions(N / 2, 0, N, N, N, N, -0.5f); // window 0.25
    DrawCommand a = quadAt(left, 1, 1, 1);
    a.state.depthTest = false; // writes depth anyway
    rast.draw(a);
    DrawCommand b = quadAt(right, 1, 1, 1);
    b.state.depthTest = false;
    b.state.depthWrite = false; // neither test nor write
    rast.draw(b);
    rast.finish();
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
            REQUIRE(target.depthAt(x, y) == (x < N / 2 ? 0.75f : 1.0f));
            REQUIRE(int(target.at(x, y, 0)) == 255);
        }
}

TEST_CASE("Depth: no depth surface means no test and no write", "[rasterizer][depth]") {
    Target target(N, N, false);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    const std::vector<float> pos = rectPositions(0, 0, N, N, N, N, 0.0f);
    DrawCommand a = quadAt(pos, 1, 0, 0);
    a.state.depthFunc = CompareFunc::Never; // would reject everything if tested
    rast.draw(a);
    rast.finish();
    CHECK(int(target.at(3, 3, 0)) == 255);
}

TEST_CASE("Depth: polygon offset units add multiples of 2^-24", "[rasterizer][depth]") {
    Target target(N, N);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.clear({});
    const std::vector<float> pos = rectPositions(0, 0, N, N, N, N, 0.0f);
    DrawCommand a = quadAt(pos, 1, 0, 0);
    a.state.depthOffsetUnits = 4.0f; // flat quad: the slope term is 0
    a.state.depthOffsetFactor = 3.0f;
    rast.draw(a);
    rast.finish();
    CHECK(target.depthAt(7, 7) == 0.5f + 4.0f * 0x1p-24f);
}
