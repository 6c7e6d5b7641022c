// BlendTest: blending (GLES 1.1 §4.1.7 plus the separate / subtract / constant
// colour extensions) and the colour write mask, on a full-target quad over a
// known destination. Expected bytes were computed by hand (exact fractions,
// then round(255·clamp(v))) and are kept away from .5 ties so any correct float
// evaluation gives them.
#include "TestHelpers.h"

#include <catch2/catch.hpp>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

// Source colour S = (0.91, 0.62, 0.31, 0.71); destination D = (40, 100, 160, 220)
// as bytes; constant colour K = (0.25, 0.5, 0.75, 0.1).
struct BlendRow {
    BlendFactor srcColor, dstColor, srcAlpha, dstAlpha;
    BlendEquation colorEq, alphaEq;
    std::uint8_t expected[4];
};

// Example of the arithmetic, first row, red: 0.91·0.71 + (40/255)·0.29
// = 0.6461 + 0.04549 = 0.69159 → ·255 = 176.36 → 176.
constexpr BlendRow ROWS[] = {
    {BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha, BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha,
     BlendEquation::Add, BlendEquation::Add, {176, 141, 103, 192}},
    {BlendFactor::One, BlendFactor::One, BlendFactor::One, BlendFactor::One,
     BlendEquation::Subtract, BlendEquation::Subtract, {192, 58, 0, 0}},          // negative clamps to 0
    {BlendFactor::One, BlendFactor::One, BlendFactor::One, BlendFactor::One,
     BlendEquation::ReverseSubtract, BlendEquation::ReverseSubtract, {0, 0, 81, 39}},
    {BlendFactor::Zero, BlendFactor::Zero, BlendFactor::Zero, BlendFactor::Zero,  // MIN/MAX ignore factors
     BlendEquation::Min, BlendEquation::Min, {40, 100, 79, 181}},
    {BlendFactor::Zero, BlendFactor::Zero, BlendFactor::Zero, BlendFactor::Zero,
     BlendEquation::Max, BlendEquation::Max, {232, 158, 160, 220}},
    {BlendFactor::ConstantColor, BlendFactor::OneMinusConstantColor, BlendFactor::ConstantAlpha,
     BlendFactor::OneMinusConstantAlpha, BlendEquation::Add, BlendEquation::Add, {88, 129, 99, 216}},
    // SRC_ALPHA_SATURATE: f = min(0.71, 1 − 220/255) = 0.13725 for RGB, 1 for A.
    {BlendFactor::SrcAlphaSaturate, BlendFactor::One, BlendFactor::One, BlendFactor::Zero,
     BlendEquation::Add, BlendEquation::Add, {72, 122, 171, 181}},
    {BlendFactor::DstColor, BlendFactor::Zero, BlendFactor::DstAlpha, BlendFactor::Zero,
     BlendEquation::Add, BlendEquation::Add, {36, 62, 50, 156}},
    {BlendFactor::Zero, BlendFactor::One, BlendFactor::One, BlendFactor::Zero,    // separate factors
     BlendEquation::Add, BlendEquation::Add, {40, 100, 160, 181}},
    {BlendFactor::OneMinusDstColor, BlendFactor::SrcColor, BlendFactor::OneMinusDstAlpha, BlendFactor::SrcAlpha,
     BlendEquation::Add, BlendEquation::ReverseSubtract, {232, 158, 79, 131}},   // separate equations
    {BlendFactor::SrcColor, BlendFactor::OneMinusSrcColor, BlendFactor::DstAlpha, BlendFactor::OneMinusDstAlpha,
     BlendEquation::Max, BlendEquation::Subtract, {232, 158, 160, 126}},
};

Target drawOver(const DrawCommand& base) {
    Target target(8, 8, false);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    ClearParams clear;
    clear.colorValue = {40 / 255.0f, 100 / 255.0f, 160 / 255.0f, 220 / 255.0f};
    rast.clear(clear);
    rast.draw(base);
    rast.finish();
    return target;
}

} // namespace

TEST_CASE("Blend: factor and equation combinations give the hand-computed bytes", "[rasterizer][blend]") {
    const std::vector<float> quad = rectPositions(0, 0, 8, 8, 8, 8);
    int row = 0;
    for (const BlendRow& r : ROWS) {
        INFO("row " << row++);
        DrawCommand cmd = makeDraw(quad);
        setColor(cmd, 0.91f, 0.62f, 0.31f, 0.71f);
        cmd.uniforms.blendColor = {0.25f, 0.5f, 0.75f, 0.1f};
        cmd.state.blend = {true, r.srcColor, r.dstColor, r.srcAlpha, r.dstAlpha, r.colorEq, r.alphaEq};
        const Target t = drawOver(cmd);
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x)
                for (int c = 0; c < 4; ++c) {
                    INFO("pixel " << x << "," << y << " channel " << c);
                    REQUIRE(int(t.at(x, y, c)) == int(r.expected[c]));
                }
    }
}

TEST_CASE("Blend: disabled blending with a colour write mask keeps masked channels", "[rasterizer][blend]") {
    const std::vector<float> quad = rectPositions(0, 0, 8, 8, 8, 8);
    DrawCommand cmd = makeDraw(quad);
    setColor(cmd, 0.91f, 0.62f, 0.31f, 0.71f);
    cmd.state.colorWriteMask = {true, false, true, false};
    const Target t = drawOver(cmd);
    // 0.91·255 = 232.05 → 232; 0.31·255 = 79.05 → 79; G and A stay 100 and 220.
    CHECK(int(t.at(3, 3, 0)) == 232);
    CHECK(int(t.at(3, 3, 1)) == 100);
    CHECK(int(t.at(3, 3, 2)) == 79);
    CHECK(int(t.at(3, 3, 3)) == 220);
}

TEST_CASE("Blend: clear honours scissor and colour write mask", "[rasterizer][blend]") {
    Target target(16, 16, false);
    Rasterizer rast(2);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    ClearParams first;
    first.colorValue = {0.2f, 0.2f, 0.2f, 0.2f}; // 51
    rast.clear(first);
    ClearParams second;
    second.colorValue = {1, 1, 1, 1};
    second.colorWriteMask = {false, true, false, true};
    second.scissorTest = true;
    second.scissor = {4, 2, 5, 3}; // x 4..8, y 2..4
    rast.clear(second);
    rast.finish();
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const bool in = x >= 4 && x < 9 && y >= 2 && y < 5;
            INFO("pixel " << x << "," << y);
            REQUIRE(int(target.at(x, y, 0)) == 51);
            REQUIRE(int(target.at(x, y, 1)) == (in ? 255 : 51));
            REQUIRE(int(target.at(x, y, 2)) == 51);
            REQUIRE(int(target.at(x, y, 3)) == (in ? 255 : 51));
        }
}
