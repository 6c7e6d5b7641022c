// NonFiniteTest: inputs at the edge of float — huge-but-finite vertices (1e6,
// 1e30, 3e38) in clip and object space, ±Inf and NaN, denormals (~1e-40),
// zero-length normals under lighting, and singular model-view matrices. The
// defined results: huge vertices are clipped and render their visible part;
// a non-finite vertex drops its own triangles only (counted); denormals act as
// zeros; a zero normal lights with emission + ambient only; degenerate
// transforms give zero-area triangles that are culled. Nothing NaN is written.
#include "StabilityHelpers.h"

#include <catch2/catch.hpp>

#include <limits>

using namespace tessera::stability;
using tessera::test::visibleRegion;

namespace {

constexpr float INF = std::numeric_limits<float>::infinity();
const float QNAN = std::numeric_limits<float>::quiet_NaN();

Mat4 rotationZ(double degrees, float tx, float ty) {
    const double a = degrees * 3.14159265358979323846 / 180.0;
    const auto c = static_cast<float>(std::cos(a)), s = static_cast<float>(std::sin(a));
    return {c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, tx, ty, 0, 1};
}

struct HugeRow {
    const char* name;
    Clip4 a, b, c;
};

} // namespace

namespace {

void checkHugeRow(const HugeRow& row, const Mat4& mv, int threads) {
    std::vector<float> pos;
    for (const Clip4* c : {&row.a, &row.b, &row.c}) pos.insert(pos.end(), c->begin(), c->end());
    DrawCommand cmd = makeDraw(pos);
    cmd.uniforms.modelView = mv;
    makeAdditive(cmd);
    recordDepth(cmd);
    const Frame f = render({cmd}, threads);
    const Clip4 a = transform(mv, row.a), b = transform(mv, row.b), c = transform(mv, row.c);
    const RegionCheck r = checkRegions(f.coverage(), {visibleRegion(a, b, c, fullViewport())}, CLIP_MARGIN);
    INFO("covered " << r.covered << ", boundary " << r.boundary << ", leaks " << r.leaks << ", holes " << r.holes
                    << ", overdraw " << r.overdraw);
    CHECK(r.leaks == 0);
    CHECK(r.holes == 0);
    CHECK(r.overdraw == 0);
    CHECK(r.covered > 0);
    CHECK(f.allFiniteDepth());
    CHECK(f.stats.trianglesDropped == 0);
}

} // namespace

TEST_CASE("NonFinite: huge-but-finite vertices render the visible part", "[stability][nonfinite]") {
    // The first two vertices are on screen; the third is far outside the guard
    // band, so the clipper cuts its edges (from the on-screen, inside endpoint).
    const HugeRow rows[] = {
        {"x = 1e6", {-0.4f, -0.3f, 0, 1}, {0.5f, -0.2f, 0, 1}, {1e6f, 0.3f, 0, 1}},
        {"x = 1e6, y = -1e6", {-0.4f, -0.3f, 0, 1}, {0.5f, -0.2f, 0, 1}, {1e6f, -1e6f, 0, 1}},
        {"x, y = 1e30", {-0.4f, -0.3f, 0, 1}, {0.5f, -0.2f, 0, 1}, {1e30f, 1e30f, 0, 1}},
        {"x = 1e30, z = 0.5e30, w = 1e30", {-0.4f, -0.3f, 0, 1}, {0.5f, -0.2f, 0, 1}, {1e30f, 2e29f, 5e29f, 1e30f}},
        {"x = 3e38", {-0.4f, -0.3f, 0, 1}, {0.5f, -0.2f, 0, 1}, {3e38f, 0.1f, 0, 1}},
        // Far on the −x side (moderate magnitudes):
        {"x = -1e6", {-0.4f, -0.3f, 0, 1}, {0.5f, -0.2f, 0, 1}, {-1e6f, 0.3f, 0, 1}},
        {"x = -1e8", {-0.4f, -0.3f, 0, 1}, {0.5f, -0.2f, 0, 1}, {-1e8f, 0.3f, 0, 1}},
        {"x, y = 1e30 at w = 1e-3", {-0.4f, -0.3f, 0, 1}, {1e30f, 0.2f, 0, 1}, {0.2f, 1e30f, 0, 1e-3f}},
    };
    for (const HugeRow& row : rows) {
        DYNAMIC_SECTION(row.name) { checkHugeRow(row, IDENTITY, 0); }
    }
    // Object space: a model-view that keeps the far vertex at large +x.
    DYNAMIC_SECTION("object space, x = 1e30 through a translation") {
        Mat4 mv = IDENTITY;
        mv[12] = 0.1f;
        mv[13] = -0.05f;
        checkHugeRow({"", {-0.4f, -0.3f, 0, 1}, {0.5f, -0.2f, 0, 1}, {1e30f, 3e29f, 0, 1}}, mv, 2);
    }
}

// Huge vertices outside the guard band, on either side of an edge: the clipper
// computes each crossing in double from the endpoint inside the plane, so the new
// vertex lands on the guard band even when the other endpoint is at 1e30 or the
// differences of coordinates would overflow float (|x| ≈ 3e38). (It once started
// from the lexicographically smaller endpoint and cancelled to the NDC origin.)
TEST_CASE("NonFinite: huge vertices on either side of an edge", "[stability][nonfinite]") {
    const HugeRow rows[] = {
        {"x = -1e30, y = 1e30", {-0.4f, -0.3f, 0, 1}, {0.5f, -0.2f, 0, 1}, {-1e30f, 1e30f, 0, 1}},
        {"x = ±3e38 (differences overflow)", {0.0f, -0.6f, 0, 1}, {-3e38f, 0.0f, 0, 1}, {3e38f, 0.5f, 0, 1}},
    };
    for (const HugeRow& row : rows) {
        DYNAMIC_SECTION(row.name) { checkHugeRow(row, IDENTITY, 0); }
    }
    // Object space through a rotation by 30°: (−3e29, 1e30) → (−7.6e29, 7.2e29).
    const Mat4 mv = rotationZ(30.0, 0.1f, -0.05f);
    DYNAMIC_SECTION("object space, rotated (-3e29, 1e30)") {
        checkHugeRow({"", {-0.4f, -0.3f, 0, 1}, {0.5f, -0.2f, 0, 1}, {-3e29f, 1e30f, 0, 1}}, mv, 2);
    }
    DYNAMIC_SECTION("object space, rotated (2e30, -1e30) and (-1e30, 3e30)") {
        checkHugeRow({"", {-0.4f, -0.3f, 0, 1}, {2e30f, -1e30f, 0, 1}, {-1e30f, 3e30f, 0, 1}}, mv, 2);
    }
    DYNAMIC_SECTION("object space, scaled by 1e10 around the whole screen") {
        Mat4 scale = IDENTITY;
        for (int i : {0, 5, 10}) scale[static_cast<std::size_t>(i)] = 1e10f;
        checkHugeRow({"", {-0.5f, -0.5f, 0, 1}, {0.5f, -0.5f, 0, 1}, {0, 0.5f, 0, 1}}, scale, 0);
    }
}

TEST_CASE("NonFinite: Inf and NaN drop only their own triangles", "[stability][nonfinite]") {
    // Six triangles; 0 and 2 share an edge and are finite, the others each hold
    // one non-finite coordinate (x = Inf, w = NaN, y = −Inf, z = NaN).
    const float bad[4][2] = {{0, INF}, {3, QNAN}, {1, -INF}, {2, QNAN}}; // component, value
    std::vector<float> pos = {
        -0.6f, -0.5f, 0, 1, 0.4f, -0.4f, 0, 1, -0.1f, 0.6f, 0, 1,  // 0
        -0.2f, -0.1f, 0, 1, 0.3f,  0.2f, 0, 1, 0.1f,  0.8f, 0, 1,  // 1 (bad)
        0.4f,  -0.4f, 0, 1, 0.7f,  0.5f, 0, 1, -0.1f, 0.6f, 0, 1,  // 2
        -0.8f, 0.1f,  0, 1, -0.5f, 0.2f, 0, 1, -0.7f, 0.7f, 0, 1,  // 3 (bad)
        0.1f,  -0.9f, 0, 1, 0.6f,  -0.8f, 0, 1, 0.3f, -0.5f, 0, 1, // 4 (bad)
        -0.9f, -0.9f, 0, 1, -0.6f, -0.9f, 0, 1, -0.8f, -0.6f, 0, 1, // 5 (bad)
    };
    const int badTriangles[4] = {1, 3, 4, 5};
    for (int k = 0; k < 4; ++k)
        pos[static_cast<std::size_t>(badTriangles[k] * 12 + 4 * k % 12 + static_cast<int>(bad[k][0]))] = bad[k][1];
    const std::vector<float> good = [&] {
        std::vector<float> g(pos.begin(), pos.begin() + 12);
        g.insert(g.end(), pos.begin() + 24, pos.begin() + 36);
        return g;
    }();
    for (const bool objectSpace : {false, true}) {
        DYNAMIC_SECTION((objectSpace ? "object space" : "clip space")) {
            DrawCommand all = makeDraw(pos), alone = makeDraw(good);
            for (DrawCommand* c : {&all, &alone}) {
                makeAdditive(*c);
                recordDepth(*c);
                if (objectSpace) c->uniforms.modelView = rotationZ(10.0, 0.05f, 0.0f);
            }
            const Frame fa = render({all}, 2), fg = render({alone}, 2);
            CHECK(fa.stats.trianglesSubmitted == 6);
            CHECK(fa.stats.trianglesDropped == 4);
            CHECK(fa.stats.trianglesBinned == 2);
            CHECK(fa.target.color == fg.target.color);
            CHECK(fa.target.depth == fg.target.depth);
            CHECK(fa.coverage().covered() > 0);
            CHECK(fa.coverage().maxCount() == 1);
        }
    }
}

TEST_CASE("NonFinite: a model-view that overflows to Inf drops the triangle", "[stability][nonfinite]") {
    const std::vector<float> pos = {1e30f, 0, 0, 1, 0, 1e30f, 0, 1, 0, 0, 1e30f, 1, // → ±Inf, NaN
                                    -0.5f, -0.5f, 0, 1, 0.5f, -0.5f, 0, 1, 0, 0.5f, 0, 1};
    DrawCommand cmd = makeDraw(pos);
    makeAdditive(cmd);
    Mat4 mv = IDENTITY;
    for (int i : {0, 5, 10}) mv[static_cast<std::size_t>(i)] = 1e10f;
    cmd.uniforms.modelView = mv;
    const Frame f = render({cmd});
    CHECK(f.stats.trianglesDropped == 1);
    // The second becomes (±5e9, −5e9), (0, 5e9): finite, around the whole screen
    // (its coverage is checked with the known clipper bug below).
    CHECK(f.stats.trianglesBinned == 1);
    CHECK(f.coverage().maxCount() == 1);
}

TEST_CASE("NonFinite: denormal inputs act as zeros", "[stability][nonfinite]") {
    // A lit, textured, vertex-coloured 4×4 grid. Every coordinate that is 0 in
    // the flushed version is 1e-40 (denormal) in the other.
    const float d = 1e-40f;
    REQUIRE(std::fpclassify(d) == FP_SUBNORMAL);
    auto build = [](float tiny, std::vector<float>& pos, std::vector<float>& nrm, std::vector<float>& col,
                    std::vector<float>& tex, std::vector<std::uint32_t>& idx) {
        const int n = 5;
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const float x = i == 2 ? tiny : -0.8f + 0.4f * static_cast<float>(i);
                const float y = j == 2 ? tiny : -0.8f + 0.4f * static_cast<float>(j);
                pos.insert(pos.end(), {x, y, tiny, 1.0f});
                if ((i + j) % 3 == 0) nrm.insert(nrm.end(), {tiny, tiny, tiny}); // a "zero" normal
                else nrm.insert(nrm.end(), {tiny, -tiny, 1.0f});
                col.insert(col.end(), {i % 2 ? 0.9f : tiny, tiny, j % 2 ? 0.7f : tiny, 1.0f});
                tex.insert(tex.end(), {i == 0 ? tiny : 0.25f * static_cast<float>(i), j == 0 ? tiny : 0.25f * static_cast<float>(j)});
            }
        for (int j = 0; j + 1 < n; ++j)
            for (int i = 0; i + 1 < n; ++i) {
                const auto a = static_cast<std::uint32_t>(j * n + i);
                idx.insert(idx.end(), {a, a + 1, a + 6, a, a + 6, a + 5});
            }
    };
    std::vector<std::uint8_t> texels;
    for (int t = 0; t < 8 * 8; ++t)
        texels.insert(texels.end(), {static_cast<std::uint8_t>(t * 4), static_cast<std::uint8_t>(255 - t * 3), 128, 255});
    const auto texture = Texture::create(8, 8, TextureFormat::RGBA, texels, true);

    std::vector<float> pos[2], nrm[2], col[2], tex[2];
    std::vector<std::uint32_t> idx[2];
    Frame frames[2] = {Frame(), Frame()};
    for (int v = 0; v < 2; ++v) {
        build(v == 0 ? d : 0.0f, pos[v], nrm[v], col[v], tex[v], idx[v]);
        DrawCommand cmd = makeDraw(pos[v]);
        cmd.vertices.normal = {nrm[v].data(), 3, 0};
        cmd.vertices.color = {col[v].data(), 4, 0};
        cmd.vertices.texCoords[0] = {tex[v].data(), 2, 0};
        cmd.indices = idx[v].data();
        cmd.indexCount = static_cast<int>(idx[v].size());
        cmd.state.lighting = true;
        cmd.state.colorMaterial = true;
        cmd.state.lightCount = 1;
        cmd.uniforms.lights[0].position = {0.3f, 0.2f, 1.0f, 0.0f};
        cmd.uniforms.lights[0].diffuse = {0.9f, 0.9f, 0.9f, 1};
        cmd.uniforms.lights[0].specular = {0.5f, 0.5f, 0.5f, 1};
        cmd.uniforms.material.specular = {0.4f, 0.4f, 0.4f, 1};
        cmd.uniforms.material.shininess = 16.0f;
        cmd.state.textureUnits[0].enabled = true;
        cmd.uniforms.textures[0] = texture;
        recordDepth(cmd);
        frames[v] = render({cmd}, v);
    }
    CHECK(frames[0].target.color == frames[1].target.color);
    CHECK(frames[0].target.depth == frames[1].target.depth);
    CHECK(frames[0].stats.fragmentsWritten == frames[1].stats.fragmentsWritten);
    CHECK(frames[0].stats.fragmentsWritten > 10000);
    CHECK(frames[0].allFiniteDepth());
}

TEST_CASE("NonFinite: zero-length normals light with emission and ambient only", "[stability][nonfinite]") {
    const std::vector<float> pos = {-0.8f, -0.8f, 0, 1, 0.8f, -0.8f, 0, 1, 0.0f, 0.8f, 0, 1};
    const std::vector<float> zeroN = {0, 0, 0, 0, 0, 0, 0, 0, 0}, unitN = {0, 0, 1, 0, 0, 1, 0, 0, 1};
    auto draw = [&](const std::vector<float>& normals, bool darkLight, bool twoSided) {
        DrawCommand cmd = makeDraw(pos);
        cmd.vertices.normal = {normals.data(), 3, 0};
        cmd.state.lighting = true;
        cmd.state.twoSidedLighting = twoSided;
        cmd.state.lightCount = 2;
        cmd.uniforms.material.emission = {0.05f, 0.1f, 0.0f, 1};
        cmd.uniforms.material.ambient = {0.5f, 0.4f, 0.3f, 1};
        cmd.uniforms.material.specular = {1, 1, 1, 1};
        cmd.uniforms.material.shininess = 10.0f;
        cmd.uniforms.lightModelAmbient = {0.2f, 0.2f, 0.2f, 1};
        for (int l = 0; l < 2; ++l) {
            LightParams& L = cmd.uniforms.lights[static_cast<std::size_t>(l)];
            L.position = l == 0 ? Vec4{0, 0, 1, 0} : Vec4{0.5f, 0.5f, 2.0f, 1.0f};
            L.ambient = {0.1f, 0.2f, 0.3f, 1};
            L.diffuse = darkLight ? Vec4{0, 0, 0, 1} : Vec4{1, 1, 1, 1};
            L.specular = darkLight ? Vec4{0, 0, 0, 1} : Vec4{1, 1, 1, 1};
        }
        return render({cmd});
    };
    for (const bool twoSided : {false, true}) {
        DYNAMIC_SECTION("two-sided " << twoSided) {
            const Frame zero = draw(zeroN, false, twoSided), ambientOnly = draw(unitN, true, twoSided);
            CHECK(zero.target.color == ambientOnly.target.color);
            // e + a_m·(a_scene + Σ a_light) = (0.05 + 0.5·0.4, 0.1 + 0.4·0.6, 0 + 0.3·0.8)
            // = (0.25, 0.34, 0.24) → 64, 87, 61 (both lights: attenuation 1, no spot).
            const int expected[3] = {64, 87, 61};
            for (int c = 0; c < 3; ++c) CHECK(std::abs(zero.target.at(128, 128, c) - expected[c]) <= 1);
            CHECK(zero.coverage().covered() > 0);
        }
    }
}

TEST_CASE("NonFinite: singular model-view matrices give culled, finite results", "[stability][nonfinite]") {
    const std::vector<float> pos = {-0.8f, -0.8f, 0, 1, 0.8f, -0.7f, 0, 1, 0.1f, 0.8f, 0, 1,
                                    -0.5f, 0.2f,  0, 1, 0.3f, 0.9f,  0, 1, -0.9f, 0.6f, 0, 1};
    const std::vector<float> nrm = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0.6f, 0, 0.8f, 0, 0, 1, 0, 0.6f, 0.8f};
    Mat4 scaleY0 = IDENTITY, scaleZ0 = IDENTITY, zero{};
    scaleY0[5] = 0.0f;
    scaleZ0[10] = 0.0f;
    struct Row {
        const char* name;
        Mat4 mv;
        bool drawn; // scale z = 0 flattens a triangle that already lies in z = 0
    };
    const Row rows[] = {{"scale y = 0", scaleY0, false}, {"scale z = 0", scaleZ0, true}, {"all zero", zero, false}};
    for (const Row& row : rows) {
        for (const bool lighting : {false, true}) {
            DYNAMIC_SECTION(row.name << (lighting ? ", lit" : "")) {
                DrawCommand cmd = makeDraw(pos);
                cmd.vertices.normal = {nrm.data(), 3, 0};
                cmd.state.lighting = lighting;
                cmd.state.lightCount = 1;
                cmd.uniforms.lights[0].diffuse = {1, 1, 1, 1};
                cmd.uniforms.modelView = row.mv;
                recordDepth(cmd);
                const Frame f = render({cmd});
                CHECK(f.allFiniteDepth());
                CHECK(f.stats.trianglesDropped == 0);
                if (row.drawn) {
                    DrawCommand plain = cmd;
                    plain.uniforms.modelView = IDENTITY;
                    const Frame g = render({plain});
                    CHECK(f.coverage().covered() == g.coverage().covered());
                    CHECK(f.target.depth == g.target.depth);
                } else {
                    CHECK(f.stats.trianglesCulled == 2);
                    CHECK(f.stats.fragmentsShaded == 0);
                    CHECK(f.coverage().covered() == 0);
                }
            }
        }
    }
}
