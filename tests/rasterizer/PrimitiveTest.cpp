// PrimitiveTest: primitive assembly (GLES 1.1 §2.6.1) — strip and fan winding,
// facing and culling (§3.5.1, y flipped to the top-left raster origin), and the
// provoking vertex of FLAT shading (the last vertex of each triangle, §2.13.7).
#include "TestHelpers.h"

#include <catch2/catch.hpp>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

constexpr int S = 16;

// A quad as a strip, counter-clockwise in GL's y-up window space:
// v0 bottom-left, v1 bottom-right, v2 top-left, v3 top-right.
const std::vector<float> STRIP = {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1, 1, 1, 0, 1};
const std::vector<float> STRIP_COLORS = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 1, 1};

Target drawStrip(CullMode cull, FrontFace face, ShadeModel shade, Primitive prim = Primitive::TriangleStrip) {
    DrawCommand cmd = makeDraw(STRIP, prim);
    cmd.state.cull = cull;
    cmd.state.frontFace = face;
    cmd.state.shadeModel = shade;
    cmd.vertices.color = {STRIP_COLORS.data(), 4, 0};
    Target target(S, S, false);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.draw(cmd);
    rast.finish();
    return target;
}

int covered(const Target& t) {
    int n = 0;
    for (int y = 0; y < S; ++y)
        for (int x = 0; x < S; ++x) n += t.at(x, y, 3) != 0;
    return n;
}

} // namespace

TEST_CASE("Primitive: strip triangles share GL's winding, so culling keeps or drops both", "[rasterizer][primitive]") {
    CHECK(covered(drawStrip(CullMode::Back, FrontFace::CCW, ShadeModel::Smooth)) == S * S);
    CHECK(covered(drawStrip(CullMode::Front, FrontFace::CCW, ShadeModel::Smooth)) == 0);
    CHECK(covered(drawStrip(CullMode::Back, FrontFace::CW, ShadeModel::Smooth)) == 0);
    CHECK(covered(drawStrip(CullMode::Front, FrontFace::CW, ShadeModel::Smooth)) == S * S);
    CHECK(covered(drawStrip(CullMode::None, FrontFace::CW, ShadeModel::Smooth)) == S * S);
}

TEST_CASE("Primitive: flat shading uses the last vertex of each triangle", "[rasterizer][primitive]") {
    // Strip triangle 0 = (v0, v1, v2) → blue; triangle 1 = (v2, v1, v3) → white.
    const Target t = drawStrip(CullMode::Back, FrontFace::CCW, ShadeModel::Flat);
    // Bottom-left pixel (window row S−1) belongs to triangle 0, top-right to 1.
    CHECK(int(t.at(1, S - 2, 0)) == 0);
    CHECK(int(t.at(1, S - 2, 2)) == 255);
    CHECK(int(t.at(S - 2, 1, 0)) == 255);
    CHECK(int(t.at(S - 2, 1, 1)) == 255);
}

TEST_CASE("Primitive: fans and lists assemble the GL triangles", "[rasterizer][primitive]") {
    // As a fan, (v0, v1, v2) then (v0, v2, v3): the second is clockwise in GL,
    // so back-face culling keeps only the lower-left half.
    const Target fan = drawStrip(CullMode::Back, FrontFace::CCW, ShadeModel::Flat, Primitive::TriangleFan);
    CHECK(int(fan.at(1, S - 2, 2)) == 255); // triangle 0, flat colour of v2
    CHECK(int(fan.at(S - 2, 1, 3)) == 0);   // triangle 1 culled
    // As a list, only the first triangle (v0, v1, v2); v3 is left over.
    const Target list = drawStrip(CullMode::None, FrontFace::CCW, ShadeModel::Flat, Primitive::Triangles);
    CHECK(covered(list) > 0);
    CHECK(covered(list) < S * S);
}

TEST_CASE("Primitive: smooth shading interpolates perspective-correctly", "[rasterizer][primitive]") {
    // One triangle with w = 1, 1, 4 at its vertices (same screen positions as
    // with w = 1 after the divide). At the screen centre of the edge v0→v2 the
    // perspective-correct weight of v2 is (½/4)/(½ + ½/4) = 0.2, not 0.5.
    const std::vector<float> pos = {-1, -1, 0, 1, 1, -1, 0, 1, -4, 4, 0, 4};
    const std::vector<float> col = {0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 1};
    DrawCommand cmd = makeDraw(pos);
    cmd.vertices.color = {col.data(), 4, 0};
    for (bool perspective : {true, false}) {
        cmd.state.perspectiveCorrection = perspective;
        Target target(S, S, false);
        Rasterizer rast(0);
        rast.beginFrame(target.surfaces(), target.fullViewport());
        rast.draw(cmd);
        rast.finish();
        // Pixel (0, 7): centre (0.5, 7.5), NDC (−0.9375, 0.0625): on the left
        // edge x = −1 side, v2's screen weight λ2 = (y_ndc + 1)/2 = 0.53125 and
        // λ1 = (x + 1)/2 = 0.03125. Perspective weight of v2:
        // (0.53125/4) / (0.4375 + 0.03125 + 0.53125/4) = 0.22078 → 56.3.
        const int expected = perspective ? 56 : 135; // affine: 0.53125·255 = 135.47
        INFO("perspective " << perspective);
        CHECK(std::abs(int(target.at(0, 7, 0)) - expected) <= 1);
    }
}
