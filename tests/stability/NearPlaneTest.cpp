// NearPlaneTest: fans whose rim vertices approach w = 0 (1e-3 … 0 … −1e-9) and
// triangles with a vertex behind the eye. The drawn coverage is compared with the
// homogeneous reference (the visible part of each triangle, no clipper), within
// a margin for the library's float clipping and 1/256 snapping; every written
// depth must be finite and in [0, 1].
#include "StabilityHelpers.h"

#include <catch2/catch.hpp>

#include <random>

using namespace tessera::stability;
using tessera::test::visibleRegion;
using tessera::test::VisibleRegion;


TEST_CASE("NearPlane: fans with rim vertices at w -> 0 stay inside the visible part", "[stability][clip]") {
    const float ws[] = {1e-3f, 1e-6f, 1e-9f, 0.0f, -1e-9f};
    enum class ZMode { Zero, OnNear, BeyondNear };
    const auto zmode = GENERATE(ZMode::Zero, ZMode::OnNear, ZMode::BeyondNear);
    const float w = GENERATE_REF(from_range(std::begin(ws), std::end(ws)));
    const int threads = GENERATE(0, 2);
    INFO("rim w = " << w << ", z mode " << static_cast<int>(zmode) << ", threads " << threads);

    // Fan centre at the screen centre, depth 0.5; rim vertices alternate between
    // w = 1 and the tested w, so every triangle has one vertex near the eye.
    const int rim = 12;
    std::vector<Clip4> v;
    v.push_back({0.03f, -0.02f, 0.0f, 1.0f});
    for (int k = 0; k <= rim; ++k) {
        const double a = 6.283185307179586 * (k % rim) / rim + 0.1;
        const float wk = (k % 2) ? w : 1.0f;
        float z = 0.0f;
        if (zmode == ZMode::OnNear) z = -wk;
        if (zmode == ZMode::BeyondNear) z = -wk - 1e-3f;
        if (!(k % 2)) z = 0.25f;
        v.push_back({static_cast<float>(0.7 * std::cos(a)), static_cast<float>(0.7 * std::sin(a)), z, wk});
    }
    std::vector<float> pos;
    for (const Clip4& c : v) pos.insert(pos.end(), c.begin(), c.end());

    DrawCommand cmd = makeDraw(pos, Primitive::TriangleFan);
    makeAdditive(cmd);
    recordDepth(cmd);
    const Frame f = render({cmd}, threads);

    std::vector<VisibleRegion> regions;
    for (int k = 1; k + 1 < static_cast<int>(v.size()); ++k)
        regions.push_back(visibleRegion(v[0], v[static_cast<std::size_t>(k)], v[static_cast<std::size_t>(k + 1)],
                                        fullViewport()));
    const RegionCheck r = checkRegions(f.coverage(), regions, CLIP_MARGIN);
    INFO("covered " << r.covered << ", boundary pixels " << r.boundary);
    CHECK(r.leaks == 0);
    CHECK(r.holes == 0);
    CHECK(r.overdraw == 0);
    CHECK(r.covered > 1000);
    CHECK(f.allFiniteDepth());
    CHECK(f.stats.trianglesSubmitted == static_cast<std::uint64_t>(rim));
    CHECK(f.stats.trianglesDropped == 0);
}

TEST_CASE("NearPlane: triangles crossing w = 0 draw their near-clipped part", "[stability][clip]") {
    const std::uint32_t seed = 20240611;
    std::mt19937 rng(seed);
    INFO("seed " << seed);
    std::uniform_real_distribution<float> xy(-3.0f, 3.0f), front(-20.0f, -0.5f), behind(0.05f, 4.0f);
    const Mat4 proj = perspective(60.0, 1.0, 0.1, 100.0);
    long totalCovered = 0;
    for (int t = 0; t < 40; ++t) {
        // Eye space: vertex 0 behind the eye (z > 0), the others in front.
        std::array<Clip4, 3> eye{};
        eye[0] = {xy(rng), xy(rng), behind(rng), 1.0f};
        eye[1] = {xy(rng), xy(rng), front(rng), 1.0f};
        eye[2] = {xy(rng), xy(rng), front(rng), 1.0f};
        std::vector<float> pos;
        for (const Clip4& e : eye) pos.insert(pos.end(), e.begin(), e.end());
        DrawCommand cmd = makeDraw(pos);
        cmd.uniforms.projection = proj;
        makeAdditive(cmd);
        recordDepth(cmd);
        const Frame f = render({cmd}, t % 4 == 0 ? 2 : 0);

        const Clip4 c0 = transform(proj, eye[0]), c1 = transform(proj, eye[1]), c2 = transform(proj, eye[2]);
        REQUIRE(c0[3] < 0.0f); // really behind the eye
        const RegionCheck r = checkRegions(f.coverage(), {visibleRegion(c0, c1, c2, fullViewport())}, CLIP_MARGIN);
        INFO("triangle " << t << ": covered " << r.covered << ", boundary " << r.boundary);
        CHECK(r.leaks == 0);
        CHECK(r.holes == 0);
        CHECK(r.overdraw == 0);
        CHECK(f.allFiniteDepth());
        CHECK(f.stats.trianglesClipped == 1);
        totalCovered += r.covered;
    }
    CHECK(totalCovered > 0); // the cases are not vacuous
}

TEST_CASE("NearPlane: a triangle wholly behind the eye or at w = 0 draws nothing", "[stability][clip]") {
    const std::vector<float> pos = {0.1f, 0.1f, 0.0f, -1e-9f, 0.5f, 0.1f, 0.0f, 0.0f, 0.1f, 0.5f, 0.0f, -1.0f,
                                    0.1f, 0.1f, 0.0f, 0.0f,   0.5f, 0.1f, 0.0f, 0.0f, 0.1f, 0.5f, 0.0f, 0.0f};
    DrawCommand cmd = makeDraw(pos);
    recordDepth(cmd);
    const Frame f = render({cmd});
    CHECK(f.coverage().covered() == 0);
    CHECK(f.stats.trianglesCulled == 2);
    CHECK(f.stats.fragmentsShaded == 0);
}
