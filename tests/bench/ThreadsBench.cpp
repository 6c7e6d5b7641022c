// tessera-bench-threads: a fill-bound scene — 1024×1024, 40 large overlapping
// textured, alpha-blended triangles — rendered by a 1-thread and a 2-thread
// Rasterizer in the same process, frames interleaved. Prints median frame times
// and the speed-up (target ≥ 1.8 on 2 cores).
#include "BenchUtil.h"

#include <rasterizer/Rasterizer.h>

#include <cstdio>
#include <cstdlib>
#include <random>

using namespace tessera;
using namespace tessera::rast;

int main(int argc, char** argv) {
    const int frames = argc > 1 ? std::atoi(argv[1]) : 5;
    const int size = 1024, triangles = 40;
    std::mt19937 rng(5150);
    std::uniform_real_distribution<float> c(-1.6f, 1.6f), col(0.2f, 1.0f);
    std::vector<float> pos, colors, tex;
    for (int i = 0; i < 3 * triangles; ++i) {
        pos.insert(pos.end(), {c(rng), c(rng), 0.0f, 1.0f});
        colors.insert(colors.end(), {col(rng), col(rng), col(rng), 0.5f});
        tex.insert(tex.end(), {c(rng) * 3, c(rng) * 3});
    }
    DrawCommand cmd;
    cmd.state.cull = CullMode::None;
    cmd.state.depthTest = false;
    cmd.state.depthWrite = false;
    cmd.state.blend.enabled = true;
    cmd.state.blend.srcColor = cmd.state.blend.srcAlpha = BlendFactor::SrcAlpha;
    cmd.state.blend.dstColor = cmd.state.blend.dstAlpha = BlendFactor::OneMinusSrcAlpha;
    cmd.state.textureUnits[0].enabled = true;
    cmd.uniforms.textures[0] = bench::makeTexture();
    cmd.vertices.vertexCount = 3 * triangles;
    cmd.vertices.position = {pos.data(), 4, 0};
    cmd.vertices.color = {colors.data(), 4, 0};
    cmd.vertices.texCoords[0] = {tex.data(), 2, 0};
    cmd.indexCount = 3 * triangles;

    Rasterizer r1(1), r2(2);
    Rasterizer* rs[2] = {&r1, &r2};
    std::vector<std::uint8_t> color[2];
    std::vector<double> times[2];
    std::uint64_t fragments = 0;
    for (int f = 0; f < frames + 2; ++f)
        for (int v = 0; v < 2; ++v) {
            color[v].assign(static_cast<std::size_t>(size) * size * 4, 0);
            Surfaces s;
            s.width = s.height = size;
            s.color = {color[v].data(), static_cast<std::size_t>(size) * 4};
            Viewport vp;
            vp.width = vp.height = size;
            const double t0 = bench::nowMs();
            rs[v]->beginFrame(s, vp);
            rs[v]->clear({});
            rs[v]->draw(cmd);
            rs[v]->finish();
            const double t1 = bench::nowMs();
            if (f >= 2) times[v].push_back(t1 - t0);
            fragments = rs[v]->stats().fragmentsShaded;
        }
    const double m1 = bench::median(times[0]), m2 = bench::median(times[1]);
    std::printf("tessera-bench-threads: %dx%d, %d textured blended triangles, %.1f Mfragments/frame, %d frames each\n",
                size, size, triangles, static_cast<double>(fragments) / 1e6, frames);
    std::printf("| threads | median ms | Mfrag/s |\n|---------|-----------|---------|\n");
    std::printf("| 1       | %9.2f | %7.1f |\n", m1, static_cast<double>(fragments) / 1e3 / m1);
    std::printf("| 2       | %9.2f | %7.1f |\n", m2, static_cast<double>(fragments) / 1e3 / m2);
    std::printf("speed-up 2 threads / 1 thread = %.2f (target >= 1.8); images identical: %s\n", m1 / m2,
                color[0] == color[1] ? "yes" : "NO");
    return color[0] == color[1] ? 0 : 1;
}
