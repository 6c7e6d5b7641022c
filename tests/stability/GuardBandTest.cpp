// GuardBandTest: vertices at, just inside and just outside the guard band
// (±(15/16)·2^15 px, where the clipper starts cutting x/y) and at ±2^15 px (the
// fixed-point limit of EdgeFunction.h); sub-pixel slivers; zero-area triangles.
// Coverage is compared with the exact int64 reference of the *unclipped*
// snapped triangle.
#include "StabilityHelpers.h"

#include <catch2/catch.hpp>

#include <random>

using namespace tessera::stability;

namespace {

/// Distance in pixels from the centre of (px, py) to the nearest edge of the triangle.
double edgeDistance(const std::array<FixedPoint, 3>& t, int px, int py) {
    double best = 1e300;
    const double x = (px + 0.5) * 256.0, y = (py + 0.5) * 256.0;
    for (int i = 0; i < 3; ++i) {
        const FixedPoint a = t[static_cast<std::size_t>(i)], b = t[static_cast<std::size_t>((i + 1) % 3)];
        const double dx = static_cast<double>(b.x - a.x), dy = static_cast<double>(b.y - a.y);
        const double d = std::abs(dx * (y - static_cast<double>(a.y)) - dy * (x - static_cast<double>(a.x))) /
                         std::hypot(dx, dy) / 256.0;
        best = std::min(best, d);
    }
    return best;
}

} // namespace

TEST_CASE("GuardBand: vertices at the guard band and at 2^15 px match the reference", "[stability][guardband]") {
    // For a 256×256 viewport at the origin the band is x ∈ [2·128 − 30720, 30720]
    // (TriangleSetup.cpp: ±(15/16)·2^15 around the centre). Positions are exact
    // in float (NDC = x/128 − 1 needs ≤ 24 bits).
    const double e = 1.0 / 256;
    const double far[] = {30720 - e, 30720, 30720 + e, 32768 - e, 32768, 32768 + e, 65536, 1e6,
                          -30464 + e, -30464, -30464 - e, -32768 + e, -32768, -32768 - e, -65536, -1e6};
    for (const double f : far) {
        for (const bool alongY : {false, true}) {
            DYNAMIC_SECTION("far vertex at " << f << (alongY ? " (y)" : " (x)")) {
                // One far vertex; the other two on screen. The edges towards the far
                // vertex cross the screen, so their clipped images must stay exact.
                std::array<FixedPoint, 3> t = {fixedPx(40.25, 60.5), fixedPx(f, 100.75), fixedPx(30.5, 200.125)};
                if (alongY) t = {fixedPx(60.5, 40.25), fixedPx(100.75, f), fixedPx(200.125, 30.5)};
                std::vector<float> pos;
                for (const FixedPoint& p : t) pushFixed(pos, p);
                DrawCommand cmd = makeDraw(pos);
                makeAdditive(cmd);
                const Frame fr = render({cmd}, 2);
                const CoverageMap expected = referenceCoverage({t[0], t[1], t[2]});
                const CoverageMap actual = fr.coverage();
                // Inside the band nothing is clipped: exact. Beyond it the clipper's
                // float intersection moves an edge by < 1e-3 px on screen; only
                // centres that close may differ (there are none in these rows).
                const bool clipped = f > 30720 || f < -30464;
                long far_ = 0, near_ = 0;
                for (int y = 0; y < H; ++y)
                    for (int x = 0; x < W; ++x)
                        if (actual.at(x, y) != expected.at(x, y)) (edgeDistance(t, x, y) < 1e-3 ? near_ : far_)++;
                INFO(diffCoverage(actual, expected) << "; clipped " << clipped << ", near-edge mismatches " << near_);
                CHECK(far_ == 0);
                CHECK(near_ == 0);
                CHECK(actual.covered() > 1000);
                CHECK(fr.stats.trianglesClipped == (clipped ? 1u : 0u));
            }
        }
    }
}

TEST_CASE("GuardBand: sub-pixel slivers cover exactly the reference", "[stability][sliver]") {
    const std::uint32_t seed = 77001;
    INFO("seed " << seed);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<std::int64_t> coord(2 * 256, 254 * 256);
    std::uniform_int_distribution<int> dir(0, 3);
    std::vector<FixedPoint> tris;
    // Random slivers: the third vertex one sub-pixel away from the second.
    const std::int64_t step[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    for (int i = 0; i < 300; ++i) {
        const FixedPoint a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)};
        const int d = dir(rng);
        tris.insert(tris.end(), {a, b, {b.x + step[d][0], b.y + step[d][1]}});
    }
    // Long axis-aligned slivers exactly on rows and columns of pixel centres (the
    // tie cases of the top-left rule), one sub-pixel wide, both orientations.
    for (int k = 0; k < 8; ++k) {
        const std::int64_t c = (20 + 29 * k) * 256 + 128, lo = 3 * 256 + 128, hi = 250 * 256 + 128;
        tris.insert(tris.end(), {{lo, c}, {hi, c}, {hi, c + 1}});
        tris.insert(tris.end(), {{lo, c}, {hi, c - 1}, {hi, c}});
        tris.insert(tris.end(), {{c, lo}, {c, hi}, {c + 1, hi}});
        tris.insert(tris.end(), {{c - 1, lo}, {c, hi}, {c, lo}});
    }
    // Needles: long diagonals with a one-sub-pixel base.
    for (int k = 0; k < 20; ++k) {
        const FixedPoint a{coord(rng), 2 * 256}, b{coord(rng), 254 * 256};
        tris.insert(tris.end(), {a, b, {b.x + 1, b.y}});
    }

    SECTION("one draw, additive, against the reference sum") {
        std::vector<float> pos;
        for (const FixedPoint& p : tris) pushFixed(pos, p);
        DrawCommand cmd = makeDraw(pos);
        makeAdditive(cmd);
        const Frame f = render({cmd}, 2);
        const CoverageMap expected = referenceCoverage(tris);
        INFO(diffCoverage(f.coverage(), expected));
        CHECK(f.coverage() == expected);
        CHECK(expected.covered() > 0);
    }
    SECTION("each alone: exactly the reference, inside its bounding box") {
        for (std::size_t i = 0; i + 2 < tris.size(); i += 9) {
            std::vector<float> pos;
            for (std::size_t k = 0; k < 3; ++k) pushFixed(pos, tris[i + k]);
            DrawCommand cmd = makeDraw(pos);
            makeAdditive(cmd);
            const Frame f = render({cmd});
            const CoverageMap expected = referenceCoverage({tris[i], tris[i + 1], tris[i + 2]});
            const CoverageMap actual = f.coverage();
            INFO("sliver " << i / 3 << ": " << diffCoverage(actual, expected));
            REQUIRE(actual == expected);
            const std::int64_t minX = std::min({tris[i].x, tris[i + 1].x, tris[i + 2].x});
            const std::int64_t maxX = std::max({tris[i].x, tris[i + 1].x, tris[i + 2].x});
            const std::int64_t minY = std::min({tris[i].y, tris[i + 1].y, tris[i + 2].y});
            const std::int64_t maxY = std::max({tris[i].y, tris[i + 1].y, tris[i + 2].y});
            for (int y = 0; y < H; ++y)
                for (int x = 0; x < W; ++x)
                    if (actual.at(x, y)) {
                        const std::int64_t cx = x * 256 + 128, cy = y * 256 + 128;
                        REQUIRE((cx >= minX && cx <= maxX && cy >= minY && cy <= maxY));
                    }
        }
    }
}

TEST_CASE("GuardBand: zero-area triangles draw nothing and are culled", "[stability][degenerate]") {
    const FixedPoint a = fixedPx(30.3, 40.7), b = fixedPx(200.1, 180.9);
    const FixedPoint beyond{2 * b.x - a.x, 2 * b.y - a.y};
    const std::vector<FixedPoint> tris = {
        a, b, beyond,                          // collinear, distinct
        a, beyond, b,                          // collinear, other order
        a, a, b,                               // repeated vertex
        b, a, b,                               // repeated, other position
        a, a, a,                               // all three equal
        fixedPx(128.5, 128.5), fixedPx(128.5, 128.5), fixedPx(128.5, 128.5), // on a pixel centre
        {a.x, a.y}, {a.x + 256 * 50, a.y}, {a.x + 256 * 90, a.y}, // horizontal through a row
    };
    std::vector<float> pos;
    for (const FixedPoint& p : tris) pushFixed(pos, p);
    for (const int threads : {0, 2}) {
        DrawCommand cmd = makeDraw(pos);
        makeAdditive(cmd);
        recordDepth(cmd);
        const Frame f = render({cmd}, threads);
        CHECK(f.stats.trianglesSubmitted == tris.size() / 3);
        CHECK(f.stats.trianglesCulled == tris.size() / 3);
        CHECK(f.stats.fragmentsShaded == 0);
        CHECK(f.coverage().covered() == 0);
        for (float z : f.target.depth) REQUIRE(z == 1.0f);
    }
    // The same in clip space, collapsed by snapping: three distinct float
    // positions within 1/1024 px of one point.
    const std::vector<float> tiny = {0.1f, 0.1f, 0, 1, 0.1f + 1e-6f, 0.1f, 0, 1, 0.1f, 0.1f + 1e-6f, 0, 1};
    DrawCommand cmd = makeDraw(tiny);
    const Frame f = render({cmd});
    CHECK(f.stats.trianglesCulled == 1);
    CHECK(f.stats.fragmentsShaded == 0);
}
