// ClipPlaneTest: user clip planes (GLES 1.1 §2.11): eye-space planes
// (a, b, c, d), a point is kept where (a, b, c, d)·eye ≥ 0; enabled by bits of
// PipelineState::clipPlaneMask, MAX_CLIP_PLANES of them. Coverage is checked per
// pixel against the plane equation at the pixel centre, except pixels whose
// centre is within 1/256 pixel of a plane's line (the snapping tolerance).
#include "TestHelpers.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

constexpr int N = 32;

/// Plane value at the centre of pixel (px, py) for eye = clip = NDC (w = 1, identity
/// projection) shifted by `eyeShiftX` (the model-view translation in x is not
/// part of it: the plane is in eye space). Also the distance in pixels.
struct PlaneEval {
    double value, distancePx;
};
PlaneEval evalPlane(const Vec4& p, int px, int py) {
    const double x = (px + 0.5) / N * 2.0 - 1.0, y = 1.0 - (py + 0.5) / N * 2.0;
    const double v = p[0] * x + p[1] * y + p[3];
    // d/dpx = 2a/N, d/dpy = −2b/N
    const double grad = std::sqrt(p[0] * p[0] + p[1] * p[1]) * 2.0 / N;
    return {v, std::fabs(v) / grad};
}

DrawCommand fullQuad(std::vector<float>& pos) {
    pos = rectPositions(0, 0, N, N, N, N, 0.0f);
    DrawCommand cmd = makeDraw(pos);
    setColor(cmd, 0.2f, 0, 0, 1);
    cmd.state.blend.enabled = true;
    cmd.state.blend.srcColor = cmd.state.blend.srcAlpha = BlendFactor::One;
    cmd.state.blend.dstColor = cmd.state.blend.dstAlpha = BlendFactor::One;
    return cmd;
}

/// Every pixel: 51 where all planes pass, 0 where one fails, nothing asserted
/// within 1/256 px of a plane. Returns the number of pixels checked.
int checkAgainstPlanes(const Target& t, const std::vector<Vec4>& planes) {
    int checked = 0;
    for (int py = 0; py < N; ++py)
        for (int px = 0; px < N; ++px) {
            bool inside = true, nearEdge = false;
            for (const Vec4& p : planes) {
                const PlaneEval e = evalPlane(p, px, py);
                if (e.distancePx <= 1.0 / 256.0) nearEdge = true;
                if (e.value < 0.0) inside = false;
            }
            const int v = t.at(px, py, 0);
            INFO("pixel " << px << ", " << py);
            REQUIRE((v == 0 || v == 51)); // never drawn twice
            if (nearEdge) continue;
            ++checked;
            CHECK(v == (inside ? 51 : 0));
        }
    return checked;
}

} // namespace

TEST_CASE("Clip planes: one plane cuts a quad along its line", "[rasterizer][clipplanes]") {
    const std::vector<Vec4> planes = {{1.0f, 0.5f, 0.0f, -0.1f}, {-0.25f, 1.0f, 0.0f, 0.0625f}};
    for (int i = 0; i < 2; ++i) {
        for (int slot : {0, 3, 5}) {
            Target target(N, N);
            Rasterizer rast(0);
            rast.beginFrame(target.surfaces(), target.fullViewport());
            rast.clear({});
            std::vector<float> pos;
            DrawCommand cmd = fullQuad(pos);
            cmd.state.clipPlaneMask = static_cast<std::uint8_t>(1u << slot);
            cmd.uniforms.clipPlanes[static_cast<std::size_t>(slot)] = planes[static_cast<std::size_t>(i)];
            rast.draw(cmd);
            rast.finish();
            INFO("plane " << i << " in slot " << slot);
            CHECK(checkAgainstPlanes(target, {planes[static_cast<std::size_t>(i)]}) > N * N - 2 * N);
        }
    }
}

TEST_CASE("Clip planes: a disabled plane has no effect", "[rasterizer][clipplanes]") {
    Target target(N, N);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.clear({});
    std::vector<float> pos;
    DrawCommand cmd = fullQuad(pos);
    cmd.uniforms.clipPlanes[0] = {-1, 0, 0, -2}; // would remove everything
    cmd.state.clipPlaneMask = 0b10;              // only plane 1 (all zero: 0 ≥ 0 keeps all)
    rast.draw(cmd);
    rast.finish();
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) REQUIRE(int(target.at(x, y, 0)) == 51);
}

TEST_CASE("Clip planes: six planes at once", "[rasterizer][clipplanes]") {
    const std::vector<Vec4> planes = {
        {1, 0, 0, 0.5f}, {-1, 0, 0, 0.55f}, {0, 1, 0, 0.6f}, {0, -1, 0, 0.4f}, {-1, -1, 0, 0.7f}, {1, -1, 0, 0.8f},
    };
    REQUIRE(planes.size() == static_cast<std::size_t>(MAX_CLIP_PLANES));
    Target target(N, N);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.clear({});
    std::vector<float> pos;
    DrawCommand cmd = fullQuad(pos);
    cmd.state.clipPlaneMask = 0x3F;
    for (std::size_t i = 0; i < planes.size(); ++i) cmd.uniforms.clipPlanes[i] = planes[i];
    rast.draw(cmd);
    rast.finish();
    CHECK(checkAgainstPlanes(target, planes) > N * N - 6 * N);
    CHECK(int(target.at(16, 16, 0)) == 51);
    CHECK(int(target.at(1, 1, 0)) == 0);
}

TEST_CASE("Clip planes: triangles sharing an edge stay watertight when cut", "[rasterizer][clipplanes]") {
    // The quad's diagonal is shared by its two triangles; the plane crosses it.
    // Additive blending: every pixel is 0 or 51, and every pixel clearly inside is 51.
    const Vec4 plane = {0.3f, -1.0f, 0.0f, 0.17f};
    for (int threads : {0, 2}) {
        Target target(N, N);
        Rasterizer rast(threads);
        rast.beginFrame(target.surfaces(), target.fullViewport());
        rast.clear({});
        std::vector<float> pos;
        DrawCommand cmd = fullQuad(pos);
        // A fan of 8 triangles around an interior vertex: many shared edges cut.
        float cx, cy;
        windowToClip(13.3, 17.7, N, N, cx, cy);
        std::vector<float> fan = {cx, cy, 0, 1};
        const double ring[][2] = {{0, 0}, {16, 0}, {32, 0}, {32, 16}, {32, 32}, {16, 32}, {0, 32}, {0, 16}, {0, 0}};
        for (const auto& r : ring) {
            float x, y;
            windowToClip(r[0], r[1], N, N, x, y);
            fan.insert(fan.end(), {x, y, 0, 1});
        }
        cmd.vertices.vertexCount = static_cast<int>(fan.size() / 4);
        cmd.vertices.position = {fan.data(), 4, 0};
        cmd.primitive = Primitive::TriangleFan;
        cmd.indexCount = cmd.vertices.vertexCount;
        cmd.state.clipPlaneMask = 1;
        cmd.uniforms.clipPlanes[0] = plane;
        rast.draw(cmd);
        rast.finish();
        INFO("threads " << threads);
        CHECK(checkAgainstPlanes(target, {plane}) > N * N - 2 * N);
        CHECK(rast.stats().trianglesClipped > 0u);
    }
}

TEST_CASE("Clip planes: planes are in eye space, after the model-view", "[rasterizer][clipplanes]") {
    // Model-view translates by +0.25 in x: eye plane x ≥ 0 keeps object x ≥ −0.25,
    // i.e. window columns with centre x ≥ 12.
    Target target(N, N);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.clear({});
    const std::vector<float> pos = rectPositions(-16, 0, N, N, N, N, 0.0f); // object x from −2 to 1
    DrawCommand cmd = makeDraw(pos);
    cmd.uniforms.modelView[12] = 0.25f;
    cmd.state.clipPlaneMask = 1;
    cmd.uniforms.clipPlanes[0] = {1, 0, 0, 0};
    rast.draw(cmd);
    rast.finish();
    for (int x = 0; x < N; ++x) {
        INFO("column " << x);
        CHECK(int(target.at(x, 5, 0)) == (x >= 16 ? 255 : 0)); // eye x = window x/16 − 1 ≥ 0
    }
}

TEST_CASE("Clip planes: lines are cut, points are dropped whole", "[rasterizer][clipplanes]") {
    Target target(N, N);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.clear({});
    float ax, ay, bx, by, px, py, qx, qy;
    windowToClip(2.125, 10.25, N, N, ax, ay);
    windowToClip(30.125, 10.25, N, N, bx, by);
    windowToClip(14.5, 20.5, N, N, px, py); // eye x < 0: dropped (its square would cross x = 0)
    windowToClip(20.5, 20.5, N, N, qx, qy); // kept
    const std::vector<float> line = {ax, ay, 0, 1, bx, by, 0, 1};
    const std::vector<float> points = {px, py, 0, 1, qx, qy, 0, 1};
    DrawCommand l = makeDraw(line, Primitive::Lines);
    l.state.clipPlaneMask = 1 << 2;
    l.uniforms.clipPlanes[2] = {1, 0, 0, 0}; // eye x ≥ 0 ⇔ window x ≥ 16
    rast.draw(l);
    DrawCommand p = makeDraw(points, Primitive::Points);
    p.uniforms.pointSize = 5.0f;
    p.state.clipPlaneMask = 1 << 2;
    p.uniforms.clipPlanes[2] = {1, 0, 0, 0};
    rast.draw(p);
    rast.finish();
    for (int x = 0; x < N; ++x) {
        INFO("column " << x);
        CHECK(int(target.at(x, 10, 0)) == (x >= 16 && x <= 29 ? 255 : 0));
    }
    int pointPixels = 0;
    for (int y = 15; y < N; ++y)
        for (int x = 0; x < N; ++x) pointPixels += target.at(x, y, 0) != 0;
    CHECK(pointPixels == 25);
    CHECK(int(target.at(14, 20, 0)) == 0);
    CHECK(int(target.at(20, 20, 0)) == 255);
    CHECK(rast.stats().pointsDrawn == 1u);
}
