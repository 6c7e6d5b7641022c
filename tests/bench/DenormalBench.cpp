// tessera-bench-denormal: the same lit, textured scene (a 96×96 grid, 18432
// triangles, 512×512) rendered from normal inputs and from inputs perturbed by
// denormals: every coordinate, colour channel, normal component and texture
// coordinate that is 0 becomes 1e-40, which leaves the image unchanged. Runs are
// interleaved; prints median frame times and the ratio denormal / normal.
#include "BenchUtil.h"

#include <rasterizer/Rasterizer.h>

#include <cmath>
#include <cstdio>
#include <cstring>

using namespace tessera;
using namespace tessera::rast;

namespace {

struct Scene {
    std::vector<float> pos, nrm, col, tex;
    std::vector<std::uint32_t> idx;
};

Scene build(float tiny) {
    Scene s;
    const int n = 96;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const float u = static_cast<float>(i) / n, v = static_cast<float>(j) / n;
            const float x = i == n / 2 ? tiny : -0.95f + 1.9f * u, y = j == n / 2 ? tiny : -0.95f + 1.9f * v;
            s.pos.insert(s.pos.end(), {x, y, tiny, 1.0f});
            const float a = 0.3f * std::sin(7.0f * u), b = 0.3f * std::cos(5.0f * v);
            s.nrm.insert(s.nrm.end(), {(i % 4) ? a : tiny, (j % 4) ? b : tiny, 1.0f});
            s.col.insert(s.col.end(), {u, tiny, (i + j) % 2 ? 1.0f - v : tiny, 1.0f});
            s.tex.insert(s.tex.end(), {i == 0 ? tiny : 4.0f * u, j == 0 ? tiny : 4.0f * v});
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const auto a = static_cast<std::uint32_t>(j * (n + 1) + i), c = a + static_cast<std::uint32_t>(n + 1);
            s.idx.insert(s.idx.end(), {a, a + 1, c + 1, a, c + 1, c});
        }
    return s;
}

DrawCommand command(const Scene& s, const std::shared_ptr<const Texture>& tex, float tiny) {
    DrawCommand cmd;
    cmd.state.cull = CullMode::None;
    cmd.state.lighting = true;
    cmd.state.colorMaterial = true;
    cmd.state.lightCount = 2;
    cmd.uniforms.lights[0].position = {0.3f, 0.4f, 1.0f, 0.0f};
    cmd.uniforms.lights[0].diffuse = {0.8f, 0.8f, 0.8f, 1};
    cmd.uniforms.lights[0].specular = {0.6f, 0.6f, 0.6f, 1};
    cmd.uniforms.lights[1].position = {-0.5f, 0.2f, 1.5f, 1.0f};
    cmd.uniforms.lights[1].diffuse = {0.3f, 0.3f, 0.5f, 1};
    cmd.uniforms.lights[1].linearAttenuation = 0.2f;
    cmd.uniforms.material.specular = {0.5f, 0.5f, 0.5f, 1};
    cmd.uniforms.material.shininess = 24.0f;
    cmd.uniforms.material.emission = {tiny, tiny, tiny, 1};
    cmd.state.textureUnits[0].enabled = true;
    cmd.uniforms.textures[0] = tex;
    cmd.vertices.vertexCount = static_cast<int>(s.pos.size() / 4);
    cmd.vertices.position = {s.pos.data(), 4, 0};
    cmd.vertices.normal = {s.nrm.data(), 3, 0};
    cmd.vertices.color = {s.col.data(), 4, 0};
    cmd.vertices.texCoords[0] = {s.tex.data(), 2, 0};
    cmd.indices = s.idx.data();
    cmd.indexCount = static_cast<int>(s.idx.size());
    return cmd;
}

} // namespace

int main(int argc, char** argv) {
    const int frames = argc > 1 ? std::atoi(argv[1]) : 30;
    const int threads = argc > 2 ? std::atoi(argv[2]) : 0;
    const int size = 512;
    const auto tex = bench::makeTexture();
    const Scene normal = build(0.0f), denormal = build(1e-40f);
    const DrawCommand cmds[2] = {command(normal, tex, 0.0f), command(denormal, tex, 1e-40f)};
    std::vector<std::uint8_t> color[2];
    std::vector<float> depth[2];
    std::vector<double> times[2];
    Rasterizer rast(threads);
    for (int f = 0; f < frames + 2; ++f)
        for (int v = 0; v < 2; ++v) {
            color[v].assign(static_cast<std::size_t>(size * size * 4), 0);
            depth[v].assign(static_cast<std::size_t>(size * size), 1.0f);
            Surfaces s;
            s.width = s.height = size;
            s.color = {color[v].data(), static_cast<std::size_t>(size) * 4};
            s.depth.values = depth[v].data();
            s.depth.rowStride = static_cast<std::size_t>(size);
            Viewport vp;
            vp.width = vp.height = size;
            const double t0 = bench::nowMs();
            rast.beginFrame(s, vp);
            rast.clear({});
            rast.draw(cmds[v]);
            rast.finish();
            const double t1 = bench::nowMs();
            if (f >= 2) times[v].push_back(t1 - t0); // two warm-up frames
        }
    const bool same = color[0] == color[1];
    const double m0 = bench::median(times[0]), m1 = bench::median(times[1]);
    std::printf("tessera-bench-denormal: %dx%d, %zu triangles, lit (2 lights), textured, %d frames each, threads=%d\n",
                size, size, normal.idx.size() / 3, frames, threads);
    std::printf("| inputs   | median ms | min ms  |\n|----------|-----------|---------|\n");
    std::printf("| normal   | %9.3f | %7.3f |\n", m0, *std::min_element(times[0].begin(), times[0].end()));
    std::printf("| denormal | %9.3f | %7.3f |\n", m1, *std::min_element(times[1].begin(), times[1].end()));
    std::printf("ratio denormal/normal = %.3f (target <= 1.2); images identical: %s\n", m1 / m0, same ? "yes" : "NO");
    return same ? 0 : 1;
}
