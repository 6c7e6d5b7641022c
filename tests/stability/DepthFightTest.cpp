// DepthFightTest: coplanar multipass and polygon offset (§3.5.5). The same
// geometry drawn twice passes LEQUAL at every pixel and LESS at none; a decal in
// the plane of a slanted surface z-fights under LESS without offset (a real
// count of lost pixels) and wins everywhere with glPolygonOffset(−1, −1).
#include "StabilityHelpers.h"

#include <catch2/catch.hpp>

using namespace tessera::stability;

namespace {

/// Eye-space point on the slanted plane Z = −6 + 0.5·X + 0.8·Y.
std::array<float, 4> onPlane(double x, double y) {
    return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(-6.0 + 0.5 * x + 0.8 * y), 1.0f};
}

struct Pass {
    std::uint64_t shaded, written;
};

/// Draws `cmds` one by one in one frame, each followed by finish(), and returns
/// each draw's fragment counts.
std::vector<Pass> drawPasses(Target& target, const std::vector<DrawCommand>& cmds, int threads) {
    Rasterizer rast(threads);
    rast.beginFrame(target.surfaces(), fullViewport());
    rast.clear({});
    std::vector<Pass> out;
    std::uint64_t s0 = 0, w0 = 0;
    for (const DrawCommand& c : cmds) {
        rast.draw(c);
        rast.finish();
        out.push_back({rast.stats().fragmentsShaded - s0, rast.stats().fragmentsWritten - w0});
        s0 = rast.stats().fragmentsShaded;
        w0 = rast.stats().fragmentsWritten;
    }
    return out;
}

} // namespace

TEST_CASE("DepthFight: coplanar second pass passes LEQUAL everywhere, LESS nowhere", "[stability][depth]") {
    const Mat4 proj = perspective(50.0, 1.0, 0.5, 50.0);
    const int n = 8;
    std::vector<float> pos;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const auto p = onPlane(-2.5 + 5.0 * i / n + 0.013 * j, -2.0 + 4.0 * j / n);
            pos.insert(pos.end(), p.begin(), p.end());
        }
    std::vector<std::uint32_t> idx;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const auto a = static_cast<std::uint32_t>(j * (n + 1) + i), c = a + static_cast<std::uint32_t>(n + 1);
            idx.insert(idx.end(), {a, a + 1, c + 1, a, c + 1, c});
        }
    auto pass = [&](CompareFunc func, float red) {
        DrawCommand cmd = makeDraw(pos);
        cmd.uniforms.projection = proj;
        cmd.indices = idx.data();
        cmd.indexCount = static_cast<int>(idx.size());
        cmd.state.depthTest = true;
        cmd.state.depthWrite = true;
        cmd.state.depthFunc = func;
        cmd.uniforms.color = {red, 1.0f - red, 0, 1};
        return cmd;
    };
    const int threads = GENERATE(0, 2);
    Target t1, t2;
    const auto leq = drawPasses(t1, {pass(CompareFunc::LEqual, 1), pass(CompareFunc::LEqual, 0)}, threads);
    const auto less = drawPasses(t2, {pass(CompareFunc::LEqual, 1), pass(CompareFunc::Less, 0)}, threads);
    REQUIRE(leq[0].written > 20000);
    CHECK(leq[0].written == leq[0].shaded);
    CHECK(leq[1].shaded == leq[0].shaded);
    CHECK(leq[1].written == leq[1].shaded); // every pixel of pass 2 written
    CHECK(less[1].shaded == less[0].shaded);
    CHECK(less[1].written == 0);            // nowhere with LESS
    long green = 0, red = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            if (t1.at(x, y, 1) == 255) ++green;
            if (t2.at(x, y, 0) == 255) ++red;
        }
    CHECK(green == static_cast<long>(leq[0].written));
    CHECK(red == static_cast<long>(less[0].written));
}

TEST_CASE("DepthFight: a decal wins with polygon offset (-1, -1), z-fights without", "[stability][depth]") {
    const Mat4 proj = perspective(50.0, 1.0, 0.5, 50.0);
    std::vector<float> plane, decal;
    for (const auto& p : {onPlane(-3, -2.5), onPlane(3, -2.5), onPlane(3, 2.5), onPlane(-3, -2.5), onPlane(3, 2.5),
                          onPlane(-3, 2.5)})
        plane.insert(plane.end(), p.begin(), p.end());
    // The decal: other vertices, exactly in the same plane (in exact arithmetic).
    for (const auto& p : {onPlane(-1.7, -1.3), onPlane(1.9, -0.9), onPlane(0.3, 1.6)})
        decal.insert(decal.end(), p.begin(), p.end());
    auto draw = [&](const std::vector<float>& pos, float red, bool offset) {
        DrawCommand cmd = makeDraw(pos);
        cmd.uniforms.projection = proj;
        cmd.state.depthTest = true;
        cmd.state.depthWrite = true;
        cmd.state.depthFunc = CompareFunc::Less;
        cmd.uniforms.color = {red, 1.0f - red, 0, 1};
        if (offset) {
            cmd.state.depthOffsetFactor = -1.0f;
            cmd.state.depthOffsetUnits = -1.0f;
        }
        return cmd;
    };
    const int threads = GENERATE(0, 2);
    Target a, b;
    const auto off = drawPasses(a, {draw(plane, 0, false), draw(decal, 1, true)}, threads);
    const auto fight = drawPasses(b, {draw(plane, 0, false), draw(decal, 1, false)}, threads);
    REQUIRE(off[1].shaded > 2000);
    INFO("decal pixels " << off[1].shaded << ", lost without offset " << fight[1].shaded - fight[1].written);
    CHECK(off[1].written == off[1].shaded);     // wins everywhere it covers
    CHECK(fight[1].shaded == off[1].shaded);
    CHECK(fight[1].written < fight[1].shaded);  // z-fighting: some pixels lose
    CHECK(fight[1].shaded - fight[1].written > fight[1].shaded / 100);
}
