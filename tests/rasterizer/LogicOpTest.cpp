// Logic ops (GLES 1.1 §4.1.9): all 16 operations on the stored bits, the rule
// that an enabled logic op replaces blending, and the colour write mask after it.
// Expectations are the spec's table written as bit formulas in the test.
#include "TestHelpers.h"

#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <vector>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

unsigned expected(LogicOp op, unsigned s, unsigned d) {
    unsigned r = 0;
    switch (op) { // §4.1.9, table 4.3
    case LogicOp::Clear: r = 0; break;
    case LogicOp::And: r = s & d; break;
    case LogicOp::AndReverse: r = s & ~d; break;
    case LogicOp::Copy: r = s; break;
    case LogicOp::AndInverted: r = ~s & d; break;
    case LogicOp::Noop: r = d; break;
    case LogicOp::Xor: r = s ^ d; break;
    case LogicOp::Or: r = s | d; break;
    case LogicOp::Nor: r = ~(s | d); break;
    case LogicOp::Equiv: r = ~(s ^ d); break;
    case LogicOp::Invert: r = ~d; break;
    case LogicOp::OrReverse: r = s | ~d; break;
    case LogicOp::CopyInverted: r = ~s; break;
    case LogicOp::OrInverted: r = ~s | d; break;
    case LogicOp::Nand: r = ~(s & d); break;
    case LogicOp::Set: r = ~0u; break;
    }
    return r & 0xFF;
}

/// Clears an 8×8 target to `dst` (8-bit values), draws a full quad of colour
/// `src` with `configure` applied, returns pixel (3, 4).
std::array<unsigned, 4> drawOver(std::array<unsigned, 4> src, std::array<unsigned, 4> dst,
                                 void (*configure)(DrawCommand&), LogicOp op) {
    Target t(8, 8, false);
    Rasterizer r(RasterizerOptions{0});
    r.beginFrame(t.surfaces(), t.fullViewport());
    ClearParams c;
    c.depth = false;
    for (int k = 0; k < 4; ++k) c.colorValue[static_cast<std::size_t>(k)] = float(dst[static_cast<std::size_t>(k)]) / 255.0f;
    r.clear(c);
    const std::vector<float> pos = rectPositions(0, 0, 8, 8, 8, 8);
    DrawCommand cmd = makeDraw(pos);
    setColor(cmd, float(src[0]) / 255.0f, float(src[1]) / 255.0f, float(src[2]) / 255.0f, float(src[3]) / 255.0f);
    cmd.state.logicOpEnabled = true;
    cmd.state.logicOp = op;
    configure(cmd);
    r.draw(cmd);
    r.finish();
    return {t.at(3, 4, 0), t.at(3, 4, 1), t.at(3, 4, 2), t.at(3, 4, 3)};
}

const LogicOp OPS[] = {LogicOp::Clear,  LogicOp::And,       LogicOp::AndReverse,   LogicOp::Copy,
                       LogicOp::AndInverted, LogicOp::Noop, LogicOp::Xor,          LogicOp::Or,
                       LogicOp::Nor,    LogicOp::Equiv,     LogicOp::Invert,       LogicOp::OrReverse,
                       LogicOp::CopyInverted, LogicOp::OrInverted, LogicOp::Nand, LogicOp::Set};

} // namespace

TEST_CASE("LogicOp: all 16 operations on the stored bits", "[rasterizer][logicop]") {
    const std::array<unsigned, 4> src{0xCA, 0x0F, 0xFF, 0x00}, dst{0x5C, 0xF0, 0x00, 0xA5};
    for (LogicOp op : OPS) {
        INFO("op " << int(op));
        const auto got = drawOver(src, dst, [](DrawCommand&) {}, op);
        for (int k = 0; k < 4; ++k) {
            INFO("channel " << k);
            CHECK(got[static_cast<std::size_t>(k)] ==
                  expected(op, src[static_cast<std::size_t>(k)], dst[static_cast<std::size_t>(k)]));
        }
    }
}

TEST_CASE("LogicOp: an enabled logic op replaces blending", "[rasterizer][logicop]") {
    // Additive blending would give 0x40 + 0x30 = 0x70 and 0x40 + 0x50 = 0x90; COPY
    // gives the source and XOR the bit difference, whatever the blend state says.
    const auto copy = drawOver({0x40, 0x40, 0x40, 0x40}, {0x30, 0x30, 0x30, 0x30},
                               [](DrawCommand& c) {
                                   c.state.blend.enabled = true;
                                   c.state.blend.srcColor = c.state.blend.srcAlpha = BlendFactor::One;
                                   c.state.blend.dstColor = c.state.blend.dstAlpha = BlendFactor::One;
                               },
                               LogicOp::Copy);
    CHECK(copy == std::array<unsigned, 4>{0x40, 0x40, 0x40, 0x40});
    const auto x = drawOver({0x40, 0x40, 0x40, 0x40}, {0x50, 0x50, 0x50, 0x50},
                            [](DrawCommand& c) {
                                c.state.blend.enabled = true;
                                c.state.blend.srcColor = c.state.blend.srcAlpha = BlendFactor::One;
                                c.state.blend.dstColor = c.state.blend.dstAlpha = BlendFactor::One;
                            },
                            LogicOp::Xor);
    CHECK(x == std::array<unsigned, 4>{0x10, 0x10, 0x10, 0x10});
}

TEST_CASE("LogicOp: the colour write mask applies after the logic op", "[rasterizer][logicop]") {
    const auto got = drawOver({0xFF, 0xFF, 0xFF, 0xFF}, {0x12, 0x34, 0x56, 0x78},
                              [](DrawCommand& c) { c.state.colorWriteMask = {true, false, true, false}; },
                              LogicOp::Invert);
    CHECK(got == std::array<unsigned, 4>{0xED, 0x34, 0xA9, 0x78});
}
