// ThreadDeterminismTest: a seeded random scene — hundreds of overlapping lit,
// textured, fogged, depth-tested and blended triangles, some crossing the near
// plane or lying behind the eye, plus scissored clears — rendered with 0, 1, 2
// and 3 worker threads must give bit-identical colour, depth and statistics
// (each tile is rendered by one thread in submission order; STYLE.md §3.6).
#include "TestHelpers.h"

#include <catch2/catch.hpp>

#include <cstring>
#include <stdexcept>
#include <random>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

constexpr int W = 200, H = 150; // not tile multiples: partial tiles at the edges

struct DrawData {
    std::vector<float> pos, nrm, col, tex;
    std::vector<std::uint32_t> idx;
    DrawCommand cmd;
};

std::vector<DrawData> makeScene(std::uint32_t seed) {
    std::mt19937 rng(seed);
    auto uni = [&](float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); };
    auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };

    std::vector<std::uint8_t> t0(16 * 16 * 4), t1(7 * 5 * 4);
    for (auto& b : t0) b = static_cast<std::uint8_t>(pick(256));
    for (auto& b : t1) b = static_cast<std::uint8_t>(pick(256));
    const auto texA = Texture::create(16, 16, TextureFormat::RGBA, t0, true);
    const auto texB = Texture::create(7, 5, TextureFormat::LuminanceAlpha, t1, true);

    const float n = 0.5f, f = 50.0f;
    const Mat4 proj = {1.2f, 0, 0, 0, 0, 1.6f, 0, 0, 0, 0, (f + n) / (n - f), -1, 0, 0, 2 * f * n / (n - f), 0};

    std::vector<DrawData> draws(12);
    for (DrawData& d : draws) {
        const int verts = 60 + pick(40);
        for (int v = 0; v < verts; ++v) {
            d.pos.insert(d.pos.end(), {uni(-8, 8), uni(-6, 6), uni(-30, 3)});
            d.nrm.insert(d.nrm.end(), {uni(-1, 1), uni(-1, 1), uni(-1, 1)});
            d.col.insert(d.col.end(), {uni(0, 1), uni(0, 1), uni(0, 1), uni(0.2f, 1)});
            d.tex.insert(d.tex.end(), {uni(-2, 3), uni(-2, 3)});
        }
        const int prim = pick(3);
        const int indexCount = prim == 0 ? 3 * (30 + pick(20)) : 20 + pick(30);
        for (int i = 0; i < indexCount; ++i) d.idx.push_back(static_cast<std::uint32_t>(pick(verts)));

        DrawCommand& c = d.cmd;
        c.primitive = prim == 0 ? Primitive::Triangles : (prim == 1 ? Primitive::TriangleStrip : Primitive::TriangleFan);
        c.vertices.vertexCount = verts;
        c.vertices.position = {d.pos.data(), 3, 0};
        c.vertices.normal = {d.nrm.data(), 3, 0};
        if (pick(2)) c.vertices.color = {d.col.data(), 4, 0};
        c.vertices.texCoords[0] = {d.tex.data(), 2, 0};
        c.vertices.texCoords[1] = {d.tex.data(), 2, 0};
        c.indices = d.idx.data();
        c.indexCount = indexCount;

        PipelineState& s = c.state;
        s.cull = static_cast<CullMode>(pick(3));
        s.shadeModel = pick(4) == 0 ? ShadeModel::Flat : ShadeModel::Smooth;
        s.perspectiveCorrection = pick(5) != 0;
        s.depthTest = pick(4) != 0;
        s.depthFunc = pick(2) ? CompareFunc::LEqual : CompareFunc::Less;
        s.depthWrite = pick(3) != 0;
        s.depthOffsetFactor = pick(3) == 0 ? 1.5f : 0.0f;
        s.depthOffsetUnits = pick(3) == 0 ? 2.0f : 0.0f;
        s.lighting = pick(3) != 0;
        s.twoSidedLighting = pick(2) != 0;
        s.localViewer = pick(2) != 0;
        s.colorMaterial = pick(3) == 0;
        s.lightCount = 3;
        s.fog = static_cast<FogMode>(pick(4));
        s.alphaFunc = pick(4) == 0 ? CompareFunc::GEqual : CompareFunc::Always;
        s.blend.enabled = pick(2) != 0;
        s.blend.srcColor = s.blend.srcAlpha = BlendFactor::SrcAlpha;
        s.blend.dstColor = s.blend.dstAlpha = pick(2) ? BlendFactor::OneMinusSrcAlpha : BlendFactor::One;
        s.scissorTest = pick(4) == 0;
        for (int u = 0; u < 2; ++u) {
            TextureUnitState& t = s.textureUnits[static_cast<std::size_t>(u)];
            t.enabled = pick(2) != 0;
            t.envMode = static_cast<TexEnvMode>(pick(5));
            t.minFilter = static_cast<TexFilter>(pick(6));
            t.magFilter = static_cast<TexFilter>(pick(2));
            t.wrapS = static_cast<TexWrap>(pick(3));
            t.wrapT = static_cast<TexWrap>(pick(3));
        }

        Uniforms& un = c.uniforms;
        un.projection = proj;
        un.modelView = IDENTITY;
        un.modelView[12] = uni(-1, 1);
        un.modelView[13] = uni(-1, 1);
        un.textures[0] = texA;
        un.textures[1] = texB;
        un.textureMatrices[1][0] = 2.0f; // scale s on unit 1
        un.envColors[0] = {uni(0, 1), uni(0, 1), uni(0, 1), 1};
        un.lights[0].position = {uni(-1, 1), uni(-1, 1), 1, 0};
        un.lights[0].diffuse = {0.7f, 0.7f, 0.6f, 1};
        un.lights[1].position = {uni(-4, 4), uni(-4, 4), -5, 1};
        un.lights[1].diffuse = {0.5f, 0.3f, 0.8f, 1};
        un.lights[1].specular = {1, 1, 1, 1};
        un.lights[1].linearAttenuation = 0.1f;
        un.lights[2].position = {0, 0, 0, 1};
        un.lights[2].spotDirection = {0, 0, -1};
        un.lights[2].spotCutoff = 25;
        un.lights[2].spotExponent = 8;
        un.lights[2].diffuse = {1, 1, 1, 1};
        un.material.shininess = 16;
        un.material.specular = {0.6f, 0.6f, 0.6f, 1};
        un.fogColor = {0.5f, 0.6f, 0.7f, 1};
        un.fogStart = 2;
        un.fogEnd = 25;
        un.fogDensity = 0.08f;
        un.alphaRef = 0.4f;
        un.scissor = {pick(80), pick(60), 40 + pick(120), 30 + pick(90)};
    }
    return draws;
}

struct Result {
    std::vector<std::uint8_t> color;
    std::vector<float> depth;
    FrameStats stats;
};

Result render(const std::vector<DrawData>& draws, const RasterizerOptions& options) {
    Target target(W, H);
    Rasterizer rast(options);
    Result r;
    for (int frame = 0; frame < 2; ++frame) { // the second frame reuses arena and bins
        rast.beginFrame(target.surfaces(), target.fullViewport());
        ClearParams clear;
        clear.colorValue = {0.1f, 0.2f, 0.3f, 1};
        rast.clear(clear);
        for (std::size_t i = 0; i < draws.size(); ++i) {
            if (i == draws.size() / 2) {
                ClearParams partial;
                partial.colorValue = {0.9f, 0.1f, 0.1f, 0.5f};
                partial.scissorTest = true;
                partial.scissor = {30, 20, 90, 70};
                partial.colorWriteMask = {true, true, false, true};
                rast.clear(partial);
            }
            rast.draw(draws[i].cmd);
        }
        rast.finish();
    }
    r.color = target.color;
    r.depth = target.depth;
    r.stats = rast.stats();
    return r;
}

} // namespace

TEST_CASE("ThreadDeterminism: 0, 1, 2 and 3 threads give bit-identical frames", "[rasterizer][threads]") {
    for (std::uint32_t seed : {1u, 2u, 3u}) {
        INFO("seed " << seed);
        const std::vector<DrawData> scene = makeScene(seed);
        const Result ref = render(scene, RasterizerOptions{0});
        REQUIRE(ref.stats.trianglesSubmitted > 300);
        REQUIRE(ref.stats.trianglesClipped > 0);
        REQUIRE(ref.stats.fragmentsWritten > 1000);
        for (int threads : {1, 2, 3}) {
            INFO("threads " << threads);
            const Result r = render(scene, RasterizerOptions{threads});
            CHECK(std::memcmp(r.color.data(), ref.color.data(), ref.color.size()) == 0);
            CHECK(std::memcmp(r.depth.data(), ref.depth.data(), ref.depth.size() * sizeof(float)) == 0);
            CHECK(r.stats.fragmentsShaded == ref.stats.fragmentsShaded);
            CHECK(r.stats.fragmentsWritten == ref.stats.fragmentsWritten);
            CHECK(r.stats.binEntries == ref.stats.binEntries);
        }
        // Every submitted triangle is accounted for exactly once.
        CHECK(ref.stats.trianglesSubmitted ==
              ref.stats.trianglesDropped + ref.stats.trianglesCulled + ref.stats.trianglesBinned);
    }
}

TEST_CASE("ThreadDeterminism: threadCount reports the workers", "[rasterizer][threads]") {
    CHECK(Rasterizer(0).threadCount() == 0);
    CHECK(Rasterizer(3).threadCount() == 3);
    CHECK(Rasterizer(-1).threadCount() >= 1);
}

TEST_CASE("Scheduling: tile size, arena budget and parallel setup change no bit", "[rasterizer][threads]") {
    // Every way of scheduling the same frame: tiles of 16 to 256 pixels, a budget
    // so small that the scene is flushed and restarted many times, and setup of
    // every draw on the workers. Colour, depth and the primitive accounting must
    // not move; only the scheduling counters may.
    struct Row { const char* name; RasterizerOptions options; };
    RasterizerOptions serial{0};
    serial.parallelSetupMinTriangles = 1 << 30;
    std::vector<Row> rows;
    for (int tile : {16, 32, 48, 128, 256}) {
        RasterizerOptions o{2};
        o.tileSize = tile;
        rows.push_back({"tile size", o});
    }
    for (int threads : {0, 2}) {
        RasterizerOptions o{threads};
        o.arenaBytes = 16 << 10; // 16 KiB: a flush every few draws
        rows.push_back({"tiny arena", o});
    }
    for (int tile : {16, 64}) {
        RasterizerOptions o{2};
        o.parallelSetupMinTriangles = 1; // every draw set up and binned on the workers
        o.tileSize = tile;
        o.arenaBytes = 32 << 10;
        rows.push_back({"parallel setup", o});
    }
    {
        RasterizerOptions o{3};
        o.parallelSetupMinTriangles = 1;
        rows.push_back({"parallel setup, no flush", o});
    }
    for (std::uint32_t seed : {4u, 5u}) {
        INFO("seed " << seed);
        const std::vector<DrawData> scene = makeScene(seed);
        const Result ref = render(scene, serial);
        REQUIRE(ref.stats.flushes == 0);
        REQUIRE(ref.stats.parallelDraws == 0);
        for (const Row& row : rows) {
            INFO(row.name << ": threads " << row.options.threads << ", tile " << row.options.tileSize << ", arena "
                          << row.options.arenaBytes << ", parallel from " << row.options.parallelSetupMinTriangles);
            const Result r = render(scene, row.options);
            CHECK(std::memcmp(r.color.data(), ref.color.data(), ref.color.size()) == 0);
            CHECK(std::memcmp(r.depth.data(), ref.depth.data(), ref.depth.size() * sizeof(float)) == 0);
            CHECK(r.stats.trianglesSubmitted == ref.stats.trianglesSubmitted);
            CHECK(r.stats.trianglesDropped == ref.stats.trianglesDropped);
            CHECK(r.stats.trianglesClipped == ref.stats.trianglesClipped);
            // A triangle whose box touches a tile but that covers no pixel centre is
            // binned or culled depending on how coarse the tile test is, so only the
            // sum is independent of the tile size (the pixels are, exactly).
            CHECK(r.stats.trianglesCulled + r.stats.trianglesBinned ==
                  ref.stats.trianglesCulled + ref.stats.trianglesBinned);
            if (row.options.tileSize == 64) CHECK(r.stats.trianglesBinned == ref.stats.trianglesBinned);
            CHECK(r.stats.fragmentsShaded == ref.stats.fragmentsShaded);
            CHECK(r.stats.fragmentsWritten == ref.stats.fragmentsWritten);
            if (row.options.arenaBytes < (1u << 20)) CHECK(r.stats.flushes > 0);
            // Same tiles and no flush: the very same SetState commands.
            if (row.options.tileSize == 64 && r.stats.flushes == 0) CHECK(r.stats.stateCommands == ref.stats.stateCommands);
            if (row.options.parallelSetupMinTriangles == 1) CHECK(r.stats.parallelDraws == r.stats.drawCalls);
        }
    }
}

TEST_CASE("Scheduling: a draw's state reaches a tile once per change", "[rasterizer][bin]") {
    // One 64×64 tile. Draw A: 50 triangles; draw B: 1 triangle; draw A again
    // (a new command, so a new state). Each draw sends its state to the tile
    // once, however many of its triangles land there.
    Target target(64, 64);
    Rasterizer rast(RasterizerOptions{0});
    std::vector<float> quad = rectPositions(4, 4, 60, 60, 64, 64);
    std::vector<float> many;
    for (int i = 0; i < 25; ++i) many.insert(many.end(), quad.begin(), quad.end()); // 50 triangles
    rast.beginFrame(target.surfaces(), target.fullViewport());
    DrawCommand a = makeDraw(many), b = makeDraw(quad);
    rast.draw(a);
    rast.draw(b);
    rast.draw(a);
    rast.finish();
    CHECK(rast.stats().trianglesBinned == 102);
    CHECK(rast.stats().stateCommands == 3);

    // With 16×16 tiles the same frame covers 16 tiles: 3 states in each of the
    // 16 tiles (the quad spans all of them).
    RasterizerOptions small{0};
    small.tileSize = 16;
    Rasterizer rast16(small);
    rast16.beginFrame(target.surfaces(), target.fullViewport());
    rast16.draw(a);
    rast16.draw(b);
    rast16.draw(a);
    rast16.finish();
    CHECK(rast16.stats().stateCommands == 3 * 16);
}

TEST_CASE("Scheduling: bad tile sizes are refused", "[rasterizer][bin]") {
    for (int tile : {0, 8, 24, 272, -16}) {
        RasterizerOptions o{0};
        o.tileSize = tile;
        INFO("tile " << tile);
        CHECK_THROWS_AS(Rasterizer(o), std::invalid_argument);
    }
}
