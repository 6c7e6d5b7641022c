// Stencil test (GLES 1.1 §4.1.5, with M3G 2.0's separate front and back): every
// compare function, every operation on each of the three outcomes with the write
// mask, the two faces, the classic mask-then-draw use, and "no stencil plane, no
// test" — in both formats that carry stencil (D24S8, D32FS8). The expectations
// come from the test's own tables of the spec's definitions.
#include "TestHelpers.h"

#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

constexpr int W = 16, H = 16;

/// A colour + depth/stencil target in one of the stencil formats (or D32F).
struct StencilTarget {
    DepthFormat format;
    std::vector<std::uint8_t> color = std::vector<std::uint8_t>(W * H * 4, 0);
    std::vector<std::uint32_t> d24 = std::vector<std::uint32_t>(W * H, 0);
    std::vector<float> d32 = std::vector<float>(W * H, 1.0f);
    std::vector<std::uint8_t> s8 = std::vector<std::uint8_t>(W * H, 0);

    explicit StencilTarget(DepthFormat f) : format(f) {}
    Surfaces surfaces() {
        Surfaces s;
        s.width = W;
        s.height = H;
        s.color = {color.data(), W * 4};
        s.depth.format = format;
        s.depth.rowStride = W;
        s.depth.values = format == DepthFormat::D24S8 ? static_cast<void*>(d24.data()) : static_cast<void*>(d32.data());
        if (format == DepthFormat::D32FS8) s.stencil = {s8.data(), W};
        return s;
    }
    std::uint8_t stencil(int x, int y) const {
        const auto i = static_cast<std::size_t>(y * W + x);
        return format == DepthFormat::D24S8 ? static_cast<std::uint8_t>(d24[i] & 0xFF) : s8[i];
    }
    std::uint32_t depthBits(int x, int y) const { return d24[static_cast<std::size_t>(y * W + x)] >> 8; }
    std::uint8_t red(int x, int y) const { return color[static_cast<std::size_t>(y * W + x) * 4]; }
};

Viewport full() {
    Viewport v;
    v.width = W;
    v.height = H;
    return v;
}

/// Clears colour to 0, depth to `depth` and stencil to `s`.
void clearAll(Rasterizer& r, std::uint8_t s, float depth = 1.0f) {
    ClearParams c;
    c.stencil = true;
    c.stencilValue = s;
    c.depthValue = depth;
    r.clear(c);
}

/// A full-screen red quad at window depth 0.5 with the given stencil state.
DrawCommand quad(const std::vector<float>& pos, const StencilState& st, int ref, std::uint8_t valueMask,
                 std::uint8_t writeMask, bool depthTest, CompareFunc depthFunc) {
    DrawCommand cmd = makeDraw(pos);
    cmd.state.stencil = st;
    cmd.uniforms.stencil[0] = {ref, valueMask, writeMask};
    cmd.uniforms.stencil[1] = {ref, valueMask, writeMask};
    cmd.state.depthTest = depthTest;
    cmd.state.depthFunc = depthFunc;
    cmd.state.depthWrite = false;
    setColor(cmd, 1, 0, 0, 1);
    return cmd;
}

// The spec's definitions, written out independently of the library.
bool expectedCompare(CompareFunc f, unsigned ref, unsigned stored) {
    switch (f) {
    case CompareFunc::Never: return false;
    case CompareFunc::Less: return ref < stored;
    case CompareFunc::Equal: return ref == stored;
    case CompareFunc::LEqual: return ref <= stored;
    case CompareFunc::Greater: return ref > stored;
    case CompareFunc::NotEqual: return ref != stored;
    case CompareFunc::GEqual: return ref >= stored;
    case CompareFunc::Always: return true;
    }
    return false;
}

unsigned expectedOp(StencilOp op, unsigned s, unsigned ref) {
    switch (op) {
    case StencilOp::Keep: return s;
    case StencilOp::Zero: return 0;
    case StencilOp::Replace: return ref;
    case StencilOp::Incr: return s < 255 ? s + 1 : 255;
    case StencilOp::Decr: return s > 0 ? s - 1 : 0;
    case StencilOp::IncrWrap: return (s + 1) % 256;
    case StencilOp::DecrWrap: return (s + 255) % 256;
    case StencilOp::Invert: return 255 - s;
    }
    return s;
}

const CompareFunc FUNCS[] = {CompareFunc::Never, CompareFunc::Less,     CompareFunc::Equal,  CompareFunc::LEqual,
                             CompareFunc::Greater, CompareFunc::NotEqual, CompareFunc::GEqual, CompareFunc::Always};
const StencilOp OPS[] = {StencilOp::Keep, StencilOp::Zero,     StencilOp::Replace,  StencilOp::Incr,
                         StencilOp::Decr, StencilOp::IncrWrap, StencilOp::DecrWrap, StencilOp::Invert};
const DepthFormat FORMATS[] = {DepthFormat::D24S8, DepthFormat::D32FS8};

} // namespace

TEST_CASE("Stencil: every compare function tests (ref & mask) against (stored & mask)", "[rasterizer][stencil]") {
    const std::vector<float> pos = rectPositions(0, 0, W, H, W, H);
    for (DepthFormat fmt : FORMATS) {
        for (CompareFunc f : FUNCS) {
            for (unsigned stored : {0x00u, 0x0Fu, 0x14u, 0x1Cu, 0x7Fu, 0xFFu}) {
                INFO("format " << int(fmt) << ", func " << int(f) << ", stored " << stored);
                StencilTarget t(fmt);
                Rasterizer r(RasterizerOptions{0});
                r.beginFrame(t.surfaces(), full());
                clearAll(r, static_cast<std::uint8_t>(stored));
                StencilState st;
                st.enabled = true;
                st.front.func = st.back.func = f;
                r.draw(quad(pos, st, 0x1D, 0x3C, 0xFF, false, CompareFunc::Always));
                r.finish();
                const bool pass = expectedCompare(f, 0x1D & 0x3C, stored & 0x3C);
                CHECK((t.red(5, 7) == 255) == pass);
                CHECK(t.stencil(5, 7) == stored); // KEEP everywhere
            }
        }
    }
}

TEST_CASE("Stencil: every operation on fail, depth fail and depth pass, with the write mask", "[rasterizer][stencil]") {
    const std::vector<float> pos = rectPositions(0, 0, W, H, W, H, 0.0f); // window z = 0.5
    const unsigned ref = 0xA5, writeMask = 0xF0;
    for (DepthFormat fmt : FORMATS) {
        for (StencilOp op : OPS) {
            for (unsigned s : {0u, 1u, 200u, 255u}) {
                for (int outcome = 0; outcome < 3; ++outcome) { // 0 stencil fail, 1 depth fail, 2 pass
                    INFO("format " << int(fmt) << ", op " << int(op) << ", stored " << s << ", outcome " << outcome);
                    StencilTarget t(fmt);
                    Rasterizer r(RasterizerOptions{0});
                    r.beginFrame(t.surfaces(), full());
                    // Depth 0.25 makes LESS fail for z = 0.5; ALWAYS passes.
                    clearAll(r, static_cast<std::uint8_t>(s), 0.25f);
                    StencilState st;
                    st.enabled = true;
                    StencilFaceState face;
                    face.func = outcome == 0 ? CompareFunc::Never : CompareFunc::Always;
                    (outcome == 0 ? face.fail : outcome == 1 ? face.depthFail : face.depthPass) = op;
                    st.front = st.back = face;
                    const CompareFunc depthFunc = outcome == 1 ? CompareFunc::Less : CompareFunc::Always;
                    r.draw(quad(pos, st, static_cast<int>(ref), 0xFF, static_cast<std::uint8_t>(writeMask), true,
                                depthFunc));
                    r.finish();
                    const unsigned written = expectedOp(op, s, ref);
                    const unsigned expected = (s & ~writeMask & 0xFF) | (written & writeMask);
                    CHECK(t.stencil(3, 9) == expected);
                    CHECK((t.red(3, 9) == 255) == (outcome == 2));
                    if (fmt == DepthFormat::D24S8) // the stencil write kept the depth bits
                        CHECK(t.depthBits(3, 9) == static_cast<std::uint32_t>(0.25 * 16777215.0 + 0.5));
                }
            }
        }
    }
}

TEST_CASE("Stencil: front and back faces use their own state", "[rasterizer][stencil]") {
    // Two triangles splitting the target along its diagonal: the first
    // counter-clockwise in GL's y-up window space (front), the second clockwise.
    for (DepthFormat fmt : FORMATS) {
        StencilTarget t(fmt);
        Rasterizer r(RasterizerOptions{0});
        r.beginFrame(t.surfaces(), full());
        clearAll(r, 0);
        const std::vector<float> ccw = {-1, -1, 0, 1, 1, -1, 0, 1, 1, 1, 0, 1};  // lower right half
        const std::vector<float> cw = {-1, -1, 0, 1, -1, 1, 0, 1, 1, 1, 0, 1};   // upper left half, clockwise
        StencilState st;
        st.enabled = true;
        st.front.depthPass = st.back.depthPass = StencilOp::Replace;
        for (const auto* p : {&ccw, &cw}) {
            DrawCommand cmd = quad(*p, st, 0, 0xFF, 0xFF, false, CompareFunc::Always);
            cmd.uniforms.stencil[0].ref = 1;
            cmd.uniforms.stencil[1].ref = 2;
            r.draw(cmd);
        }
        r.finish();
        CHECK(t.stencil(12, 12) == 1); // bottom right (y down): the front-facing one
        CHECK(t.stencil(3, 3) == 2);   // top left: back-facing
    }
}

TEST_CASE("Stencil: a mask drawn first limits a later draw to its pixels", "[rasterizer][stencil]") {
    for (DepthFormat fmt : FORMATS) {
        StencilTarget t(fmt);
        Rasterizer r(RasterizerOptions{0});
        r.beginFrame(t.surfaces(), full());
        clearAll(r, 0);
        StencilState write;
        write.enabled = true;
        write.front.depthPass = write.back.depthPass = StencilOp::Replace;
        // The commands point into these vectors: keep them alive while drawing.
        const std::vector<float> small = rectPositions(4, 6, 10, 9, W, H), all = rectPositions(0, 0, W, H, W, H);
        DrawCommand mask = quad(small, write, 1, 0xFF, 0xFF, false, CompareFunc::Always);
        mask.state.colorWriteMask = {false, false, false, false};
        r.draw(mask);
        StencilState test;
        test.enabled = true;
        test.front.func = test.back.func = CompareFunc::Equal;
        r.draw(quad(all, test, 1, 0xFF, 0xFF, false, CompareFunc::Always));
        r.finish();
        int red = 0;
        std::string map;
        for (int y = 0; y < H; ++y, map += '\n')
            for (int x = 0; x < W; ++x) map += t.red(x, y) == 255 ? '#' : (t.stencil(x, y) ? 's' : '.');
        INFO("red (#) and stencil (s) map:\n" << map);
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const bool inside = x >= 4 && x < 10 && y >= 6 && y < 9;
                CHECK((t.red(x, y) == 255) == inside);
                red += t.red(x, y) == 255;
            }
        CHECK(red == 6 * 3);
    }
}

TEST_CASE("Stencil: without a stencil plane the test is off", "[rasterizer][stencil]") {
    // §4.1.5: "If there is no stencil buffer, no stencil modification can occur,
    // and it is as if the stencil test always passes."
    const std::vector<float> all = rectPositions(0, 0, W, H, W, H);
    StencilTarget t(DepthFormat::D32F);
    Rasterizer r(RasterizerOptions{0});
    r.beginFrame(t.surfaces(), full());
    StencilState st;
    st.enabled = true;
    st.front.func = st.back.func = CompareFunc::Never;
    r.draw(quad(all, st, 0, 0xFF, 0xFF, false, CompareFunc::Always));
    r.finish();
    CHECK(t.red(8, 8) == 255);

    // D32FS8 without a separate stencil surface is the same.
    StencilTarget u(DepthFormat::D32FS8);
    Surfaces s = u.surfaces();
    s.stencil = {};
    Rasterizer r2(RasterizerOptions{0});
    r2.beginFrame(s, full());
    r2.draw(quad(all, st, 0, 0xFF, 0xFF, false, CompareFunc::Always));
    r2.finish();
    CHECK(u.red(8, 8) == 255);
}
