// The synthetic workloads of tessera-bench-perf. Geometry is given in clip space
// (identity matrices) where the picture is a stack of full-screen layers, so the
// amount of work does not depend on projection details; the sphere and the
// torus use a real perspective camera. Everything is deterministic (mt19937,
// whose output the standard fixes, mapped to floats by hand).
#include "perf/Workload.h"

#include "BenchUtil.h"

#include <rasterizer/Texture.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace tessera::bench::perf {
namespace {

using rast::Mat4;

constexpr double TARGET = 0.5; // Tessera ÷ llvmpipe, the general target
constexpr double TARGET_LIT_MESH = 0.33;

struct Random {
    std::mt19937 engine;
    explicit Random(std::uint32_t seed) : engine(seed) {}
    float uniform(float lo, float hi) {
        return lo + (hi - lo) * static_cast<float>(engine() >> 8) / 16777216.0f;
    }
};

// --- Matrices (column-major, as GL) --------------------------------------------------

Mat4 multiply(const Mat4& a, const Mat4& b) {
    Mat4 c{};
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) {
            float s = 0;
            for (int k = 0; k < 4; ++k)
                s += a[static_cast<std::size_t>(k * 4 + row)] * b[static_cast<std::size_t>(col * 4 + k)];
            c[static_cast<std::size_t>(col * 4 + row)] = s;
        }
    return c;
}

Mat4 perspective(float fovyDegrees, float aspect, float zNear, float zFar) {
    const float f = 1.0f / std::tan(fovyDegrees * std::numbers::pi_v<float> / 360.0f);
    Mat4 m{};
    m[0] = f / aspect;
    m[5] = f;
    m[10] = (zFar + zNear) / (zNear - zFar);
    m[11] = -1.0f;
    m[14] = 2.0f * zFar * zNear / (zNear - zFar);
    return m;
}

Mat4 translation(float x, float y, float z) {
    Mat4 m = rast::IDENTITY;
    m[12] = x, m[13] = y, m[14] = z;
    return m;
}

Mat4 rotationX(float degrees) {
    const float a = degrees * std::numbers::pi_v<float> / 180.0f, c = std::cos(a), s = std::sin(a);
    Mat4 m = rast::IDENTITY;
    m[5] = c, m[6] = s, m[9] = -s, m[10] = c;
    return m;
}

Mat4 rotationY(float degrees) {
    const float a = degrees * std::numbers::pi_v<float> / 180.0f, c = std::cos(a), s = std::sin(a);
    Mat4 m = rast::IDENTITY;
    m[0] = c, m[2] = -s, m[8] = s, m[10] = c;
    return m;
}

// --- Textures ---------------------------------------------------------------------------

std::shared_ptr<const rast::Texture> checker256() {
    return rast::Texture::create(256, 256, rast::TextureFormat::RGBA, checkerTexels(), false);
}

/// 512² with detail down to single texels (a fine checker on coloured bricks), so
/// that every mip level differs and trilinear filtering has real work.
std::shared_ptr<const rast::Texture> detail512() {
    const int n = 512;
    std::vector<std::uint8_t> t(static_cast<std::size_t>(n * n * 4));
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const bool mortar = (y % 32) < 2 || ((x + (y / 32 % 2) * 32) % 64) < 2;
            const bool fine = ((x ^ y) & 1) != 0;
            std::uint8_t* p = &t[static_cast<std::size_t>((y * n + x) * 4)];
            p[0] = static_cast<std::uint8_t>(mortar ? 210 : 120 + (x / 4) % 100 + (fine ? 30 : 0));
            p[1] = static_cast<std::uint8_t>(mortar ? 205 : 60 + (y / 8) % 60 + (fine ? 20 : 0));
            p[2] = static_cast<std::uint8_t>(mortar ? 190 : 40 + ((x + y) / 16) % 50);
            p[3] = 200;
        }
    return rast::Texture::create(n, n, rast::TextureFormat::RGBA, std::move(t), true);
}

/// 64² light map: a few soft light blobs on a dim base (RGB, no mipmaps: it is
/// magnified across the screen).
std::shared_ptr<const rast::Texture> lightMap64() {
    const int n = 64;
    const float blobs[][3] = {{16, 20, 14}, {44, 12, 10}, {36, 44, 18}, {8, 54, 9}};
    std::vector<std::uint8_t> t(static_cast<std::size_t>(n * n * 4));
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            float light = 0.25f;
            for (const auto& b : blobs) {
                const float dx = static_cast<float>(x) - b[0], dy = static_cast<float>(y) - b[1];
                light += std::exp(-(dx * dx + dy * dy) / (2 * b[2] * b[2]));
            }
            const auto v = static_cast<std::uint8_t>(std::min(255.0f, 255.0f * light));
            std::uint8_t* p = &t[static_cast<std::size_t>((y * n + x) * 4)];
            p[0] = v, p[1] = static_cast<std::uint8_t>(v * 0.9f), p[2] = static_cast<std::uint8_t>(v * 0.75f),
            p[3] = 255;
        }
    return rast::Texture::create(n, n, rast::TextureFormat::RGB, std::move(t), false);
}

/// 128² cube map, mipmapped: each face its own colour with a grid, so reflections
/// show which face they sample.
std::shared_ptr<const rast::Texture> cubeMap128() {
    const int n = 128;
    const std::uint8_t colours[6][3] = {{220, 80, 60}, {60, 200, 90},  {230, 230, 240},
                                        {70, 60, 50},  {80, 110, 230}, {230, 190, 60}};
    std::array<std::vector<std::uint8_t>, 6> faces;
    for (int f = 0; f < 6; ++f) {
        auto& t = faces[static_cast<std::size_t>(f)];
        t.resize(static_cast<std::size_t>(n * n * 4));
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const bool line = x % 16 == 0 || y % 16 == 0;
                std::uint8_t* p = &t[static_cast<std::size_t>((y * n + x) * 4)];
                for (int c = 0; c < 3; ++c)
                    p[c] = line ? static_cast<std::uint8_t>(255 - colours[f][c] / 2) : colours[f][c];
                p[3] = 255;
            }
    }
    return rast::Texture::createCube(n, rast::TextureFormat::RGB, std::move(faces), true);
}

// --- Building blocks ------------------------------------------------------------------

rast::ClearParams clearAll(std::array<float, 4> colour, bool stencil) {
    rast::ClearParams c;
    c.color = c.depth = true;
    c.stencil = stencil;
    c.colorValue = colour;
    return c;
}

Workload& add(std::vector<WorkloadPtr>& list, int width, int height, std::string id, std::string title,
              std::string description, Group group, double target = TARGET) {
    auto w = std::make_unique<Workload>();
    w->id = std::move(id);
    w->title = std::move(title);
    w->description = std::move(description);
    w->group = group;
    w->targetRatio = target;
    w->target.width = width;
    w->target.height = height;
    list.push_back(std::move(w));
    return *list.back();
}

/// A full-screen quad (two triangles) in clip space with z at its corners
/// (bottom-left, bottom-right, top-right, top-left); no culling, no depth.
rast::DrawCommand layer(Workload& w, std::array<float, 4> z = {0, 0, 0, 0}) {
    static const std::vector<std::uint32_t> QUAD = {0, 1, 2, 0, 2, 3};
    rast::DrawCommand cmd;
    cmd.state.cull = rast::CullMode::None;
    cmd.state.depthTest = cmd.state.depthWrite = false;
    cmd.vertices.vertexCount = 4;
    cmd.vertices.position = {w.keep({-1, -1, z[0], 1, 1, -1, z[1], 1, 1, 1, z[2], 1, -1, 1, z[3], 1}), 4, 0};
    cmd.indices = w.keepIndices(QUAD);
    cmd.indexCount = 6;
    return cmd;
}

/// Texture coordinates for a layer: [s0, s0 + ds] × [t0, t0 + dt] across the screen.
rast::VertexStream layerTexCoords(Workload& w, float s0, float t0, float ds, float dt) {
    return {w.keep({s0, t0, s0 + ds, t0, s0 + ds, t0 + dt, s0, t0 + dt}), 2, 0};
}

/// Unit 0 samples `tex` with `filter` (magnification LINEAR) and MODULATE.
void texture0(rast::DrawCommand& cmd, std::shared_ptr<const rast::Texture> tex, rast::TexFilter filter) {
    rast::TextureUnitState& u = cmd.state.textureUnits[0];
    u.enabled = true;
    u.minFilter = filter;
    u.magFilter = rast::TexFilter::Linear;
    u.envMode = rast::TexEnvMode::Modulate;
    cmd.uniforms.textures[0] = std::move(tex);
}

/// A layer colour that varies from layer to layer (so no two layers are alike).
std::array<float, 4> layerColour(int i, float alpha) {
    return {0.55f + 0.45f * std::sin(1.3f * static_cast<float>(i)),
            0.6f + 0.4f * std::cos(0.9f * static_cast<float>(i)),
            0.7f + 0.3f * std::sin(2.1f * static_cast<float>(i) + 1.0f), alpha};
}

enum class TrilinearExtra { None, Fog, Blend, Stencil, LightMap };

/// Workloads 4–8: 8 layers of the 512² texture, trilinear, each minified by its
/// own factor from 1.5 to 5 (texels per pixel), plus one extra effect.
void trilinearLayers(Workload& w, TrilinearExtra extra) {
    const auto tex = detail512();
    const auto light = extra == TrilinearExtra::LightMap ? lightMap64() : nullptr;
    const bool stencil = extra == TrilinearExtra::Stencil;
    w.operations.emplace_back(clearAll({0.1f, 0.1f, 0.12f, 1}, stencil));
    for (int i = 0; i < 8; ++i) {
        // Fog needs an eye distance that varies over the layer: the quad is tilted
        // (identity matrices, so z_eye is the clip z) from 0.1 to 1.
        rast::DrawCommand cmd = extra == TrilinearExtra::Fog
                                    ? layer(w, {0.1f, 0.4f + 0.05f * static_cast<float>(i), 1.0f, 0.6f})
                                    : layer(w);
        const float minification = 1.5f + 3.5f * static_cast<float>(i) / 7.0f;
        const float ds = minification * static_cast<float>(w.target.width) / 512.0f;
        const float dt = minification * static_cast<float>(w.target.height) / 512.0f;
        cmd.vertices.texCoords[0] =
            layerTexCoords(w, 0.37f * static_cast<float>(i), 0.21f * static_cast<float>(i), ds, dt);
        texture0(cmd, tex, rast::TexFilter::LinearMipmapLinear);
        cmd.uniforms.color = layerColour(i, extra == TrilinearExtra::Blend ? 0.7f : 1.0f);
        switch (extra) {
        case TrilinearExtra::None: break;
        case TrilinearExtra::Fog:
            cmd.state.fog = rast::FogMode::Exp2;
            cmd.uniforms.fogDensity = 1.4f;
            cmd.uniforms.fogColor = {0.5f, 0.55f, 0.6f, 1.0f};
            break;
        case TrilinearExtra::Blend:
            cmd.state.blend.enabled = true;
            cmd.state.blend.srcColor = cmd.state.blend.srcAlpha = rast::BlendFactor::SrcAlpha;
            cmd.state.blend.dstColor = cmd.state.blend.dstAlpha = rast::BlendFactor::OneMinusSrcAlpha;
            break;
        case TrilinearExtra::Stencil:
            // Layer i passes where the stencil is i and increments it: every fragment
            // reads, tests and writes the stencil, and all of them pass.
            cmd.state.stencil.enabled = true;
            cmd.state.stencil.front =
                cmd.state.stencil.back = {rast::CompareFunc::Equal, rast::StencilOp::Keep,
                                          rast::StencilOp::Keep, rast::StencilOp::Incr};
            cmd.uniforms.stencil[0].ref = cmd.uniforms.stencil[1].ref = i;
            break;
        case TrilinearExtra::LightMap: {
            rast::TextureUnitState& u1 = cmd.state.textureUnits[1];
            u1.enabled = true;
            u1.minFilter = u1.magFilter = rast::TexFilter::Linear;
            u1.envMode = rast::TexEnvMode::Modulate;
            cmd.uniforms.textures[1] = light;
            // Its own coordinates: the light map spans the screen once, shifted per layer.
            cmd.vertices.texCoords[1] = layerTexCoords(w, 0.1f * static_cast<float>(i), 0.0f, 1.0f, 1.0f);
            break;
        }
        }
        w.operations.emplace_back(std::move(cmd));
    }
}

/// A UV sphere of radius 1: (stacks + 1) × (slices + 1) vertices, positions and
/// normals (the same numbers), 2 · stacks · slices triangles counter-clockwise.
void sphere(Workload& w, rast::DrawCommand& cmd, int stacks, int slices) {
    std::vector<float> pos;
    std::vector<std::uint32_t> idx;
    const float pi = std::numbers::pi_v<float>;
    for (int i = 0; i <= stacks; ++i) {
        const float phi = pi * static_cast<float>(i) / static_cast<float>(stacks);
        for (int j = 0; j <= slices; ++j) {
            const float theta = 2 * pi * static_cast<float>(j) / static_cast<float>(slices);
            pos.insert(pos.end(),
                       {std::sin(phi) * std::cos(theta), std::cos(phi), -std::sin(phi) * std::sin(theta)});
        }
    }
    const auto row = static_cast<std::uint32_t>(slices + 1);
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(stacks); ++i)
        for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j) {
            const std::uint32_t a = i * row + j, b = a + row;
            idx.insert(idx.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    cmd.vertices.vertexCount = static_cast<int>(pos.size() / 3);
    const float* p = w.keep(std::move(pos));
    cmd.vertices.position = {p, 3, 0};
    cmd.vertices.normal = {p, 3, 0};
    cmd.indexCount = static_cast<int>(idx.size());
    cmd.indices = w.keepIndices(std::move(idx));
}

/// A torus (ring radius R, tube radius r) of major × minor quads, 2 · major · minor triangles.
void torus(Workload& w, rast::DrawCommand& cmd, int major, int minor, float R, float r) {
    std::vector<float> pos, nrm;
    std::vector<std::uint32_t> idx;
    const float pi = std::numbers::pi_v<float>;
    for (int i = 0; i < major; ++i) {
        const float u = 2 * pi * static_cast<float>(i) / static_cast<float>(major);
        for (int j = 0; j < minor; ++j) {
            const float v = 2 * pi * static_cast<float>(j) / static_cast<float>(minor);
            const float nx = std::cos(v) * std::cos(u), ny = std::cos(v) * std::sin(u), nz = std::sin(v);
            pos.insert(pos.end(),
                       {(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * nz});
            nrm.insert(nrm.end(), {nx, ny, nz});
        }
    }
    const auto M = static_cast<std::uint32_t>(major), N = static_cast<std::uint32_t>(minor);
    for (std::uint32_t i = 0; i < M; ++i)
        for (std::uint32_t j = 0; j < N; ++j) {
            const std::uint32_t a = i * N + j, b = ((i + 1) % M) * N + j;
            const std::uint32_t a1 = i * N + (j + 1) % N, b1 = ((i + 1) % M) * N + (j + 1) % N;
            idx.insert(idx.end(), {a, b, b1, a, b1, a1});
        }
    cmd.vertices.vertexCount = static_cast<int>(pos.size() / 3);
    cmd.vertices.position = {w.keep(std::move(pos)), 3, 0};
    cmd.vertices.normal = {w.keep(std::move(nrm)), 3, 0};
    cmd.indexCount = static_cast<int>(idx.size());
    cmd.indices = w.keepIndices(std::move(idx));
}

rast::LightParams directional(std::array<float, 3> towards, std::array<float, 3> colour) {
    rast::LightParams l;
    l.position = {towards[0], towards[1], towards[2], 0};
    l.diffuse = {colour[0], colour[1], colour[2], 1};
    l.specular = {0.6f, 0.6f, 0.6f, 1};
    return l;
}

} // namespace

std::vector<WorkloadPtr> syntheticWorkloads(int width, int height) {
    std::vector<WorkloadPtr> list;
    const float aspect = static_cast<float>(width) / static_cast<float>(height);

    {
        Workload& w =
            add(list, width, height, "flat-overdraw", "flat overdraw",
                "16 full-screen layers, one constant colour each, no depth test, opaque", Group::Fill);
        w.operations.emplace_back(clearAll({0, 0, 0, 1}, false));
        for (int i = 0; i < 16; ++i) {
            rast::DrawCommand cmd = layer(w);
            cmd.state.shadeModel = rast::ShadeModel::Flat;
            cmd.uniforms.color = layerColour(i, 1.0f);
            w.operations.emplace_back(std::move(cmd));
        }
    }
    {
        Workload& w =
            add(list, width, height, "gouraud-depth", "Gouraud + depth",
                "24 large overlapping triangles (circumradius 1.2-1.8 in NDC) with per-vertex colours and "
                "depths, one draw, depth test LESS + write",
                Group::Fill);
        w.operations.emplace_back(clearAll({0, 0, 0, 1}, false));
        Random rnd(20240);
        std::vector<float> pos, col;
        const int triangles = 24;
        for (int t = 0; t < triangles; ++t) {
            const float cx = rnd.uniform(-0.5f, 0.5f), cy = rnd.uniform(-0.5f, 0.5f),
                        radius = rnd.uniform(1.2f, 1.8f);
            const float turn = rnd.uniform(0, 2 * std::numbers::pi_v<float>);
            for (int k = 0; k < 3; ++k) {
                const float a = turn + 2 * std::numbers::pi_v<float> * static_cast<float>(k) / 3;
                pos.insert(pos.end(), {cx + radius * std::cos(a), cy + radius * std::sin(a),
                                       rnd.uniform(-0.9f, 0.9f), 1});
                col.insert(col.end(), {rnd.uniform(0.1f, 1), rnd.uniform(0.1f, 1), rnd.uniform(0.1f, 1), 1});
            }
        }
        rast::DrawCommand cmd;
        cmd.state.cull = rast::CullMode::None;
        cmd.state.depthTest = cmd.state.depthWrite = true;
        cmd.state.depthFunc = rast::CompareFunc::Less;
        cmd.vertices.vertexCount = 3 * triangles;
        cmd.vertices.position = {w.keep(std::move(pos)), 4, 0};
        cmd.vertices.color = {w.keep(std::move(col)), 4, 0};
        cmd.indexCount = 3 * triangles;
        w.operations.emplace_back(std::move(cmd));
    }
    {
        Workload& w = add(list, width, height, "bilinear", "bilinear",
                          "8 full-screen layers, 256x256 RGBA texture LINEAR (magnified), MODULATE, opaque",
                          Group::Fill);
        w.operations.emplace_back(clearAll({0, 0, 0, 1}, false));
        const auto tex = checker256();
        for (int i = 0; i < 8; ++i) {
            rast::DrawCommand cmd = layer(w);
            const float span = 0.6f + 0.1f * static_cast<float>(i); // 0.6-1.3 repeats across the screen
            cmd.vertices.texCoords[0] = layerTexCoords(w, 0.13f * static_cast<float>(i),
                                                       0.07f * static_cast<float>(i), span, span / aspect);
            texture0(cmd, tex, rast::TexFilter::Linear);
            cmd.uniforms.color = layerColour(i, 1.0f);
            w.operations.emplace_back(std::move(cmd));
        }
    }
    trilinearLayers(
        add(list, width, height, "trilinear", "trilinear",
            "8 full-screen layers, 512x512 mipmapped texture LINEAR_MIPMAP_LINEAR, minified 1.5x to 5x "
            "(one factor per layer), MODULATE, opaque",
            Group::Fill),
        TrilinearExtra::None);
    trilinearLayers(
        add(list, width, height, "trilinear-fog", "trilinear + EXP2 fog",
            "the trilinear layers tilted in z (eye distance 0.1 to 1), EXP2 fog of density 1.4 per fragment",
            Group::Fill),
        TrilinearExtra::Fog);
    trilinearLayers(add(list, width, height, "trilinear-blend", "trilinear + alpha blending",
                        "the trilinear layers with alpha 0.7 x texel alpha 200/255, blending SRC_ALPHA, "
                        "ONE_MINUS_SRC_ALPHA",
                        Group::Fill),
                    TrilinearExtra::Blend);
    trilinearLayers(
        add(list, width, height, "trilinear-stencil", "trilinear + stencil test",
            "the trilinear layers, each with the stencil test EQUAL i, INCR on pass (every fragment "
            "reads, tests and writes the stencil and passes)",
            Group::Fill),
        TrilinearExtra::Stencil);
    trilinearLayers(
        add(list, width, height, "two-units", "two units (trilinear + light map)",
            "the trilinear layers plus a 64x64 RGB light map, LINEAR, MODULATE, on unit 1 with its own "
            "coordinates",
            Group::Fill),
        TrilinearExtra::LightMap);
    {
        Workload& w =
            add(list, width, height, "cube-map", "cube map (reflection-map sphere)",
                "a 64x64-segment UV sphere (8192 triangles) filling most of the height, REFLECTION_MAP "
                "texgen on a 128x128 mipmapped cube map (LINEAR_MIPMAP_LINEAR), REPLACE, depth LESS + write, "
                "back faces culled",
                Group::Fill);
        w.operations.emplace_back(clearAll({0.2f, 0.2f, 0.25f, 1}, false));
        rast::DrawCommand cmd;
        sphere(w, cmd, 64, 64);
        cmd.state.depthFunc = rast::CompareFunc::Less;
        rast::TextureUnitState& u = cmd.state.textureUnits[0];
        u.enabled = true;
        u.target = rast::TexTarget::CubeMap;
        u.texGen = rast::TexGenMode::ReflectionMap;
        u.envMode = rast::TexEnvMode::Replace;
        u.minFilter = rast::TexFilter::LinearMipmapLinear;
        cmd.uniforms.textures[0] = cubeMap128();
        cmd.uniforms.modelView = multiply(translation(0, 0, -2.2f), rotationY(30));
        cmd.uniforms.projection = perspective(60, aspect, 0.5f, 10);
        w.operations.emplace_back(std::move(cmd));
    }
    {
        Workload& w = add(
            list, width, height, "lit-mesh-100k", "100k-triangle lit mesh",
            "a torus of 250x200 segments (100,000 triangles, 50,000 vertices, one indexed draw), two "
            "directional lights with specular, per-vertex lighting, depth LESS + write, back faces culled",
            Group::Geometry, TARGET_LIT_MESH);
        w.operations.emplace_back(clearAll({0.05f, 0.05f, 0.1f, 1}, false));
        rast::DrawCommand cmd;
        torus(w, cmd, 250, 200, 1.0f, 0.4f);
        cmd.state.depthFunc = rast::CompareFunc::Less;
        cmd.state.lighting = true;
        cmd.state.lightCount = 2;
        cmd.uniforms.lights[0] = directional({0.5f, 0.7f, 1.0f}, {0.9f, 0.85f, 0.8f});
        cmd.uniforms.lights[1] = directional({-0.8f, -0.2f, 0.6f}, {0.2f, 0.3f, 0.6f});
        cmd.uniforms.material.diffuse = {0.8f, 0.5f, 0.3f, 1};
        cmd.uniforms.material.specular = {0.7f, 0.7f, 0.7f, 1};
        cmd.uniforms.material.shininess = 32;
        cmd.uniforms.modelView = multiply(translation(0, 0, -3.4f), rotationX(-60));
        cmd.uniforms.projection = perspective(50, aspect, 0.5f, 10);
        w.operations.emplace_back(std::move(cmd));
    }
    {
        const int cell = 4; // pixels: two triangles of 8 pixels' area per cell
        const int cols = width / cell, rows = height / cell;
        Workload& w = add(list, width, height, "small-triangles", "small triangles",
                          "a grid of " + std::to_string(cols) + "x" + std::to_string(rows) +
                              " 4x4-pixel cells, two triangles (8 pixels' area) each, " +
                              std::to_string(2 * cols * rows) +
                              " triangles in one indexed draw, per-vertex colours, depth LESS + write",
                          Group::Geometry);
        w.operations.emplace_back(clearAll({0, 0, 0, 1}, false));
        std::vector<float> pos, col;
        std::vector<std::uint32_t> idx;
        for (int y = 0; y <= rows; ++y)
            for (int x = 0; x <= cols; ++x) {
                const float px = static_cast<float>(x * cell), py = static_cast<float>(y * cell);
                pos.insert(pos.end(), {2 * px / static_cast<float>(width) - 1,
                                       1 - 2 * py / static_cast<float>(height), 0.5f});
                col.insert(col.end(), {static_cast<float>(x % 7) / 6, static_cast<float>(y % 5) / 4,
                                       static_cast<float>((x + y) % 3) / 2, 1});
            }
        const auto stride = static_cast<std::uint32_t>(cols + 1);
        for (std::uint32_t y = 0; y < static_cast<std::uint32_t>(rows); ++y)
            for (std::uint32_t x = 0; x < static_cast<std::uint32_t>(cols); ++x) {
                const std::uint32_t a = y * stride + x, b = a + stride; // a: top-left, b: bottom-left
                idx.insert(idx.end(), {a, b, a + 1, a + 1, b, b + 1});
            }
        rast::DrawCommand cmd;
        cmd.state.cull = rast::CullMode::None;
        cmd.state.depthFunc = rast::CompareFunc::Less;
        cmd.vertices.vertexCount = static_cast<int>(pos.size() / 3);
        cmd.vertices.position = {w.keep(std::move(pos)), 3, 0};
        cmd.vertices.color = {w.keep(std::move(col)), 4, 0};
        cmd.indexCount = static_cast<int>(idx.size());
        cmd.indices = w.keepIndices(std::move(idx));
        w.operations.emplace_back(std::move(cmd));
    }
    return list;
}

WorkloadPtr emptyFrame(int width, int height) {
    auto w = std::make_unique<Workload>();
    w->id = "empty-frame";
    w->title = "empty frame";
    w->description = "beginFrame, clear colour + depth + stencil, finish";
    w->target.width = width;
    w->target.height = height;
    w->operations.emplace_back(clearAll({0.2f, 0.3f, 0.4f, 1}, true));
    return w;
}

WorkloadPtr tinyDraws(int width, int height, int draws) {
    auto w = std::make_unique<Workload>();
    w->id = "tiny-draws";
    w->title = std::to_string(draws) + " tiny draws";
    w->description = "the empty frame plus " + std::to_string(draws) +
                     " draw calls of one flat triangle of 2 pixels' area each, no depth test";
    w->target.width = width;
    w->target.height = height;
    w->operations.emplace_back(clearAll({0.2f, 0.3f, 0.4f, 1}, true));
    // All the triangles in one array; each draw reads its own three vertices.
    std::vector<float> pos;
    const float sx = 2.0f / static_cast<float>(width), sy = 2.0f / static_cast<float>(height);
    for (int i = 0; i < draws; ++i) {
        const float x = -1 + sx * static_cast<float>(8 + (i * 13) % (width - 16));
        const float y = -1 + sy * static_cast<float>(8 + (i * 7) % (height - 16));
        pos.insert(pos.end(), {x, y, x + 2 * sx, y, x, y + 2 * sy});
    }
    const float* p = w->keep(std::move(pos));
    for (int i = 0; i < draws; ++i) {
        rast::DrawCommand cmd;
        cmd.state.cull = rast::CullMode::None;
        cmd.state.depthTest = cmd.state.depthWrite = false;
        cmd.uniforms.color = layerColour(i, 1.0f);
        cmd.vertices.vertexCount = 3;
        cmd.vertices.position = {p + 6 * i, 2, 0};
        cmd.indexCount = 3;
        w->operations.emplace_back(std::move(cmd));
    }
    return w;
}

} // namespace tessera::bench::perf
