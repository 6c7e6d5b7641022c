// LightingReferenceTest: the rasterizer's lit colours against the double-precision
// evaluation of the GLES 1.1 lighting equation in support/LightingReference.h,
// over seeded random lights, materials, normals and positions.
//
// How one vertex's lit colour is read back exactly:
//   * points: Primitive::Points of size 1 at a pixel centre, one per sample;
//   * flat triangles: ShadeModel::Flat, a tiny triangle inside one pixel that
//     covers its centre; the provoking (last) vertex is the lit sample, and all
//     three vertices carry its normal and colour. Needed for back faces.
// Every draw is checked to have written exactly one fragment per sample.
//
// Tolerance: |rasterizer − 255·reference| ≤ 1 per channel (8-bit RGBA8 target).
// The rasterizer rounds its float colour, so ≤ 0.5 LSB of the bound is the
// rounding and the rest (0.5 LSB ≈ 2·10⁻³) covers float-vs-double error of the
// equation, which is far smaller here (≲ 10⁻⁵ even with 8 lights and (n·ĥ)^128).
//
// Spot cone edges: samples "just inside" and "just outside" have
// |cos(angle to the axis) − cos(cutoff)| in [1e-4, 1e-2]. The lower bound, the
// margin, is ~100× the float error of either cosine (≲ 10⁻⁶), so float and
// double agree on which side of the edge a sample lies.
//
// Public rasterizer API only.
#include "TestHelpers.h"
#include "support/LightingReference.h"
#include "support/RandomLighting.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace tessera::rast;
using namespace tessera::rast::test;
using tessera::test::add;
using tessera::test::dot;
using tessera::test::Frustum;
using tessera::test::LightKind;
using tessera::test::lightPoint;
using tessera::test::ModelView;
using tessera::test::mul;
using tessera::test::randomLight;
using tessera::test::randomMaterial;
using tessera::test::randomNormal;
using tessera::test::randomPixels;
using tessera::test::Rng;
using tessera::test::sub;
using tessera::test::towardsLight;
using tessera::test::unit;
using tessera::test::referenceEyeNormal;
using tessera::test::referenceEyePosition;
using tessera::test::referenceLighting;
using tessera::test::RefVec3;
using tessera::test::RefVec4;

namespace {

// ---------------------------------------------------------------------------
// Samples, rendering and comparison.

enum class Mode { Points, FlatTriangles };

struct Sample {
    int px = 0, py = 0;
    std::array<std::array<float, 4>, 3> position{}; ///< object space; [2] is the lit (provoking) one
    std::array<float, 3> normal{};                  ///< object space
    Vec4 color{1, 1, 1, 1};
    bool back = false;                              ///< wound clockwise (flat triangles only)
};

struct Scene {
    DrawCommand cmd;   ///< state and uniforms (the vertex streams are set by render())
    ModelView mv;
    Frustum frustum;
    int width = 64, height = 64;
    Mode mode = Mode::Points;
    std::vector<Sample> samples;

    Scene() {
        static const std::vector<float> none;
        cmd = makeDraw(none);
        cmd.state.lighting = true;
        cmd.uniforms.projection = frustum.matrix();
    }
    void setModelView(const ModelView& m) {
        mv = m;
        cmd.uniforms.modelView = m.m;
    }
    /// The eye-space position a sample at pixel (px, py), eye depth z, is lit at.
    RefVec3 litEye(int px, int py, double z) const {
        const double wy = mode == Mode::Points ? py + 0.5 : py + 0.15;
        return frustum.eyeAt(px + 0.5, wy, z, width, height);
    }
    /// Adds a sample lit at litEye(px, py, z) with the eye-space normal direction
    /// `eyeNormal` (given object length `normalLength`) and colour `color`.
    void add(int px, int py, double z, const RefVec3& eyeNormal, double normalLength, const Vec4& color,
             bool back = false) {
        Sample s;
        s.px = px;
        s.py = py;
        s.back = back;
        s.color = color;
        s.position[2] = mv.objectPosition(litEye(px, py, z));
        if (mode == Mode::FlatTriangles) {
            // Window corners (y down): bottom-left and bottom-right of the lit top
            // one; in that order the triangle is counter-clockwise in GL (front).
            RefVec3 a = frustum.eyeAt(px + 0.1, py + 0.85, z, width, height);
            RefVec3 b = frustum.eyeAt(px + 0.9, py + 0.85, z, width, height);
            if (back) std::swap(a, b);
            s.position[0] = mv.objectPosition(a);
            s.position[1] = mv.objectPosition(b);
        }
        const RefVec3 n = mul(unit(mv.objectNormal(eyeNormal)), normalLength);
        s.normal = {float(n[0]), float(n[1]), float(n[2])};
        samples.push_back(s);
    }
};

struct Counts {
    int samples = 0;
    int channels = 0;
    int unclamped = 0; ///< RGB channels whose reference is strictly inside (0.5, 254.5)/255
    int failures = 0;
};

/// Renders the scene's samples into `target` and returns what was drawn.
void render(Rasterizer& rast, Target& target, const Scene& scene) {
    std::vector<float> pos, nrm, col;
    const int perSample = scene.mode == Mode::Points ? 1 : 3;
    for (const Sample& s : scene.samples)
        for (int v = 3 - perSample; v < 3; ++v) {
            pos.insert(pos.end(), s.position[std::size_t(v)].begin(), s.position[std::size_t(v)].end());
            nrm.insert(nrm.end(), s.normal.begin(), s.normal.end());
            col.insert(col.end(), s.color.begin(), s.color.end());
        }
    DrawCommand cmd = scene.cmd;
    cmd.vertices.vertexCount = int(pos.size() / 4);
    cmd.vertices.position = {pos.data(), 4, 0};
    cmd.vertices.normal = {nrm.data(), 3, 0};
    cmd.vertices.color = {col.data(), 4, 0};
    cmd.indexCount = cmd.vertices.vertexCount;
    cmd.primitive = scene.mode == Mode::Points ? Primitive::Points : Primitive::Triangles;
    if (scene.mode == Mode::FlatTriangles) cmd.state.shadeModel = ShadeModel::Flat;
    cmd.state.cull = CullMode::None;

    rast.beginFrame(target.surfaces(), target.fullViewport());
    ClearParams clear;
    clear.depth = false;
    clear.colorValue = {0.5f, 0.5f, 0.5f, 0.5f};
    rast.clear(clear);
    rast.draw(cmd);
    rast.finish();
    // One fragment per sample: no sample was lost (clipped, culled) or spread.
    REQUIRE(rast.stats().fragmentsWritten == scene.samples.size());
}

RefVec4 expectedColor(const Scene& scene, const Sample& s, const Uniforms* override = nullptr) {
    const Uniforms& u = override ? *override : scene.cmd.uniforms;
    const auto& p = s.position[2];
    const RefVec4 eye = referenceEyePosition(u.modelView, {p[0], p[1], p[2], p[3]});
    const RefVec3 n = referenceEyeNormal(u.modelView, {s.normal[0], s.normal[1], s.normal[2]});
    return referenceLighting(scene.cmd.state, u, eye, n, {s.color[0], s.color[1], s.color[2], s.color[3]},
                             s.back);
}

std::string describe(const Scene& scene, std::size_t i, const RefVec4& expected, const Target& target) {
    const Sample& s = scene.samples[i];
    const PipelineState& st = scene.cmd.state;
    std::ostringstream o;
    o << "sample " << i << " pixel (" << s.px << "," << s.py << ")" << (s.back ? " back" : "")
      << " lights " << st.lightCount << " localViewer " << st.localViewer << " colorMaterial " << st.colorMaterial
      << " normalize " << st.normalize << " rescale " << st.rescaleNormal << " twoSided " << st.twoSidedLighting
      << " shininess " << scene.cmd.uniforms.material.shininess << "\n  expected";
    for (double e : expected) o << " " << e * 255.0;
    o << "\n  got     ";
    for (int c = 0; c < 4; ++c) o << " " << int(target.at(s.px, s.py, c));
    return o.str();
}

/// Renders and compares every sample (one assertion per sample).
void renderAndCheck(Rasterizer& rast, Target& target, const Scene& scene, Counts& counts) {
    render(rast, target, scene);
    for (std::size_t i = 0; i < scene.samples.size(); ++i) {
        const Sample& s = scene.samples[i];
        const RefVec4 expected = expectedColor(scene, s);
        double err = 0;
        for (int c = 0; c < 4; ++c) {
            const double e = expected[std::size_t(c)] * 255.0;
            err = std::max(err, std::abs(double(target.at(s.px, s.py, c)) - e));
            if (c < 3) {
                ++counts.channels;
                if (e > 0.5 && e < 254.5) ++counts.unclamped;
            }
        }
        ++counts.samples;
        const bool ok = err <= 1.0;
        if (!ok) {
            ++counts.failures;
            if (counts.failures <= 10) UNSCOPED_INFO(describe(scene, i, expected, target));
        }
        CHECK(ok);
    }
}

/// The largest channel difference, in LSB, between two reference colours.
double lsbDifference(const RefVec4& a, const RefVec4& b) {
    double d = 0;
    for (std::size_t c = 0; c < 4; ++c) d = std::max(d, std::abs(a[c] - b[c]) * 255.0);
    return d;
}

// ---------------------------------------------------------------------------
// Random scenes (lights, materials, normals and pixels: support/RandomLighting.h).

/// A random model-view: identity, rigid, or (only with GL_NORMALIZE) scaling.
ModelView randomModelView(Rng& rng, bool allowScale) {
    const int kind = rng.pick(allowScale ? 4 : 2);
    if (kind == 0) return ModelView{};
    RefVec3 scale{1, 1, 1};
    if (kind == 2) {
        const double s = rng.uni(0.3, 3.0);
        scale = {s, s, s};
    } else if (kind == 3) {
        scale = {rng.uni(0.3, 3.0), rng.uni(0.3, 3.0), rng.uni(0.3, 3.0)};
    }
    return ModelView::make(rng.direction(), rng.uni(0, 2 * std::numbers::pi), scale,
                           {rng.uni(-2, 2), rng.uni(-2, 2), rng.uni(-2, 2)});
}

/// A random scene: lights of random kinds, material, flags, model-view and
/// `count` samples.
Scene randomScene(Rng& rng, Mode mode, int lightCount, int count, bool twoSided = false) {
    Scene scene;
    scene.mode = mode;
    PipelineState& st = scene.cmd.state;
    Uniforms& u = scene.cmd.uniforms;
    st.lightCount = lightCount;
    st.localViewer = rng.coin();
    st.colorMaterial = rng.coin();
    st.normalize = rng.coin(0.7);
    st.twoSidedLighting = twoSided;
    randomMaterial(rng, u);
    const double strength = 1.3 / std::sqrt(double(std::max(lightCount, 1)));
    for (int i = 0; i < lightCount; ++i)
        u.lights[std::size_t(i)] = randomLight(rng, LightKind(rng.pick(3)), strength);
    scene.setModelView(randomModelView(rng, st.normalize));
    for (const auto& [px, py] : randomPixels(rng, scene.width, scene.height, count)) {
        const double z = rng.uni(-12, -2);
        const RefVec3 V = scene.litEye(px, py, z);
        // Without GL_NORMALIZE the object normals are unit and the model-view rigid.
        const double len = st.normalize ? rng.uni(0.2, 5.0) : 1.0;
        scene.add(px, py, z, randomNormal(rng, scene.cmd, V), len, rng.color(0, 1, rng.uni()),
                  mode == Mode::FlatTriangles && rng.coin());
    }
    return scene;
}

void requireMostlyUnclamped(const Counts& c, double fraction) {
    INFO("unclamped RGB channels " << c.unclamped << " of " << c.channels);
    REQUIRE(c.unclamped >= fraction * c.channels);
}

} // namespace

// ---------------------------------------------------------------------------

TEST_CASE("Lighting reference: random lights, materials and normals on points", "[rasterizer][lighting-ref]") {
    // 48 scenes × 48 points: 1–8 lights of every kind (directional, point, spot;
    // the attenuation patterns of randomAttenuation), random shininess (0, 1, 5,
    // 128 or any), emission, light-model ambient, local viewer and colour
    // material on or off, GL_NORMALIZE on (non-unit normals, possibly scaling
    // model-view) or off (unit normals, rigid model-view).
    Rng rng(20240611u);
    Rasterizer rast(0);
    Target target(64, 64, false);
    Counts counts;
    int withEight = 0;
    for (int s = 0; s < 48; ++s) {
        const int lights = s % 6 == 0 ? MAX_LIGHTS : 1 + rng.pick(MAX_LIGHTS);
        withEight += lights == MAX_LIGHTS ? 1 : 0;
        const Scene scene = randomScene(rng, Mode::Points, lights, 48);
        INFO("scene " << s);
        renderAndCheck(rast, target, scene, counts);
    }
    CHECK(counts.failures == 0);
    REQUIRE(counts.samples == 48 * 48);
    REQUIRE(withEight >= 8);
    requireMostlyUnclamped(counts, 0.5);
}

TEST_CASE("Lighting reference: two-sided lighting on flat-shaded triangles, front and back faces",
          "[rasterizer][lighting-ref]") {
    // Half the triangles are wound clockwise (back-facing, CullMode::None). With
    // two-sided lighting they take the colour lit with −n, else the front colour.
    Rng rng(777u);
    Rasterizer rast(0);
    Target target(64, 64, false);
    Counts counts;
    int backDiffers = 0;
    for (int s = 0; s < 16; ++s) {
        const bool twoSided = s % 4 != 3;
        const Scene scene = randomScene(rng, Mode::FlatTriangles, 1 + rng.pick(MAX_LIGHTS), 40, twoSided);
        INFO("scene " << s << " twoSided " << twoSided);
        renderAndCheck(rast, target, scene, counts);
        if (twoSided)
            for (const Sample& smp : scene.samples) {
                if (!smp.back) continue;
                Sample front = smp;
                front.back = false;
                if (lsbDifference(expectedColor(scene, smp), expectedColor(scene, front)) > 4) ++backDiffers;
            }
    }
    CHECK(counts.failures == 0);
    REQUIRE(counts.samples == 16 * 40);
    INFO("back-facing samples whose back colour differs from the front one: " << backDiffers);
    REQUIRE(backDiffers >= 100);
    requireMostlyUnclamped(counts, 0.5);
}

TEST_CASE("Lighting reference: eight lights at once, one of each kind and attenuation", "[rasterizer][lighting-ref]") {
    Rng rng(8u);
    Rasterizer rast(0);
    Target target(64, 64, false);
    Counts counts;
    for (int s = 0; s < 4; ++s) {
        Scene scene;
        scene.cmd.state.lightCount = MAX_LIGHTS;
        scene.cmd.state.localViewer = s % 2 == 1;
        scene.cmd.state.colorMaterial = s >= 2;
        Uniforms& u = scene.cmd.uniforms;
        randomMaterial(rng, u);
        u.material.shininess = 5;
        const double strength = 0.45;
        const LightKind kinds[MAX_LIGHTS] = {LightKind::Directional, LightKind::Directional, LightKind::Point,
                                             LightKind::Point,       LightKind::Point,       LightKind::Point,
                                             LightKind::Spot,        LightKind::Spot};
        for (int i = 0; i < MAX_LIGHTS; ++i) u.lights[std::size_t(i)] = randomLight(rng, kinds[i], strength);
        const float att[4][3] = {{1, 0, 0}, {0, 0.3f, 0}, {0, 0, 0.03f}, {0.4f, 0.1f, 0.01f}};
        for (int i = 0; i < 4; ++i) {
            LightParams& L = u.lights[std::size_t(2 + i)];
            L.constantAttenuation = att[i][0];
            L.linearAttenuation = att[i][1];
            L.quadraticAttenuation = att[i][2];
        }
        u.lights[6].spotCutoff = 40;
        u.lights[6].spotExponent = 0;
        u.lights[7].spotCutoff = 70;
        u.lights[7].spotExponent = 3;
        for (const auto& [px, py] : randomPixels(rng, scene.width, scene.height, 64)) {
            const double z = rng.uni(-12, -2);
            scene.add(px, py, z, randomNormal(rng, scene.cmd, scene.litEye(px, py, z)), rng.uni(0.5, 2),
                      rng.color(0, 1, rng.uni()));
        }
        INFO("scene " << s);
        renderAndCheck(rast, target, scene, counts);
    }
    CHECK(counts.failures == 0);
    requireMostlyUnclamped(counts, 0.5);
}

TEST_CASE("Lighting reference: degenerate attenuation k0 = k1 = k2 = 0 contributes nothing",
          "[rasterizer][lighting-ref]") {
    // GL leaves 1/(0 + 0·d + 0·d²) undefined. The rasterizer (src/vertex/Lighting.cpp)
    // lets such a light contribute nothing, ambient included, rather than produce
    // Inf/NaN; the reference does the same. The colour must be finite and equal
    // to that of the same scene without the light — not NaN-clamped black or
    // Inf-saturated white.
    Rng rng(1234u);
    Rasterizer rast(0);
    Target target(64, 64, false), without(64, 64, false);
    Counts counts;
    for (int s = 0; s < 4; ++s) {
        Scene scene = randomScene(rng, Mode::Points, 3, 48);
        scene.cmd.uniforms.lightModelAmbient = {0.05f, 0.05f, 0.05f, 1};
        LightParams& L = scene.cmd.uniforms.lights[1];
        L.position = {0.5f, 0.5f, -5.0f, 1.0f};
        L.ambient = {0.6f, 0.6f, 0.6f, 1};
        L.diffuse = {1, 1, 1, 1};
        L.spotCutoff = 180;
        L.constantAttenuation = L.linearAttenuation = L.quadraticAttenuation = 0;
        INFO("scene " << s);
        renderAndCheck(rast, target, scene, counts);

        Scene reference = scene; // the same scene, light 1 switched off by black colours
        reference.cmd.uniforms.lights[1].ambient = reference.cmd.uniforms.lights[1].diffuse =
            reference.cmd.uniforms.lights[1].specular = {0, 0, 0, 1};
        reference.cmd.uniforms.lights[1].constantAttenuation = 1;
        render(rast, without, reference);
        for (const Sample& smp : scene.samples)
            for (int c = 0; c < 4; ++c) REQUIRE(target.at(smp.px, smp.py, c) == without.at(smp.px, smp.py, c));
    }
    CHECK(counts.failures == 0);
}

TEST_CASE("Lighting reference: spot cut-off edge and exponent", "[rasterizer][lighting-ref]") {
    // One spot light; samples are found by rejection so that the angle between
    // the light→vertex direction and the spot axis is just inside or just outside
    // the cut-off: |cos(angle) − cos(cutoff)| ∈ [1e-4, 1e-2] (margin 1e-4, see
    // the top of the file). Normals face the light so the spot's contribution
    // is large; the exponent keeps cos(cutoff)^e ≥ 0.3 at the edge.
    Rng rng(4242u);
    Rasterizer rast(0);
    Target target(64, 64, false);
    Counts counts;
    int inside = 0, outside = 0, insideVisible = 0;
    for (int s = 0; s < 24; ++s) {
        Scene scene;
        PipelineState& st = scene.cmd.state;
        Uniforms& u = scene.cmd.uniforms;
        st.lightCount = 1;
        st.localViewer = rng.coin();
        randomMaterial(rng, u);
        u.material.diffuse = rng.color(0.5, 1, 1);
        u.lightModelAmbient = {0.02f, 0.02f, 0.02f, 1};
        u.material.emission = {0, 0, 0, 1};
        LightParams& L = u.lights[0];
        L = randomLight(rng, LightKind::Spot, 1.0);
        L.diffuse = rng.color(0.6, 1.0);
        L.ambient = rng.color(0, 0.1);
        // Not exactly 90°: there cos(cutoff) = 0 and the spec compares the
        // *clamped* P_pliV ⊙ ŝ_dli with it, so every vertex behind the light sits
        // exactly on the edge (0 ≥ 0): the rasterizer's float cos(90°) ≈ −4e-8
        // puts them inside (with exponent 0, fully lit: 0^0 = 1), the double
        // cos(90°) ≈ 6e-17 outside. 89° keeps the margin.
        const double cutoff = s < 2 ? 89.0 : rng.uni(5, 89);
        L.spotCutoff = float(cutoff);
        const double cosCutoff = std::cos(cutoff * std::numbers::pi / 180.0);
        const double maxExponent = cosCutoff > 0.05 ? std::min(128.0, std::log(0.3) / std::log(cosCutoff)) : 0.0;
        L.spotExponent = float(s % 3 == 0 ? 0.0 : rng.uni(0, maxExponent));
        const RefVec3 P = lightPoint(L);
        const RefVec3 axis = unit({L.spotDirection[0], L.spotDirection[1], L.spotDirection[2]});
        // The float cosine (what the rasterizer compares with) and the double one
        // must agree by far less than the margin; in-range by construction.
        for (const auto& [px, py] : randomPixels(rng, scene.width, scene.height, scene.width * scene.height)) {
            if (scene.samples.size() >= 48) break;
            for (int attempt = 0; attempt < 8; ++attempt) {
                const double z = rng.uni(-12, -2);
                const RefVec3 V = scene.litEye(px, py, z);
                const double cosAngle = dot(unit(sub(V, P)), axis);
                const double gap = cosAngle - cosCutoff;
                if (std::abs(gap) < 1e-4 || std::abs(gap) > 1e-2) continue;
                const RefVec3 vp = unit(sub(P, V));
                scene.add(px, py, z, unit(add(vp, mul(rng.direction(), 0.3))), 1.0, rng.color(0, 1));
                const Sample& smp = scene.samples.back();
                if (gap > 0) {
                    ++inside;
                    Scene off = scene;
                    off.cmd.state.lightCount = 0;
                    if (lsbDifference(expectedColor(scene, smp), expectedColor(off, smp)) > 8) ++insideVisible;
                } else {
                    ++outside;
                }
                break;
            }
        }
        INFO("scene " << s << " cutoff " << cutoff << " exponent " << L.spotExponent);
        renderAndCheck(rast, target, scene, counts);
    }
    CHECK(counts.failures == 0);
    INFO("inside " << inside << " (visibly lit " << insideVisible << "), outside " << outside);
    REQUIRE(inside >= 200);
    REQUIRE(outside >= 200);
    REQUIRE(insideVisible >= inside / 2);
}

TEST_CASE("Lighting reference: specular with shininess 0, 1, 5 and 128, infinite and local viewer",
          "[rasterizer][lighting-ref]") {
    // (n⊙ĥ)^0 = 1 where n⊙VP > 0, and 0 where n⊙VP = 0 through f_i: the normals
    // below include ones facing away from the light, ones facing it and ones
    // near the half vector.
    Rng rng(99u);
    Rasterizer rast(0);
    Target target(64, 64, false);
    Counts counts;
    int specularVisible = 0, facingAway = 0;
    for (float shininess : {0.0f, 1.0f, 5.0f, 128.0f})
        for (bool local : {false, true})
            for (LightKind kind : {LightKind::Directional, LightKind::Point}) {
                Scene scene;
                PipelineState& st = scene.cmd.state;
                Uniforms& u = scene.cmd.uniforms;
                st.lightCount = 1;
                st.localViewer = local;
                randomMaterial(rng, u);
                u.material.shininess = shininess;
                u.material.diffuse = rng.color(0, 0.4, 1);
                u.material.specular = rng.color(0.5, 1, 1);
                u.lights[0] = randomLight(rng, kind, 0.8);
                u.lights[0].constantAttenuation = 1;
                u.lights[0].linearAttenuation = u.lights[0].quadraticAttenuation = 0;
                for (const auto& [px, py] : randomPixels(rng, scene.width, scene.height, 60)) {
                    const double z = rng.uni(-12, -2);
                    const RefVec3 V = scene.litEye(px, py, z);
                    const RefVec3 vp = towardsLight(u.lights[0], V);
                    RefVec3 n;
                    switch (scene.samples.size() % 3) {
                    case 0: { // facing away: n⊙VP = 0, so f_i = 0 and no specular even for s = 0
                        n = rng.direction();
                        if (dot(n, vp) > 0) n = sub(n, mul(vp, 2 * dot(n, vp)));
                        ++facingAway;
                        break;
                    }
                    case 1: n = unit(add(vp, mul(rng.direction(), 0.8))); break;
                    default: n = randomNormal(rng, scene.cmd, V); break;
                    }
                    scene.add(px, py, z, n, 1.0, rng.color(0, 1));
                    Scene dull = scene;
                    dull.cmd.uniforms.material.specular = {0, 0, 0, 1};
                    if (lsbDifference(expectedColor(scene, scene.samples.back()),
                                      expectedColor(dull, scene.samples.back())) > 4)
                        ++specularVisible;
                }
                INFO("shininess " << shininess << " local " << local << " kind " << int(kind));
                renderAndCheck(rast, target, scene, counts);
            }
    CHECK(counts.failures == 0);
    INFO("samples with visible specular " << specularVisible << ", facing away " << facingAway);
    REQUIRE(specularVisible >= 150);
    REQUIRE(facingAway >= 150);
}

TEST_CASE("Lighting reference: emission and light-model ambient alone, alpha from the diffuse alpha",
          "[rasterizer][lighting-ref]") {
    // No light: c = e_cm + a_cm·a_cs. Alpha is d_cm's alpha: the material's, or
    // the vertex colour's with colour material.
    Rng rng(5u);
    Rasterizer rast(0);
    Target target(64, 64, false);
    Counts counts;
    for (int lights : {0, 2})
        for (bool colorMaterial : {false, true}) {
            Scene scene = randomScene(rng, Mode::Points, lights, 64);
            scene.cmd.state.colorMaterial = colorMaterial;
            scene.cmd.uniforms.material.emission = rng.color(0.05, 0.4, 1);
            scene.cmd.uniforms.lightModelAmbient = rng.color(0.1, 0.5, 1);
            scene.cmd.uniforms.material.diffuse[3] = 0.3f;
            INFO("lights " << lights << " colorMaterial " << colorMaterial);
            renderAndCheck(rast, target, scene, counts);
            for (const Sample& smp : scene.samples) {
                const double alpha = colorMaterial ? smp.color[3] : 0.3;
                REQUIRE(std::abs(double(target.at(smp.px, smp.py, 3)) - alpha * 255.0) <= 0.5 + 1e-9);
            }
        }
    CHECK(counts.failures == 0);
}

TEST_CASE("Lighting reference: GL_NORMALIZE with non-unit normals and a scaling model-view",
          "[rasterizer][lighting-ref]") {
    Rng rng(31u);
    Rasterizer rast(0);
    Target target(64, 64, false);
    Counts counts;
    for (int s = 0; s < 6; ++s) {
        Scene scene = randomScene(rng, Mode::Points, 3, 1); // lights and material; samples below
        scene.samples.clear();
        scene.cmd.state.normalize = true;
        const RefVec3 scale = s % 2 == 0 ? RefVec3{2.5, 2.5, 2.5} : RefVec3{0.4, 1.7, 3.0};
        scene.setModelView(ModelView::make(rng.direction(), rng.uni(0, 6.28), scale, {0.5, -0.3, 0.2}));
        for (const auto& [px, py] : randomPixels(rng, scene.width, scene.height, 64)) {
            const double z = rng.uni(-12, -2);
            scene.add(px, py, z, randomNormal(rng, scene.cmd, scene.litEye(px, py, z)), rng.uni(0.1, 10.0),
                      rng.color(0, 1, rng.uni()));
        }
        INFO("scene " << s);
        renderAndCheck(rast, target, scene, counts);
    }
    CHECK(counts.failures == 0);
    requireMostlyUnclamped(counts, 0.5);
}

TEST_CASE("Lighting reference: GL_RESCALE_NORMAL with a uniformly scaled model-view",
          "[rasterizer][lighting-ref]") {
    // Unit object normals, model-view = rotation · uniform scale s: the eye normal
    // M⁻ᵀ·n has length 1/s, and rescaling by f = 1/|third row of M⁻¹| = s makes
    // it unit again, so the colour equals that of the unscaled (rigid) model-view.
    // With GL_NORMALIZE on as well normalizing wins (non-unit normals then).
    // Last, two non-uniform scales against the reference alone: f is §2.11.3's
    // 1/sqrt(m31² + m32² + m33²) of M⁻¹ (the normal matrix's third *column*),
    // and the rescaled normal is then not unit.
    Rng rng(2718u);
    Rasterizer rast(0);
    Target target(64, 64, false), rigid(64, 64, false);
    Counts counts;
    int scaleMatters = 0;
    for (int s = 0; s < 10; ++s) {
        const bool normalizeToo = s == 6 || s == 7, uniform = s < 8;
        Scene scene = randomScene(rng, Mode::Points, 2, 1);
        scene.samples.clear();
        scene.cmd.state.normalize = normalizeToo;
        scene.cmd.state.rescaleNormal = true;
        const double k = s % 2 == 0 ? rng.uni(0.25, 0.7) : rng.uni(1.5, 4.0);
        const RefVec3 axis = rng.direction();
        const double angle = rng.uni(0, 6.28);
        const RefVec3 translation = {0.2, 0.1, -0.4};
        Scene unscaled = scene;
        scene.setModelView(ModelView::make(
            axis, angle, uniform ? RefVec3{k, k, k} : RefVec3{rng.uni(0.3, 3), rng.uni(0.3, 3), rng.uni(0.3, 3)},
            translation));
        unscaled.setModelView(ModelView::make(axis, angle, {1, 1, 1}, translation));
        unscaled.cmd.state.rescaleNormal = false;
        unscaled.cmd.state.normalize = true;
        for (const auto& [px, py] : randomPixels(rng, scene.width, scene.height, 48)) {
            const double z = rng.uni(-12, -2);
            const RefVec3 n = randomNormal(rng, scene.cmd, scene.litEye(px, py, z));
            const Vec4 color = rng.color(0, 1, rng.uni());
            scene.add(px, py, z, n, normalizeToo ? rng.uni(0.2, 5) : 1.0, color);
            unscaled.add(px, py, z, n, 1.0, color);
            // Without rescaling (and without normalizing) the colour would differ.
            Scene plain = scene;
            plain.cmd.state.rescaleNormal = false;
            if (!normalizeToo && uniform &&
                lsbDifference(expectedColor(scene, scene.samples.back()), expectedColor(plain, plain.samples.back())) >
                    4)
                ++scaleMatters;
        }
        INFO("scene " << s << " scale " << k << " uniform " << uniform << " normalize " << normalizeToo);
        renderAndCheck(rast, target, scene, counts);
        if (!uniform) continue;
        render(rast, rigid, unscaled);
        for (const Sample& smp : scene.samples)
            for (int c = 0; c < 4; ++c)
                CHECK(std::abs(int(target.at(smp.px, smp.py, c)) - int(rigid.at(smp.px, smp.py, c))) <= 1);
    }
    CHECK(counts.failures == 0);
    INFO("samples where the unrescaled normal would change the colour: " << scaleMatters);
    REQUIRE(scaleMatters >= 100);
}

namespace {

/// A large triangle in the plane through Q with normal N (facing the viewer),
/// its corners on the view rays through three window points.
struct BigTriangle {
    static constexpr int SIZE = 128;
    Frustum frustum;
    RefVec3 Q{0.2, -0.1, -4.0}, N = unit({0.25, -0.15, 1.0});
    /// Window corners (y down), counter-clockwise as seen on the screen: front-facing.
    std::array<std::array<double, 2>, 3> window{{{6.0, 10.0}, {28.0, 122.0}, {122.0, 18.0}}};
    std::array<RefVec3, 3> eye{};
    bool back = false; ///< wound clockwise (back-facing), the light behind it
    std::vector<float> pos, nrm;

    explicit BigTriangle(bool backFacing) : back(backFacing) {
        for (std::size_t i = 0; i < 3; ++i) eye[i] = underPixel(window[i][0], window[i][1]);
        for (std::size_t i : back ? std::array<std::size_t, 3>{1, 0, 2} : std::array<std::size_t, 3>{0, 1, 2}) {
            pos.insert(pos.end(), {float(eye[i][0]), float(eye[i][1]), float(eye[i][2]), 1.0f});
            nrm.insert(nrm.end(), {float(N[0]), float(N[1]), float(N[2])});
        }
    }
    /// The eye-space point of the plane under window point (wx, wy): the view ray
    /// t·d meets the plane N·(X − Q) = 0 at t = (N·Q)/(N·d).
    RefVec3 underPixel(double wx, double wy) const {
        const RefVec3 d = frustum.ray(wx, wy, SIZE, SIZE);
        return mul(d, dot(N, Q) / dot(N, d));
    }
    RefVec3 centroid() const { return mul(add(add(eye[0], eye[1]), eye[2]), 1.0 / 3.0); }
    /// The smallest window-space distance (pixels) from (x, y) to an edge,
    /// negative outside.
    double insideBy(double x, double y) const {
        double m = 1e30;
        for (std::size_t i = 0; i < 3; ++i) {
            const auto& a = window[i];
            const auto& b = window[(i + 1) % 3];
            const auto& c = window[(i + 2) % 3];
            const double ex = b[0] - a[0], ey = b[1] - a[1], len = std::hypot(ex, ey);
            const double side = (ex * (c[1] - a[1]) - ey * (c[0] - a[0])) > 0 ? 1.0 : -1.0;
            m = std::min(m, side * (ex * (y - a[1]) - ey * (x - a[0])) / len);
        }
        return m;
    }
    DrawCommand command() const {
        DrawCommand cmd = makeDraw(pos);
        cmd.vertices.normal = {nrm.data(), 3, 0};
        cmd.uniforms.projection = frustum.matrix();
        cmd.state.lighting = true;
        cmd.state.lightCount = 1;
        Uniforms& u = cmd.uniforms;
        u.material.ambient = {0.2f, 0.2f, 0.25f, 1};
        u.material.diffuse = {0.45f, 0.35f, 0.3f, 0.8f};
        u.material.specular = {0.9f, 0.85f, 0.8f, 1};
        u.material.emission = {0.02f, 0.01f, 0.0f, 1};
        u.material.shininess = 40;
        u.lightModelAmbient = {0.1f, 0.1f, 0.1f, 1};
        LightParams& L = u.lights[0];
        const RefVec3 P = add(centroid(), mul(N, back ? -0.7 : 0.7)); // close to the lit side
        L.position = {float(P[0]), float(P[1]), float(P[2]), 1.0f};
        L.ambient = {0.05f, 0.05f, 0.05f, 1};
        L.diffuse = {0.5f, 0.5f, 0.45f, 1}; // the highlight peaks below saturation
        L.specular = {0.5f, 0.5f, 0.5f, 1};
        L.constantAttenuation = 0.6f;
        L.linearAttenuation = 0.2f;
        L.quadraticAttenuation = 0.1f;
        return cmd;
    }
};

} // namespace

TEST_CASE("Lighting reference: per-pixel lighting at pixel centres of a large triangle",
          "[rasterizer][lighting-ref]") {
    // Perspective projection (glFrustum), one normal at all three corners, a
    // point light 0.7 above the triangle. Each pixel centre at least 1.5 px
    // inside must show the reference evaluated at the eye-space point under it
    // (ray ∩ plane), within 1 LSB: the interpolated eye position differs from
    // that point only by float error and the 1/256-pixel vertex snapping
    // (≲ 10⁻⁴ eye units here, ≪ 1 LSB of colour change).
    // Per-vertex lighting misses the highlight between the vertices. Also a
    // back-facing (clockwise) triangle with two-sided lighting, lit with −n by a
    // light behind it.
    const int S = BigTriangle::SIZE;
    Rasterizer rast(0);
    for (int variant = 0; variant < 4; ++variant) {
        const bool local = variant % 2 == 1, back = variant >= 2;
        INFO("local viewer " << local << " back " << back);
        const BigTriangle tri(back);
        DrawCommand cmd = tri.command();
        cmd.state.localViewer = local;
        cmd.state.twoSidedLighting = back;
        cmd.state.perPixelLighting = true;
        Target perPixel(S, S, false), perVertex(S, S, false);
        for (Target* t : {&perPixel, &perVertex}) {
            rast.beginFrame(t->surfaces(), t->fullViewport());
            rast.draw(cmd);
            rast.finish();
            cmd.state.perPixelLighting = false;
        }
        int checked = 0, failures = 0;
        double brightest = -1;
        int bx = 0, by = 0;
        for (int y = 0; y < S; ++y)
            for (int x = 0; x < S; ++x) {
                if (tri.insideBy(x + 0.5, y + 0.5) < 1.5) continue;
                const RefVec3 P = tri.underPixel(x + 0.5, y + 0.5);
                const RefVec4 e = referenceLighting(cmd.state, cmd.uniforms, {P[0], P[1], P[2], 1.0}, tri.N,
                                                    {1, 1, 1, 1}, back);
                ++checked;
                double err = 0;
                for (int c = 0; c < 4; ++c)
                    err = std::max(err, std::abs(double(perPixel.at(x, y, c)) - e[std::size_t(c)] * 255.0));
                if (err > 1.0 && ++failures <= 10)
                    UNSCOPED_INFO("pixel " << x << "," << y << " expected " << e[0] * 255 << " " << e[1] * 255 << " "
                                           << e[2] * 255 << " " << e[3] * 255 << " got " << int(perPixel.at(x, y, 0))
                                           << " " << int(perPixel.at(x, y, 1)) << " " << int(perPixel.at(x, y, 2))
                                           << " " << int(perPixel.at(x, y, 3)));
                CHECK(err <= 1.0);
                if (e[0] > brightest) {
                    brightest = e[0];
                    bx = x;
                    by = y;
                }
            }
        CHECK(failures == 0);
        REQUIRE(checked > 3000);
        if (back) continue;
        // The highlight: near the middle, far from the corners, much brighter
        // than the per-vertex (Gouraud) colour there.
        INFO("highlight at " << bx << "," << by << " reference " << brightest * 255 << " per-pixel "
                             << int(perPixel.at(bx, by, 0)) << " per-vertex " << int(perVertex.at(bx, by, 0)));
        REQUIRE(brightest * 255 > 150);
        REQUIRE(brightest * 255 < 250);
        for (const auto& w : tri.window) REQUIRE(std::hypot(bx + 0.5 - w[0], by + 0.5 - w[1]) > 30);
        CHECK(int(perPixel.at(bx, by, 0)) - int(perVertex.at(bx, by, 0)) > 80);
    }
}

TEST_CASE("Lighting reference: per-pixel lighting with flat shading lights the provoking vertex",
          "[rasterizer][lighting-ref]") {
    Rng rng(606u);
    Rasterizer rast(0);
    Target target(64, 64, false);
    Counts counts;
    for (int s = 0; s < 4; ++s) {
        Scene scene = randomScene(rng, Mode::FlatTriangles, 1 + rng.pick(MAX_LIGHTS), 40, s % 2 == 0);
        scene.cmd.state.perPixelLighting = true;
        INFO("scene " << s);
        renderAndCheck(rast, target, scene, counts);
    }
    CHECK(counts.failures == 0);
}
