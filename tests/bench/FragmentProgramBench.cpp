// tessera-bench-programs: what the SIMD fragment chains (fragment/simd/Chain.h)
// gain over the scalar generic program they are tested against. For eight
// common states the same fill-bound frame — 512×512, 24 large overlapping
// triangles, one thread — is rendered by a Rasterizer with the chains and one
// without (every draw generic), frames interleaved in this one process. Prints
// the median frame times and the ratio generic/chain. Also checks that both
// images are identical (the test suite proves it too).
#include "BenchUtil.h"

#include <rasterizer/Rasterizer.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

using namespace tessera;
using namespace tessera::rast;

namespace {

struct Case {
    const char* name;
    bool textured, depthWrite, blend;
};

} // namespace

int main(int argc, char** argv) {
    const int frames = argc > 1 ? std::atoi(argv[1]) : 7;
    const int size = 512, triangles = 24;
    std::mt19937 rng(77);
    std::uniform_real_distribution<float> c(-1.6f, 1.6f), col(0.2f, 1.0f), z(-0.9f, 0.9f), w(0.7f, 1.5f);
    std::vector<float> pos, colors, tex;
    for (int i = 0; i < 3 * triangles; ++i) {
        const float wi = w(rng);
        pos.insert(pos.end(), {c(rng) * wi, c(rng) * wi, z(rng) * wi, wi});
        colors.insert(colors.end(), {col(rng), col(rng), col(rng), 0.6f});
        tex.insert(tex.end(), {c(rng) * 3, c(rng) * 3});
    }
    const Case cases[] = {
        {"untextured depth opaque", false, true, false},   {"untextured depthtest opaque", false, false, false},
        {"untextured depth blend", false, true, true},     {"untextured depthtest blend", false, false, true},
        {"textured depth opaque", true, true, false},      {"textured depthtest opaque", true, false, false},
        {"textured depth blend", true, true, true},        {"textured depthtest blend", true, false, true},
    };
    RasterizerOptions fastOpt, genericOpt;
    fastOpt.threads = genericOpt.threads = 1;
    genericOpt.fastFragmentPrograms = false;
    Rasterizer fast(fastOpt), generic(genericOpt);
    Rasterizer* rs[2] = {&generic, &fast};

    std::printf("tessera-bench-programs: %dx%d, %d triangles, 1 thread, median of %d frames\n", size, size,
                triangles, frames);
    std::printf("| state | instance | Mfrag/frame | generic ms | chain ms | generic/chain |\n");
    std::printf("|---|---|---|---|---|---|\n");
    bool identical = true;
    for (const Case& k : cases) {
        DrawCommand cmd;
        cmd.state.cull = CullMode::None;
        cmd.state.depthTest = true;
        cmd.state.depthFunc = CompareFunc::LEqual;
        cmd.state.depthWrite = k.depthWrite;
        cmd.state.blend.enabled = k.blend;
        cmd.state.blend.srcColor = cmd.state.blend.srcAlpha = BlendFactor::SrcAlpha;
        cmd.state.blend.dstColor = cmd.state.blend.dstAlpha = BlendFactor::OneMinusSrcAlpha;
        cmd.state.textureUnits[0].enabled = k.textured;
        cmd.uniforms.textures[0] = bench::makeTexture();
        cmd.vertices.vertexCount = 3 * triangles;
        cmd.vertices.position = {pos.data(), 4, 0};
        cmd.vertices.color = {colors.data(), 4, 0};
        cmd.vertices.texCoords[0] = {tex.data(), 2, 0};
        cmd.indexCount = 3 * triangles;

        std::vector<std::uint8_t> color[2];
        std::vector<float> depth[2];
        std::vector<double> times[2];
        std::uint64_t fragments = 0;
        std::string instance;
        for (int f = 0; f < frames + 2; ++f)
            for (int v = 0; v < 2; ++v) {
                color[v].assign(static_cast<std::size_t>(size) * size * 4, 0);
                depth[v].assign(static_cast<std::size_t>(size) * size, 1.0f);
                Surfaces s;
                s.width = s.height = size;
                s.color = {color[v].data(), static_cast<std::size_t>(size) * 4};
                s.depth = {depth[v].data(), static_cast<std::size_t>(size), DepthFormat::D32F};
                Viewport vp;
                vp.width = vp.height = size;
                ClearParams clear;
                clear.color = clear.depth = false; // the planes are cleared above, untimed
                const double t0 = bench::nowMs();
                rs[v]->beginFrame(s, vp);
                rs[v]->draw(cmd);
                rs[v]->finish();
                const double t1 = bench::nowMs();
                if (f >= 2) times[v].push_back(t1 - t0);
                fragments = rs[v]->stats().fragmentsShaded;
                if (v == 1 && !rs[v]->programStats().empty()) instance = rs[v]->programStats()[0].instance;
            }
        identical = identical && color[0] == color[1] && depth[0] == depth[1];
        const double g = bench::median(times[0]), fa = bench::median(times[1]);
        std::printf("| %s | %s | %.2f | %.2f | %.2f | %.2f |\n", k.name, instance.c_str(),
                    static_cast<double>(fragments) / 1e6, g, fa, g / fa);
    }
    std::printf("images identical: %s\n", identical ? "yes" : "NO");
    return identical ? 0 : 1;
}
