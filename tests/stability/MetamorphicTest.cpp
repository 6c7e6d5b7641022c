// MetamorphicTest: relations that must hold exactly whatever the reference says —
// rotating a triangle's vertex order, translating by whole pixels, splitting a
// triangle at a grid point on an edge, and toggling state that must not affect
// coverage or depth (blending, colour write mask, ALWAYS vs LEQUAL on an empty
// depth buffer).
#include "StabilityHelpers.h"

#include <catch2/catch.hpp>

#include <numeric>
#include <random>

using namespace tessera::stability;

namespace {

struct Tri {
    FixedPoint p[3];
    float z[3];
};

std::vector<Tri> randomTriangles(std::mt19937& rng, int count, std::int64_t lo, std::int64_t hi) {
    std::uniform_int_distribution<std::int64_t> c(lo, hi);
    std::uniform_real_distribution<float> z(-0.9f, 0.9f);
    std::vector<Tri> out;
    for (int i = 0; i < count; ++i) out.push_back({{{c(rng), c(rng)}, {c(rng), c(rng)}, {c(rng), c(rng)}}, {z(rng), z(rng), z(rng)}});
    return out;
}

Frame drawTriangles(const std::vector<Tri>& tris, const int order[3], FixedPoint shift, int threads) {
    std::vector<float> pos;
    for (const Tri& t : tris)
        for (int k = 0; k < 3; ++k) {
            const FixedPoint& p = t.p[order[k]];
            pushFixed(pos, {p.x + shift.x, p.y + shift.y}, W, H, t.z[order[k]]);
        }
    DrawCommand cmd = makeDraw(pos);
    makeAdditive(cmd);
    recordDepth(cmd);
    return render({cmd}, threads);
}

} // namespace

TEST_CASE("Metamorphic: rotating the vertex order keeps coverage and depth", "[stability][metamorphic]") {
    const std::uint32_t seed = 31337;
    INFO("seed " << seed);
    std::mt19937 rng(seed);
    const auto tris = randomTriangles(rng, 200, 0, 256 * 256);
    const int abc[3] = {0, 1, 2}, bca[3] = {1, 2, 0}, cab[3] = {2, 0, 1};
    const Frame f0 = drawTriangles(tris, abc, {0, 0}, 0);
    const Frame f1 = drawTriangles(tris, bca, {0, 0}, 2);
    const Frame f2 = drawTriangles(tris, cab, {0, 0}, 0);
    CHECK(f0.coverage().covered() > 10000);
    CHECK(f0.coverage() == f1.coverage());
    CHECK(f0.coverage() == f2.coverage());
    CHECK(f0.target.depth == f1.target.depth);
    CHECK(f0.target.depth == f2.target.depth);
}

TEST_CASE("Metamorphic: translating by whole pixels translates coverage exactly", "[stability][metamorphic]") {
    const std::uint32_t seed = 2718;
    INFO("seed " << seed);
    std::mt19937 rng(seed);
    // Triangles inside [40, 216]² so every shift below keeps them on screen.
    const auto tris = randomTriangles(rng, 120, 40 * 256, 216 * 256);
    const int abc[3] = {0, 1, 2};
    const Frame base = drawTriangles(tris, abc, {0, 0}, 0);
    const int shifts[][2] = {{1, 0}, {0, 1}, {-3, 5}, {17, -11}, {-33, -29}};
    for (const auto& s : shifts) {
        DYNAMIC_SECTION("shift " << s[0] << ", " << s[1]) {
            const Frame moved = drawTriangles(tris, abc, {s[0] * 256, s[1] * 256}, 2);
            long bad = 0, badDepth = 0;
            for (int y = 0; y < H; ++y)
                for (int x = 0; x < W; ++x) {
                    const int sx = x - s[0], sy = y - s[1];
                    const bool in = sx >= 0 && sy >= 0 && sx < W && sy < H;
                    const int want = in ? base.target.at(sx, sy) : 0;
                    if (moved.target.at(x, y) != want) ++bad;
                    if (in && moved.target.depthAt(x, y) != base.target.depthAt(sx, sy)) ++badDepth;
                }
            CHECK(bad == 0);
            CHECK(badDepth == 0);
        }
    }
}

TEST_CASE("Metamorphic: splitting at a grid point on an edge covers the same pixels once", "[stability][metamorphic]") {
    const std::uint32_t seed = 1618;
    INFO("seed " << seed);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<std::int64_t> c(10 * 256, 246 * 256), d(-40, 40);
    std::uniform_int_distribution<int> kdist(2, 300);
    std::vector<FixedPoint> whole, halves;
    for (int i = 0; i < 150; ++i) {
        // B and C = B + k·(dx, dy), D = B + m·(dx, dy) with 0 < m < k: D lies
        // exactly on BC and on the 1/256 grid.
        const FixedPoint a{c(rng), c(rng)}, b{c(rng), c(rng)};
        const std::int64_t dx = d(rng), dy = d(rng);
        const int k = kdist(rng);
        const FixedPoint cc{b.x + k * dx, b.y + k * dy};
        if (cc.x < 0 || cc.y < 0 || cc.x > 256 * 256 || cc.y > 256 * 256 || (dx == 0 && dy == 0)) continue;
        std::uniform_int_distribution<int> mdist(1, k - 1);
        const int m = mdist(rng);
        const FixedPoint dd{b.x + m * dx, b.y + m * dy};
        whole.insert(whole.end(), {a, b, cc});
        halves.insert(halves.end(), {a, b, dd, a, dd, cc});
    }
    REQUIRE(whole.size() > 300);
    for (std::size_t t = 0; t < whole.size(); t += 3) {
        std::vector<float> p1, p2;
        for (std::size_t k = 0; k < 3; ++k) pushFixed(p1, whole[t + k]);
        for (std::size_t k = 0; k < 6; ++k) pushFixed(p2, halves[2 * t + k]);
        DrawCommand c1 = makeDraw(p1), c2 = makeDraw(p2);
        makeAdditive(c1);
        makeAdditive(c2);
        const Frame f1 = render({c1}), f2 = render({c2}, t % 2 ? 2 : 0);
        INFO("triangle " << t / 3 << ": " << diffCoverage(f2.coverage(), f1.coverage()));
        REQUIRE(f1.coverage() == f2.coverage());
        REQUIRE(f2.coverage().maxCount() <= 1);
    }
}

TEST_CASE("Metamorphic: blending, colour mask and ALWAYS vs LEQUAL keep coverage and depth", "[stability][metamorphic]") {
    const std::uint32_t seed = 8080;
    INFO("seed " << seed);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> j(-0.3, 0.3);
    std::uniform_real_distribution<float> z(-0.95f, 0.95f);
    // A non-overlapping jittered grid mesh with random depths.
    const int n = 10;
    std::vector<float> pos;
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) {
            const bool inner = x > 0 && y > 0 && x < n && y < n;
            const FixedPoint p = fixedPx(8 + 24.0 * (x + (inner ? j(rng) : 0)), 8 + 24.0 * (y + (inner ? j(rng) : 0)));
            pushFixed(pos, p, W, H, z(rng));
        }
    std::vector<std::uint32_t> idx;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const auto a = static_cast<std::uint32_t>(y * (n + 1) + x), c = a + static_cast<std::uint32_t>(n + 1);
            idx.insert(idx.end(), {a, a + 1, c + 1, a, c + 1, c});
        }
    auto make = [&](int variant) {
        DrawCommand cmd = makeDraw(pos);
        cmd.indices = idx.data();
        cmd.indexCount = static_cast<int>(idx.size());
        cmd.state.depthTest = true;
        cmd.state.depthWrite = true;
        cmd.state.depthFunc = CompareFunc::LEqual;
        cmd.uniforms.color = {0.8f, 0.4f, 0.2f, 0.6f};
        if (variant == 1) {
            cmd.state.blend.enabled = true;
            cmd.state.blend.srcColor = cmd.state.blend.srcAlpha = BlendFactor::SrcAlpha;
            cmd.state.blend.dstColor = cmd.state.blend.dstAlpha = BlendFactor::OneMinusSrcAlpha;
        }
        if (variant == 2) cmd.state.colorWriteMask = {false, false, false, false};
        if (variant == 3) cmd.state.depthFunc = CompareFunc::Always;
        return cmd;
    };
    const Frame base = render({make(0)});
    REQUIRE(base.stats.fragmentsWritten > 40000);
    for (int v = 1; v <= 3; ++v) {
        DYNAMIC_SECTION("variant " << v) {
            const Frame f = render({make(v)}, v == 2 ? 2 : 0);
            CHECK(f.target.depth == base.target.depth);
            CHECK(f.stats.fragmentsWritten == base.stats.fragmentsWritten);
            CHECK(f.stats.fragmentsShaded == base.stats.fragmentsShaded);
            long differ = 0; // covered (non-zero colour) in one and not the other
            for (int y = 0; y < H; ++y)
                for (int x = 0; x < W; ++x)
                    if ((f.target.at(x, y) != 0) != (base.target.at(x, y) != 0)) ++differ;
            if (v != 2) CHECK(differ == 0);
            else CHECK(f.coverage().covered() == 0);
        }
    }
}
