// FragmentProgramTest: the fragment programs chosen by canonical keys.
//
// 1. Differential: random states (a third of them plain RGBA8 ones, a third
//    over every fragment option, a third adding cube maps, GL_COMBINE, the
//    projective clip, per-pixel lighting, radial and per-vertex fog, textures
//    that are not powers of two and multisampled targets), random triangles
//    with perspective, colours and texture coordinates, over random colour,
//    depth and stencil contents, rendered by the SIMD chains — once for every
//    instruction set this CPU runs (AVX-512, AVX2, SSE4, portable) — and by the
//    generic program (RasterizerOptions::fastFragmentPrograms off). The generic
//    program is the reference; every byte of every plane must be identical.
// 2. Canonical keys: states that cannot differ in output share one program,
//    and a program runs only the stages its state calls for (programStats()).
#include "TestHelpers.h"

#include <rasterizer/Rasterizer.h>
#include <rasterizer/Texture.h>

#include "fragment/simd/Chain.h"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace tessera::rast;

namespace {

constexpr int W = 46, H = 38; // not tile multiples, nor of 4: partial tiles and blocks too

struct Planes {
    ColorFormat format;
    DepthFormat depthFormat;
    std::vector<std::uint8_t> color;
    std::vector<std::uint32_t> depth; // D24S8 words, or D32F bit patterns
    std::vector<std::uint8_t> stencil;
    int samples = 1; ///< side by side in each row (Surface.h)

    Surfaces surfaces() {
        Surfaces s;
        s.width = W;
        s.height = H;
        s.samples = samples;
        const auto cols = static_cast<std::size_t>(W * samples);
        s.color = {color.data(), cols * static_cast<std::size_t>(bytesPerPixel(format)), format};
        s.depth = {depth.data(), cols, depthFormat};
        if (depthFormat == DepthFormat::D32FS8) s.stencil = {stencil.data(), cols};
        return s;
    }
};

template <class E>
E pick(std::mt19937& rng, int count) {
    return static_cast<E>(std::uniform_int_distribution<int>(0, count - 1)(rng));
}

bool coin(std::mt19937& rng, double p = 0.5) { return std::bernoulli_distribution(p)(rng); }

float unit(std::mt19937& rng) { return std::uniform_real_distribution<float>(0.0f, 1.0f)(rng); }

/// A random 8×8 texture, or with `anySize` one of 1 … 9 texels a side.
std::shared_ptr<const Texture> randomTexture(std::mt19937& rng, bool anySize = false) {
    const TextureFormat f = pick<TextureFormat>(rng, 5);
    const int w = anySize ? 1 + static_cast<int>(rng() % 9) : 8, h = anySize ? 1 + static_cast<int>(rng() % 9) : 8;
    std::vector<std::uint8_t> texels(static_cast<std::size_t>(w * h * 4)); // RGBA8 whatever the base format (Texture.h)
    for (auto& t : texels) t = static_cast<std::uint8_t>(rng());
    return Texture::create(w, h, f, texels, coin(rng, 0.8));
}

std::shared_ptr<const Texture> randomCube(std::mt19937& rng) {
    std::array<std::vector<std::uint8_t>, 6> faces;
    for (auto& face : faces) {
        face.resize(4 * 4 * 4);
        for (auto& t : face) t = static_cast<std::uint8_t>(rng());
    }
    return Texture::createCube(4, pick<TextureFormat>(rng, 5), faces, true);
}

TexCombine randomCombine(std::mt19937& rng) {
    TexCombine c;
    c.func = pick<CombineFunc>(rng, 8);
    for (auto& src : c.source) src = pick<CombineSource>(rng, 4);
    for (auto& op : c.operand) op = pick<CombineOperand>(rng, 4);
    c.scale = static_cast<std::uint8_t>(1u << (rng() % 3));
    return c;
}

/// A random state; with `fastShaped` one that a fast instance may serve
/// (RGBA8, smooth, unit 0 MODULATE or none, no fog/alpha/stencil/logic/dither).
void randomState(std::mt19937& rng, bool fastShaped, DrawCommand& cmd, ColorFormat& format, DepthFormat& depthFormat) {
    PipelineState& st = cmd.state;
    Uniforms& u = cmd.uniforms;
    st.cull = CullMode::None;
    st.depthTest = coin(rng, 0.8);
    st.depthFunc = pick<CompareFunc>(rng, 8);
    st.depthWrite = coin(rng, 0.7);
    st.blend.enabled = coin(rng);
    st.blend.srcColor = pick<BlendFactor>(rng, 15);
    st.blend.dstColor = pick<BlendFactor>(rng, 15);
    st.blend.srcAlpha = pick<BlendFactor>(rng, 15);
    st.blend.dstAlpha = pick<BlendFactor>(rng, 15);
    st.blend.colorEquation = pick<BlendEquation>(rng, 5);
    st.blend.alphaEquation = pick<BlendEquation>(rng, 5);
    u.blendColor = {unit(rng), unit(rng), unit(rng), unit(rng)};
    st.textureUnits[0].enabled = coin(rng, 0.6);
    st.textureUnits[0].envMode = TexEnvMode::Modulate;
    st.textureUnits[0].minFilter = pick<TexFilter>(rng, 6);
    st.textureUnits[0].magFilter = pick<TexFilter>(rng, 2);
    st.textureUnits[0].wrapS = pick<TexWrap>(rng, 3);
    st.textureUnits[0].wrapT = pick<TexWrap>(rng, 3);
    u.textures[0] = randomTexture(rng);
    format = ColorFormat::RGBA8;
    depthFormat = coin(rng) ? DepthFormat::D24S8 : DepthFormat::D32F;
    if (fastShaped) return;

    format = pick<ColorFormat>(rng, 7);
    depthFormat = pick<DepthFormat>(rng, 4);
    st.shadeModel = coin(rng, 0.8) ? ShadeModel::Smooth : ShadeModel::Flat;
    st.perspectiveCorrection = coin(rng, 0.8);
    for (int t = 0; t < 2; ++t) {
        TextureUnitState& tu = st.textureUnits[static_cast<std::size_t>(t)];
        tu.enabled = coin(rng, 0.5);
        tu.envMode = pick<TexEnvMode>(rng, 5);
        u.textures[static_cast<std::size_t>(t)] = randomTexture(rng);
        u.envColors[static_cast<std::size_t>(t)] = {unit(rng), unit(rng), unit(rng), unit(rng)};
    }
    st.fog = coin(rng, 0.3) ? pick<FogMode>(rng, 4) : FogMode::None;
    u.fogColor = {unit(rng), unit(rng), unit(rng), unit(rng)};
    u.fogStart = 0.5f;
    u.fogEnd = 1.5f;
    u.fogDensity = 2.0f * unit(rng);
    st.alphaFunc = coin(rng, 0.3) ? pick<CompareFunc>(rng, 8) : CompareFunc::Always;
    u.alphaRef = unit(rng);
    st.stencil.enabled = coin(rng, 0.4);
    for (StencilFaceState* f : {&st.stencil.front, &st.stencil.back}) {
        f->func = pick<CompareFunc>(rng, 8);
        f->fail = pick<StencilOp>(rng, 8);
        f->depthFail = pick<StencilOp>(rng, 8);
        f->depthPass = pick<StencilOp>(rng, 8);
    }
    for (auto& s : u.stencil) s = {static_cast<int>(rng() % 256), static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng())};
    st.logicOpEnabled = coin(rng, 0.2);
    st.logicOp = pick<LogicOp>(rng, 16);
    for (bool& m : st.colorWriteMask) m = coin(rng, 0.85);
    st.dither = coin(rng, 0.3);
}

/// On top of randomState's: cube maps, GL_COMBINE, the projective clip and
/// textures of any size on four units, per-pixel lighting, radial and
/// per-vertex fog; `samples` is the target's (4: multisampled, GL_MULTISAMPLE random).
void extendState(std::mt19937& rng, DrawCommand& cmd, int& samples) {
    PipelineState& st = cmd.state;
    Uniforms& u = cmd.uniforms;
    for (int t = 0; t < MAX_TEXTURE_UNITS; ++t) {
        TextureUnitState& tu = st.textureUnits[static_cast<std::size_t>(t)];
        tu.enabled = coin(rng, 0.45);
        tu.envMode = pick<TexEnvMode>(rng, 6);
        tu.combineRgb = randomCombine(rng);
        tu.combineAlpha = randomCombine(rng);
        tu.projectiveClip = coin(rng, 0.3);
        tu.minFilter = pick<TexFilter>(rng, 6);
        tu.magFilter = pick<TexFilter>(rng, 2);
        tu.wrapS = pick<TexWrap>(rng, 3);
        tu.wrapT = pick<TexWrap>(rng, 3);
        const bool cube = coin(rng, 0.25);
        tu.target = cube ? TexTarget::CubeMap : TexTarget::Texture2D;
        u.textures[static_cast<std::size_t>(t)] = cube ? randomCube(rng) : randomTexture(rng, true);
        u.envColors[static_cast<std::size_t>(t)] = {unit(rng), unit(rng), unit(rng), unit(rng)};
    }
    if (coin(rng, 0.3)) {
        st.lighting = true;
        st.perPixelLighting = true;
        st.twoSidedLighting = coin(rng);
        st.colorMaterial = coin(rng);
        st.lightCount = 1 + static_cast<int>(rng() % 2);
        for (int l = 0; l < st.lightCount; ++l) {
            LightParams& light = u.lights[static_cast<std::size_t>(l)];
            light.position = {unit(rng) - 0.5f, unit(rng) - 0.5f, 1.0f, coin(rng) ? 0.0f : 1.0f};
            light.diffuse = {unit(rng), unit(rng), unit(rng), 1.0f};
            light.specular = {unit(rng), unit(rng), unit(rng), 1.0f};
        }
        u.material.specular = {unit(rng), unit(rng), unit(rng), 1.0f};
        u.material.shininess = 64.0f * unit(rng);
    }
    st.fogDistance = coin(rng) ? FogDistance::Radial : FogDistance::EyeZ;
    st.fogPerVertex = coin(rng, 0.3);
    samples = coin(rng, 0.3) ? MAX_SAMPLES : 1;
    st.multisample = coin(rng);
    st.sampleAlphaToCoverage = coin(rng);
    st.sampleAlphaToOne = coin(rng);
}

/// Six random triangles with w in [0.5, 2], colours and texture coordinates.
std::vector<float> randomTriangles(std::mt19937& rng, std::vector<float>& colors, std::vector<float>& tex,
                                   std::vector<float>& normals) {
    std::vector<float> pos;
    for (int v = 0; v < 18; ++v) {
        const float w = 0.5f + 1.5f * unit(rng);
        pos.insert(pos.end(), {(2.4f * unit(rng) - 1.2f) * w, (2.4f * unit(rng) - 1.2f) * w,
                               (2.0f * unit(rng) - 1.0f) * w, w});
        colors.insert(colors.end(), {unit(rng), unit(rng), unit(rng), unit(rng)});
        tex.insert(tex.end(), {3.0f * unit(rng) - 1.0f, 3.0f * unit(rng) - 1.0f, 2.0f * unit(rng) - 1.0f,
                               2.0f * unit(rng) - 0.5f});
        normals.insert(normals.end(), {unit(rng) - 0.5f, unit(rng) - 0.5f, 1.0f});
    }
    return pos;
}

Planes randomPlanes(std::mt19937& rng, ColorFormat format, DepthFormat depthFormat, int samples = 1) {
    Planes p{format, depthFormat, {}, {}, {}, samples};
    const int n = W * H * samples;
    p.color.resize(static_cast<std::size_t>(n * bytesPerPixel(format)));
    for (auto& b : p.color) b = static_cast<std::uint8_t>(rng());
    p.depth.resize(static_cast<std::size_t>(n));
    for (auto& d : p.depth) {
        if (depthFormat == DepthFormat::D24S8 || depthFormat == DepthFormat::D16) {
            d = static_cast<std::uint32_t>(rng());
        } else {
            const float z = unit(rng);
            std::memcpy(&d, &z, 4);
        }
    }
    p.stencil.resize(static_cast<std::size_t>(n));
    for (auto& s : p.stencil) s = static_cast<std::uint8_t>(rng());
    return p;
}

void render(Rasterizer& rast, Planes& planes, const DrawCommand& cmd) {
    Viewport vp;
    vp.width = W;
    vp.height = H;
    rast.beginFrame(planes.surfaces(), vp);
    rast.draw(cmd);
    rast.finish();
}

} // namespace

TEST_CASE("fragment programs: every SIMD chain, on every instruction set, is bit-identical to the generic program",
          "[program]") {
    RasterizerOptions genericOpt;
    genericOpt.threads = 0;
    genericOpt.fastFragmentPrograms = false;
    Rasterizer generic(genericOpt);
    const std::vector<std::string> targets = chainTargets();
    INFO("instruction sets: " << targets.size());
    REQUIRE(!targets.empty());
    for (const std::string& target : targets) {
        setChainTarget(target);
        RasterizerOptions simdOpt;
        simdOpt.threads = 0;
        Rasterizer simd(simdOpt); // a new program cache: chains built for `target`
        std::set<std::string> instancesUsed;
        int compared = 0;
        for (int seed = 1; seed <= 1500; ++seed) {
            std::mt19937 rng(static_cast<std::uint32_t>(seed));
            DrawCommand cmd;
            ColorFormat format;
            DepthFormat depthFormat;
            int samples = 1;
            randomState(rng, seed % 3 == 0, cmd, format, depthFormat);
            if (seed % 3 == 2) extendState(rng, cmd, samples);
            std::vector<float> colors, tex, normals;
            const std::vector<float> pos = randomTriangles(rng, colors, tex, normals);
            cmd.vertices.vertexCount = 18;
            cmd.vertices.position = {pos.data(), 4, 0};
            cmd.vertices.color = {colors.data(), 4, 0};
            cmd.vertices.normal = {normals.data(), 3, 0};
            for (auto& t : cmd.vertices.texCoords) t = {tex.data(), seed % 3 == 2 ? 4 : 2, 0};
            cmd.indexCount = 18;
            Planes a = randomPlanes(rng, format, depthFormat, samples);
            Planes b = a;
            render(simd, a, cmd);
            render(generic, b, cmd);
            for (const ProgramStats& p : simd.programStats()) instancesUsed.insert(p.instance);
            for (const ProgramStats& p : generic.programStats()) REQUIRE(p.instance == "generic");

            INFO(target << ", seed " << seed << ", stages "
                        << (simd.programStats().empty() ? "-" : simd.programStats()[0].stages) << ", instance "
                        << (simd.programStats().empty() ? "-" : simd.programStats()[0].instance));
            REQUIRE(simd.stats().fragmentsShaded == generic.stats().fragmentsShaded);
            REQUIRE(simd.stats().fragmentsWritten == generic.stats().fragmentsWritten);
            REQUIRE(a.color == b.color);
            REQUIRE(a.depth == b.depth);
            REQUIRE(a.stencil == b.stencil);
            ++compared;
        }
        CHECK(compared == 1500);
        // The chain of this instruction set ran, and the generic program only
        // for per-sample coverage (GL_MULTISAMPLE on a multisampled target).
        INFO(target);
        CHECK(instancesUsed.count("simd:" + target) == 1);
        CHECK(instancesUsed.size() == 2);
    }
    setChainTarget("");
}

namespace {

/// The stage list of the one program a single draw with `st` uses.
std::string stagesOf(const PipelineState& st, ColorFormat format = ColorFormat::RGBA8,
                     DepthFormat depthFormat = DepthFormat::D24S8) {
    RasterizerOptions o;
    o.threads = 0;
    Rasterizer rast(o);
    Planes p{format, depthFormat, std::vector<std::uint8_t>(static_cast<std::size_t>(W * H * 4)),
             std::vector<std::uint32_t>(static_cast<std::size_t>(W * H)), std::vector<std::uint8_t>(static_cast<std::size_t>(W * H))};
    const std::vector<float> pos = tessera::rast::test::rectPositions(0, 0, W, H, W, H);
    DrawCommand cmd = tessera::rast::test::makeDraw(pos);
    cmd.state = st;
    render(rast, p, cmd);
    const auto stats = rast.programStats();
    REQUIRE(stats.size() == 1);
    CHECK(stats[0].draws == 1);
    CHECK(stats[0].fragments == static_cast<std::uint64_t>(W * H));
    return stats[0].stages;
}

} // namespace

TEST_CASE("fragment programs: canonical keys fold what cannot change a pixel", "[program]") {
    PipelineState base;
    base.cull = CullMode::None;
    base.depthTest = false;
    base.depthWrite = false;
    CHECK(stagesOf(base) == "interpolate colorwrite:rgba8");

    SECTION("blending with ONE, ZERO, ADD is no blending; a logic op replaces blending") {
        PipelineState st = base;
        st.blend.enabled = true;
        CHECK(stagesOf(st) == "interpolate colorwrite:rgba8");
        st.blend.dstColor = BlendFactor::One;
        CHECK(stagesOf(st) == "interpolate blend colorwrite:rgba8");
        st.logicOpEnabled = true; // COPY: neither
        CHECK(stagesOf(st) == "interpolate colorwrite:rgba8");
        st.logicOp = LogicOp::Xor;
        CHECK(stagesOf(st) == "interpolate logicop colorwrite:rgba8");
    }
    SECTION("depth: ALWAYS is no test, the write stays (M3G); the function is ignored without a test") {
        PipelineState st = base;
        st.depthTest = true;
        st.depthFunc = CompareFunc::Always;
        st.depthWrite = true;
        CHECK(stagesOf(st) == "interpolate depthwrite colorwrite:rgba8");
        st.depthFunc = CompareFunc::Less;
        CHECK(stagesOf(st) == "interpolate depth depthwrite colorwrite:rgba8");
    }
    SECTION("stencil that can neither fail nor write is off; no stencil plane, no stencil stage") {
        PipelineState st = base;
        st.stencil.enabled = true;
        CHECK(stagesOf(st) == "interpolate colorwrite:rgba8");
        st.stencil.front.depthPass = StencilOp::Incr;
        CHECK(stagesOf(st) == "interpolate stencil colorwrite:rgba8");
        CHECK(stagesOf(st, ColorFormat::RGBA8, DepthFormat::D32F) == "interpolate colorwrite:rgba8");
    }
    SECTION("no colour channel written: no colour stages, unless the alpha test needs the colour") {
        PipelineState st = base;
        st.colorWriteMask = {false, false, false, false};
        st.blend.enabled = true;
        st.blend.dstColor = BlendFactor::One;
        st.fog = FogMode::Linear;
        st.dither = true;
        CHECK(stagesOf(st) == "interpolate");
        st.alphaFunc = CompareFunc::Greater;
        CHECK(stagesOf(st) == "interpolate alphatest");
        // RGB565 has no alpha: a mask of alpha alone writes nothing.
        st.colorWriteMask = {false, false, false, true};
        st.alphaFunc = CompareFunc::Always;
        CHECK(stagesOf(st, ColorFormat::RGB565) == "interpolate");
        CHECK(stagesOf(st, ColorFormat::RGBA4444) == "interpolate fog:linear blend dither colorwrite:rgba4444");
    }
}

TEST_CASE("fragment programs: the chains pick cube-map faces as the generic program does on ties, zeros and NaN",
          "[program]") {
    // A triangle over the whole target with one direction at every vertex, so
    // every pixel looks up exactly that direction (interpolating a constant).
    const float nan = std::nanf(""), inf = HUGE_VALF;
    const std::vector<std::array<float, 3>> directions = {
        {1, 1, 1},   {-1, 1, 1},   {1, -1, 1},   {1, 1, -1},  {-1, -1, -1}, {0.5f, 0.5f, 0.2f}, {0.2f, -0.5f, 0.5f},
        {0, 0, 0},   {-0.0f, 0, 0}, {0, -0.0f, 1}, {0, 0, -0.0f}, {nan, 1, 0},  {1, nan, 0},  {0, 0, nan},
        {inf, 1, 0}, {1, -inf, 0}, {inf, inf, 0}, {0, 0, -inf}, {1e-30f, 0, 0}, {3, -3, 3},  {-2, 2, -1}};
    std::array<std::vector<std::uint8_t>, 6> faces;
    for (int f = 0; f < 6; ++f) {
        faces[static_cast<std::size_t>(f)].resize(4 * 4 * 4);
        for (std::size_t i = 0; i < faces[static_cast<std::size_t>(f)].size(); ++i)
            faces[static_cast<std::size_t>(f)][i] = static_cast<std::uint8_t>(37 * f + 11 * i);
    }
    const auto cube = Texture::createCube(4, TextureFormat::RGBA, faces, true);
    for (const std::string& target : chainTargets()) {
        setChainTarget(target);
        RasterizerOptions simdOpt, genericOpt;
        simdOpt.threads = genericOpt.threads = 0;
        genericOpt.fastFragmentPrograms = false;
        Rasterizer simd(simdOpt), generic(genericOpt);
        for (const auto& d : directions)
            for (const TexFilter filter : {TexFilter::Nearest, TexFilter::LinearMipmapLinear}) {
                const std::vector<float> pos = {-1, -1, 0, 1, 3, -1, 0, 1, -1, 3, 0, 1};
                const std::vector<float> tex = {d[0], d[1], d[2], d[0], d[1], d[2], d[0], d[1], d[2]};
                DrawCommand cmd;
                cmd.state.cull = CullMode::None;
                cmd.state.depthTest = false;
                cmd.state.textureUnits[0].enabled = true;
                cmd.state.textureUnits[0].target = TexTarget::CubeMap;
                cmd.state.textureUnits[0].envMode = TexEnvMode::Replace;
                cmd.state.textureUnits[0].minFilter = filter;
                cmd.uniforms.textures[0] = cube;
                cmd.vertices.vertexCount = 3;
                cmd.vertices.position = {pos.data(), 4, 0};
                cmd.vertices.texCoords[0] = {tex.data(), 3, 0};
                cmd.indexCount = 3;
                std::mt19937 rng(3);
                Planes a = randomPlanes(rng, ColorFormat::RGBA8, DepthFormat::D24S8);
                Planes b = a;
                render(simd, a, cmd);
                render(generic, b, cmd);
                INFO(target << ": direction (" << d[0] << ", " << d[1] << ", " << d[2] << ")");
                REQUIRE(simd.programStats().at(0).instance == "simd:" + target);
                REQUIRE(a.color == b.color);
            }
    }
    setChainTarget("");
}
