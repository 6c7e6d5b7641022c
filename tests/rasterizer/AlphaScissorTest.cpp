// AlphaScissorTest: the alpha test (GLES 1.1 §4.1.4) with all 8 functions and
// references, and the scissor test (§4.1.2) on draws. Expectations come from
// the spec's rules: the fragment's alpha and the reference are both converted
// to 8 bits (round(255·clamp(v))) and compared with the function; the scissor
// keeps exactly the pixels of its rectangle (origin top-left here).
#include "TestHelpers.h"

#include <catch2/catch.hpp>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

bool expectedPass(CompareFunc f, int a, int ref) {
    switch (f) {
    case CompareFunc::Never: return false;
    case CompareFunc::Less: return a < ref;
    case CompareFunc::Equal: return a == ref;
    case CompareFunc::LEqual: return a <= ref;
    case CompareFunc::Greater: return a > ref;
    case CompareFunc::NotEqual: return a != ref;
    case CompareFunc::GEqual: return a >= ref;
    case CompareFunc::Always: return true;
    }
    return false;
}

} // namespace

TEST_CASE("Alpha test: every function against references below, at and above the alpha", "[rasterizer][alphatest]") {
    // Fragment alpha 128/255 exactly; references around it, and the ends.
    const int refs[] = {0, 1, 127, 128, 129, 254, 255};
    int checked = 0;
    for (int f = 0; f < 8; ++f)
        for (int ref : refs) {
            Target target(4, 4, false);
            Rasterizer rast(0);
            rast.beginFrame(target.surfaces(), target.fullViewport());
            ClearParams clear;
            clear.colorValue = {0, 0, 0, 0};
            rast.clear(clear);
            const auto pos = rectPositions(0, 0, 4, 4, 4, 4);
            DrawCommand cmd = makeDraw(pos);
            cmd.state.alphaFunc = static_cast<CompareFunc>(f);
            cmd.uniforms.alphaRef = static_cast<float>(ref) / 255.0f;
            setColor(cmd, 1.0f, 0.5f, 0.25f, 128.0f / 255.0f);
            rast.draw(cmd);
            rast.finish();
            const bool pass = expectedPass(static_cast<CompareFunc>(f), 128, ref);
            INFO("func " << f << " ref " << ref);
            CHECK(target.at(1, 2, 0) == (pass ? 255 : 0));
            CHECK(target.at(1, 2, 3) == (pass ? 128 : 0));
            CHECK(rast.stats().fragmentsWritten == (pass ? 16u : 0u));
            ++checked;
        }
    CHECK(checked == 56);
}

TEST_CASE("Alpha test: the reference is clamped to [0, 1]", "[rasterizer][alphatest]") {
    for (float ref : {-3.0f, 7.0f}) {
        Target target(2, 2, false);
        Rasterizer rast(0);
        rast.beginFrame(target.surfaces(), target.fullViewport());
        const auto pos = rectPositions(0, 0, 2, 2, 2, 2);
        DrawCommand cmd = makeDraw(pos);
        cmd.state.alphaFunc = CompareFunc::GEqual;
        cmd.uniforms.alphaRef = ref;
        setColor(cmd, 1, 1, 1, 1.0f); // alpha 255 ≥ clamp(ref)·255 for both
        rast.draw(cmd);
        rast.finish();
        CHECK(rast.stats().fragmentsWritten == 4u);
    }
}

TEST_CASE("Scissor: a draw touches exactly the pixels of the rectangle", "[rasterizer][scissor]") {
    struct Box { int x, y, w, h; };
    const Box boxes[] = {{0, 0, 16, 16}, {3, 5, 7, 2}, {15, 15, 1, 1}, {4, 4, 0, 3}, {-5, -5, 8, 9}, {10, 2, 40, 40}};
    for (const Box& b : boxes) {
        Target target(16, 16, false);
        Rasterizer rast(0);
        rast.beginFrame(target.surfaces(), target.fullViewport());
        ClearParams clear;
        clear.colorValue = {0, 0, 0, 0};
        rast.clear(clear);
        const auto pos = rectPositions(-2, -2, 18, 18, 16, 16); // larger than the target
        DrawCommand cmd = makeDraw(pos);
        cmd.state.scissorTest = true;
        cmd.uniforms.scissor = {b.x, b.y, b.w, b.h};
        setColor(cmd, 1, 1, 1, 1);
        rast.draw(cmd);
        rast.finish();
        int inside = 0;
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) {
                const bool in = x >= b.x && x < b.x + b.w && y >= b.y && y < b.y + b.h;
                INFO("box " << b.x << "," << b.y << " " << b.w << "x" << b.h << " pixel " << x << "," << y);
                REQUIRE(target.at(x, y, 0) == (in ? 255 : 0));
                inside += in ? 1 : 0;
            }
        CHECK(rast.stats().fragmentsShaded == static_cast<std::uint64_t>(inside));
    }
}
